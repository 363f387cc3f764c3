femservo_add_test(NAME fem_server_tracked_model_test LABEL fem_server TIMEOUT 300
  SOURCES tracked_model_test.cc
  LIBS femservo::fem_server_translators)
femservo_add_test(NAME fem_server_pose_history_test LABEL fem_server
  SOURCES pose_history_test.cc
  LIBS femservo::fem_server_core)
