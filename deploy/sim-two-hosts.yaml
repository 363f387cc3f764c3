# The simulated system over two machines, as deploy/lab-two-hosts.yaml but
# with sim_world (the stand-in for the real object) on the robot PC. Run on
# each machine (README, "Deployment across machines"):
#   femservo launch deploy/sim-two-hosts.yaml --host fem-host
#   femservo launch deploy/sim-two-hosts.yaml --host robot-host
# tests/system/across_machines_test.cc runs this file in two network
# namespaces (its URL's port and its key_file replaced).
name: sim-two-hosts
lcm_url: "udpm://239.255.76.67:7667?ttl=1"   # ttl=1: the lab network, one hop
key_file: /etc/femservo/command.key           # command key (femservo keygen), the same on both hosts (docs/SECURITY.md)
processes:
  - {name: fem_server, binary: femservo_fem_server, config: ../config/fem_server.yaml, host: fem-host}
  - {name: robot_bridge, binary: femservo_robot_bridge, config: ../config/robot_bridge.yaml, host: robot-host}
  - {name: sim_world, binary: femservo_sim_world, config: ../config/sim_world.yaml, host: robot-host}
  - {name: camera_capture, binary: femservo_camera_capture, host: robot-host}
  - {name: segmenter, binary: femservo_segmenter, config: ../config/segmenter.yaml, host: robot-host}
  - {name: marker_tracker, binary: femservo_marker_tracker, config: ../config/marker_tracker.yaml, host: robot-host}
  - {name: controller, binary: femservo_controller, config: ../config/controller.yaml, host: robot-host}
