# Embeds every file under a shader directory into a generated C++ source as
# (path, text) pairs, so an installed library needs no shader directory.
# The table is exposed by src/gl/embedded_shaders.hpp.
function(marea_embed_shaders SHADER_DIR OUTPUT)
  file(GLOB_RECURSE _shaders CONFIGURE_DEPENDS
       ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.comp
       ${SHADER_DIR}/*.geom ${SHADER_DIR}/*.glsl)
  add_custom_command(OUTPUT ${OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${SHADER_DIR} -DOUTPUT=${OUTPUT}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
    DEPENDS ${_shaders} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
    COMMENT "Embedding shaders from ${SHADER_DIR}" VERBATIM)
endfunction()
