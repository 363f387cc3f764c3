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
