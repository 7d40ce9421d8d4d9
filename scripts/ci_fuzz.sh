#!/usr/bin/env bash
# CI: a short libFuzzer run of every reader (tests/fuzz, docs/fuzzing.md), built with clang, ASan
# and UBSan in build-fuzz. Each target starts from its seeds in tests/fuzz/corpus/<target>/ plus
# what earlier runs on this machine found (build-fuzz/corpus/<target>/), and fails on a crash, a
# sanitizer report, an input slower than -timeout or a process above the memory limits. A failing
# input is written to build-fuzz/crashes/. Prints one line per phase with the time it took.
#   scripts/ci_fuzz.sh [SECONDS_PER_TARGET] [TARGET...]   (default 45 s; every target)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/need_packages.sh clang libclang-rt-14-dev llvm
seconds=${1:-45}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(scene lammps_data lammps_dump checkpoint trajectory)
export CCACHE_BASEDIR="$PWD"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
export ASAN_SYMBOLIZER_PATH=$(command -v llvm-symbolizer || true)
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

CI_NAME=ci_fuzz
source "$(dirname "$0")/ci_phase.sh"

phase "configure" quiet cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DTHICKEN_SANITIZE=fuzz \
  -DTHICKEN_BUILD_BENCH=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}"
phase "build" cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
mkdir -p build-fuzz/crashes
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  # The HDF5 targets read their input as a list of edits to the seed file (tests/fuzz/h5_edit.hpp):
  # a few hundred bytes say all they can, and shorter inputs mutate faster.
  len=()
  [[ $t == checkpoint || $t == trajectory ]] && len=(-max_len=1024)
  # -timeout: seconds per input; -rss_limit_mb / -malloc_limit_mb: a reader that believes a size in
  # the file and allocates for it fails here instead of on the user's machine.
  phase "fuzz $t (${seconds} s)" "build-fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 "${len[@]}" -artifact_prefix="build-fuzz/crashes/$t-" \
    "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" 2>"build-fuzz/fuzz-$t.log" ||
    { tail -n 60 "build-fuzz/fuzz-$t.log"; echo "ci_fuzz: fuzz_$t failed; input in build-fuzz/crashes/" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build-fuzz/fuzz-$t.log" | tr '\n' ' ' | tr -s ' ' | sed "s/^/ci_fuzz: $t: /"; echo
done
