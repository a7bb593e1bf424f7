#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the whole suite (CTest with GoogleTest), then
# every fuzz target for 30 s (scripts/fuzz.sh, docs/fuzzing.md; its own build in build-fuzz/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest --output-on-failure -j"$(nproc)")
scripts/fuzz.sh --seconds 30
