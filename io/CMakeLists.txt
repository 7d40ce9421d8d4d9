# The only place that touches files: HDF5 output, LAMMPS data and dump files, scene files.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(thicken_io STATIC ${IO_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(thicken_io PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(thicken_io PUBLIC thicken_engine thicken_analysis ${HDF5_C_LIBRARIES} tomlplusplus::tomlplusplus fmt::fmt)
target_compile_definitions(thicken_io PUBLIC ${HDF5_DEFINITIONS})
