# ctest script: the viewer opens a real window under Xvfb, draws a few
# frames with its ImGui panel, writes a screenshot of the scene, and exits 0;
# a bad --size exits non-zero. The same renderer code as the headless path.
find_program(XVFB_RUN xvfb-run REQUIRED)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${MAREA} view --frames 3 --size 320x180
                        --screenshot ${OUT}/view.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "marea view failed (${rc}):\n${out}\n${err}")
endif()
if(NOT EXISTS ${OUT}/view.png)
  message(FATAL_ERROR "marea view wrote no screenshot:\n${err}")
endif()
# PNG IHDR: width and height are big-endian 32-bit at byte offsets 16 and 20.
file(READ ${OUT}/view.png header LIMIT 24 HEX)
string(SUBSTRING "${header}" 32 8 w_hex)
string(SUBSTRING "${header}" 40 8 h_hex)
math(EXPR w "0x${w_hex}")
math(EXPR h "0x${h_hex}")
if(NOT w EQUAL 320 OR NOT h EQUAL 180)
  message(FATAL_ERROR "screenshot is ${w}x${h}, expected 320x180")
endif()
if(err MATCHES "fallback_used")
  message(FATAL_ERROR "the viewer fell back to a fallback shader:\n${err}")
endif()
# The ocean scene through the same window, with its panel in the shot.
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${MAREA} view --scene ocean --preset beaufort6
                        --frames 3 --size 320x180 --screenshot ${OUT}/view_ocean.png --screenshot-ui
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/view_ocean.png)
  message(FATAL_ERROR "marea view --scene ocean failed (${rc}):\n${out}\n${err}")
endif()
if(err MATCHES "fallback_used")
  message(FATAL_ERROR "the ocean viewer fell back to a fallback shader:\n${err}")
endif()
if(NOT err MATCHES "ocean.sim_path")
  message(FATAL_ERROR "the ocean viewer did not log its simulation path:\n${err}")
endif()
execute_process(COMMAND ${MAREA} view --scene moon RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "marea view --scene moon exited 0")
endif()
execute_process(COMMAND ${MAREA} view --size 0x-3 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "marea view --size 0x-3 exited 0")
endif()
message(STATUS "viewer screenshot ${w}x${h}")
