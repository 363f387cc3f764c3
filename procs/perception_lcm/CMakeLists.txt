# femservo::perception_lcm — translators between LCM messages and the
# perception core's structs, and the frame queue shared by the segmenter and
# the marker tracker. No logic of its own beyond checks and conversions.
add_library(femservo_perception_lcm
  cloud_translator.cc
  feature_translator.cc
  library_threads.cc
  rgbd_frame_queue.cc
  rgbd_frame_translator.cc
  truth_translator.cc)
add_library(femservo::perception_lcm ALIAS femservo_perception_lcm)
target_link_libraries(femservo_perception_lcm PUBLIC femservo::perception femservo::runtime)

femservo_add_test(NAME perception_lcm_test LABEL perception
  SOURCES test/translators_test.cc
  LIBS femservo::perception_lcm)
