# Translators between LCM messages and the cores' structs, with the semantic
# checks of each message (femservo::translators).
add_library(femservo_translators control_translators.cc)
add_library(femservo::translators ALIAS femservo_translators)
target_link_libraries(femservo_translators PUBLIC femservo::runtime femservo::control)
