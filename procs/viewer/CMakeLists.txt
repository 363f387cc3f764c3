# The browser viewer: a Foxglove WebSocket server (websocketpp, nlohmann-json;
# Debian packages) that serves its own page (procs/viewer/web, with the npm
# packages scripts/install-deps puts in third_party/npm).
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp)
find_package(nlohmann_json 3 QUIET)
find_package(Boost QUIET)
if(NOT WEBSOCKETPP_INCLUDE_DIR OR NOT nlohmann_json_FOUND OR NOT Boost_FOUND)
  message(STATUS "femservo_viewer not built: needs libwebsocketpp-dev, nlohmann-json3-dev, libboost-dev (scripts/install-deps)")
  return()
endif()
add_library(femservo_viewer_core foxglove_server.cc foxglove_messages.cc scene_geometry.cc static_files.cc
  viewer_inputs.cc scene_publisher.cc log_player.cc)
add_library(femservo::viewer_core ALIAS femservo_viewer_core)
target_include_directories(femservo_viewer_core SYSTEM PUBLIC ${WEBSOCKETPP_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
target_link_libraries(femservo_viewer_core PUBLIC femservo::runtime femservo::message_checks nlohmann_json::nlohmann_json Threads::Threads)
add_executable(femservo_viewer main.cc viewer_node.cc)
target_link_libraries(femservo_viewer PRIVATE femservo::viewer_core)
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(test)
endif()
