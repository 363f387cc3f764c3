# The real system on one PC: a Panda (libfranka 0.9, config/lab/robot_bridge.yaml)
# and a RealSense D435 (config/lab/camera_capture.yaml), everything on the PC
# wired to the robot. Before the first run (docs/OPERATIONS.md, "Running on
# the real robot"): the command key, the robot's FCI address and X_BC from
# `femservo calibrate`. Then
#   femservo launch deploy/lab-one-host.yaml        (nothing moves: robot_bridge waits, idle)
#   femservo arm                                    (the operator arms; the key signs it)
#   femservo task config/scenarios/exp2.yaml
name: lab-one-host
lcm_url: "udpm://239.255.76.67:7667?ttl=0"    # ttl=0: nothing leaves this PC
key_file: /etc/femservo/command.key            # femservo keygen; mode 0600, owned by the user that runs femservo
processes:
  - {name: robot_bridge, binary: femservo_robot_bridge, config: ../config/lab/robot_bridge.yaml}
  - {name: camera_capture, binary: femservo_camera_capture, config: ../config/lab/camera_capture.yaml}
  - {name: segmenter, binary: femservo_segmenter, config: ../config/segmenter.yaml}
  - {name: marker_tracker, binary: femservo_marker_tracker, config: ../config/marker_tracker.yaml}
  - {name: fem_server, binary: femservo_fem_server, config: ../config/fem_server.yaml}
  - {name: controller, binary: femservo_controller, config: ../config/lab/controller.yaml}
