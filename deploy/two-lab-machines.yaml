# Two lab machines: the FEM on a workstation with more cores, the camera,
# controller and bridge on the PC wired to the robot. Run on each machine:
#   femservo launch deploy/two-lab-machines.yaml           (its hostname picks its processes)
# or write systemd units for both:
#   femservo launch deploy/two-lab-machines.yaml --emit-systemd units/
name: lab
lcm_url: "udpm://239.255.76.67:7667?ttl=1"   # ttl=1: the lab network, one hop
key_file: /etc/femservo/command.key           # command key (femservo keygen), the same on both hosts, mode 0600
processes:
  - {name: fem_server, binary: femservo_fem_server, config: ../config/fem_server.yaml, host: fem-workstation}
  - {name: robot_bridge, binary: femservo_robot_bridge, config: ../config/robot_bridge.yaml, host: robot-pc}
  - {name: camera_capture, binary: femservo_camera_capture, host: robot-pc}
  - {name: segmenter, binary: femservo_segmenter, config: ../config/segmenter.yaml, host: robot-pc}
  - {name: marker_tracker, binary: femservo_marker_tracker, config: ../config/marker_tracker.yaml, host: robot-pc}
  - {name: controller, binary: femservo_controller, config: ../config/controller.yaml, host: robot-pc}
