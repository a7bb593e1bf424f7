#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/fuzzing.md) with clang under build-fuzz/ and runs each
# for a fixed time on its seed corpus (fuzz/corpus/<target>/, read only) and the inputs earlier runs
# kept (build-fuzz/corpus/<target>/). Prints each target's executions and executions per second.
# A crash, a leak, undefined behaviour, a hang (-timeout) or running out of memory fails the target:
# the script runs the others, then exits 1 naming the reproducers kept in build-fuzz/crashes/.
#
#   scripts/fuzz.sh                      # every target, 30 s each (what CI runs)
#   scripts/fuzz.sh --seconds 600 scenario record_at2   # longer, some targets (names without fuzz_)
#   scripts/fuzz.sh --build-only
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=30
build_only=0
wanted=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) wanted+=("$1"); shift ;;
  esac
done
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: --seconds takes a whole number of seconds (got '$seconds')" >&2; exit 2 ;; esac

# ccache, when installed, keeps the instrumented objects between runs (CI's fresh clone rebuilds them).
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# RelWithDebInfo at -O1 and with assertions on: sanitizer reports with lines, and checks kept. No
# tests, benchmarks, Python, render or physics engines: the readers do not use them (an engine left
# out keeps its engines.<name> section, so scenarios read as in a full build).
cmake -S . -B build-fuzz -DSLIDELAB_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DSLIDELAB_BUILD_TESTS=OFF -DSLIDELAB_BUILD_BENCHMARKS=OFF \
  -DSLIDELAB_WITH_PYTHON=OFF -DSLIDELAB_WITH_RENDER=OFF -DSLIDELAB_WITH_BULLET=OFF -DSLIDELAB_WITH_ODE=OFF \
  -DSLIDELAB_WITH_MUJOCO=OFF -DSLIDELAB_WITH_SIMBODY=OFF -DSLIDELAB_WITH_DART=OFF \
  ${launcher[@]+"${launcher[@]}"} >/dev/null
cmake --build build-fuzz --target fuzz -j"$(nproc)"
[ "$build_only" -eq 1 ] && exit 0

if [ ${#wanted[@]} -eq 0 ]; then
  for seeds in fuzz/corpus/*/; do wanted+=("$(basename "$seeds")"); done
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
mkdir -p build-fuzz/crashes build-fuzz/logs
failed=()
for target in "${wanted[@]}"; do
  binary="build-fuzz/fuzz/fuzz_$target"
  if [ ! -x "$binary" ] || [ ! -d "fuzz/corpus/$target" ]; then
    echo "fuzz.sh: no target '$target' (fuzz/corpus/ has: $(ls fuzz/corpus | tr '\n' ' '))" >&2
    exit 2
  fi
  kept="build-fuzz/corpus/$target"
  mkdir -p "$kept"
  dict=()
  [ -f "fuzz/dict/$target.dict" ] && dict=(-dict="fuzz/dict/$target.dict")
  log="build-fuzz/logs/$target.log"
  code=0
  # -timeout: an input that takes 10 s is a hang; -max_len: the largest seed (a shipped record) fits.
  "$binary" "$kept" "fuzz/corpus/$target" "${dict[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$target-" >"$log" 2>&1 || code=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  if [ "$code" -eq 0 ]; then
    printf 'fuzz %-20s ok      %8s execs  %6s execs/s  in %s s\n' "$target" "${execs:-?}" "${rate:-?}" "$seconds"
  else
    printf 'fuzz %-20s FAILED  %8s execs  %6s execs/s  (exit %s; log %s)\n' "$target" "${execs:-?}" "${rate:-?}" "$code" "$log"
    grep -m1 -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|.*uncaught exception|.*deadly signal)' "$log" || true
    failed+=("$target")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: ${failed[*]} failed; reproducers (run one: build-fuzz/fuzz/fuzz_TARGET FILE):"
  for target in "${failed[@]}"; do ls -1 build-fuzz/crashes/"$target"-* 2>/dev/null | sed "s|^|  |" || true; done
  exit 1
fi
