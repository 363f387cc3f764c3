# femservo_camera_capture: CAMERA_RGBD from the simulated camera (default), a
# RealSense (librealsense2) or a recorded sequence on disk (files).
find_package(realsense2 QUIET)
add_library(femservo_camera_config camera_capture_config.cc)
add_library(femservo::camera_config ALIAS femservo_camera_config)
target_link_libraries(femservo_camera_config PUBLIC femservo::perception_lcm)

# Recorded sequences in the TUM RGB-D layout: the files backend reads them,
# femservo export-frames writes them.
add_library(femservo_tum_sequence tum_sequence.cc tum_sequence_writer.cc)
add_library(femservo::tum_sequence ALIAS femservo_tum_sequence)
target_link_libraries(femservo_tum_sequence PUBLIC femservo::runtime femservo::perception)

# The process without its realsense backend; each binary adds main.cc and
# source_factory.cc with the backend it links.
add_library(femservo_camera_process STATIC camera_process.cc depth_range_check.cc files_rgbd_source.cc
  sim_rgbd_source.cc)
target_link_libraries(femservo_camera_process PUBLIC femservo::camera_config femservo::tum_sequence)

add_executable(femservo_camera_capture main.cc source_factory.cc)
target_link_libraries(femservo_camera_capture PRIVATE femservo_camera_process)

# The realsense backend, against the real library when it is found...
if(realsense2_FOUND)
  add_library(femservo_camera_realsense STATIC realsense_rgbd_source.cc)
  target_link_libraries(femservo_camera_realsense PUBLIC femservo::runtime femservo::perception realsense2::realsense2)
  target_link_libraries(femservo_camera_capture PRIVATE femservo_camera_realsense)
  target_compile_definitions(femservo_camera_capture PRIVATE FEMSERVO_HAVE_REALSENSE)
endif()

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  # ...and always against the stand-in of the librealsense2 API it uses
  # (test/mock_realsense), so the backend is compiled and exercised in CI:
  # alone, and in a camera_capture binary whose device a test scripts.
  add_library(femservo_camera_realsense_mock STATIC realsense_rgbd_source.cc test/mock_realsense/mock_device.cc)
  target_include_directories(femservo_camera_realsense_mock BEFORE PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test/mock_realsense)
  target_link_libraries(femservo_camera_realsense_mock PUBLIC femservo::runtime femservo::perception)
  add_executable(femservo_camera_capture_rs_standin main.cc source_factory.cc)
  target_link_libraries(femservo_camera_capture_rs_standin PRIVATE femservo_camera_process femservo_camera_realsense_mock)
  target_compile_definitions(femservo_camera_capture_rs_standin PRIVATE FEMSERVO_HAVE_REALSENSE)

  femservo_add_test(NAME camera_realsense_backend_test LABEL perception
    SOURCES test/realsense_backend_test.cc
    LIBS femservo_camera_realsense_mock femservo::perception_translators)
  femservo_add_test(NAME camera_files_backend_test LABEL perception
    SOURCES test/tum_sequence_test.cc test/files_backend_test.cc test/depth_range_check_test.cc
    LIBS femservo_camera_process)
endif()
