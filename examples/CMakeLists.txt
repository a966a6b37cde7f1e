# marea's examples, built against an installed marea exactly as an outside
# project would (tests/install/examples.cmake installs the tree, configures
# this directory with CMAKE_PREFIX_PATH and runs both). docs/examples.md.
cmake_minimum_required(VERSION 3.22)
project(marea_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# float_box needs the GL-free core only.
find_package(marea 0.1 REQUIRED COMPONENTS sim)
add_executable(float_box float_box/main.cpp)
target_link_libraries(float_box PRIVATE marea::sim)

# embed_ocean: an "engine" with its own EGL context and framebuffer.
option(MAREA_EXAMPLES_GL "Build the GL example too (needs marea's gl component)" ON)
if(NOT MAREA_EXAMPLES_GL)
  return()
endif()
find_package(marea 0.1 REQUIRED COMPONENTS gl)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EXAMPLE_GL REQUIRED IMPORTED_TARGET epoxy egl stb)
add_executable(embed_ocean embed_ocean/main.cpp)
target_link_libraries(embed_ocean PRIVATE marea::gl PkgConfig::EXAMPLE_GL)
