# fem_solve: statics, modes and gripper trajectories of a mesh and material.
add_library(femservo_fem_tools
  fem_solve.cc
  node_output.cc
  pose_csv.cc)
target_link_libraries(femservo_fem_tools PUBLIC femservo::fem femservo::fem_mesh femservo::options)

add_executable(fem_solve fem_solve_main.cc)
target_link_libraries(fem_solve PRIVATE femservo_fem_tools CLI11::CLI11)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test)
  add_subdirectory(test)
endif()
