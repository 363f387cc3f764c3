femservo_add_test(NAME viewer_test LABEL viewer TIMEOUT 180 SERIAL
  SOURCES viewer_test.cc viewer_test_util.cc synthetic_session.cc
  LIBS femservo::test_harness femservo::viewer_core)
add_dependencies(viewer_test femservo_viewer)

# femservo plot on logs/sample_task.lcmlog against femservo dump; bad input.
if(TARGET femservo::plots_test_util)
  femservo_add_test(NAME plot_command_test LABEL viewer TIMEOUT 120
    SOURCES plot_command_test.cc
    LIBS femservo::test_harness femservo::plots_test_util)
  add_dependencies(plot_command_test femservo)
endif()

# The page against the running simulated system (femservo launch).
if(TARGET femservo_sim_world AND TARGET femservo_camera_capture)
  femservo_add_test(NAME viewer_live_test LABEL viewer TIMEOUT 300 SERIAL
    SOURCES viewer_live_test.cc viewer_test_util.cc synthetic_session.cc
    LIBS femservo::test_harness femservo::viewer_core)
  add_dependencies(viewer_live_test femservo femservo_viewer femservo_sim_world femservo_camera_capture
    femservo_segmenter femservo_marker_tracker femservo_fem_server femservo_controller femservo_robot_bridge)
endif()
