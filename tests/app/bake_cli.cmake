# Smoke test of `marea bake`: a small bake (64^2, 3 frames) writes every
# file with valid NPY/EXR headers and a JSON sidecar whose sea state and
# measured Hs are consistent; bad arguments exit non-zero with a message.
# Run by ctest with -DMAREA=<exe> -DOUT=<dir> -DDATA=<dir> -DSOURCE_DIR=<repo>.
include(${CMAKE_CURRENT_LIST_DIR}/support/checks.cmake)
cmake_minimum_required(VERSION 3.19)  # string(JSON)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

function(run_bake name expect_rc)
  execute_process(COMMAND "${MAREA}" bake ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(WRITE "${OUT}/${name}.out" "${out}")
  file(WRITE "${OUT}/${name}.err" "${err}")
  if(expect_rc STREQUAL "fail")
    if(rc EQUAL 0)
      message(FATAL_ERROR "marea bake ${ARGN}: exit 0, expected a failure\n${out}")
    endif()
    if(err STREQUAL "")
      message(FATAL_ERROR "marea bake ${ARGN}: failed (${rc}) without saying why")
    endif()
  elseif(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "marea bake ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  message(STATUS "marea bake ${name}: exit ${rc} ${err}")
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()


# 1. The issue's command, small: 64^2, 3 frames.
set(dir "${OUT}/jonswap")
run_bake(ok 0 --spectrum jonswap --wind 12 --fetch 100 --size 64 --patch 500 --frames 3 --dt 0.1 --out "${dir}")
foreach(frame 0000 0001 0002)
  foreach(field height displacement slope jacobian)
    foreach(ext exr npy)
      if(NOT EXISTS "${dir}/${field}.c0.${frame}.${ext}")
        message(FATAL_ERROR "missing ${dir}/${field}.c0.${frame}.${ext}")
      endif()
    endforeach()
  endforeach()
endforeach()
if(EXISTS "${dir}/height.c0.0003.npy")
  message(FATAL_ERROR "a fourth frame was written")
endif()

# NPY 1.0: magic \x93NUMPY, version 1 0, header to a 64-byte boundary, then
# 64*64 float32 (height) or 64*64*3 (displacement).
file(READ "${dir}/height.c0.0001.npy" head LIMIT 10 HEX)
if(NOT head MATCHES "^934e554d5059")
  message(FATAL_ERROR "height NPY magic: ${head}")
endif()
string(SUBSTRING "${head}" 12 4 version)
if(NOT version STREQUAL "0100")
  message(FATAL_ERROR "NPY version bytes ${version}, expected 0100")
endif()
file(READ "${dir}/height.c0.0001.npy" dict OFFSET 10 LIMIT 118)
if(NOT dict MATCHES "'descr': '<f4'" OR NOT dict MATCHES "'shape': \\(64, 64\\)")
  message(FATAL_ERROR "height NPY header: ${dict}")
endif()
file(SIZE "${dir}/height.c0.0001.npy" size)
expect_between("height NPY bytes" ${size} 16512 16512)          # 128 + 64*64*4
file(SIZE "${dir}/displacement.c0.0001.npy" size)
expect_between("displacement NPY bytes" ${size} 49280 49280)    # 128 + 64*64*3*4
# OpenEXR magic 76 2f 31 01.
file(READ "${dir}/displacement.c0.0002.exr" head LIMIT 4 HEX)
if(NOT head STREQUAL "762f3101")
  message(FATAL_ERROR "EXR magic: ${head}")
endif()

# The sidecar: parameters as given, the spectrum's sea state, the measured Hs.
file(READ "${dir}/bake.json" json)
string(JSON wind GET "${json}" spectrum wind_speed_mps)
string(JSON type GET "${json}" spectrum type)
string(JSON res GET "${json}" ocean resolution)
string(JSON frames GET "${json}" time frames)
string(JSON patch GET "${json}" ocean cascades 0 patch_size_m)
string(JSON hs GET "${json}" sea_state hs_m)
string(JSON tp GET "${json}" sea_state peak_period_s)
string(JSON mss GET "${json}" sea_state mean_square_slope)
string(JSON hs_measured GET "${json}" measured hs_m)
string(JSON nframes LENGTH "${json}" measured hs_per_frame_m)
if(NOT type STREQUAL "jonswap" OR NOT wind EQUAL 12 OR NOT res EQUAL 64 OR NOT frames EQUAL 3 OR NOT nframes EQUAL 3)
  message(FATAL_ERROR "sidecar parameters wrong: type ${type} wind ${wind} res ${res} frames ${frames}/${nframes}")
endif()
expect_between("patch (m)" ${patch} 499.999 500.001)
# Hasselmann et al. 1973: Tp = 2 pi / (22 (g^2/(U10 F))^(1/3)) = 6.62 s at 12 m/s, 100 km.
expect_between("sidecar Tp (s)" ${tp} 6.4 6.85)
expect_between("sidecar Hs from the spectrum (m)" ${hs} 1.5 3.5)
expect_between("sidecar mss" ${mss} 0.001 0.1)
# One 64^2 patch of 500 m (waves 15.6 m to 500 m) holds most of the energy;
# the measured Hs of 3 frames of one seed is within 25% of the spectrum's.
# CMake has no floating-point math: compare in millimetres.
foreach(v hs hs_measured)
  string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" ${v}_milli "${${v}}")
endforeach()
math(EXPR lo "${hs_milli} * 75 / 100")
math(EXPR hi "${hs_milli} * 125 / 100")
expect_between("measured Hs (mm)" ${hs_measured_milli} ${lo} ${hi})

# 2. Bad arguments: clear message, non-zero exit, nothing left behind.
run_bake(bad_size fail --size 100 --frames 1 --out "${OUT}/bad_size")
run_bake(bad_frames fail --size 32 --frames 0 --out "${OUT}/bad_frames")
run_bake(bad_dt fail --size 32 --frames 1 --dt -1 --out "${OUT}/bad_dt")
run_bake(bad_wind fail --size 32 --frames 1 --wind nan --out "${OUT}/bad_wind")
run_bake(no_out fail --size 32 --frames 1)
foreach(d bad_size bad_frames bad_dt bad_wind)
  if(EXISTS "${OUT}/${d}")
    message(FATAL_ERROR "bad arguments (${d}) created the output directory")
  endif()
endforeach()
# An output directory that cannot be created (under a regular file).
file(WRITE "${OUT}/a_file" "x")
run_bake(bad_dir 3 --size 32 --frames 1 --out "${OUT}/a_file/sub")
if(NOT err MATCHES "bake.output_dir")
  message(FATAL_ERROR "bad output directory: message lacks the id: ${err}")
endif()
