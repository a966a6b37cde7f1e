# Tests. One executable per file, found by name:
#   tests/sim/<concept>_test.cpp      GL-free, link marea::sim only (and stb to write test images)
#   tests/support/                    helpers shared by both kinds
#   tests/gl/<concept>_gl_test.cpp    need a GL context (headless EGL)
#   tests/gl/<concept>_test.cpp       GL-free functions of marea::gl (no context)
#   tests/app/*.cmake                 smoke runs of the marea executable
if(NOT (CMAKE_CROSSCOMPILING AND WIN32))  # there: googletest built from source (MareaWindowsDependencies)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

set(MAREA_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MAREA_TEST_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${MAREA_TEST_OUTPUT_DIR})

function(marea_test_flags target)
  target_link_libraries(${target} PRIVATE marea_warnings GTest::gtest GTest::gmock)
  # Through a precompiled header, libstdc++'s inlined code no longer counts as
  # a system header's, so GCC 12's middle-end false positives on std::string
  # (PR105329, PR105651: -Warray-bounds, -Wrestrict, -Wstringop-overflow,
  # naming no line of ours) would reach every test; the libraries keep them.
  if(MAREA_PRECOMPILED_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-restrict -Wno-stringop-overflow)
  endif()
  target_compile_definitions(${target} PRIVATE
    MAREA_TEST_DATA_DIR="${MAREA_TEST_DATA_DIR}"
    MAREA_TEST_OUTPUT_DIR="${MAREA_TEST_OUTPUT_DIR}"
    MAREA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  # The tests' own code (assertions, image statistics) gains little from -O3
  # and its compile costs a third more than at -O1; the code under test, the
  # libraries, keeps the build type's optimisation.
  if(NOT MSVC)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  endif()
endfunction()

# Every test file parses gtest and much of the standard library: about half
# of its compile time. One precompiled header, built once by this object
# library with the tests' own flags, is reused by every test target (CI
# builds the tests three times: GCC, clang with sanitizers, mingw-w64).
if(MAREA_PRECOMPILED_HEADERS)
  add_library(marea_test_pch OBJECT support/test_pch.cpp)
  marea_test_flags(marea_test_pch)
  target_link_libraries(marea_test_pch PRIVATE marea_sim)  # its include directories (glm on mingw-w64)
  target_precompile_headers(marea_test_pch PRIVATE support/test_pch.hpp)
endif()

function(marea_test_defaults target)
  marea_test_flags(${target})
  if(MAREA_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM marea_test_pch)
  endif()
endfunction()

file(GLOB MAREA_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*_test.cpp)
foreach(src IN LISTS MAREA_SIM_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  marea_test_defaults(${name})
  target_link_libraries(${name} PRIVATE marea_sim GTest::gtest_main PkgConfig::MAREA_DEP_STB)  # stb: test image files
  if(CMAKE_CROSSCOMPILING AND WIN32)
    # Under Wine: one ctest entry per executable (each start costs a second).
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS sim)
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS sim)
  endif()
endforeach()

if(MAREA_BUILD_GL)
  add_library(marea_gl_test_support STATIC gl/gl_test_support.cpp gl/image_compare.cpp gl/engine_frame_support.cpp)
  marea_test_defaults(marea_gl_test_support)
  target_link_libraries(marea_gl_test_support PUBLIC marea_gl marea_platform GTest::gtest PkgConfig::MAREA_DEP_STB)
  file(GLOB MAREA_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*_gl_test.cpp)
  foreach(src IN LISTS MAREA_GL_TESTS)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    marea_test_defaults(${name})
    target_link_libraries(${name} PRIVATE marea_gl_test_support)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)
  endforeach()
  # marea::gl's GL-free parts (settings, per-frame constants, block layouts):
  # linked against marea_gl, never given a context.
  file(GLOB MAREA_GL_FREE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*_test.cpp)
  list(FILTER MAREA_GL_FREE_TESTS EXCLUDE REGEX "_gl_test\\.cpp$")
  foreach(src IN LISTS MAREA_GL_FREE_TESTS)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    marea_test_defaults(${name})
    target_link_libraries(${name} PRIVATE marea_gl GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)
  endforeach()
endif()

if(TARGET marea)
  # LD_PRELOAD shim that fails or kills writes at byte N (output_cli.cmake).
  add_library(marea_write_fault SHARED support/write_fault.c)
  target_link_libraries(marea_write_fault PRIVATE ${CMAKE_DL_LIBS})
  # Measured image properties (luminance statistics, EXR channel ranges) for the app tests.
  add_executable(marea_image_stats support/image_stats.cpp)
  target_link_libraries(marea_image_stats PRIVATE marea_sim marea_warnings tinyexr::tinyexr)
  file(GLOB MAREA_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cmake)
  foreach(script IN LISTS MAREA_APP_TESTS)
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME app.${name}
      COMMAND ${CMAKE_COMMAND} -DMAREA=$<TARGET_FILE:marea> -DOUT=${MAREA_TEST_OUTPUT_DIR}/app_${name}
              -DDATA=${MAREA_TEST_DATA_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
              -DFAULT_SHIM=$<TARGET_FILE:marea_write_fault> -DIMAGE_STATS=$<TARGET_FILE:marea_image_stats>
              -P ${script})
    set_tests_properties(app.${name} PROPERTIES LABELS app)
  endforeach()
endif()

if(MAREA_INSTALL)
  add_test(NAME install.find_package_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DOUT=${MAREA_TEST_OUTPUT_DIR}/consumer
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.cmake)
  set_tests_properties(install.find_package_consumer PROPERTIES LABELS install)
  if(MAREA_BUILD_GL)
    add_test(NAME install.examples
      COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DOUT=${MAREA_TEST_OUTPUT_DIR}/examples
              -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/examples.cmake)
    set_tests_properties(install.examples PROPERTIES LABELS install)
  endif()
endif()

add_test(NAME install.sim_is_gl_free
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/sim_is_gl_free.cmake)
set_tests_properties(install.sim_is_gl_free PROPERTIES LABELS install)
