# Analyses on plain snapshot structs: the same code in situ and on files.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(thicken_analysis STATIC ${ANALYSIS_SOURCES})
target_include_directories(thicken_analysis PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_link_libraries(thicken_analysis PUBLIC PkgConfig::FFTW3 Threads::Threads fmt::fmt)
set_target_properties(thicken_analysis PROPERTIES LINKER_LANGUAGE CXX)
