# Paper experiment 2: the foam arch with its left foot fixed, one feature
# point on its top, a large initial error; lambda = 1.5 (config/controller.yaml).
name: exp2
duration: 8.0
fixed: true
world: ../sim_world_arch.yaml
model: ../fem_server_arch.yaml
features_from: markers     # the full perception path: rendered camera, segmenter, marker tracker
start_after: 1.5
task:
  features: [1]
  offsets: [[0.0, -0.03, 0.0]]
  tolerance: 0.002
  hold: 0.3
marker_tracker: ../marker_tracker_arch.yaml
