# libFuzzer targets of the readers (docs/fuzzing.md, scripts/ci_fuzz.sh). Built only with
# THICKEN_SANITIZE=fuzz (clang), whose compile options instrument everything here. The targets link
# the reader sources alone (they need nothing of the engine but its huge-page allocator, the time
# step of engine/physics.cpp, which the scene's step counts are checked with, and the particles and
# pair list that a checkpoint's overlaps are searched with), so that a fuzz build does not compile
# the engine and the analyses.
set(READERS scene scene_keys scene_resolve scene_warnings scene_write lammps_data lammps_dump_read line_reader
            checkpoint dt_choice deepest_overlap trajectory h5 output_path replace_file toml_nesting message_text coincident)
list(TRANSFORM READERS PREPEND ${CMAKE_SOURCE_DIR}/io/)
list(TRANSFORM READERS APPEND .cpp)
add_library(thicken_fuzz_readers STATIC ${READERS} ${CMAKE_SOURCE_DIR}/engine/huge_page_vector.cpp
                                          ${CMAKE_SOURCE_DIR}/engine/physics.cpp
                                          ${CMAKE_SOURCE_DIR}/engine/pair_list.cpp ${CMAKE_SOURCE_DIR}/engine/particles.cpp)
target_include_directories(thicken_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(thicken_fuzz_readers PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(thicken_fuzz_readers PUBLIC ${HDF5_C_LIBRARIES} tomlplusplus::tomlplusplus fmt::fmt
                                                  Eigen3::Eigen OpenMP::OpenMP_CXX)
foreach(target scene lammps_data lammps_dump checkpoint trajectory)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE thicken_fuzz_readers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE THICKEN_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
