# cmake --install: the libraries as the package thicken (find_package(thicken) gives thicken::engine,
# thicken::analysis, thicken::io, thicken::run), their headers under
# include/thicken/{engine,analysis,io,run}, the thicken executable and the plotting script of
# `thicken plot`.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(THICKEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/thicken)
set(THICKEN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/thicken)
set(THICKEN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/thicken)

# The same names inside this build as for a user of the package.
foreach(lib engine analysis io run)
  add_library(thicken::${lib} ALIAS thicken_${lib})
  set_target_properties(thicken_${lib} PROPERTIES EXPORT_NAME ${lib})
  # Headers are included as "engine/x.hpp": the include root is the folder above engine/.
  target_include_directories(thicken_${lib} INTERFACE $<INSTALL_INTERFACE:${THICKEN_INSTALL_INCLUDEDIR}>)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${lib}/*.hpp)
  install(FILES ${headers} DESTINATION ${THICKEN_INSTALL_INCLUDEDIR}/${lib})
endforeach()

install(TARGETS thicken_engine thicken_analysis thicken_io thicken_run EXPORT thickenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS thicken RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT thickenTargets NAMESPACE thicken:: DESTINATION ${THICKEN_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/thickenConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/thickenConfig.cmake
                              INSTALL_DESTINATION ${THICKEN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/thickenConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/thickenConfig.cmake ${CMAKE_BINARY_DIR}/thickenConfigVersion.cmake
        DESTINATION ${THICKEN_INSTALL_CMAKEDIR})

# thicken plot looks for the script beside the installed executable first (this path, relative to
# bin/), then in the source tree it was built from.
install(FILES ${CMAKE_SOURCE_DIR}/scripts/plot_study.py DESTINATION ${THICKEN_INSTALL_DATADIR})
file(RELATIVE_PATH THICKEN_DATA_FROM_BIN /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${THICKEN_INSTALL_DATADIR})
target_compile_definitions(thicken_driver PRIVATE THICKEN_DATA_FROM_BIN="${THICKEN_DATA_FROM_BIN}")
