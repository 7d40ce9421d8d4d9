#!/usr/bin/env bash
# Installs those of the given Debian packages that are missing (one apt-get update first), as
# scripts/setup.sh does for the build's own packages. Safe to run again: nothing to do is silent.
#   scripts/need_packages.sh clang libomp-dev
set -euo pipefail
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "need_packages: installing ${missing[*]}" >&2
  sudo=""
  [[ $(id -u) == 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
