# The install (cmake --install build --prefix PREFIX) and its Debian package (cpack -G DEB):
#   PREFIX/bin                 tdbn, tdbn-viewer
#   PREFIX/share/tdbn          models/*.tdbn, shaders/ (found by the tools from their own
#                              location: core/bundled_data.h)
#   PREFIX/include/tdbn        the engine's headers, in their module folders (models/tdbn.h, ...)
#   PREFIX/lib                 libtdbn_runtime.a, libtdbn_lab.a
#   PREFIX/lib/cmake/tdbn      tdbnConfig.cmake, tdbnConfigVersion.cmake, tdbnTargets.cmake
#   PREFIX/lib/python3/dist-packages   the `tdbn` Python module (TDBN_BUILD_PYTHON)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TDBN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/tdbn)
set(TDBN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/tdbn)

install(TARGETS tdbn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET tdbn-viewer)
  install(TARGETS tdbn-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/models DESTINATION ${TDBN_INSTALL_DATADIR}
        FILES_MATCHING PATTERN "*.tdbn")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders DESTINATION ${TDBN_INSTALL_DATADIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tdbn
        FILES_MATCHING PATTERN "*.h")

# Exported as tdbn::runtime and tdbn::lab, the names the build tree's aliases have.
set_target_properties(tdbn_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(tdbn_lab PROPERTIES EXPORT_NAME lab)
install(TARGETS tdbn_runtime tdbn_lab EXPORT tdbnTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tdbn ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tdbnTargets NAMESPACE tdbn:: DESTINATION ${TDBN_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tdbnConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tdbnConfig.cmake
                              INSTALL_DESTINATION ${TDBN_INSTALL_CMAKEDIR}
                              PATH_VARS TDBN_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tdbnConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tdbnConfig.cmake ${PROJECT_BINARY_DIR}/tdbnConfigVersion.cmake
        DESTINATION ${TDBN_INSTALL_CMAKEDIR})

# Debian package: the tools, data, headers, libraries and CMake package in one.
set(CPACK_PACKAGE_NAME tdbn)
set(CPACK_PACKAGE_VENDOR "tdbn")
set(CPACK_PACKAGE_CONTACT "tdbn maintainers <tdbn@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Temporal Deep Belief Network gait synthesis: CLI, viewer, C++ library, Python module")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
# The shared libraries the programs link come from dpkg-shlibdeps; added: the header-only libraries
# the installed headers include (for users of the CMake package) and what the Python module needs.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(TDBN_DEB_DEPENDS "libeigen3-dev (>= 3.3), nlohmann-json3-dev (>= 3)")
if(TARGET tdbn_python)
  math(EXPR TDBN_PYTHON_NEXT_MINOR "${Python_VERSION_MINOR} + 1")
  string(APPEND TDBN_DEB_DEPENDS ", python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), "
         "python3 (<< ${Python_VERSION_MAJOR}.${TDBN_PYTHON_NEXT_MINOR}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${TDBN_DEB_DEPENDS}")
include(CPack)
