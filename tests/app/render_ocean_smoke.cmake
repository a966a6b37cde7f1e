# Smoke run of `marea render --scene ocean` (headless EGL): a PNG of the
# asked size, byte-identical for the same arguments, different for another
# preset, and bad presets / times of day rejected with a message.
# Variables: MAREA (the executable), OUT (scratch dir), DATA, SOURCE_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/support/checks.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(render name)
  execute_process(COMMAND ${MAREA} render --scene ocean --size 160x90 --out ${OUT}/${name}.png ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/${name}.png)
    message(FATAL_ERROR "marea render --scene ocean ${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  if(NOT out MATCHES "scene ocean")
    message(FATAL_ERROR "marea render --scene ocean did not say what it rendered:\n${out}")
  endif()
endfunction()

render(a --preset beaufort6 --time-of-day sunset --time 12.5 --resolution 64)
render(b --preset beaufort6 --time-of-day sunset --time 12.5 --resolution 64)
render(c --preset calm --time-of-day sunset --time 12.5 --resolution 64)

expect_png_size(${OUT}/a.png 160 90)
file(SHA256 ${OUT}/a.png ha)
file(SHA256 ${OUT}/b.png hb)
file(SHA256 ${OUT}/c.png hc)
if(NOT ha STREQUAL hb)
  message(FATAL_ERROR "two ocean renders with the same arguments differ")
endif()
if(ha STREQUAL hc)
  message(FATAL_ERROR "a calm sea rendered the same as Beaufort 6")
endif()

foreach(bad "--preset;beaufort12" "--time-of-day;midnight" "--sim;quantum" "--resolution;100")
  execute_process(COMMAND ${MAREA} render --scene ocean ${bad} --size 32x18 --out ${OUT}/bad.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "marea render --scene ocean ${bad} exited 0; expected a failure")
  endif()
  if("${out}${err}" STREQUAL "")
    message(FATAL_ERROR "marea render --scene ocean ${bad} failed without a message")
  endif()
endforeach()
if(EXISTS ${OUT}/bad.png)
  message(FATAL_ERROR "a rejected command still wrote an image")
endif()
