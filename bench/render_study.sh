#!/usr/bin/env bash
# Whole-command timing of `slidelab render` on the reference study: both scenarios (fixed and free)
# run by the coupled engine and drawn side by side, 32 s of motion + 2 s tail at 30 frames/s
# (1021 frames of 1280x720), 4x multisampling (or MSAA=N in the environment), H.264 encoding
# included. Target (issue 18): < 15 s.
# Prints wall and CPU seconds and the load average (the machine may be shared); exits 1 when the
# wall time misses the target.
# Usage: bench/render_study.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)   cores: $(nproc)"
start=$(date +%s.%N)
/usr/bin/time -f "cpu: %U s user + %S s system" "$build/slidelab" render \
  scenarios/botero_romo_fixed.yaml scenarios/botero_romo_free.yaml \
  --size 1280x720 --fps 30 --msaa "${MSAA:-4}" --out "$out"
end=$(date +%s.%N)
wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
ls -l "$out"/*.mp4
echo "wall: ${wall} s (target < 15 s)"
if awk -v w="$wall" 'BEGIN { exit !(w < 15) }'; then echo "render_study: within target"; else echo "render_study: MISSED target"; exit 1; fi
