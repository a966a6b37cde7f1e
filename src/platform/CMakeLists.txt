# marea_platform -- application-side helpers that create GL contexts: an EGL
# surfaceless headless context and a GLFW window. NOT part of the library
# (marea::gl never creates windows or contexts); used by apps/ and tests/.
add_library(marea_platform STATIC headless_context.cpp window.cpp gl_debug.cpp)
target_include_directories(marea_platform PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marea_platform PUBLIC marea_gl PkgConfig::MAREA_DEP_EPOXY
  PRIVATE marea_warnings PkgConfig::MAREA_DEP_EGL glfw)
