# libFuzzer targets (MAREA_BUILD_FUZZ, clang only): the input parsers of
# marea::sim (image decoding, the GLSL preprocessor), GL-free. Each compiles
# the sources it tests straight from src/sim/ rather than linking marea_sim,
# so exactly the parser (and stb_image) is built with the fuzzer's
# instrumentation, not the whole core (FFT kernels and all, which clang
# would also hold to -Werror). scripts/fuzz.sh configures, builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MAREA_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(MAREA_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

function(marea_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${MAREA_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${MAREA_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE marea_warnings)
endfunction()

# Image probes and decoders; stb_image built from source (instrumented) as
# marea::sim builds it (src/sim/image_stb.cpp).
marea_fuzz_target(fuzz_image fuzz_image.cpp ${PROJECT_SOURCE_DIR}/src/sim/image.cpp
                  ${PROJECT_SOURCE_DIR}/src/sim/image_stb.cpp)
# stb_image.h's own code is not held to marea's warnings.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/sim/image_stb.cpp PROPERTIES COMPILE_OPTIONS "-w")

# GLSL preprocessor: #include/#version/#define assembly and log mapping.
marea_fuzz_target(fuzz_glsl_preprocess fuzz_glsl_preprocess.cpp ${PROJECT_SOURCE_DIR}/src/sim/glsl_preprocess.cpp)
