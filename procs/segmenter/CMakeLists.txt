# femservo_segmenter: CAMERA_RGBD -> OBJECT_CLOUD, and the HSV calibration helper.
add_executable(femservo_segmenter main.cc segmenter_config.cc threshold_calibration.cc)
target_link_libraries(femservo_segmenter PRIVATE femservo::perception_lcm)
