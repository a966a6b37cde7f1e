# marea::sim -- the GL-free core. It must never see a GL header: no GL
# include path is given to this target, and nothing here links GL. Besides
# the simulation it holds the renderer's GL-free parts (image decoding, the
# panorama to cube faces, the GLSL preprocessor and shader file reading, the
# camera maths, foam), so
# they are tested and fuzzed without a context. Private dependencies, none
# of them GL: tinyexr (bakes), nlohmann_json (header-only) and stb_image,
# whose implementation is compiled in with internal linkage (image_stb.cpp,
# from Debian's <stb/stb_image.h>): consumers need nothing for it.
file(GLOB MAREA_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(marea_sim STATIC ${MAREA_SIM_SOURCES})
set_target_properties(marea_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)
add_library(marea::sim ALIAS marea_sim)
target_include_directories(marea_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marea_sim PUBLIC Threads::Threads
  PRIVATE $<BUILD_INTERFACE:marea_warnings> tinyexr::tinyexr
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # header-only: nothing to link for consumers
# stb_image.h's own code is not held to marea's warnings.
set_source_files_properties(image_stb.cpp PROPERTIES COMPILE_OPTIONS -w)  # header-only: nothing to link for consumers
if(CMAKE_CROSSCOMPILING AND WIN32)
  target_link_libraries(marea_sim PUBLIC $<BUILD_INTERFACE:marea_win_headers>)  # glm
endif()
# Vectorised kernels pick their instruction set at run time; the portable
# path is always compiled. See src/sim/fft*.cpp.
