# marea::platform -- application-side helpers that create GL contexts: an EGL
# surfaceless headless context, a GLFW window, KHR_debug routed to a Logger.
# NOT part of the renderer (marea::gl never creates windows or contexts):
# an optional, installed component for programs that have no context of
# their own (apps/, tests/, bench/ use it). Headers: include/marea/platform/.
add_library(marea_platform STATIC headless_context.cpp window.cpp gl_debug.cpp)
set_target_properties(marea_platform PROPERTIES EXPORT_NAME platform POSITION_INDEPENDENT_CODE ON)
add_library(marea::platform ALIAS marea_platform)
target_include_directories(marea_platform PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(marea_platform PUBLIC marea_gl
  PRIVATE $<BUILD_INTERFACE:marea_warnings> PkgConfig::MAREA_DEP_EPOXY PkgConfig::MAREA_DEP_EGL glfw)
