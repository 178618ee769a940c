#!/usr/bin/env bash
# The project's test command (README, CI): installs what is missing, checks the
# formatting (scripts/check-format.sh), builds in Release and runs every test
# (unit + end-to-end), then builds with ASan+UBSan and runs the unit tests again.
#   scripts/test.sh            everything
#   SKIP_SANITIZE=1 scripts/test.sh   Release tests only
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}

bash scripts/install-deps.sh

echo "== formatting (clang-format)"
bash scripts/check-format.sh

echo "== Release build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$JOBS"
echo "== Release tests (unit + e2e)"
ctest --test-dir build --output-on-failure -j"$JOBS"

if [ "${SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== ASan+UBSan build"
  # libtorch is not sanitizer-instrumented: the sanitizer build covers the
  # torch-free libraries and stages (LAGAT_WITH_TORCH=OFF).
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLAGAT_SANITIZE=ON -DLAGAT_WITH_TORCH=OFF
  cmake --build build-asan -j"$JOBS"
  echo "== ASan+UBSan unit tests"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan -L unit --output-on-failure -j"$JOBS"
fi
echo "== all tests passed"
