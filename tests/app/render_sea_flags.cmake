# `marea render --scene ocean` takes the spectrum flags of bake and seastate
# over a preset: only the flags given change the preset's sea. Measured on
# the images (tests/support/image_stats.cpp): Beaufort 4 with --wind 12 is a
# rougher, whiter sea than Beaufort 4; --wind 6.7 (Beaufort 4's own wind)
# renders Beaufort 4 exactly; bad values exit 2 naming the flag, and the
# flags are refused by the lake.
# Variables: MAREA, OUT, IMAGE_STATS (and DATA, SOURCE_DIR, unused).
include(${CMAKE_CURRENT_LIST_DIR}/support/checks.cmake)
cmake_minimum_required(VERSION 3.19)  # string(JSON)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(render name)
  execute_process(COMMAND ${MAREA} render --scene ocean --size 320x180 --resolution 256 --time 0
                          --out ${OUT}/${name}.png ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/${name}.png)
    message(FATAL_ERROR "marea render --scene ocean ${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# Ratios A / B of the water's luminance statistics (rows below the horizon,
# which the default camera, pitched 8 degrees down, puts near 37% of the height).
function(water_ratios a b prefix)
  execute_process(COMMAND ${IMAGE_STATS} ${a} ${b} 0.45 1.0 RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "image_stats ${a} ${b}: ${err}")
  endif()
  message(STATUS "${a} / ${b}: ${json}")
  foreach(key luma_mean luma_std hf_energy)
    string(JSON v GET "${json}" ${key}_ratio)
    set(${prefix}_${key} ${v} PARENT_SCOPE)
  endforeach()
endfunction()

render(b4 --preset beaufort4)
render(b4_w12 --preset beaufort4 --wind 12)
if(NOT out MATCHES "beaufort4 with --wind 12")
  message(FATAL_ERROR "the summary does not say which flags changed the preset:\n${out}")
endif()
# Beaufort 4's own wind given as a flag: the same sea, the same image.
render(b4_same --preset beaufort4 --wind 6.7)
file(SHA256 ${OUT}/b4.png h_b4)
file(SHA256 ${OUT}/b4_same.png h_same)
if(NOT h_b4 STREQUAL h_same)
  message(FATAL_ERROR "--preset beaufort4 --wind 6.7 (its own wind) rendered differently from --preset beaufort4: "
                      "flags not given did not keep the preset's values")
endif()

# Rougher at 12 m/s: brighter water (whitecaps; measured x1.26) with more
# fine structure (high-frequency energy of the luminance, measured x1.34).
# At 128^2 and t = 6 s the fine structure read only x1.07 with the vertex
# stage's bilinear cascades and x1.012 with its Catmull-Rom near the eye
# (the facets of the bilinear near field were part of it): 256^2 at t = 0
# resolves the wind's short waves.
water_ratios(${OUT}/b4_w12.png ${OUT}/b4.png w12)
expect_between("high-frequency energy, Beaufort 4 + --wind 12 / Beaufort 4" ${w12_hf_energy} 1.03 4.0)
expect_between("mean luminance, Beaufort 4 + --wind 12 / Beaufort 4" ${w12_luma_mean} 1.08 3.0)
# Only the wind changed: a longer fetch alone (same wind) changes the sea too.
render(b4_fetch --preset beaufort4 --fetch 400)
file(SHA256 ${OUT}/b4_fetch.png h_fetch)
if(h_fetch STREQUAL h_b4)
  message(FATAL_ERROR "--fetch 400 did not change Beaufort 4's sea")
endif()
# A flag without a value takes the same path.
render(b4_cap --preset beaufort4 --capillary)
file(SHA256 ${OUT}/b4_cap.png h_cap)
if(h_cap STREQUAL h_b4)
  message(FATAL_ERROR "--capillary did not change Beaufort 4's sea")
endif()

# Bad values: exit 2, the flag named, no image.
foreach(bad "--wind;-3;--wind" "--fetch;0;--fetch" "--depth;-5;--depth" "--swell-period;99;--swell-period"
            "--spectrum;quux;--spectrum")
  list(GET bad 0 flag)
  list(GET bad 1 value)
  list(GET bad 2 named)
  execute_process(COMMAND ${MAREA} render --scene ocean --preset beaufort4 ${flag} ${value} --size 32x18
                          --out ${OUT}/bad.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "render --scene ocean ${flag} ${value}: exit ${rc}, expected 2\n${out}\n${err}")
  endif()
  string(FIND "${err}" "${named}" at)
  if(at LESS 0)
    message(FATAL_ERROR "render --scene ocean ${flag} ${value}: the message does not name ${named}:\n${err}")
  endif()
  message(STATUS "${flag} ${value}: ${err}")
endforeach()
# The lake has no spectrum: the flags are refused there.
execute_process(COMMAND ${MAREA} render --scene lake --wind 12 --size 32x18 --out ${OUT}/bad.png
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--wind")
  message(FATAL_ERROR "render --scene lake --wind 12: exit ${rc}, expected 2 naming --wind:\n${err}")
endif()
if(EXISTS ${OUT}/bad.png)
  message(FATAL_ERROR "a rejected command still wrote an image")
endif()
