# femservo::runtime — what every process shares: config, clock, loops, LCM
# node with checked subscriptions, HEARTBEAT, signals. The pure parts (config,
# clock, loop, wire schema) do not need LCM; the node and publisher do.
add_library(femservo_runtime
  channels.cc
  clock.cc
  config.cc
  config_archive.cc
  data_files.cc
  config_eigen.cc
  fixed_rate_loop.cc
  heartbeat_publisher.cc
  lcm_node.cc
  lcm_url.cc
  logging.cc
  process_health.cc
  process_main.cc
  realtime.cc
  service_notify.cc
  stop_token.cc
  version.cc
  wire_schema.cc)
add_library(femservo::runtime ALIAS femservo_runtime)
# Only version.cc sees the revision: a new commit does not rebuild the rest.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE FEMSERVO_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FEMSERVO_GIT_REVISION)
  set(FEMSERVO_GIT_REVISION "unknown")
endif()
# The hardware libraries the backends use when found (robot_bridge and
# camera_capture look for them the same way), so --version says it.
find_package(Franka 0.9 QUIET)
find_package(realsense2 QUIET)
set(franka_found "libfranka not found")
if(Franka_FOUND)
  set(franka_found "libfranka ${Franka_VERSION}")
endif()
set(realsense_found "librealsense2 not found")
if(realsense2_FOUND)
  set(realsense_found "librealsense2 ${realsense2_VERSION}")
endif()
set(FEMSERVO_HARDWARE_LIBS "${franka_found}, ${realsense_found}")
set_source_files_properties(version.cc PROPERTIES COMPILE_DEFINITIONS
  "FEMSERVO_VERSION=\"${PROJECT_VERSION}\";FEMSERVO_GIT_REVISION=\"${FEMSERVO_GIT_REVISION}\";FEMSERVO_HARDWARE_LIBS=\"${FEMSERVO_HARDWARE_LIBS}\"")
# systemd's notify protocol (READY, WATCHDOG) when libsystemd is found
# (Debian libsystemd-dev, in scripts/install-deps); otherwise a no-op.
pkg_check_modules(SYSTEMD IMPORTED_TARGET libsystemd)
if(SYSTEMD_FOUND)
  target_link_libraries(femservo_runtime PRIVATE PkgConfig::SYSTEMD)
  set_source_files_properties(service_notify.cc PROPERTIES COMPILE_DEFINITIONS FEMSERVO_HAVE_SYSTEMD)
else()
  message(STATUS "libsystemd not found: processes do not tell systemd they are ready (Type=notify units time out)")
endif()
target_link_libraries(femservo_runtime PUBLIC
  femservo::options femservo::lcmtypes femservo::lcmtypes_schema yaml-cpp Eigen3::Eigen spdlog::spdlog CLI11::CLI11 Threads::Threads)

femservo_add_test(NAME runtime_test LABEL foundation
  SOURCES test/config_test.cc test/config_archive_test.cc test/wire_schema_test.cc test/fixed_rate_loop_test.cc test/lcm_url_test.cc test/spsc_queue_test.cc
  LIBS femservo::runtime)

# femservo::command_auth — the command key, which key a process uses, and the
# mac of GRIPPER_CMD, ARM and TASK (docs/SECURITY.md). With libsodium when
# found; otherwise every process refuses to start unless --unauthenticated.
if(FEMSERVO_HAVE_SODIUM)
  add_library(femservo_command_auth command_key.cc command_authority.cc message_auth.cc)
  target_link_libraries(femservo_command_auth PRIVATE PkgConfig::SODIUM)
else()
  add_library(femservo_command_auth command_key_unavailable.cc command_authority.cc message_auth.cc)
endif()
add_library(femservo::command_auth ALIAS femservo_command_auth)
target_link_libraries(femservo_command_auth PUBLIC femservo::runtime)
if(FEMSERVO_HAVE_SODIUM)
  femservo_add_test(NAME command_auth_test LABEL foundation
    SOURCES test/command_key_test.cc test/message_auth_test.cc test/command_authority_test.cc
    LIBS femservo::command_auth)
endif()
