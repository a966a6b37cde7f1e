# Benchmarks (Google Benchmark): one executable per bench/<name>_bench.cpp.
# FFTW is GPL: it may be linked into benchmarks as a reference, never into
# the library. Benchmarks that want it check MAREA_HAVE_FFTW.
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MAREA_DEP_FFTW QUIET IMPORTED_TARGET fftw3f)
file(GLOB MAREA_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS MAREA_BENCHES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE marea_sim marea_warnings benchmark::benchmark benchmark::benchmark_main)
  if(MAREA_DEP_FFTW_FOUND)
    target_link_libraries(${name} PRIVATE PkgConfig::MAREA_DEP_FFTW)
    target_compile_definitions(${name} PRIVATE MAREA_HAVE_FFTW=1)
  endif()
endforeach()

# GL benchmarks: bench/<name>_gl_bench.cpp, linked with marea::gl and the
# app-side platform helpers (a headless EGL context is made by the bench).
if(MAREA_BUILD_GL)
  file(GLOB MAREA_GL_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*_gl_bench.cpp)
  foreach(src IN LISTS MAREA_GL_BENCHES)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} PRIVATE marea_gl marea_platform marea_warnings benchmark::benchmark
                                          benchmark::benchmark_main PkgConfig::MAREA_DEP_EPOXY)
  endforeach()
endif()
