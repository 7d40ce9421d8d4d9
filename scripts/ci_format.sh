#!/usr/bin/env bash
# CI: every C++ file of the repository is as .clang-format writes it (Debian 12's clang-format-14,
# installed when missing: another version would format some lines otherwise). Prints the files that are not and exits 1; `scripts/ci_format.sh --fix`
# rewrites them.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/need_packages.sh clang-format-14
format=clang-format-14
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [[ ${1:-} == --fix ]]; then
  "$format" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$format" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "ci_format: ${#bad[@]} files differ from .clang-format (scripts/ci_format.sh --fix rewrites them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "ci_format: ${#files[@]} files as .clang-format writes them"
