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

render(b4 --preset beaufort4 --aov normal)
render(b4_w12 --preset beaufort4 --wind 12 --aov normal)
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

# Rougher at 12 m/s: brighter water (whitecaps; measured x1.15) and steeper
# facets. The facets are read from the normal AOV (world-space normals, the
# water rows): the variance of the normal's horizontal components, to first
# order the resolved mean-square slope, measured x1.80, against Cox & Munk's
# clean-surface 0.003 + 5.12e-3 U: x1.73 from 6.7 to 12 m/s. (The luminance's
# high-frequency energy, used before, is no measure of it: the foam's
# patches and the physical sky's light moved it from x1.34 to x0.86.)
function(slope_variance exr var)
  execute_process(COMMAND ${IMAGE_STATS} ${exr} 0.45 1.0 RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "image_stats ${exr}: ${err}")
  endif()
  string(JSON sx GET "${json}" channels R std)
  string(JSON sz GET "${json}" channels B std)
  # CMake's math() is integer only: each std (printed 0.dddddd) in units of
  # 1e-6, the variance in units of 1e-6 too.
  set(v 0)
  foreach(s ${sx} ${sz})
    if(NOT s MATCHES "^0\\.([0-9]+)$")
      message(FATAL_ERROR "${exr}: a normal component's std ${s} is not of the form 0.ddd")
    endif()
    string(SUBSTRING "${CMAKE_MATCH_1}000000" 0 6 digits)  # leading zeros: math() reads decimal
    math(EXPR v "${v} + (${digits} * ${digits}) / 1000000")
  endforeach()
  set(${var} ${v} PARENT_SCOPE)
endfunction()
slope_variance(${OUT}/b4.normal.exr b4_var)
slope_variance(${OUT}/b4_w12.normal.exr w12_var)
math(EXPR ratio_milli "(${w12_var} * 1000) / ${b4_var}")
message(STATUS "normal variance (1e-6): Beaufort 4 ${b4_var}, + --wind 12 ${w12_var}: ratio ${ratio_milli}/1000")
if(ratio_milli LESS 1300 OR ratio_milli GREATER 2500)
  message(FATAL_ERROR "slope variance, Beaufort 4 + --wind 12 / Beaufort 4 = ${ratio_milli}/1000, expected in "
                      "[1.3, 2.5] (Cox & Munk: 1.73)")
endif()
water_ratios(${OUT}/b4_w12.png ${OUT}/b4.png w12)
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
