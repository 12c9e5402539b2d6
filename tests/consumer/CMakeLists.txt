# A program outside the simspace tree, built against an installed simspace package only
# (find_package(simspace)): the consumer test of tests/consumer/consumer_test.cmake.
cmake_minimum_required(VERSION 3.25)
project(simspace_consumer LANGUAGES CXX)
find_package(simspace 0.1 REQUIRED CONFIG)
add_executable(fly_mission fly_mission.cpp)
target_link_libraries(fly_mission PRIVATE simspace::io)
