#!/bin/sh
# Compiler launcher of the engine (engine/CMakeLists.txt): `vectoriser_report.sh COMMAND...` runs the
# compile COMMAND. When COMMAND asks for a vectoriser report, -fopt-info-vec-optimized=REPORT, the
# report is taken from the compiler's stderr instead (the flag without =REPORT), and REPORT is
# rewritten with this compile's lines. Why not GCC's own file: GCC appends to it, so a loop that
# stopped vectorising could hide behind an older build's line, and a ccache hit does not write it at
# all, while ccache does replay a cached compile's stderr. The report's lines stay out of the build
# log; everything else the compiler says (warnings, errors) passes through.
report=
for arg do
  shift
  case $arg in
    -fopt-info-vec-optimized=*)
      report=${arg#*=}
      set -- "$@" -fopt-info-vec-optimized
      ;;
    *) set -- "$@" "$arg" ;;
  esac
done
[ -n "$report" ] || exec "$@"
said=$report.stderr.$$
"$@" 2>"$said"
code=$?
grep -v ': optimized: ' "$said" >&2
# A temporary file renamed over the report: a test never reads half of it.
grep ': optimized: ' "$said" >"$report.$$"
mv -f "$report.$$" "$report"
rm -f "$said"
exit $code
