# A downstream project that uses an installed cosk through find_package (configured and built by
# the ctest test Install.FindPackageConsumer, see install_test.cmake). Not part of cosk's build.
cmake_minimum_required(VERSION 3.22)
project(cosk_consumer LANGUAGES CXX)

find_package(cosk 0.1 REQUIRED CONFIG)

add_executable(cosk_consumer main.cpp)
target_link_libraries(cosk_consumer PRIVATE cosk::cosk)
