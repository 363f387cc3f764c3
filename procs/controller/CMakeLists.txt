# The config reader is a library: the closed-loop simulator reads the same file.
add_library(femservo_controller_config controller_config.cc)
add_library(femservo::controller_config ALIAS femservo_controller_config)
target_link_libraries(femservo_controller_config PUBLIC femservo::runtime femservo::control femservo::command_auth)
add_executable(femservo_controller main.cc controller_node.cc)
target_link_libraries(femservo_controller PRIVATE femservo::controller_config femservo::controller_translators femservo::command_auth)
