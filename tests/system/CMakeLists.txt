femservo_add_test(NAME launch_test LABEL system TIMEOUT 180
  SOURCES launch_test.cc
  LIBS femservo::test_harness)
add_dependencies(launch_test femservo femservo_relay femservo_controller)
femservo_add_test(NAME doctor_test LABEL system TIMEOUT 120
  SOURCES doctor_test.cc
  LIBS femservo::test_harness)
add_dependencies(doctor_test femservo)
femservo_add_test(NAME service_notify_test LABEL system TIMEOUT 60
  SOURCES service_notify_test.cc
  LIBS femservo::test_harness)
add_dependencies(service_notify_test femservo_relay)
if(TARGET femservo_robot_bridge AND TARGET femservo_camera_capture AND TARGET femservo_fem_server)
  femservo_add_test(NAME shipped_deployments_test LABEL system TIMEOUT 240
    SOURCES shipped_deployments_test.cc
    LIBS femservo::test_harness)
  add_dependencies(shipped_deployments_test femservo femservo_robot_bridge femservo_camera_capture femservo_segmenter
    femservo_marker_tracker femservo_fem_server femservo_controller femservo_sim_world)
endif()
if(TARGET femservo_robot_bridge AND TARGET femservo_camera_capture AND TARGET femservo_fem_server)
  # Installs the build into a temporary prefix and runs from there.
  femservo_add_test(NAME install_test LABEL system TIMEOUT 600 SERIAL
    SOURCES install_test.cc
    LIBS femservo::test_harness)
  target_compile_definitions(install_test PRIVATE FEMSERVO_CMAKE_COMMAND="${CMAKE_COMMAND}"
    FEMSERVO_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(install_test femservo femservo_robot_bridge femservo_camera_capture femservo_segmenter
    femservo_marker_tracker femservo_fem_server femservo_controller femservo_sim_world femservo_relay)
endif()
if(TARGET femservo_robot_bridge)
  femservo_add_test(NAME sim_time_launch_test LABEL system TIMEOUT 120
    SOURCES sim_time_launch_test.cc
    LIBS femservo::test_harness)
  add_dependencies(sim_time_launch_test femservo femservo_controller femservo_robot_bridge)
endif()
if(TARGET femservo_sim_world AND TARGET femservo_robot_bridge)
  femservo_add_test(NAME sim_world_test LABEL system TIMEOUT 120
    SOURCES sim_world_test.cc
    LIBS femservo::test_harness)
  add_dependencies(sim_world_test femservo femservo_sim_world femservo_robot_bridge)
endif()
if(TARGET femservo_fem_server)
  # Replays logs/sample_task.lcmlog (made by scripts/record_sample) into fresh processes.
  femservo_add_test(NAME replay_rerun_test LABEL system TIMEOUT 240 SERIAL
    SOURCES replay_rerun_test.cc
    LIBS femservo::test_harness)
  add_dependencies(replay_rerun_test femservo femservo_fem_server femservo_controller)
endif()
# Issue 8: the system over two network namespaces (root only; skipped otherwise).
if(TARGET femservo::test_two_hosts AND TARGET femservo_fem_server AND TARGET femservo_camera_capture)
  femservo_add_test(NAME across_machines_test LABEL system TIMEOUT 120 SERIAL
    SOURCES across_machines_test.cc
    LIBS femservo::test_two_hosts)
  add_dependencies(across_machines_test ${two_host_processes})
endif()
