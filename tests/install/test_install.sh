#!/bin/bash
# cmake --install of this build into a fresh prefix; its thicken plot runs its own script; apps/examples built against that prefix alone
# (find_package(thicken)); the example's run of a scene built in code checked against the installed
# `thicken run` of the same scene, and the example's analysis of its final state against the engine.
#   test_install.sh BUILD_DIR SOURCE_DIR CXX_COMPILER GENERATOR [COMPILER_LAUNCHER]
set -euo pipefail
build=$1 src=$2 cxx=$3 generator=$4 launcher=${5:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/thicken share/thicken/plot_study.py include/thicken/engine/simulation.hpp \
         include/thicken/analysis/analyzer.hpp include/thicken/io/scene.hpp; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
# An installed thicken plot runs the script installed beside it, not the source tree's: a stand-in
# for the installed script says which one ran.
cp "$prefix/share/thicken/plot_study.py" "$tmp/plot_study.py"
printf 'import sys\nprint("installed plot_study.py", sys.argv[1])\n' > "$prefix/share/thicken/plot_study.py"
plotted=$("$prefix/bin/thicken" plot "$tmp") || fail "thicken plot with the installed script"
[ "$plotted" = "installed plot_study.py $tmp" ] || fail "the installed thicken plot ran another script: $plotted"
cp "$tmp/plot_study.py" "$prefix/share/thicken/plot_study.py"

args=(-S "$src/apps/examples" -B "$tmp/example" -G "$generator" -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix")
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
cmake "${args[@]}" > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring the example"; }
# The package must be the installed one, not this build tree.
grep -q "^thicken_DIR:PATH=$prefix/" "$tmp/example/CMakeCache.txt" || fail "thicken_DIR is not under $prefix"
cmake --build "$tmp/example" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building the example"; }

OMP_NUM_THREADS=1 "$tmp/example/shear_in_code" "$tmp/scene.toml" > "$tmp/example.txt" || fail "the example failed"
cat "$tmp/example.txt"
"$prefix/bin/thicken" run "$tmp/scene.toml" -o "$tmp/run.h5" --threads 1 --quiet > "$tmp/run.txt" \
  || { cat "$tmp/run.txt"; fail "thicken run of the example's scene"; }

/usr/bin/python3 - "$tmp/example.txt" "$tmp/run.h5" <<'PY'
import math, sys
import h5py
vals = {}
for line in open(sys.argv[1]):
    parts = line.split()
    if len(parts) == 2:
        vals[parts[0]] = float(parts[1])
with h5py.File(sys.argv[2], "r") as f:
    s = f["summary"].attrs
    run_eta, run_n, run_samples = float(s["eta_r_mean"]), int(s["N"]), int(s["eta_r_samples"])
eta = vals["eta_r"]
print(f"example eta_r {eta!r} ({int(vals['eta_r_samples'])} samples), thicken run {run_eta!r} ({run_samples})")
ok = True
def check(cond, what):
    global ok
    if not cond:
        print("FAIL:", what)
        ok = False
check(math.isfinite(eta) and eta > 0, f"eta_r = {eta} is not positive and finite")
check(int(vals["N"]) == 300 and run_n == 300, f"N = {vals['N']} (example), {run_n} (thicken run); the scene has 300")
check(int(vals["eta_r_samples"]) == run_samples and run_samples > 0, "different numbers of samples")
# Same packing, same steps, the same sums in the same order: the two agree to the last bits (the
# engine is bitwise deterministic). Any other start, step or averaging differs by far more than 1e-12.
check(abs(eta - run_eta) <= 1e-12 * abs(run_eta), f"eta_r {eta!r} (example) != {run_eta!r} (thicken run)")
# The analysis finds the pairs with r < 1 itself: they are the engine's contacts of the same state.
check(vals["contacts_engine"] == vals["contacts_analysis"] and vals["contacts_engine"] > 0,
      f"contacts: engine {vals['contacts_engine']}, analysis {vals['contacts_analysis']}")
sys.exit(0 if ok else 1)
PY
