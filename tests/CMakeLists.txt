find_package(GTest REQUIRED)
include(GoogleTest)
# One test executable per source folder; every tests/<folder>/*.cpp is part of it, linked only to
# the libraries that folder tests (so a broken file elsewhere does not stop it building).
set(LIBS_engine thicken_engine thicken_analysis)  # analysis: the error of a mean (test_overdamped_stress)
set(LIBS_io thicken_io thicken_engine)
set(LIBS_analysis thicken_analysis)
set(LIBS_apps thicken_io thicken_engine thicken_analysis)
set(LIBS_run thicken_run)
foreach(area engine io analysis run apps)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(TEST_SOURCES)
    add_executable(test_${area} ${TEST_SOURCES})
    target_link_libraries(test_${area} PRIVATE ${LIBS_${area}} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${area} PRIVATE THICKEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    THICKEN_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()
# The command-line tests run the thicken executable; the run library's tests compare with it.
foreach(area apps run)
  if(TARGET test_${area})
    add_dependencies(test_${area} thicken)
  endif()
endforeach()
# tests/engine/test_vectorised.cpp compiles a loop through the engine's vectoriser-report launcher.
target_compile_definitions(test_engine PRIVATE THICKEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
# Eigen's AVX-512 reductions, inlined here, trip GCC 12's false maybe-uninitialized warning inside
# GCC's own intrinsics headers (_mm512_undefined_*).
set_source_files_properties(engine/test_dissipative.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
# The installed package: cmake --install into a temporary prefix, apps/examples configured and built
# against it (find_package(thicken)) and run, its eta_r checked against the installed thicken run.
add_test(NAME install_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_GENERATOR}" "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install_example PROPERTIES TIMEOUT 600)
# thicken sweep --slurm on a real single-node Slurm cluster (tests/slurm/test_slurm_sweep.sh). It
# installs slurm-wlm and munge and starts their daemons, so under ctest it runs only when asked
# (THICKEN_TEST_SLURM=1 ctest -L slurm); otherwise, or without root or Slurm, it is skipped (77).
add_test(NAME slurm_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_sweep.sh $<TARGET_FILE:thicken>)
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1200
                                            ENVIRONMENT CTEST_SKIP_UNLESS_ASKED=1)
# The libFuzzer targets (clang, THICKEN_SANITIZE=fuzz; docs/fuzzing.md).
if(THICKEN_SANITIZE STREQUAL "fuzz")
  add_subdirectory(fuzz)
endif()
