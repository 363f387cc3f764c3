# libFuzzer targets (FEMSERVO_FUZZ=ON, clang; `cmake --preset fuzz`): the wire
# check and decoders of every message type, the YAML config loader, the Gmsh
# loader. Each gets a ctest (label reliability) that runs it for a fixed
# number of inputs from a fixed seed and the corpus in fuzz/corpus, so a
# regression found once is found again; longer runs by hand:
#   build/fuzz/fuzz/wire_fuzzer -max_total_time=600 /tmp/wire fuzz/corpus/wire
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FEMSERVO_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++, e.g. cmake --preset fuzz")
endif()

# `cmake --build build/fuzz --target femservo_fuzzers` builds them all (and only
# what they need); then `ctest --test-dir build/fuzz -R fuzz`.
add_custom_target(femservo_fuzzers)

# femservo_add_fuzzer(NAME <n> SOURCES <...> LIBS <...> CORPUS <dir> RUNS <n> [DICT <file>] [FLAGS <...>])
function(femservo_add_fuzzer)
  cmake_parse_arguments(F "" "NAME;CORPUS;RUNS;DICT" "SOURCES;LIBS;FLAGS" ${ARGN})
  add_executable(${F_NAME} ${F_SOURCES})
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS} femservo::options)
  # -fsanitize=fuzzer links libFuzzer's main: it is what makes this a fuzz target.
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}.work)
  set(dict "")
  if(F_DICT)
    set(dict "-dict=${F_DICT}")
  endif()
  list(JOIN F_FLAGS " " flags)
  add_dependencies(femservo_fuzzers ${F_NAME})
  # New inputs go to a fresh work folder (first corpus folder), never to the source tree.
  add_test(NAME fuzz.${F_NAME}
    COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && exec \"$0\" -seed=1 -runs=${F_RUNS} -max_total_time=60 -timeout=10 -rss_limit_mb=2048 -artifact_prefix='${work}/' ${dict} ${flags} '${work}' '${F_CORPUS}'"
            $<TARGET_FILE:${F_NAME}>)
  set_tests_properties(fuzz.${F_NAME} PROPERTIES LABELS reliability TIMEOUT 120)
endfunction()

femservo_add_fuzzer(NAME wire_fuzzer SOURCES wire_fuzzer.cc LIBS femservo::runtime
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/wire RUNS 300000)

if(TARGET femservo::bridge AND TARGET femservo::control)
  femservo_add_fuzzer(NAME config_fuzzer
    SOURCES config_fuzzer.cc
            ${PROJECT_SOURCE_DIR}/procs/robot_bridge/bridge_process_config.cc
            ${PROJECT_SOURCE_DIR}/procs/controller/controller_config.cc
            ${PROJECT_SOURCE_DIR}/procs/femservo_tool/deployment.cc
    LIBS femservo::runtime femservo::bridge femservo::control
    CORPUS ${PROJECT_SOURCE_DIR}/config RUNS 30000 DICT ${CMAKE_CURRENT_SOURCE_DIR}/config.dict)
endif()

if(TARGET femservo::fem_mesh)
  # Debian's libgmsh 4.8 itself crashes (SEGV in gmsh::open) on malformed
  # files within ~1 s of mutation (reproducer: findings/), and leaks a few
  # bytes on others. So the ctest runs only the corpus (RUNS 0: every seed
  # loads, bad ones throw MeshError); run mutations by hand, e.g.
  #   build/fuzz/fuzz/gmsh_fuzzer -detect_leaks=0 /tmp/g fuzz/corpus/gmsh
  femservo_add_fuzzer(NAME gmsh_fuzzer SOURCES gmsh_fuzzer.cc LIBS femservo::fem_mesh
    CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gmsh RUNS 0 FLAGS -detect_leaks=0)
endif()
