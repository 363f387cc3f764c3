# `cmake --install build/<preset> [--prefix P]` (or `make install PREFIX=P`):
# the binaries to P/bin, the shipped configs, deployments and object meshes
# to P/share/femservo (where the binaries look for data, procs/runtime/
# data_files.h), the Java message types for `femservo spy` to
# P/share/femservo/java. Run `femservo launch P/share/femservo/deploy/...`.
set(femservo_programs
  femservo femservo_sim fem_solve femservo_robot_bridge femservo_controller femservo_fem_server
  femservo_sim_world femservo_camera_capture femservo_segmenter femservo_marker_tracker femservo_relay
  femservo_viewer)
foreach(program ${femservo_programs})
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
set(femservo_data ${CMAKE_INSTALL_DATADIR}/femservo)
install(DIRECTORY config deploy DESTINATION ${femservo_data})
install(DIRECTORY fem_server/objects DESTINATION ${femservo_data}/fem_server FILES_MATCHING PATTERN "*.msh")
# The viewer's page and the npm packages it loads (scripts/install-deps).
install(DIRECTORY procs/viewer/web DESTINATION ${femservo_data}/procs/viewer)
install(DIRECTORY third_party/npm/node_modules DESTINATION ${femservo_data}/third_party/npm OPTIONAL)
if(FEMSERVO_LCMTYPES_JAR)
  install(FILES ${FEMSERVO_LCMTYPES_JAR} DESTINATION ${femservo_data}/java OPTIONAL)
endif()
