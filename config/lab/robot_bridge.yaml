# robot_bridge on the lab's Panda through libfranka 0.9 (deploy/lab-*.yaml).
# Keys not given here take their defaults (femservo_robot_bridge
# --print-config prints them all). Nothing moves until an operator arms it:
# `femservo arm` (docs/OPERATIONS.md, "Running on the real robot").
backend: franka
auto_arm: false              # refused with backend franka in any case: arming is the operator's
realtime: true               # SCHED_FIFO + mlockall: give the user rtprio 95 and memlock (docs/OPERATIONS.md)
franka:
  address: 172.16.0.2        # the robot's FCI address (Desk: Settings > Network): replace with yours
  limit_rate: true           # libfranka's rate limiter, a second line of defence
  cutoff_frequency: 100      # Hz, libfranka's command low-pass
# The camera in the robot base. Replace these two lines with the fragment
# `femservo calibrate --output FILE` writes (the same key, the same format);
# until then the camera's frame is a guess and the twists it gives are wrong.
X_BC:
  translation: [0.32, -0.55, 0.60]
  rpy: [-1.9, 0.0, 0.0]
X_EG:                        # gripper centre G in the Franka Hand's TCP frame E (0.1034 m past the flange):
  translation: [0.0, 0.0, 0.0]   # where the fingers hold the object, if not at the TCP
workspace: {min: [0.25, -0.45, 0.10], max: [0.75, 0.45, 0.70]}   # G, m, in B: keep it inside the table's free space
margins: {velocity: 0.3, acceleration: 0.2, jerk: 0.1, cartesian: 0.3, position_margin: 0.05}
commands: {timeout: 0.05, max_future: 0.02, max_latency: 0.1}   # s
heartbeat_timeout: 1.0       # s without the controller's HEARTBEAT: ramp to rest
key_file: /etc/femservo/command.key   # `femservo keygen /etc/femservo/command.key`, mode 0600, the same on every host
