#!/usr/bin/env bash
# Installs what is missing, builds in Release, and runs the reference study (fixed and free) through
# the native engines, writing under out/ and printing the summary table, then compares them and
# renders the fixed and free runs side by side as out/botero_romo_fixed+botero_romo_free.coupled.mp4
# (docs/render.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/slidelab run scenarios/botero_romo_fixed.yaml scenarios/botero_romo_free.yaml \
  --engines coupled,decoupled,newmark --out out --plots
# The compare report of the reference study (free and fixed): out/botero_romo_free.compare.md and plots.
build/slidelab compare scenarios/botero_romo_free.yaml scenarios/botero_romo_fixed.yaml --out out
# The fixed and free runs side by side (docs/render.md).
build/slidelab render out/botero_romo_fixed.coupled.json out/botero_romo_free.coupled.json --out out
