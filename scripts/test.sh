#!/usr/bin/env bash
# Installs what is missing, builds in Release, runs the whole suite (CTest with GoogleTest), then
# every reader's libFuzzer target for 30 s (scripts/fuzz.sh, docs/fuzzing.md). Fails when either
# fails; the fuzz targets run even when the suite failed, so one CI run reports both.
# Its arguments go to scripts/setup.sh (e.g. --with-dart).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh "$@"
code=0
(cd build && ctest --output-on-failure -j"$(nproc)") || code=$?
if ! scripts/fuzz.sh --seconds 30; then [ "$code" -ne 0 ] || code=1; fi
exit "$code"
