#!/usr/bin/env bash
# Installs the Debian 12 packages slidelab builds, tests and renders with (only those missing),
# then configures and builds it in Release under build/. Run as root on a fresh machine.
# --with-dart also installs libdart-dev and builds the dart engine (-DSLIDELAB_WITH_DART=ON); other
# arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake_args=()
with_dart=0
for arg in "$@"; do
  if [ "$arg" = "--with-dart" ]; then with_dart=1; else cmake_args+=("$arg"); fi
done

# Every library and tool the build, the tests and the demo use, by Debian package name.
PACKAGES=(
  build-essential cmake pkg-config          # compiler, CMake/CTest
  libyaml-cpp-dev                           # scenario files
  libeigen3-dev                             # body matrices, modes, exact propagation
  nlohmann-json3-dev                        # JSON outputs
  libcli11-dev                              # command line
  libfmt-dev                                # formatting of CSV and tables
  libgtest-dev libgmock-dev                 # the test suite
  libbenchmark-dev                          # bench/
  gnuplot-nox fonts-dejavu-core             # run --plots and compare plots (pngcairo needs a font)
  libbullet-dev                             # the bullet engine (double-precision libraries)
  libode-dev                                # the ode engine
  libmujoco-dev                             # the mujoco engine (MuJoCo 2.2; 5 packages, 2.7 MB installed)
  libsimbody-dev                            # the simbody engine (Simbody 3.7; 31 packages, 57 MB installed: LAPACK, GL and X dev packages)
  libosmesa6-dev                            # off-screen rendering (render/: Mesa llvmpipe, no GPU)
  libpng-dev                                # PNG frames and stills (render/png_writer.cc)
  ffmpeg                                    # MP4 encoding
  python3-dev pybind11-dev                  # the Python module (python/, docs/python.md), for Debian's python3
  python3-numpy python3-pandas              # its arrays and DataFrames
  python3-pytest python3-matplotlib         # its test suite (python/tests) and docs/python.md's figure
  clang libclang-rt-14-dev                  # the fuzz targets (fuzz/, scripts/fuzz.sh): clang's libFuzzer, ASan, UBSan
)
# The dart engine, only with --with-dart: libdart-dev pulls libboost-all-dev and openmpi (149 packages,
# 26 MB download, 269 MB installed on Debian 12), far more than the other engines (README).
if [ "$with_dart" -eq 1 ]; then
  PACKAGES+=(libdart-dev)
  cmake_args+=(-DSLIDELAB_WITH_DART=ON)
fi

missing=()
for package in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${cmake_args[@]+"${cmake_args[@]}"}
cmake --build build -j"$(nproc)"
