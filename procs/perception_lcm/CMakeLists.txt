# femservo::perception_lcm — what the perception processes share on the LCM
# side: the newest-frame queue of the segmenter and the marker tracker, and
# the stop of OpenBLAS's worker threads before RunProcess. The translators
# themselves are in procs/translators.
add_library(femservo_perception_lcm library_threads.cc rgbd_frame_queue.cc)
add_library(femservo::perception_lcm ALIAS femservo_perception_lcm)
target_link_libraries(femservo_perception_lcm PUBLIC femservo::perception_translators femservo::runtime)
