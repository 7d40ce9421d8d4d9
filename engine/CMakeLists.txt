# The simulation engine: knows nothing of files or analysis (docs/architecture.md).
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thicken_engine STATIC ${ENGINE_SOURCES})
target_include_directories(thicken_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_link_libraries(thicken_engine PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt)
# GCC 12 reports a false maybe-uninitialized inside Eigen's AVX-512 packet code.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/dissipative_integrator.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/resistance.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The pair pass's loops vectorise only if sqrt needs no errno branch; -fno-math-errno changes no
# result (IEEE sqrt either way), it only drops the errno write for negative arguments. GCC 12 also
# reports a false maybe-uninitialized inside its own AVX-512 intrinsics (row_expand.hpp).
set(PAIR_FORCES_OPTIONS -fno-math-errno -Wno-maybe-uninitialized)
# GCC's report of the loops it vectorised in pair_forces.cpp and integrator.cpp, written by the
# normal compile into build/vectoriser/: tests/engine/test_vectorised.cpp checks the loops marked
# "// vectorised" against it (a loop that stops vectorising runs several times slower, and nothing
# else would fail). The launcher rewrites each report with its compile's lines, also on a ccache
# hit (cmake/vectoriser_report.sh says why GCC's own file will not do).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/vectoriser)
  set_property(TARGET thicken_engine PROPERTY CXX_COMPILER_LAUNCHER sh ${CMAKE_SOURCE_DIR}/cmake/vectoriser_report.sh
                                                                   ${CMAKE_CXX_COMPILER_LAUNCHER})
  list(APPEND PAIR_FORCES_OPTIONS -fopt-info-vec-optimized=${CMAKE_BINARY_DIR}/vectoriser/pair_forces.txt)
  set_source_files_properties(integrator.cpp PROPERTIES COMPILE_OPTIONS
                              -fopt-info-vec-optimized=${CMAKE_BINARY_DIR}/vectoriser/integrator.txt)
endif()
set_source_files_properties(pair_forces.cpp PROPERTIES COMPILE_OPTIONS "${PAIR_FORCES_OPTIONS}")
