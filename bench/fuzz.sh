#!/usr/bin/env bash
# bench/fuzz.sh [SECONDS] [TARGET...]: builds the libFuzzer targets (clang,
# build-fuzz/, -DLAGAT_FUZZ=ON) and runs each for SECONDS (default 600) on its
# committed seeds and past findings, JOBS at a time (default 1), then prints a
# table: executions, executions/s, coverage, corpus growth and findings.
# Findings stay in bench-out/fuzz/<target>/ (crash-*, leak-*, timeout-*, oom-*);
# each one fixed becomes a file in tests/fuzz/regressions/<target>/ (docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(movingai_map pogema_map scen result tables model_json store)
jobs=${JOBS:-1}
out=bench-out/fuzz
if [ ! -x build-fuzz/bin/fuzz_store ] || [ "${REBUILD:-1}" = 1 ]; then
  cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAGAT_FUZZ=ON > /dev/null
  cmake --build build-fuzz --target lagat_fuzzers -j"$(nproc)" > /dev/null
fi
mkdir -p "$out"
run_one() {
  bash tests/fuzz/run_fuzzer.sh "build-fuzz/bin/fuzz_$1" "$out/$1" "$seconds" > "$out/$1.summary" 2>&1 || true
}
echo "fuzzing ${#targets[@]} targets for ${seconds}s each, $jobs at a time ($(date -u +%FT%TZ), $(git rev-parse --short HEAD))"
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait
printf '\n| target | seconds | executions | exec/s | coverage | corpus | findings |\n|---|---|---|---|---|---|---|\n'
status=0
for t in "${targets[@]}"; do
  line=$(head -1 "$out/$t.summary")
  get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$line"; }
  corpus=$(ls "$out/$t/corpus" | wc -l)
  printf '| %s | %s | %s | %s | %s | %s new | %s |\n' "$t" "$(get seconds)" "$(get execs)" \
    "$(get execs_per_s)" "$(get cov)" "$corpus" "$(get findings)"
  [ "$(get findings)" = 0 ] || status=1
done
if [ "$status" -ne 0 ]; then
  echo
  for t in "${targets[@]}"; do
    [ "$(sed -n 's/.* findings=\([0-9]*\).*/\1/p' "$out/$t.summary")" = 0 ] || {
      echo "== $t: $(ls "$out/$t"/crash-* "$out/$t"/leak-* "$out/$t"/timeout-* "$out/$t"/oom-* 2> /dev/null | tr '\n' ' ')"
      sed -n '2,30p' "$out/$t.summary"
    }
  done
fi
exit "$status"
