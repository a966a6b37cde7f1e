# Outputs that never lie (CLI end to end): a write that fails at byte N
# (full disk) or a process killed mid-write leaves the previous file whole
# and exits non-zero naming the path and the reason; devices, directories,
# '-', symlinks and unwritable places are refused before any work; every
# numeric flag rejects NaN and infinities; flags of the other scene are
# errors; --strict turns a fallback into exit 4; a bake killed mid-way
# keeps the previous bake and --resume ends byte-identical to a bake that
# was never interrupted.
# Run by ctest with -DMAREA=<exe> -DOUT=<dir> -DFAULT_SHIM=<libmarea_write_fault.so>.
include(${CMAKE_CURRENT_LIST_DIR}/support/checks.cmake)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
# The shim is preloaded ahead of a sanitizer runtime; let ASan accept that.
# Whatever is preloaded already stays (scripts/test-sanitizers.sh preloads
# Mesa's driver so LeakSanitizer can scan it).
set(shim_env "LD_PRELOAD=${FAULT_SHIM}:$ENV{LD_PRELOAD}" "ASAN_OPTIONS=verify_asan_link_order=0:$ENV{ASAN_OPTIONS}")

# run(<name> <expected rc or "killed"> [ENV k=v ...] ARGS ...): runs marea.
function(run name expect)
  cmake_parse_arguments(R "" "" "ENV;ARGS" ${ARGN})
  set(cmd "${MAREA}" ${R_ARGS})
  if(R_ENV)
    set(cmd ${CMAKE_COMMAND} -E env ${R_ENV} "${MAREA}" ${R_ARGS})
  endif()
  execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect STREQUAL "killed")
    # Killed directly: rc is a signal's name; through `cmake -E env`: exit 1
    # and "Subprocess killed".
    if(rc STREQUAL "0" OR (rc MATCHES "^[0-9]+$" AND NOT err MATCHES "Subprocess killed"))
      message(FATAL_ERROR "${name}: marea ${R_ARGS} exited ${rc}, expected to be killed\n${err}")
    endif()
  elseif(NOT rc STREQUAL "${expect}")
    message(FATAL_ERROR "${name}: marea ${R_ARGS} exited ${rc}, expected ${expect}\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ${rc} ${err}")
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_err name pattern)
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${name}: stderr lacks '${pattern}':\n${err}")
  endif()
endfunction()

function(expect_no_temporaries dir)
  file(GLOB_RECURSE temps LIST_DIRECTORIES false "${dir}/.*.tmp-*")
  if(temps)
    message(FATAL_ERROR "temporaries left behind: ${temps}")
  endif()
endfunction()

set(small --size 64x36)
set(keep "${OUT}/keep.png")

# 1. A good render, then failing writes over it.
run(first 0 ARGS render ${small} --out "${keep}")
expect_png_size("${keep}" 64 36)
file(SHA256 "${keep}" keep_hash)

run(enospc 3 ENV ${shim_env} MAREA_FAULT_ENOSPC_AFTER=1000 ARGS render ${small} --time 5 --out "${keep}")
expect_err(enospc "cannot write '[^']*keep.png': No space left on device")
file(SHA256 "${keep}" h)
if(NOT h STREQUAL keep_hash)
  message(FATAL_ERROR "a failed write changed ${keep}")
endif()
expect_no_temporaries("${OUT}")

run(killed killed ENV ${shim_env} MAREA_FAULT_KILL_AFTER=1000 ARGS render ${small} --time 5 --out "${keep}")
file(SHA256 "${keep}" h)
if(NOT h STREQUAL keep_hash)
  message(FATAL_ERROR "a write killed half-way changed ${keep}")
endif()
file(GLOB stale "${OUT}/.keep.png.tmp-*")  # a killed process cannot clean up; remove it here
file(REMOVE ${stale})

# 2. Targets that are refused before any work (no GL context is made).
foreach(target /dev/full /proc/version /proc/marea-test.png "${OUT}" -)
  run(refused 3 ARGS render ${small} --out "${target}")
  if(out MATCHES "GL renderer")
    message(FATAL_ERROR "--out ${target}: the render started before the output was checked")
  endif()
endforeach()
file(WRITE "${OUT}/real.png" "precious")
file(CREATE_LINK "real.png" "${OUT}/link.png" SYMBOLIC)
run(symlink 3 ARGS render ${small} --out "${OUT}/link.png")
expect_err(symlink "symbolic link")
file(READ "${OUT}/real.png" real)
if(NOT real STREQUAL "precious")
  message(FATAL_ERROR "render wrote through a symlink")
endif()
run(symlink_followed 0 ARGS render ${small} --follow-symlinks --out "${OUT}/link.png")
expect_png_size("${OUT}/real.png" 64 36)
if(NOT IS_SYMLINK "${OUT}/link.png")
  message(FATAL_ERROR "--follow-symlinks replaced the link itself")
endif()
run(view_screenshot_dir 3 ARGS view --frames 1 --screenshot "${OUT}")
run(view_screenshot_no_frames 2 ARGS view --screenshot "${OUT}/v.png")

