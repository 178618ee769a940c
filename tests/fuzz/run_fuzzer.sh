#!/usr/bin/env bash
# run_fuzzer.sh FUZZER WORK SECONDS [SEEDS...]: runs a libFuzzer target
# (.../fuzz_<target>) for SECONDS on its seed folders (default: the committed
# corpus/<target> and regressions/<target>), writing new inputs to WORK/corpus
# and any finding to WORK/crash-* (leak-*, timeout-*, oom-*); prints one summary
# line and exits non-zero on a finding. ctest -L fuzz and bench/fuzz.sh both run
# the targets through it, so each target's options live here only.
# LAGAT_FUZZ_FLAGS adds libFuzzer flags.
set -uo pipefail
fuzzer=$1 work=$2 seconds=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
target=$(basename "$fuzzer")
target=${target#fuzz_}
if [ $# -eq 0 ]; then
  set -- "$here/corpus/$target"
  [ -d "$here/regressions/$target" ] && set -- "$@" "$here/regressions/$target"
fi
asan=detect_leaks=1:allocator_may_return_null=1
flags=${LAGAT_FUZZ_FLAGS:-}
if [ "$target" = store ]; then
  # libhdf5 allocates the size a damaged chunk index claims (up to 4 GiB) before
  # the read fails cleanly: not a finding (docs/reliability.md). ASan refuses such
  # an allocation (NULL, as under ulimit -v; libhdf5 reports it) instead of
  # filling 4 GiB on free, which made the runs time out.
  asan=$asan:max_allocation_size_mb=2048
  flags="-malloc_limit_mb=8192 $flags"
fi
mkdir -p "$work/corpus" "$work/previous"
# Findings of an earlier run are kept aside, so this run's verdict is its own.
for f in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-*; do
  [ -e "$f" ] && mv "$f" "$work/previous/"
done
log=$work/fuzz.log
ASAN_OPTIONS=${ASAN_OPTIONS:-$asan} \
LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
TMPDIR=$work "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/" $flags \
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
