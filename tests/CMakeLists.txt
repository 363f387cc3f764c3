# Process-level tests: real binaries on a unique LCM URL, fake publishers.
add_library(femservo_test_harness STATIC harness/process_harness.cc)
add_library(femservo::test_harness ALIAS femservo_test_harness)
target_link_libraries(femservo_test_harness PUBLIC femservo::runtime GTest::gtest)

foreach(area foundation bridge perception fem_server controller system reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
