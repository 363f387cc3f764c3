# robot_bridge: the simulated Panda by default. Every key is optional; the
# values below are the defaults unless marked.
backend: sim                 # sim | franka (only when built with libfranka 0.9)
controller: controller       # HEARTBEAT name watched until an ARM names another
state_rate: 1000             # Hz, ROBOT_STATE
auto_arm: true               # simulation: arm at start (default false; refused with a real backend)
realtime: true               # SCHED_FIFO + mlockall when permitted (HEARTBEAT says when not)
X_BC:                        # camera in the robot base, from `femservo calibrate` (not a default):
  translation: [0.32, -0.55, 0.60]   # 0.55 m in front of the gripper, 0.2 m above it,
  rpy: [-1.9, 0.0, 0.0]              # looking along +y_B and 19 deg down (z_C forward, y_C down)
X_EG:                        # gripper centre G in the hand's TCP frame E
  translation: [0.0, 0.0, 0.0]
margins: {velocity: 0.5, acceleration: 0.3, jerk: 0.1, cartesian: 0.5, position_margin: 0.05}
workspace: {min: [0.2, -0.6, 0.05], max: [0.8, 0.6, 0.8]}   # G, m, in B
commands: {timeout: 0.05, max_future: 0.02, max_latency: 0.25}  # s
heartbeat_timeout: 2.5       # s without the controller's HEARTBEAT: ramp to rest
# key_file: /etc/femservo/command.key   # only GRIPPER_CMDs and ARMs with a valid HMAC-SHA256 under this key are
                             # taken; others are rejected (HEARTBEAT rejected; docs/SECURITY.md). Default: --key-file,
                             # $FEMSERVO_KEY_FILE, else the host key. `femservo keygen FILE` makes one.
# arm_max_age: 5             # s an ARM's stamp may differ from this host's clock
sim: {latency_cycles: 0, packet_loss: 0.0, seed: 1}
