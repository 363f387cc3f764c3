# Paper experiment 2 at the paper's scale: the foam column, its bottom clamped,
# one feature point near its top moved 150 mm sideways; lambda = 1.5.
# The twist saturation is raised to 0.25 m/s for this run (config/controller.yaml
# keeps 0.10): at 0.10 m/s a 150 mm error alone takes 1.5 s to cover.
fixed: true
world: ../sim_world_column.yaml
model: ../fem_server_column.yaml
controller: ../controller_fast.yaml
start_after: 1.5
marker_tracker: ../marker_tracker_arch.yaml
name: c3b
duration: 10
features_from: ideal
task: {features: [1], offsets: [[0.28, 0, 0.0]], tolerance: 0.002, hold: 0.3}
