# A disturbance: the free block holds its feature at a target while a 0.3 s
# push (1 N along +x_B on the feature's neighbourhood) knocks it away.
name: push
duration: 8.0
fixed: false
world: ../sim_world.yaml
model: ../fem_server.yaml
features_from: markers
start_after: 1.5
task:
  features: [1]
  offsets: [[0.0, -0.01, 0.0]]
  tolerance: 0.002
  hold: 5.0
push: {at: 4.0, duration: 0.3, force: [1.0, 0.0, 0.0], radius: 0.02}
