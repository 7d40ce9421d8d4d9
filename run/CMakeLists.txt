# The run loop as a library over io/, engine/ and analysis/: the loop with its observers and stop
# rules (run.hpp), and a scene's whole run as `thicken run` makes it (scene_run.hpp).
file(GLOB RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thicken_run STATIC ${RUN_SOURCES})
target_include_directories(thicken_run PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_link_libraries(thicken_run PUBLIC thicken_io thicken_engine thicken_analysis fmt::fmt)
