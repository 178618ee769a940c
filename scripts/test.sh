#!/usr/bin/env bash
# The project's test command (README, CI): installs what is missing, checks the
# formatting (scripts/check-format.sh), builds in Release and runs every test
# (unit + end-to-end), then builds with ASan+UBSan and runs the unit tests again,
# then builds the libFuzzer targets with clang and runs each for FUZZ_SECONDS.
#   scripts/test.sh            everything
#   SKIP_SANITIZE=1 scripts/test.sh   no sanitizer build
#   SKIP_FUZZ=1 scripts/test.sh       no fuzz smoke
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}

bash scripts/install-deps.sh

echo "== formatting (clang-format)"
bash scripts/check-format.sh

echo "== Release build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$JOBS"
echo "== Release tests (unit, e2e, cluster, reliability; the load test: ctest -L load)"
ctest --test-dir build --output-on-failure -j"$JOBS" -LE load

if [ "${SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== ASan+UBSan build"
  # libtorch is not sanitizer-instrumented: the sanitizer build covers the
  # torch-free libraries and stages (LAGAT_WITH_TORCH=OFF).
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAGAT_SANITIZE=ON -DLAGAT_WITH_TORCH=OFF
  cmake --build build-asan -j"$JOBS"
  echo "== ASan+UBSan unit tests"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp \
    ctest --test-dir build-asan -L unit --output-on-failure -j"$JOBS"
fi
if [ "${SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzz smoke (clang + libFuzzer, ${FUZZ_SECONDS:-20} s per reader; bench/fuzz.sh runs longer)"
  cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAGAT_FUZZ=ON -DLAGAT_FUZZ_SMOKE_SECONDS="${FUZZ_SECONDS:-20}"
  cmake --build build-fuzz --target lagat_fuzzers -j"$JOBS"
  ctest --test-dir build-fuzz -L fuzz --output-on-failure -j"$JOBS"
fi
echo "== all tests passed"
