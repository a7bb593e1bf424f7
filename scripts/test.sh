#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the whole suite (CTest with GoogleTest).
# Its arguments go to scripts/setup.sh (e.g. --with-dart).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh "$@"
cd build
ctest --output-on-failure -j"$(nproc)"
