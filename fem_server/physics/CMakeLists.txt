# femservo::fem: corotational tetrahedral FEM, backward Euler step, J_D / gamma / J_S.
# The dense kernels of the supernodal Cholesky go through the system
add_library(femservo_fem
  box_mesh.cc
  dense_kernels.cc
  dense_reference.cc
  fem_data.cc
  fem_model.cc
  fem_params.cc
  fem_step.cc
  free_system.cc
  gripper_motion.cc
  modal_analysis.cc
  static_solver.cc
  supernodal_factor.cc
  supernodal_symbolic.cc
  tet_element.cc
)
add_library(femservo::fem ALIAS femservo_fem)
target_link_libraries(femservo_fem PUBLIC femservo::fem_mesh femservo::options Eigen3::Eigen
                      PRIVATE LAPACK::LAPACK)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test)
  add_subdirectory(test)
endif()
