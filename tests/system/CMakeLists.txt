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
