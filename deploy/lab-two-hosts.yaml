# The real system on two PCs: the FEM on a workstation with more cores, the
# bridge, camera, perception and controller on the PC wired to the robot
# (the 1 kHz loop and the images stay there). Run on each PC (its hostname
# picks its processes, or --host):
#   femservo launch deploy/lab-two-hosts.yaml
# or install systemd units for both:
#   femservo launch deploy/lab-two-hosts.yaml --emit-systemd units/
# Configs as in deploy/lab-one-host.yaml; the same key file on both hosts.
name: lab-two-hosts
lcm_url: "udpm://239.255.76.67:7667?ttl=1"    # ttl=1: the lab network, one hop; images stay on robot-pc (ttl=0)
key_file: /etc/femservo/command.key            # the same file on both hosts (femservo keygen, then copy it)
processes:
  - {name: robot_bridge, binary: femservo_robot_bridge, config: ../config/lab/robot_bridge.yaml, host: robot-pc}
  - {name: camera_capture, binary: femservo_camera_capture, config: ../config/lab/camera_capture.yaml, host: robot-pc}
  - {name: segmenter, binary: femservo_segmenter, config: ../config/segmenter.yaml, host: robot-pc}
  - {name: marker_tracker, binary: femservo_marker_tracker, config: ../config/marker_tracker.yaml, host: robot-pc}
  - {name: fem_server, binary: femservo_fem_server, config: ../config/fem_server.yaml, host: fem-workstation}
  - {name: controller, binary: femservo_controller, config: ../config/lab/controller.yaml, host: robot-pc}
