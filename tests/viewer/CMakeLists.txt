femservo_add_test(NAME viewer_test LABEL viewer TIMEOUT 180 SERIAL
  SOURCES viewer_test.cc viewer_test_util.cc synthetic_session.cc
  LIBS femservo::test_harness femservo::viewer_core)
add_dependencies(viewer_test femservo_viewer)
