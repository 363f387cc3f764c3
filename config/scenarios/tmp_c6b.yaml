# Paper experiment 3: two feature points (the block's two top markers, 3 cm
# apart), whose targets need a rotation of the gripper: one goes toward the
# camera, the other away, both up. The block hangs free from the gripper.
fixed: false
world: ../sim_world.yaml
model: ../fem_server.yaml
start_after: 1.5
name: c6b
duration: 10
features_from: markers
task: {features: [1, 2], offsets: [[-0.01, 0, 0, 0.01, 0, 0]], tolerance: 0.002, hold: 0.3}
