# Robot bridge core (pure C++, no LCM): femservo::bridge.
add_library(femservo_bridge INTERFACE)
add_library(femservo::bridge ALIAS femservo_bridge)
target_link_libraries(femservo_bridge INTERFACE femservo::options Eigen3::Eigen)
