# The commands as a library (thicken_driver: run, sweep, analyze, pack), so that every command runs
# through the same code, and the executable as a thin main.cpp over it.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(thicken_driver STATIC ${APP_SOURCES})
target_link_libraries(thicken_driver PUBLIC thicken_run thicken_engine thicken_io thicken_analysis fmt::fmt CLI11::CLI11)
# thicken plot runs scripts/plot_study.py from the source tree unless installed (cmake/thickenInstall.cmake)
target_compile_definitions(thicken_driver PRIVATE THICKEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(thicken main.cpp)
target_link_libraries(thicken PRIVATE thicken_driver CLI11::CLI11 fmt::fmt)
set_target_properties(thicken PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
