# The fem_solve tool through its real command line (the binary is started
# with arguments, its files and exit code checked).
femservo_add_test(NAME fem_solve_cli_test LABEL fem
  SOURCES fem_solve_cli_test.cc
  LIBS Eigen3::Eigen)
target_compile_definitions(fem_solve_cli_test PRIVATE FEM_SOLVE_BIN="$<TARGET_FILE:fem_solve>")
add_dependencies(fem_solve_cli_test fem_solve)
