# The only place that touches files: HDF5 output, LAMMPS data and dump files, scene files.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(thicken_io STATIC ${IO_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(thicken_io PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
# hdf5::hdf5 (FindHDF5's target, with its include folder and definitions) rather than the paths, so
# that the installed package (cmake/thickenInstall.cmake) names no file of this machine.
target_link_libraries(thicken_io PUBLIC thicken_engine thicken_analysis hdf5::hdf5 tomlplusplus::tomlplusplus fmt::fmt)
