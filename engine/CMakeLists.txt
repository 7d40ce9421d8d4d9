# The simulation engine: knows nothing of files or analysis (docs/architecture.md).
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thicken_engine STATIC ${ENGINE_SOURCES})
target_include_directories(thicken_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(thicken_engine PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt)
