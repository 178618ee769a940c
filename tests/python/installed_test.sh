#!/usr/bin/env bash
# The installed layout, used from an unrelated folder: `cmake --install` puts the
# stages in PREFIX/bin, the models in PREFIX/share/lagat/models and the Python
# package in PREFIX/<python dir>; the installed solve and module find the shipped
# fine-tuned model from anywhere, and so does the build tree's solve.
#   installed_test.sh BUILD_DIR PYTHON PYTHON_INSTALL_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
py=$2
pydir=$3
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT

cmake --install "$build" --prefix "$prefix" >/dev/null
for stage in gen_instances expert dataset train finetune solve; do
  test -x "$build/bin/$stage" || continue  # train, finetune: only with libtorch
  test -x "$prefix/bin/$stage" || { echo "FAIL: $prefix/bin/$stage not installed"; exit 1; }
done
test -f "$prefix/share/lagat/models/dense-warehouse/model.h5" || { echo "FAIL: models not installed"; exit 1; }

cd "$work"
export PYTHONPATH="$prefix/$pydir"
"$py" - <<PY
import lagat
assert lagat.__file__.startswith("$prefix"), lagat.__file__
ins = lagat.Instance.random(lagat.Grid.builtin("dense-warehouse"), 32, seed=7)
ins.write_scen("a.scen", "dense-warehouse")
r = lagat.solve(ins, time_limit=1, mode="lagat", threads=1)
assert r.solved and lagat.check(ins, r.paths), r
assert r.model_choice == "fine-tuned", r.model_choice
assert r.model.startswith("$prefix/share/lagat/models/dense-warehouse/"), r.model
print("installed module:", r, r.model)
PY

unset PYTHONPATH
for solve in "$prefix/bin/solve" "$build/bin/solve"; do
  rm -f r.txt
  "$solve" -m dense-warehouse -i a.scen -N 32 --mode lagat -t 1 -o r.txt
  grep -q "^model_choice=fine-tuned$" r.txt || { echo "FAIL: $solve did not take the fine-tuned model"; cat r.txt | head -20; exit 1; }
  grep "^model=" r.txt
  "$solve" check -m dense-warehouse -i a.scen r.txt
done
grep -q "^model=$prefix/share/lagat/models/dense-warehouse/model.pt$" <("$prefix/bin/solve" -m dense-warehouse -i a.scen -N 32 --mode lagat -t 1 -o r.txt >/dev/null 2>&1; cat r.txt) \
  || { echo "FAIL: the installed solve did not read PREFIX/share/lagat/models"; exit 1; }
LAGAT_MODELS="$work/none" "$prefix/bin/solve" -m dense-warehouse -i a.scen -N 32 --mode lagat -t 1 -o r2.txt 2>err.txt && { echo "FAIL: LAGAT_MODELS=missing accepted"; exit 1; }
grep -q "LAGAT_MODELS=$work/none is not a folder" err.txt || { echo "FAIL: unclear error:"; cat err.txt; exit 1; }
# --backend torch: the installed solve loads PREFIX/lib/lagat/liblagat_torch.so (built
# with libtorch only); solve itself never links libtorch.
if ldd "$prefix/bin/solve" | grep -q libtorch; then echo "FAIL: solve links libtorch"; exit 1; fi
if [ -f "$build/lib/lagat/liblagat_torch.so" ]; then
  test -f "$prefix/lib/lagat/liblagat_torch.so" || { echo "FAIL: the torch plugin not installed"; exit 1; }
  "$prefix/bin/solve" -m dense-warehouse -i a.scen -N 32 --mode lagat --backend torch -t 1 -o r3.txt
  grep -q "^model_backend=torch-cpu$" r3.txt || { echo "FAIL: --backend torch did not run torch"; exit 1; }
  LAGAT_PLUGIN_DIR="$work/none" "$build/bin/solve" -m dense-warehouse -i a.scen -N 32 --mode lagat \
    --backend torch -t 1 -o r4.txt >/dev/null 2>&1 || { echo "FAIL: the build tree's plugin not found"; exit 1; }
fi
echo "installed layout: ok"
