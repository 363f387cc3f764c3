# The browser viewer's delivered update rate (needs the viewer and node).
if(TARGET femservo_viewer AND TARGET femservo::test_harness)
  femservo_add_bench(NAME viewer_bench
    SOURCES viewer_bench.cc ${PROJECT_SOURCE_DIR}/tests/viewer/viewer_test_util.cc
      ${PROJECT_SOURCE_DIR}/tests/viewer/synthetic_session.cc
    LIBS femservo::test_harness femservo::viewer_core)
  add_dependencies(viewer_bench femservo_viewer)
endif()
