#!/usr/bin/env bash
# Installs the Debian 12 packages pkm needs to build, test and run (idempotent).
# Every dependency comes from Debian's archive; nothing is downloaded elsewhere.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config   # toolchain: g++ 12, CMake >= 3.25
  libeigen3-dev        # linear algebra (fixed-size 6x6 work)
  libyaml-cpp-dev      # machine files
  nlohmann-json3-dev   # JSON output
  libcli11-dev         # command line
  libfmt-dev           # formatting (g++ 12 has no <format>)
  libgtest-dev libgmock-dev   # unit tests (GoogleTest + CTest)
  libbenchmark-dev     # benchmarks in bench/
  libplplot-dev plplot-driver-cairo   # figures (pngcairo / svgcairo)
  calculix-ccx gmsh    # finite-element solver and mesher (pkm fe-check)
  libmujoco-dev        # independent multibody check of the 3PTT-2R dynamics (tests)
  python3-numpy        # the NumPy baseline of the speed comparison (bench/); reads .npy maps back (tests); the arrays of the Python module
  pybind11-dev python3-dev   # the Python module build/python/pkm (python/: import pkm)
  python3-pytest       # the Python module's tests (python/tests, CTest python.pytest)
  python3-matplotlib   # the figures of the Python examples (examples/*.py)
  libhdf5-dev          # HDF5 output of maps and tables (--format hdf5)
  hdf5-tools python3-h5py   # independent readers of the HDF5 output (tests: h5dump, h5py)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
