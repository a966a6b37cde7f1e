# All third-party packages, found once at the top level so the imported
# targets are visible everywhere. Every one comes from Debian's archive
# (scripts/install-deps.sh).
find_package(Threads REQUIRED)
if(CMAKE_CROSSCOMPILING AND WIN32)
  # marea::sim for Windows (docs/portability.md): no GL part, own copies.
  include(MareaWindowsDependencies)
  return()
endif()
find_package(PkgConfig REQUIRED)
# stb: its header is compiled into marea::sim (src/sim/image_stb.cpp); the
# library (Debian's libstb) serves the tests' image files and comparisons.
pkg_check_modules(MAREA_DEP_STB REQUIRED IMPORTED_TARGET GLOBAL stb)
find_package(tinyexr REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # JSON of bakes (header-only, private to marea::sim)
if(MAREA_BUILD_GL)
  pkg_check_modules(MAREA_DEP_EPOXY REQUIRED IMPORTED_TARGET GLOBAL epoxy)
  pkg_check_modules(MAREA_DEP_EGL REQUIRED IMPORTED_TARGET GLOBAL egl)
  find_package(glfw3 REQUIRED)
endif()
if(MAREA_BUILD_APPS)
  pkg_check_modules(MAREA_DEP_IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
endif()
