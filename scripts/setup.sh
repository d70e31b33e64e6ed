#!/usr/bin/env bash
# Installs exactly the Debian 12 packages that suspsim's build, tests and figures need.
# Idempotent: installs only what is missing. Run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev          # Eigen 3.4, Boost.Odeint (header-only)
  libslicot-dev liblapack-dev libblas-dev  # the Riccati equation of the Kalman filter
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtbb-dev libopenmpi-dev openmpi-bin
  libhdf5-dev python3-h5py            # trajectories as HDF5 (serial libhdf5, C API); h5py reads them in tests
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-scipy
  gnuplot-nox
  clang-14 clang-tidy-14 clang-format-14 libclang-rt-14-dev  # scripts/lint.sh, fuzz/
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
