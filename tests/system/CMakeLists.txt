femservo_add_test(NAME launch_test LABEL system TIMEOUT 180
  SOURCES launch_test.cc
  LIBS femservo::test_harness)
add_dependencies(launch_test femservo femservo_relay femservo_controller)
if(TARGET femservo_sim_world AND TARGET femservo_robot_bridge)
  femservo_add_test(NAME sim_world_test LABEL system TIMEOUT 120
    SOURCES sim_world_test.cc
    LIBS femservo::test_harness)
  add_dependencies(sim_world_test femservo_sim_world femservo_robot_bridge)
endif()
# Issue 8: the system over two network namespaces (root only; skipped otherwise).
if(TARGET femservo::test_two_hosts AND TARGET femservo_fem_server AND TARGET femservo_camera_capture)
  femservo_add_test(NAME across_machines_test LABEL system TIMEOUT 120 SERIAL
    SOURCES across_machines_test.cc
    LIBS femservo::test_two_hosts)
  add_dependencies(across_machines_test ${two_host_processes})
endif()
