# install() rules and an exported package so that outside projects can
# find_package(marea) and link marea::sim / marea::gl.
include(CMakePackageConfigHelpers)

set(MAREA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/marea)
set(_marea_targets marea_sim)
if(TARGET marea_gl)
  list(APPEND _marea_targets marea_gl)
endif()
install(TARGETS ${_marea_targets} EXPORT mareaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/marea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(NOT TARGET marea_gl)
  install(CODE "file(REMOVE_RECURSE \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/marea/gl\")")
endif()
install(EXPORT mareaTargets NAMESPACE marea:: DESTINATION ${MAREA_CMAKE_DIR})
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
