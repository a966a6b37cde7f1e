# Cross-compiling marea::sim and its unit tests for 64-bit Windows with
# Debian's mingw-w64 (POSIX threads flavour, for std::thread), run under
# Wine: scripts/test-windows.sh.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc-posix)
set(CMAKE_CXX_COMPILER x86_64-w64-mingw32-g++-posix)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)
set(CMAKE_FIND_ROOT_PATH /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# ctest runs the .exe files (and gtest discovery lists their tests) through Wine.
# Debian's wine64 package installs the loader outside PATH.
find_program(MAREA_WINE NAMES wine64 wine PATHS /usr/lib/wine NO_CMAKE_FIND_ROOT_PATH REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${MAREA_WINE})
# Self-contained executables: no libstdc++/libgcc/winpthread DLLs to find.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
