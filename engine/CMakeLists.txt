# The simulation engine: knows nothing of files or analysis (docs/architecture.md).
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thicken_engine STATIC ${ENGINE_SOURCES})
target_include_directories(thicken_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(thicken_engine PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt)
# GCC 12 reports a false maybe-uninitialized inside Eigen's AVX-512 packet code.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/dissipative_integrator.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/resistance.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The pair pass's loops vectorise only if sqrt needs no errno branch; -fno-math-errno changes no
# result (IEEE sqrt either way), it only drops the errno write for negative arguments. GCC 12 also
# reports a false maybe-uninitialized inside its own AVX-512 intrinsics (row_expand.hpp).
set_source_files_properties(pair_forces.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-maybe-uninitialized")
