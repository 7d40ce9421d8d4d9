#!/usr/bin/env bash
# CI: the tests under sanitizers (cmake/sanitize.cmake), each in its own build folder.
#   asan      build-asan, GCC, AddressSanitizer + UndefinedBehaviorSanitizer: the whole ctest suite
#             but the long statistical tests of tests/sanitizers/asan_exclude.txt (each with its reason).
#   asan-all  the same, with those tests too.
#   tsan      build-tsan, clang + LLVM's libomp with its Archer tool (OpenMP's synchronisation made
#             visible to TSan): the threaded tests of tests/sanitizers/tsan_tests.txt.
# No suppressions: every sanitizer stops its process at the first report, so a report fails the
# test. Prints one line per phase with the time it took.
#   scripts/ci_sanitizers.sh [asan|asan-all|tsan]...   (default: asan tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/need_packages.sh clang libomp-dev libclang-rt-14-dev llvm
export CCACHE_BASEDIR="$PWD"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
jobs=$(nproc)

CI_NAME=ci_sanitizers
source "$(dirname "$0")/ci_phase.sh"

# ctest -E pattern from the names of asan_exclude.txt (first word of each non-comment line).
exclude_pattern() {
  local names
  names=$(grep -v '^#' tests/sanitizers/asan_exclude.txt | awk 'NF {print $1}' | paste -sd'|')
  echo "^(${names//./\\.})\$"
}
tsan_pattern() {
  echo "^($(grep -v '^#' tests/sanitizers/tsan_tests.txt | awk 'NF {print $1}' | paste -sd'|'))\$"
}

symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | tail -1 || true)
export ASAN_SYMBOLIZER_PATH="$symbolizer" TSAN_SYMBOLIZER_PATH="$symbolizer"
# Not detect_stack_use_after_return: GCC 12's fake stack frames are 32-byte aligned, and the AVX-512
# spills of the pair pass (vmovdqa64, 64-byte aligned) fault on them (docs/fuzzing.md).
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

asan() {
  local scope=$1
  phase "asan configure" quiet cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DTHICKEN_SANITIZE=address \
    -DTHICKEN_BUILD_BENCH=OFF "${launcher[@]}"
  phase "asan build" cmake --build build-asan -j "$jobs"
  local filter=()
  [[ $scope == all ]] || filter=(-E "$(exclude_pattern)")
  phase "asan tests ($scope)" ctest --test-dir build-asan --output-on-failure --no-tests=error -j 1 "${filter[@]}"
}

tsan() {
  # The engine's and the analysis' threads, and libomp's own, all seen by TSan.
  local archer
  archer=$(ls /usr/lib/llvm-*/lib/libarcher.so | tail -1)
  phase "tsan configure" quiet cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Release -DTHICKEN_SANITIZE=thread \
    -DTHICKEN_BUILD_BENCH=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}"
  phase "tsan build" cmake --build build-tsan -j "$jobs" --target test_engine test_analysis test_apps thicken
  # ignore_noninstrumented_modules: libomp's own code is not instrumented; Archer asks for it, as
  # without it TSan reports libomp's internal allocations as races. Accesses in thicken's code,
  # Eigen's and the standard library's (all compiled here) are all checked.
  OMP_TOOL_LIBRARIES="$archer" TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1" \
    phase "tsan tests" ctest --test-dir build-tsan --output-on-failure --no-tests=error -j 1 -R "$(tsan_pattern)"
}

steps=("$@")
((${#steps[@]})) || steps=(asan tsan)
for s in "${steps[@]}"; do
  case $s in
    asan) asan some ;;
    asan-all) asan all ;;
    tsan) tsan ;;
    *) echo "ci_sanitizers: unknown step '$s' (asan, asan-all, tsan)" >&2; exit 2 ;;
  esac
done
