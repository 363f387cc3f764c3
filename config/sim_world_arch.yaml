# sim_world with the foam arch (the second reference object; paper experiment 2:
# its left foot fixed). 30 % stiffer than the model, like config/sim_world.yaml.
object:
  mesh: fem_server/objects/foam_arch_fine.msh
  young_modulus: 65000
  poisson_ratio: 0.3
  density: 45
  rayleigh_mass: 0.05
  rayleigh_stiffness: 0.005
  fixed: false                # true: the bottom ("static" group) is clamped (paper experiment 2)
  features: [{group: feature_1, id: 1}, {group: feature_2, id: 2}, {group: feature_3, id: 3}]
  X_GM:                       # the grasp: the end face x = L of the block centred on G, its top
    translation: [-0.12, -0.03, 0.025]  # face (the two markers) toward the camera: R_GM = Rx(-90 deg)
    rpy: [-1.5707963, 0.0, 0.0]
physics_step: 0.01            # s: 100 Hz, which one core keeps up with beside the camera and the model
truth_rate: 30                # Hz
marker_size: 0.015            # m: the arch's two top markers are 2 cm apart
