#!/usr/bin/env bash
# Installs the Debian packages thicken needs, only those missing (one apt-get update first).
# Called by `make run` and `make test`; safe to run again.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config git
  libeigen3-dev libhdf5-dev libfftw3-dev libtomlplusplus-dev libcli11-dev libfmt-dev libspdlog-dev
  librandom123-dev libgtest-dev libgmock-dev libbenchmark-dev
  hdf5-tools python3-numpy python3-scipy python3-h5py python3-matplotlib python3-networkx
  python3-mdanalysis  # reads the H5MD trajectories in a test (users open them with it)
  lammps openmpi-bin  # the peer engine: a cross-check in tests, the reference in bench/peer.sh
)
exec "$(dirname "$0")/need_packages.sh" "${packages[@]}"
