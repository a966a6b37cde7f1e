# A tiny outside project that builds against an installed marea through
# find_package(marea); tests/install/consumer.cmake drives it.
cmake_minimum_required(VERSION 3.22)
project(marea_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(marea 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE marea::sim marea::gl)
