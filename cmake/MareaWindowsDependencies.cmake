# Dependencies of marea::sim when cross-compiling for Windows (toolchain-
# mingw64.cmake). Debian ships the header-only libraries (glm, nlohmann-json,
# tinyexr's and stb's single headers) for the host only and the host's
# /usr/include must never reach a mingw compile, so their headers are copied
# into the build tree (marea::sim compiles stb_image itself,
# src/sim/image_stb.cpp); tinyexr's and stb_image_write's implementations are
# compiled here (tinyexr against the mingw zlib, libz-mingw-w64-dev), and
# googletest from Debian's sources (googletest).
set(MAREA_WIN_INCLUDE ${CMAKE_BINARY_DIR}/windows-include)
file(MAKE_DIRECTORY ${MAREA_WIN_INCLUDE})
file(COPY /usr/include/glm /usr/include/nlohmann /usr/include/tinyexr.h DESTINATION ${MAREA_WIN_INCLUDE})
file(COPY /usr/include/stb/stb_image.h /usr/include/stb/stb_image_write.h DESTINATION ${MAREA_WIN_INCLUDE}/stb)

set(ZLIB_USE_STATIC_LIBS ON)  # no zlib1.dll to ship beside the tests
find_package(ZLIB REQUIRED)
add_library(marea_win_headers INTERFACE)
target_include_directories(marea_win_headers SYSTEM INTERFACE ${MAREA_WIN_INCLUDE})
add_library(nlohmann_json::nlohmann_json ALIAS marea_win_headers)

# tinyexr: the implementation Debian compiles into libtinyexr.so on Linux.
file(WRITE ${CMAKE_BINARY_DIR}/tinyexr_impl.cpp "#define TINYEXR_IMPLEMENTATION\n#include <tinyexr.h>\n")
add_library(marea_win_tinyexr STATIC ${CMAKE_BINARY_DIR}/tinyexr_impl.cpp)
target_include_directories(marea_win_tinyexr SYSTEM PUBLIC ${MAREA_WIN_INCLUDE})
target_link_libraries(marea_win_tinyexr PUBLIC ZLIB::ZLIB)
add_library(tinyexr::tinyexr ALIAS marea_win_tinyexr)

# stb_image_write (the tests' image files): what Debian compiles into
# libstb.so on Linux, under the name the Linux build gets from pkg-config.
# stb's own code is not held to marea's warnings.
file(WRITE ${CMAKE_BINARY_DIR}/stb_impl.c "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb/stb_image_write.h>\n")
add_library(marea_win_stb STATIC ${CMAKE_BINARY_DIR}/stb_impl.c)
target_include_directories(marea_win_stb SYSTEM PUBLIC ${MAREA_WIN_INCLUDE})
target_compile_options(marea_win_stb PRIVATE -w)
add_library(PkgConfig::MAREA_DEP_STB ALIAS marea_win_stb)

if(MAREA_BUILD_TESTS)
  set(gtest_force_shared_crt ON CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)  # defines GTest::*
endif()
