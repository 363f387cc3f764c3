# Paper experiment 1: the free foam block hanging from the gripper, one
# feature point far from the gripper, two successive targets.
fixed: false
world: ../sim_world.yaml
model: ../fem_server.yaml
start_after: 1.5
name: c4
duration: 6
features_from: markers
task: {features: [3], offsets: [[0, -0.02, 0]], tolerance: 0.002, hold: 0.3}
