# The marea CLI: one executable, one source file per subcommand (cmd_*.cpp).
file(GLOB MAREA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Dear ImGui's GLFW/OpenGL3 backends ship as sources with libimgui-dev.
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(marea_imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(marea_imgui_backends PUBLIC /usr/include/imgui/backends)
target_link_libraries(marea_imgui_backends PUBLIC PkgConfig::MAREA_DEP_IMGUI glfw PkgConfig::MAREA_DEP_EPOXY)
add_executable(marea ${MAREA_APP_SOURCES})
target_include_directories(marea PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(marea PRIVATE MAREA_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(marea PRIVATE marea_sim marea_gl marea_platform marea_imgui_backends marea_warnings
  PkgConfig::MAREA_DEP_STB)
if(MAREA_PRECOMPILED_HEADERS)
  # CLI11 is header-only and costs most of each subcommand file's compile.
  target_precompile_headers(marea PRIVATE <CLI/CLI.hpp> <algorithm> <cmath> <cstdio> <memory> <optional> <string>
    <vector>)
endif()
