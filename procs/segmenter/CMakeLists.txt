# femservo_segmenter: CAMERA_RGBD -> OBJECT_CLOUD, and the HSV calibration helper.
add_library(femservo_segmenter_config segmenter_config.cc)
add_library(femservo::segmenter_config ALIAS femservo_segmenter_config)
target_link_libraries(femservo_segmenter_config PUBLIC femservo::perception_lcm)
add_executable(femservo_segmenter main.cc threshold_calibration.cc)
target_link_libraries(femservo_segmenter PRIVATE femservo::segmenter_config)
