# femservo_marker_tracker: CAMERA_RGBD -> FEATURE_POINTS (ViSP AprilTag 36h11).
add_library(femservo_marker_tracker_config marker_tracker_config.cc)
add_library(femservo::marker_tracker_config ALIAS femservo_marker_tracker_config)
target_link_libraries(femservo_marker_tracker_config PUBLIC femservo::perception_lcm)
add_executable(femservo_marker_tracker main.cc)
target_link_libraries(femservo_marker_tracker PRIVATE femservo::marker_tracker_config)
