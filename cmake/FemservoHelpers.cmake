# femservo_add_test(NAME <name> LABEL <label> SOURCES <...> [LIBS <...>] [TIMEOUT <s>] [SERIAL])
# One GoogleTest executable; each TEST becomes a ctest test carrying LABEL, so
# `ctest -L <label>` runs one area. SERIAL: its tests run alone (RUN_SERIAL),
# for whole-system tests whose timing figures a parallel test would skew on 2 cores.
include(GoogleTest)
function(femservo_add_test)
  cmake_parse_arguments(T "SERIAL" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} femservo::options GTest::gtest GTest::gtest_main)
  set(serial "")
  if(T_SERIAL)
    set(serial RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${T_NAME}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ${serial}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# femservo_add_bench(NAME <name> SOURCES <...> [LIBS <...>])
# A benchmark binary; bench/run_all runs every one registered here.
function(femservo_add_bench)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} femservo::options)
  set_property(GLOBAL APPEND PROPERTY FEMSERVO_BENCHES ${B_NAME})
endfunction()
