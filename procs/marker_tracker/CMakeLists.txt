# femservo_marker_tracker: CAMERA_RGBD -> FEATURE_POINTS (ViSP AprilTag 36h11).
add_executable(femservo_marker_tracker main.cc marker_tracker_config.cc)
target_link_libraries(femservo_marker_tracker PRIVATE femservo::perception_lcm)