# 3. NaN and infinities on every numeric flag of every command.
set(render_flags --time --sun-elevation --sun-azimuth --turbidity --exposure --ior --ripple --fov --resolution)
set(spectrum_flags --wind --direction --fetch --depth --spreading-s --gamma --amplitude --small-wave-cutoff
    --against-wind --swell-height --swell-period --swell-direction --swell-spreading --swell-gamma)
set(i 0)
foreach(cmd_flag IN LISTS render_flags)
  foreach(v nan inf -inf)
    run(nan 2 ARGS render ${small} --out "${OUT}/nan.png" ${cmd_flag} ${v})
    expect_err(nan "${cmd_flag}")
  endforeach()
endforeach()
foreach(cmd_flag IN LISTS spectrum_flags --patch --choppiness --dt --start --size --frames --cascades)
  run(nan_bake 2 ARGS bake --out "${OUT}/nan_bake" ${cmd_flag} nan)
  expect_err(nan_bake "${cmd_flag}")
endforeach()
foreach(cmd_flag IN LISTS spectrum_flags --min-wavelength)
  run(nan_seastate 2 ARGS seastate ${cmd_flag} inf)
  expect_err(nan_seastate "${cmd_flag}")
endforeach()
run(nan_view 2 ARGS view --frames nan)
if(EXISTS "${OUT}/nan.png" OR EXISTS "${OUT}/nan_bake")
  message(FATAL_ERROR "a rejected command wrote its output")
endif()

# 4. Flags of the other scene.
run(ocean_ior 2 ARGS render --scene ocean ${small} --out "${OUT}/x.png" --ior 3)
expect_err(ocean_ior "--ior does not apply to --scene ocean")
run(ocean_env 2 ARGS render --scene ocean ${small} --out "${OUT}/x.png" --env /nonexistent.hdr)
run(lake_sim 2 ARGS render ${small} --out "${OUT}/x.png" --sim warp)
expect_err(lake_sim "--sim does not apply to --scene lake")
run(view_lake_preset 2 ARGS view --preset bogus --frames 1)

# 5. --strict: a fallback still renders, but the exit says so.
run(fallback 0 ARGS render ${small} --env /nonexistent.hdr --out "${OUT}/fallback.png")
run(strict 4 ARGS render ${small} --env /nonexistent.hdr --strict --out "${OUT}/strict.png")
expect_png_size("${OUT}/strict.png" 64 36)
run(strict_clean 0 ARGS render ${small} --strict --out "${OUT}/strict_clean.png")

# 6. Bakes: killed re-bake keeps the previous bake; resume is byte-identical.
set(bake_args bake --size 64 --patch 200 --frames 12 --dt 0.1 --format both --quiet)
run(bake_reference 0 ARGS ${bake_args} --out "${OUT}/bake_ref")
run(bake_previous 0 ARGS bake --size 64 --patch 200 --frames 5 --seed 9 --quiet --out "${OUT}/bake")
file(GLOB previous_files RELATIVE "${OUT}/bake" "${OUT}/bake/*")
foreach(f IN LISTS previous_files)
  file(SHA256 "${OUT}/bake/${f}" previous_${f})
endforeach()
# About 120 kB a frame: killed during the fifth frame.
run(bake_killed killed ENV ${shim_env} MAREA_FAULT_KILL_AFTER=500000
    ARGS ${bake_args} --overwrite --out "${OUT}/bake")
foreach(f IN LISTS previous_files)
  file(SHA256 "${OUT}/bake/${f}" h)
  if(NOT h STREQUAL previous_${f})
    message(FATAL_ERROR "the killed re-bake changed the previous bake's ${f}")
  endif()
endforeach()
run(bake_enospc 3 ENV ${shim_env} MAREA_FAULT_ENOSPC_AFTER=700000 ARGS ${bake_args} --resume --out "${OUT}/bake")
expect_err(bake_enospc "No space left on device")
run(bake_no_flag 2 ARGS ${bake_args} --out "${OUT}/bake")
expect_err(bake_no_flag "interrupted bake")
run(bake_resumed 0 ARGS ${bake_args} --resume --out "${OUT}/bake")
file(GLOB_RECURSE ref_files RELATIVE "${OUT}/bake_ref" "${OUT}/bake_ref/*")
file(GLOB_RECURSE new_files RELATIVE "${OUT}/bake" "${OUT}/bake/*")
list(SORT ref_files)
list(SORT new_files)
if(NOT ref_files STREQUAL new_files)
  message(FATAL_ERROR "resumed bake holds other files than the reference:\n${new_files}\nvs\n${ref_files}")
endif()
foreach(f IN LISTS ref_files)
  file(SHA256 "${OUT}/bake_ref/${f}" a)
  file(SHA256 "${OUT}/bake/${f}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "resumed bake: ${f} differs from the uninterrupted bake")
  endif()
endforeach()
list(LENGTH ref_files n)
message(STATUS "resumed bake: ${n} files byte-identical to the uninterrupted bake")
run(bake_not_empty 2 ARGS ${bake_args} --out "${OUT}/bake")
expect_err(bake_not_empty "not empty")
