add_executable(femservo
  main.cc
  arm_command.cc
  task_command.cc
  child_process.cc
  dump_command.cc
  record_command.cc
  replay_command.cc
  spy_command.cc
  status_command.cc)
target_link_libraries(femservo PRIVATE femservo::runtime)
set(types_jar "${FEMSERVO_LCMTYPES_JAR}")
if(NOT types_jar)
  set(types_jar "")
endif()
target_compile_definitions(femservo PRIVATE FEMSERVO_LCMTYPES_JAR="${types_jar}")
