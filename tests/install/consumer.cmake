# ctest script: install the build tree to a scratch prefix, configure and
# build tests/consumer against it with find_package(marea), and run it.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${OUT}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${OUT}/build -G Ninja
                        -DCMAKE_PREFIX_PATH=${OUT}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${OUT}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
# The consumer exits 77 when it cannot make an EGL/GL 4.5 context (its sim
# checks passed); any other non-zero status is a failed check.
execute_process(COMMAND ${OUT}/build/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(rc EQUAL 77)
  message(WARNING "consumer: no EGL/GL 4.5 context here, marea::gl was not exercised:\n${out}")
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer failed (${rc}):\n${out}")
endif()
message(STATUS "consumer: ${out}")
