# Smoke test of `marea render --scenario FILE --time T`: the example
# scenarios (small windows) render deterministically on their own scene; the
# same scenario without its disturbances renders a different image (the
# waves are drawn); bad input exits 2 naming it. What the waves look like is
# measured in tests/gl/wave_layer_gl_test.cpp (rings at the group-speed
# radius, a V-shaped wake); here: the command.
# Run by ctest with -DMAREA=<exe> -DOUT=<dir> -DDATA=<dir> -DSOURCE_DIR=<repo>.
include(${CMAKE_CURRENT_LIST_DIR}/support/checks.cmake)
cmake_minimum_required(VERSION 3.19)  # string(JSON)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

function(run_render name expect_rc)
  execute_process(COMMAND "${MAREA}" render --size 160x90 ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(WRITE "${OUT}/${name}.log" "${out}\n${err}")
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "marea render ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  if(NOT expect_rc EQUAL 0 AND err STREQUAL "")
    message(FATAL_ERROR "marea render ${ARGN}: failed (${rc}) without saying why")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# A copy of an example with a 128^2 window of the same texel, and one
# without any disturbance.
function(small_copies example window)
  file(READ "${SOURCE_DIR}/examples/scenarios/${example}.json" json)
  string(JSON json SET "${json}" waves resolution 128)
  string(JSON json SET "${json}" waves window_m ${window})
  file(WRITE "${OUT}/${example}.json" "${json}")
  string(JSON json SET "${json}" disturbances "[]")
  file(WRITE "${OUT}/${example}_still.json" "${json}")
endfunction()

foreach(case "stone;32;ocean;3" "lake_jetty;32;lake;4")
  list(GET case 0 example)
  list(GET case 1 window)
  list(GET case 2 scene)
  list(GET case 3 t)
  small_copies(${example} ${window})
  run_render(${example}_a 0 --scenario "${OUT}/${example}.json" --time ${t} --out "${OUT}/${example}_a.png")
  if(NOT out MATCHES "simulated scenario" OR NOT out MATCHES "scene ${scene}, scenario")
    message(FATAL_ERROR "render --scenario ${example}: summary does not name the scene and scenario:\n${out}")
  endif()
  expect_png_size("${OUT}/${example}_a.png" 160 90)
  run_render(${example}_b 0 --scenario "${OUT}/${example}.json" --time ${t} --out "${OUT}/${example}_b.png")
  run_render(${example}_still 0 --scenario "${OUT}/${example}_still.json" --time ${t}
             --out "${OUT}/${example}_still.png")
  file(SHA256 "${OUT}/${example}_a.png" ha)
  file(SHA256 "${OUT}/${example}_b.png" hb)
  file(SHA256 "${OUT}/${example}_still.png" hs)
  if(NOT ha STREQUAL hb)
    message(FATAL_ERROR "render --scenario ${example}: two runs with the same arguments differ")
  endif()
  if(ha STREQUAL hs)
    message(FATAL_ERROR "render --scenario ${example}: the waves do not show (same image without disturbances)")
  endif()
endforeach()

# Bodies: drawn (the image differs from the same scenario without them),
# deterministically; the crate's OBJ found beside the scenario.
file(COPY "${SOURCE_DIR}/examples/scenarios/crate.obj" DESTINATION "${OUT}")
file(READ "${SOURCE_DIR}/examples/scenarios/floating.json" json)
string(JSON json SET "${json}" waves resolution 128)
string(JSON json SET "${json}" waves window_m 32)
file(WRITE "${OUT}/floating.json" "${json}")
string(JSON json SET "${json}" bodies "[]")
file(WRITE "${OUT}/floating_empty.json" "${json}")
foreach(name floating floating_empty)
  run_render(${name} 0 --scenario "${OUT}/${name}.json" --time 2 --camera -6,4,20 --look-at 1,0,4
             --out "${OUT}/${name}.png")
endforeach()
run_render(floating_again 0 --scenario "${OUT}/floating.json" --time 2 --camera -6,4,20 --look-at 1,0,4
           --out "${OUT}/floating_again.png")
file(SHA256 "${OUT}/floating.png" hf)
file(SHA256 "${OUT}/floating_again.png" hg)
file(SHA256 "${OUT}/floating_empty.png" he)
if(NOT hf STREQUAL hg)
  message(FATAL_ERROR "render --scenario with bodies: two runs differ")
endif()
if(hf STREQUAL he)
  message(FATAL_ERROR "render --scenario: the bodies do not show")
endif()

# Bad input: exit 2 and a message naming it.
run_render(missing 2 --scenario "${OUT}/nope.json" --out "${OUT}/bad.png")
if(NOT err MATCHES "nope.json")
  message(FATAL_ERROR "a missing scenario is not named:\n${err}")
endif()
file(WRITE "${OUT}/broken.json" "{\"waves\": {\"window_m\": -3}}")
run_render(broken 2 --scenario "${OUT}/broken.json" --out "${OUT}/bad.png")
if(NOT err MATCHES "waves.window_m")
  message(FATAL_ERROR "a bad scenario value is not named by its JSON path:\n${err}")
endif()
run_render(scene_clash 2 --scene lake --scenario "${OUT}/stone.json" --out "${OUT}/bad.png")
if(NOT err MATCHES "contradicts")
  message(FATAL_ERROR "--scene against the scenario's scene is not refused:\n${err}")
endif()
run_render(preset 2 --scenario "${OUT}/stone.json" --preset calm --out "${OUT}/bad.png")
run_render(negative_time 2 --scenario "${OUT}/stone.json" --time -1 --out "${OUT}/bad.png")
if(EXISTS "${OUT}/bad.png")
  message(FATAL_ERROR "a refused render wrote ${OUT}/bad.png")
endif()
