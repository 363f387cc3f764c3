# femservo::perception — pure perception core (no LCM): the simulated RGB-D
# camera (z-buffer rasterizer, AprilTag textures, D435-like depth noise),
# colour segmentation to a point cloud, AprilTag feature points, and the
# eye-to-hand calibration. PCL is confined to cloud_filter.cc and cloud_io.cc,
# ViSP to apriltag_tracker.cc and hand_eye_calibration.cc (slow headers).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(VISP REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters io kdtree search)

# The scene the simulated camera sees, alone: the simulated world's object
# reports its truth with it and needs nothing else of perception.
add_library(femservo_scene_truth scene_truth.cc)
add_library(femservo::scene_truth ALIAS femservo_scene_truth)
target_link_libraries(femservo_scene_truth PUBLIC femservo::options Eigen3::Eigen)

add_library(femservo_perception
  apriltag_texture.cc
  apriltag_tracker.cc
  camera_intrinsics.cc
  cloud_filter.cc
  cloud_io.cc
  color_segmenter.cc
  depth_noise_model.cc
  depth_registration.cc
  hand_eye_calibration.cc
  hsv_thresholds.cc
  image_codec.cc
  organized_cloud.cc
  pixel_rays.cc
  organized_outlier_filter.cc
  sample_scenes.cc
  sim_camera.cc
  zbuffer_rasterizer.cc)
add_library(femservo::perception ALIAS femservo_perception)
target_link_libraries(femservo_perception
  PUBLIC femservo::options femservo::scene_truth Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE ${VISP_LIBRARIES} ${PCL_LIBRARIES})
target_include_directories(femservo_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS}
  PRIVATE ${VISP_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
target_compile_definitions(femservo_perception PRIVATE ${PCL_DEFINITIONS})

femservo_add_test(NAME perception_test LABEL perception TIMEOUT 300
  SOURCES
    test/zbuffer_rasterizer_test.cc
    test/sim_camera_test.cc
    test/color_segmenter_test.cc
    test/organized_outlier_filter_test.cc
    test/hsv_thresholds_test.cc
    test/apriltag_tracker_test.cc
    test/hand_eye_calibration_test.cc
    test/image_codec_test.cc
    test/camera_lens_test.cc
    test/depth_registration_test.cc
  LIBS femservo::perception)
