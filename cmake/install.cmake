# Installs augtask::core: the library, its headers under include/augtask/, and a CMake package
# (find_package(augtask) -> target augtask::core). tests/downstream/ builds a project against it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS augtask_core EXPORT augtaskTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${AUGTASK_CORE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/augtask/core)
install(FILES ${CMAKE_SOURCE_DIR}/include/augtask/augtask.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/augtask)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/augtask)
install(EXPORT augtaskTargets NAMESPACE augtask:: DESTINATION ${config_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/augtaskConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/augtaskConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/augtaskConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/augtaskConfig.cmake ${CMAKE_BINARY_DIR}/augtaskConfigVersion.cmake
        DESTINATION ${config_dir})
