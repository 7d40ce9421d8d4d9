file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(thicken ${APP_SOURCES})
target_link_libraries(thicken PRIVATE thicken_engine thicken_io thicken_analysis CLI11::CLI11 fmt::fmt)
set_target_properties(thicken PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
