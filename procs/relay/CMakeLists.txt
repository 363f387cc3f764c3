add_executable(femservo_relay main.cc relay_config.cc)
target_link_libraries(femservo_relay PRIVATE femservo::runtime)
