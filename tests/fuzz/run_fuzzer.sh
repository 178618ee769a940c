#!/usr/bin/env bash
# run_fuzzer.sh FUZZER WORK SECONDS SEEDS...: runs a libFuzzer target for SECONDS
# on the seed folders (the committed corpus and past findings), writing new
# inputs to WORK/corpus and any finding to WORK/crash-* (leak-*, timeout-*,
# oom-*); prints one summary line and exits non-zero on a finding.
# LAGAT_FUZZ_FLAGS adds libFuzzer flags (the store target's malloc limit).
set -uo pipefail
fuzzer=$1 work=$2 seconds=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work/corpus" "$work/previous"
# Findings of an earlier run are kept aside, so this run's verdict is its own.
for f in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-*; do
  [ -e "$f" ] && mv "$f" "$work/previous/"
done
log=$work/fuzz.log
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1} \
LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
TMPDIR=$work "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/" ${LAGAT_FUZZ_FLAGS:-} \
  "$work/corpus" "$@" > "$log" 2>&1
rc=$?
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
findings=$(ls "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* 2>/dev/null | wc -l)
echo "$(basename "$fuzzer") seconds=$seconds execs=${execs:-0} execs_per_s=${rate:-0} cov=${cov:-0} findings=$findings"
if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then
  echo "finding (exit $rc); the log's tail ($log):"
  tail -40 "$log"
  exit 1
fi
