# Message definitions of femservo (package `femservo`), generated at build time
# with lcm-gen into the build tree. Nothing generated is committed.
#   femservo::lcmtypes        C++ headers (femservo/<type>.hpp), header-only
#   femservo::lcmtypes_schema wire layout table of every type (for checks and dump)
#   femservo_lcmtypes.jar     Java classes, for lcm-spy (when a JDK is present)
file(GLOB FEMSERVO_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(gen_headers)
foreach(lcm_file ${FEMSERVO_LCM_FILES})
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND gen_headers ${gen_dir}/femservo/${type_name}.hpp)
endforeach()

# --cpp-std=c++11: LCM 1.3.1's default output has constants that fail under C++17.
add_custom_command(
  OUTPUT ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-std=c++11 --cpp-hpath ${gen_dir} ${FEMSERVO_LCM_FILES}
  DEPENDS ${FEMSERVO_LCM_FILES}
  COMMENT "lcm-gen: C++ message types"
  VERBATIM)
add_custom_target(femservo_lcmtypes_gen DEPENDS ${gen_headers})

add_library(femservo_lcmtypes INTERFACE)
add_library(femservo::lcmtypes ALIAS femservo_lcmtypes)
add_dependencies(femservo_lcmtypes femservo_lcmtypes_gen)
# SYSTEM: lcm-gen output is not warning-clean under -Wpedantic.
target_include_directories(femservo_lcmtypes SYSTEM INTERFACE ${gen_dir})
target_link_libraries(femservo_lcmtypes INTERFACE PkgConfig::LCM)

set(schema_cc ${CMAKE_CURRENT_BINARY_DIR}/lcm_schema_table.cc)
add_custom_command(
  OUTPUT ${schema_cc}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/lcm_schema_gen.py ${schema_cc} ${FEMSERVO_LCM_FILES}
  DEPENDS ${FEMSERVO_LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/tools/lcm_schema_gen.py
  COMMENT "lcm schema table"
  VERBATIM)
add_library(femservo_lcmtypes_schema STATIC ${schema_cc})
add_library(femservo::lcmtypes_schema ALIAS femservo_lcmtypes_schema)
target_link_libraries(femservo_lcmtypes_schema PUBLIC femservo::options femservo::lcmtypes)

if(Java_Development_FOUND AND LCM_JAR)
  include(UseJava)
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(jar ${CMAKE_CURRENT_BINARY_DIR}/femservo_lcmtypes.jar)
  add_custom_command(
    OUTPUT ${jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/classes
    COMMAND ${LCM_GEN_EXECUTABLE} --java --jpath ${java_dir}/src ${FEMSERVO_LCM_FILES}
    COMMAND sh -c "${Java_JAVAC_EXECUTABLE} -nowarn -source 8 -target 8 -cp ${LCM_JAR} -d ${java_dir}/classes ${java_dir}/src/femservo/*.java 2>/dev/null || ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${java_dir}/classes ${java_dir}/src/femservo/*.java"
    COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C ${java_dir}/classes .
    DEPENDS ${FEMSERVO_LCM_FILES}
    COMMENT "lcm-gen: Java message types (for lcm-spy)"
    VERBATIM)
  add_custom_target(femservo_lcmtypes_jar ALL DEPENDS ${jar})
  set(FEMSERVO_LCMTYPES_JAR ${jar} CACHE INTERNAL "")
endif()
