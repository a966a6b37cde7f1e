# marea::gl -- the OpenGL 4.5 renderer. GL entry points come from libepoxy,
# kept PRIVATE so an engine with its own loader is not disturbed: public
# headers under include/marea/gl/ include no GL header. What needs no GL
# (image decoding, the GLSL preprocessor, shader file reading, camera maths,
# foam) is marea::sim's; the private include of src/ lets these sources
# reach sim's internal headers as "sim/...".
file(GLOB MAREA_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
include(EmbedShaders)
marea_embed_shaders(${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_library(marea_gl STATIC ${MAREA_GL_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
set_target_properties(marea_gl PROPERTIES EXPORT_NAME gl POSITION_INDEPENDENT_CODE ON)
add_library(marea::gl ALIAS marea_gl)
target_include_directories(marea_gl PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(marea_gl PUBLIC marea_sim
  PRIVATE $<BUILD_INTERFACE:marea_warnings> PkgConfig::MAREA_DEP_EPOXY tinyexr::tinyexr)
