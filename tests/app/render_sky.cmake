# `marea render --sky physical|preetham` (headless EGL): the physical sky is
# the default (the same image as --sky physical), --sky preetham still
# renders the lake and the ocean and gives another image; a bad name exits 2
# naming the flag and writes nothing.
# Variables: MAREA (the executable), OUT (scratch dir), DATA, SOURCE_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/support/checks.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

foreach(scene lake ocean)
  set(extra "")
  if(scene STREQUAL "ocean")
    set(extra --resolution 32)
  endif()
  foreach(sky default physical preetham)
    set(flag "")
    if(NOT sky STREQUAL "default")
      set(flag --sky ${sky})
    endif()
    execute_process(COMMAND ${MAREA} render --scene ${scene} ${extra} --size 96x54 ${flag} --out ${OUT}/${scene}_${sky}.png
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/${scene}_${sky}.png)
      message(FATAL_ERROR "marea render --scene ${scene} ${flag} failed (${rc}):\n${out}\n${err}")
    endif()
    expect_png_size(${OUT}/${scene}_${sky}.png 96 54)
    file(SHA256 ${OUT}/${scene}_${sky}.png h_${sky})
  endforeach()
  if(NOT h_default STREQUAL h_physical)
    message(FATAL_ERROR "${scene}: the default sky is not the physical one")
  endif()
  if(h_physical STREQUAL h_preetham)
    message(FATAL_ERROR "${scene}: --sky preetham gives the physical sky's image: the flag did nothing")
  endif()
endforeach()

execute_process(COMMAND ${MAREA} render --sky hosek --size 32x18 --out ${OUT}/bad.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "--sky")
  message(FATAL_ERROR "marea render --sky hosek exited ${rc}; expected a failure naming --sky:\n${out}\n${err}")
endif()
if(EXISTS ${OUT}/bad.png)
  message(FATAL_ERROR "a rejected command still wrote an image")
endif()
