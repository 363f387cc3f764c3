# Paper experiment 1: the free foam block hanging from the gripper, one
# feature point far from the gripper, two successive targets.
name: exp1
duration: 10.0
fixed: false
world: ../sim_world.yaml
model: ../fem_server.yaml
features_from: markers
start_after: 1.5
task:
  features: [1]
  offsets: [[0.0, -0.02, 0.0], [0.02, -0.02, 0.0]]   # up 2 cm, then 2 cm right
  tolerance: 0.002
  hold: 0.3
