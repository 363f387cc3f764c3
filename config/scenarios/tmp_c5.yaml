# Paper experiment 2: the foam arch with its left foot fixed, one feature
# point on its top, a large initial error; lambda = 1.5 (config/controller.yaml).
fixed: true
world: ../sim_world_arch.yaml
model: ../fem_server_arch.yaml
start_after: 1.5
marker_tracker: ../marker_tracker_arch.yaml
name: c5
duration: 8
features_from: markers
model_young_modulus: 50000
world_young_modulus: 50000
task: {features: [1], offsets: [[0.0, -0.03, 0.0]], tolerance: 0.002, hold: 0.3}
