# A tiny outside project that builds against an installed marea through
# find_package(marea) and uses it for real (main.cpp: Ocean, spectrum and a
# headless marea::gl render); tests/install/consumer.cmake drives it.
cmake_minimum_required(VERSION 3.22)
project(marea_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(marea 0.1 REQUIRED COMPONENTS sim gl)
add_executable(consumer main.cpp)
# GL entry points (and EGL's, for the consumer's own context) come from
# libepoxy, which marea::gl's installed config already finds.
target_link_libraries(consumer PRIVATE marea::sim marea::gl)
