# Tests of femservo::fem_mesh (ctest -L fem). They run in this directory.
foreach(name gmsh_loader mesh_validation node_selection surface surface_mesher)
  femservo_add_test(NAME fem_mesh_${name}_test LABEL fem
    SOURCES ${name}_test.cc gmsh_lsan_suppressions.cc
    LIBS femservo::fem_mesh Threads::Threads)
endforeach()
