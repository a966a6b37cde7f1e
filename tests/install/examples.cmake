# ctest script: install the build tree to a scratch prefix and build
# examples/ against it as an outside project would, twice:
#   1. sim only (COMPONENTS sim) on a "machine" where no pkg-config file and
#      no glfw3 package can be found -- a sim-only program needs no GL package;
#   2. everything, then run float_box and embed_ocean (headless), which check
#      what they compute and render and exit non-zero otherwise.
# -DBUILD_DIR=<build> -DOUT=<scratch> -DSOURCE_DIR=<repo>
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/no-pkgconfig)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${OUT}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${OUT})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ${out}")
endfunction()

# 1. sim only, GL packages out of sight.
step("configure (sim only, no pkg-config files, no glfw3)"
  ${CMAKE_COMMAND} -E env PKG_CONFIG_LIBDIR=${OUT}/no-pkgconfig PKG_CONFIG_PATH=
  ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${OUT}/build-sim -G Ninja -DMAREA_EXAMPLES_GL=OFF
  -DCMAKE_PREFIX_PATH=${OUT}/prefix -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON)
step("build float_box (sim only)" ${CMAKE_COMMAND} --build ${OUT}/build-sim)
step("float_box" ${OUT}/build-sim/float_box)

# 2. everything.
step("configure (sim and gl)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${OUT}/build -G Ninja
  -DCMAKE_PREFIX_PATH=${OUT}/prefix)
step("build the examples" ${CMAKE_COMMAND} --build ${OUT}/build)
step("embed_ocean" ${OUT}/build/embed_ocean)
if(NOT EXISTS ${OUT}/embed_ocean.png)
  message(FATAL_ERROR "embed_ocean did not write embed_ocean.png")
endif()
