# sim_world with the foam column (paper experiment 2 at the paper's scale: its
# bottom clamped on a bar, the gripper at its top). 30 % stiffer than the model,
# like config/sim_world.yaml.
object:
  mesh: fem_server/objects/foam_column_fine.msh   # 782 nodes (the model: 433)
  young_modulus: 65000
  poisson_ratio: 0.3
  density: 45
  rayleigh_mass: 0.05
  rayleigh_stiffness: 0.005
  fixed: true                 # the bottom ("static" group) is clamped
  features: [{group: feature_1, id: 1}, {group: feature_2, id: 2}, {group: feature_3, id: 3}]
  X_GM:                       # the grasp: the top face z = H centred on G (G's z down), the front
    translation: [-0.025, 0.025, 0.25]  # face y = 0 (the markers) toward the camera: R_GM = Rx(180 deg)
    rpy: [3.14159265358979, 0.0, 0.0]
physics_step: 0.01            # s
truth_rate: 30                # Hz
marker_size: 0.015            # m: the two top markers are 2 cm apart
