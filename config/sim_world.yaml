# sim_world: the simulated true object. Defaults: the finer foam block mesh,
# 30 % stiffer than the model (E 65 kPa vs 50 kPa), nu 0.3, 45 kg/m^3.
object:
  mesh: fem_server/objects/foam_block_fine.msh
  young_modulus: 65000
  poisson_ratio: 0.3
  density: 45
  rayleigh_mass: 0.05
  rayleigh_stiffness: 0.005
  fixed: false                # true: the bottom ("static" group) is clamped (paper experiment 2)
  features: [{group: feature_1, id: 1}, {group: feature_2, id: 2}, {group: feature_3, id: 3}]
  X_GM:                       # the grasp: the end face x = L of the block centred on G, its top
    translation: [-0.10, -0.02, 0.03]   # face (the two markers) toward the camera: R_GM = Rx(-90 deg)
    rpy: [-1.5707963, 0.0, 0.0]
physics_step: 0.01            # s: 100 Hz, which one core keeps up with beside the camera and the model
truth_rate: 100               # Hz: above the camera rate (30), so a frame shows the world at most 10 ms before its tick and carries the stamp of what it shows
marker_size: 0.02             # m
robot_state_timeout: 0.5      # s without ROBOT_STATE: the object holds still, HEARTBEAT degraded
max_push_force: 5.0           # N: a SIM_PUSH above this is rejected and counted
# Keeping up with the clock (the wall clock, or SIM_CLOCK at its time factor):
# over each window, the physics steps' wall and CPU time and the loop's
# missed periods. More than keep_up_tolerance of the periods missed: HEARTBEAT
# degraded, detail "cannot keep up: ... femservo launch --time-factor F", and
# a warning at most every 10 s. On SIM_CLOCK the detail says the factor it follows.
keep_up_window: 2.0           # s of wall time per verdict, [0.5, 60]
keep_up_tolerance: 0.05       # fraction of physics steps missed before it says so, [0, 1]
