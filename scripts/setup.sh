#!/usr/bin/env bash
# Installs exactly the Debian 12 packages that suspsim's build, tests and figures need, and the
# HTML report's browser code from the npm registry (web/package-lock.json, into web/node_modules).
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
  chromium                            # the HTML report's browser test (tests/browser)
)
# Node.js and npm for web/ (the plotting library of the HTML report, the browser test's driver):
# Debian's, unless a Node.js with npm is installed already (e.g. from NodeSource, whose nodejs
# package brings its own npm and conflicts with Debian's).
command -v npm > /dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
elif [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root" >&2
  exit 1
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# web/: exactly the versions of web/package-lock.json (npm ci), again only when they changed
web="$(dirname "$0")/../web"
if [ -f "$web/node_modules/.package-lock.json" ] &&
   [ "$web/node_modules/.package-lock.json" -nt "$web/package-lock.json" ]; then
  echo "setup: web/node_modules up to date"
else
  echo "setup: npm ci in web/"
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error
fi
