femservo_add_test(NAME viewer_core_test LABEL viewer
  SOURCES viewer_core_test.cc
  LIBS femservo::viewer_core)
