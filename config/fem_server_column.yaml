# fem_server with the foam column model (433 nodes); see config/fem_server.yaml
# for every key. The truth (config/sim_world_column.yaml) is 30 % stiffer.
object:
  mesh: fem_server/objects/foam_column.msh
  young_modulus: 50000        # Pa
  poisson_ratio: 0.35
  density: 40                 # kg/m^3
  rayleigh_mass: 0.1          # 1/s
  rayleigh_stiffness: 0.01    # s
  fixed: true                 # the "static" group (the bottom face) is clamped
  features: [{group: feature_1, id: 1}, {group: feature_2, id: 2}, {group: feature_3, id: 3}]
  X_GM:                       # as config/sim_world_column.yaml
    translation: [-0.025, 0.025, 0.25]
    rpy: [3.14159265358979, 0.0, 0.0]
