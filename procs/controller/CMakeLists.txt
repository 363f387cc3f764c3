add_executable(femservo_controller main.cc controller_config.cc controller_node.cc)
target_link_libraries(femservo_controller PRIVATE femservo::translators femservo::command_auth)
