# femservo_camera_capture: CAMERA_RGBD from the simulated camera (default) or
# a RealSense (only when librealsense2 is found; not on the Debian 12 image).
find_package(realsense2 QUIET)
add_library(femservo_camera_config camera_capture_config.cc)
add_library(femservo::camera_config ALIAS femservo_camera_config)
target_link_libraries(femservo_camera_config PUBLIC femservo::perception_lcm)
add_executable(femservo_camera_capture main.cc sim_rgbd_source.cc)
target_link_libraries(femservo_camera_capture PRIVATE femservo::camera_config)
if(realsense2_FOUND)
  target_sources(femservo_camera_capture PRIVATE realsense_rgbd_source.cc)
  target_link_libraries(femservo_camera_capture PRIVATE realsense2::realsense2)
  target_compile_definitions(femservo_camera_capture PRIVATE FEMSERVO_HAVE_REALSENSE)
endif()
