# Everything simulated, on this host (the default deployment).
# femservo launch deploy/sim-one-host.yaml
name: sim-one-host
lcm_url: "udpm://239.255.76.67:7667?ttl=0"   # ttl=0: nothing leaves this host
# No key_file: commands are signed with this user's host key
# (~/.local/state/femservo/command.key, made on first launch; docs/SECURITY.md).
restart: {max_restarts: 5, backoff_initial: 0.5, backoff_max: 10}
processes:
  - {name: robot_bridge, binary: femservo_robot_bridge, config: ../config/robot_bridge.yaml}
  - {name: sim_world, binary: femservo_sim_world, config: ../config/sim_world.yaml}
  - {name: camera_capture, binary: femservo_camera_capture}
  - {name: segmenter, binary: femservo_segmenter, config: ../config/segmenter.yaml}
  - {name: marker_tracker, binary: femservo_marker_tracker, config: ../config/marker_tracker.yaml}
  - {name: fem_server, binary: femservo_fem_server, config: ../config/fem_server.yaml}
  - {name: controller, binary: femservo_controller, config: ../config/controller.yaml}
