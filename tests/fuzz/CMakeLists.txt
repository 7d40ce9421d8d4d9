# libFuzzer targets of the readers (docs/fuzzing.md, scripts/ci_fuzz.sh). Built only with
# THICKEN_SANITIZE=fuzz (clang), whose compile options instrument every library they link.
foreach(target scene lammps_data lammps_dump checkpoint trajectory)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE thicken_io thicken_engine thicken_analysis)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
