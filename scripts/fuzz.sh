#!/usr/bin/env bash
# Runs every libFuzzer harness of a fuzz build (make fuzz / make fuzz-ci)
# for SECONDS each, one after the other (the machine has 2 cores).
#   scripts/fuzz.sh BUILD_DIR SECONDS [HARNESS...]
# Each harness fuzz_NAME grows a working corpus in BUILD_DIR/fuzz/NAME,
# started from tests/fuzz/seeds/NAME (hand-written), tests/fuzz/corpus/NAME
# (grown earlier, minimised) and tests/fuzz/regressions/NAME (the inputs
# in the repository are never written). A crash, a failed property,
# a leak, a timeout (10 s per input) or running out of memory (2 GB) stops
# with the input saved as BUILD_DIR/fuzz/artifacts/NAME/crash-... : copy it
# into tests/fuzz/regressions/NAME/ when fixing it, so it stays a test.
# Prints, per harness, the executions, the time and the corpus size.
# FUZZ_FLAGS adds libFuzzer flags. FUZZ_RUNS=N runs N inputs per harness
# instead (SECONDS then only caps the time): with -seed=1 in FUZZ_FLAGS the
# run is deterministic, so `make fuzz-ci` passes in CI exactly when it
# passes here. FUZZ_FRESH=1 starts the working corpus afresh (as in a clean
# clone) instead of growing the one of earlier runs.
set -euo pipefail
build=${1:?usage: scripts/fuzz.sh BUILD_DIR SECONDS [HARNESS...]}
seconds=${2:?usage: scripts/fuzz.sh BUILD_DIR SECONDS [HARNESS...]}
shift 2
src=$(cd "$(dirname "$0")/../tests/fuzz" && pwd)
if [ $# -eq 0 ]; then
  set -- $(cd "$src" && ls fuzz_*.c | sed 's/\.c$//')
fi
# detect_leaks: a leak is a failure too. The fuzzer's own -rss_limit_mb
# guards memory; ASan's allocator limit must not trip first.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
summary=()
for harness in "$@"; do
  name=${harness#fuzz_}
  bin="$build/tests/fuzz/$harness"
  if [ ! -x "$bin" ]; then
    echo "fuzz.sh: $bin not built (make fuzz builds it)" >&2
    exit 2
  fi
  work="$build/fuzz/$name"
  art="$build/fuzz/artifacts/$name"
  if [ "${FUZZ_FRESH:-0}" = 1 ]; then
    rm -rf "$work" "$art"
  fi
  mkdir -p "$work" "$art"
  dict=()
  if [ -f "$src/$name.dict" ]; then
    dict=("-dict=$src/$name.dict")
  fi
  seeds=("$src/seeds/$name")
  for kind in corpus regressions; do
    if [ -d "$src/$kind/$name" ]; then
      seeds+=("$src/$kind/$name")
    fi
  done
  log="$build/fuzz/$name.log"
  echo "== $harness: ${seconds} s, log $log"
  t0=$SECONDS
  set +e
  limit=(-max_total_time="$seconds")
  if [ -n "${FUZZ_RUNS:-}" ]; then
    limit+=(-runs="$FUZZ_RUNS")
  fi
  "$bin" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 -artifact_prefix="$art/" ${FUZZ_FLAGS:-} "${dict[@]}" "$work" "${seeds[@]}" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  secs=$((SECONDS - t0))
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
  files=$(find "$work" -type f | wc -l)
  line="$harness: exit $rc, ${execs:-?} executions in ${secs:-?} s, $cov, corpus $files files"
  echo "$line"
  summary+=("$line")
  if [ $rc -ne 0 ]; then
    status=1
    echo "---- $harness failed; the end of its log:" >&2
    tail -40 "$log" >&2
    ls -l "$art" >&2
  fi
done
echo "== fuzz summary"
printf '%s\n' "${summary[@]}"
exit $status
