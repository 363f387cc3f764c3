# Process-level tests of fem_server: bad clouds against fake publishers, and
# the whole simulated chain sim_world -> camera_capture -> segmenter ->
# fem_server with the simulated robot.
femservo_add_test(NAME fem_server_rejects_test LABEL fem_server TIMEOUT 120
  SOURCES rejects_test.cc
  LIBS femservo::test_harness)
add_dependencies(fem_server_rejects_test femservo_fem_server)
if(TARGET femservo_camera_capture AND TARGET femservo_segmenter AND TARGET femservo_robot_bridge)
  femservo_add_test(NAME fem_server_pipeline_test LABEL fem_server TIMEOUT 300 SERIAL
    SOURCES pipeline_test.cc
    LIBS femservo::test_harness)
  add_dependencies(fem_server_pipeline_test femservo_fem_server femservo_sim_world femservo_camera_capture
                   femservo_segmenter femservo_robot_bridge)
endif()
