# install() rules and an exported package with one component per target:
#   find_package(marea REQUIRED COMPONENTS sim)            GL-free core only
#   find_package(marea REQUIRED COMPONENTS gl)             + the renderer (implies sim)
#   find_package(marea REQUIRED COMPONENTS platform)       + EGL/GLFW context helpers (implies gl)
# No COMPONENTS: sim, and gl when it was built. Each component has its own
# export file and finds only its own dependencies (mareaConfig.cmake.in), so
# a sim-only program needs no GL package at all.
include(CMakePackageConfigHelpers)

set(MAREA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/marea)
set(MAREA_BUILT_COMPONENTS sim)
function(marea_install_component target component)
  install(TARGETS ${target} EXPORT marea_${component}_targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT marea_${component}_targets NAMESPACE marea:: FILE marea-${component}-targets.cmake
          DESTINATION ${MAREA_CMAKE_DIR})
endfunction()

marea_install_component(marea_sim sim)
install(DIRECTORY include/marea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN gl EXCLUDE PATTERN platform EXCLUDE)
if(TARGET marea_gl)
  marea_install_component(marea_gl gl)
  install(DIRECTORY include/marea/gl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/marea)
  list(APPEND MAREA_BUILT_COMPONENTS gl)
endif()
if(TARGET marea_platform)
  marea_install_component(marea_platform platform)
  install(DIRECTORY include/marea/platform DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/marea)
  list(APPEND MAREA_BUILT_COMPONENTS platform)
endif()

configure_package_config_file(cmake/mareaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mareaConfig.cmake INSTALL_DESTINATION ${MAREA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mareaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mareaConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mareaConfigVersion.cmake
        DESTINATION ${MAREA_CMAKE_DIR})
if(TARGET marea)
  install(TARGETS marea RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
