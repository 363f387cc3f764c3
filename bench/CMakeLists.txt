# Benchmarks. Each domain has a subfolder; bench/run_all runs every benchmark
# binary registered with femservo_add_bench and prints the BENCH lines.
foreach(area foundation fem fem_tracking fem_server bridge controller perception system viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
get_property(benches GLOBAL PROPERTY FEMSERVO_BENCHES)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/bench/bench_list.txt CONTENT "$<JOIN:${benches},\n>\n")
