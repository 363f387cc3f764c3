# fem_server: the tracked model as a library (unit tests, bench) and the process.
add_library(femservo_fem_server_core tracked_model.cc pose_history.cc cloud_motion.cc)
add_library(femservo::fem_server_core ALIAS femservo_fem_server_core)
target_link_libraries(femservo_fem_server_core PUBLIC femservo::common femservo::fem_common femservo::fem_tracking)

add_executable(femservo_fem_server main.cc fem_server_node.cc)
target_link_libraries(femservo_fem_server PRIVATE femservo::fem_server_translators)

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(test)
endif()
