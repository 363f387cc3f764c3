# LCM edge of femservo: the runtime every process shares, the translators
# between messages and core structs, and the process binaries.
add_subdirectory(runtime)
foreach(sub translators femservo_tool relay robot_bridge camera_capture segmenter marker_tracker fem_server controller sim_world)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
