# Installation: tltlc, the runtime library and headers, and a package config so that a
# downstream project can find_package(tltl) and call tltl_add_specs.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TLTL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tltl)
set(tltl_install_targets tltlc)
if(TLTL_BUILD_RUNTIME AND TARGET tltl_runtime)
  list(APPEND tltl_install_targets tltl_runtime)
endif()
install(TARGETS ${tltl_install_targets} EXPORT tltlTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The runtime installs its headers itself (runtime/CMakeLists.txt).
install(EXPORT tltlTargets NAMESPACE tltl:: DESTINATION ${TLTL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tltlConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tltlConfig.cmake
                              INSTALL_DESTINATION ${TLTL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tltlConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tltlConfig.cmake ${PROJECT_BINARY_DIR}/tltlConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/TltlSpecs.cmake
        DESTINATION ${TLTL_CMAKE_DIR})

# The gnuplot script that plots a training log (the runtime's CSV, TrainerOptions::csv):
#   gnuplot -e "csv='log.csv'; out='log.png'" <prefix>/share/tltl/plot_train.gp
install(FILES ${PROJECT_SOURCE_DIR}/examples/arm2d/plot_train.gp
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tltl)
