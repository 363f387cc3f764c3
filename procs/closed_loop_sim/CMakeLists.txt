# The closed-loop simulator: the processes' cores composed on a simulated clock.
add_library(femservo_closed_loop scenario.cc closed_loop.cc plots.cc
  convergence_metrics.cc feature_errors.cc periodic_schedule.cc trace_csv.cc trace_session.cc)
add_library(femservo::closed_loop ALIAS femservo_closed_loop)
target_link_libraries(femservo_closed_loop PUBLIC femservo::runtime femservo::fem_server_translators femservo::sim_object
  femservo::controller_config femservo::controller_translators femservo::bridge_config femservo::segmenter_config
  femservo::marker_tracker_config femservo::camera_config femservo::plots)

add_executable(femservo_sim main.cc)
target_link_libraries(femservo_sim PRIVATE femservo::closed_loop)

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(test)
endif()
