#!/usr/bin/env bash
# End-to-end: the whole lifecycle on a tiny profile, as a user runs it.
#   gen_instances pretrain -> expert -> dataset pack -> train (quick, 2 epochs, DAgger)
#   gen_instances target (dense-warehouse) -> expert -> dataset pack -> finetune
#   gen_instances eval -> solve (lagat, lacam, lacam-star, cspibt) -> solve check
# Every solution written is checked again with `solve check`.
# usage: pipeline.sh BIN_DIR WORK_DIR
set -euo pipefail
B=$1
W=$2
rm -rf "$W"
mkdir -p "$W"
step() { echo "== $*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

step "pretrain instances"
"$B/gen_instances" pretrain --count 12 --out "$W/pre" --seed 3 --no-progress
[ "$(tail -n +2 "$W/pre/index.csv" | wc -l)" = 12 ] || fail "expected 12 pretrain rows"

step "expert on pretrain (batch, staged timeouts)"
"$B/expert" --index "$W/pre/index.csv" --out "$W/pre/expert" --timeouts 1,5 --jobs 2 --no-progress -v 0
solved=$(awk -F, 'NR>1 && $2==1' "$W/pre/expert/expert.csv" | wc -l)
[ "$solved" = 12 ] || fail "expert solved $solved of 12"
# resume: a second run redoes nothing and keeps the same files
before=$(md5sum "$W"/pre/expert/solutions/*.txt | md5sum)
"$B/expert" --index "$W/pre/index.csv" --out "$W/pre/expert" --timeouts 1,5 --jobs 2 --no-progress -v 0
[ "$before" = "$(md5sum "$W"/pre/expert/solutions/*.txt | md5sum)" ] || fail "resume rewrote solutions"

step "dataset pack + inspect"
"$B/dataset" pack --index "$W/pre/index.csv" --solutions "$W/pre/expert" -o "$W/pre.h5" --no-progress -v 0
"$B/dataset" inspect "$W/pre.h5" | tee "$W/inspect.txt"
grep -q "12" "$W/inspect.txt" || fail "inspect does not show 12 episodes"

step "train (quick profile, 2 epochs, a DAgger round after the first)"
"$B/train" --data "$W/pre.h5" --index "$W/pre/index.csv" --out "$W/model" --profile quick --epochs 2 \
  --dagger-every 1 --dagger-instances 3 --dagger-timeouts 1 --no-progress -v 0
[ -s "$W/model/model.pt" ] && [ -s "$W/model/model.json" ] && [ -s "$W/model/train.csv" ] || fail "train outputs missing"
# epoch 1's row has the round's counts (failed,added); a one-epoch model fails some rollouts
awk -F, 'NR == 2 && $6 != "" && $7 != "" && $6 >= $7 { ok = 1 } END { exit !ok }' "$W/model/train.csv" \
  || fail "train.csv has no DAgger counts for epoch 1"
if [ "$(awk -F, 'NR == 2 { print $7 }' "$W/model/train.csv")" -gt 0 ]; then
  [ -s "$W/model/dagger.h5" ] || fail "DAgger added episodes but wrote no dagger.h5"
fi

step "target instances on the built-in dense-warehouse + expert + pack"
"$B/gen_instances" target --map dense-warehouse --count 4 -N 16,24 --out "$W/tgt" --seed 4 --no-progress
"$B/expert" --index "$W/tgt/index.csv" --out "$W/tgt/expert" --timeouts 1,5 --jobs 2 --no-progress -v 0
"$B/dataset" pack --index "$W/tgt/index.csv" --solutions "$W/tgt/expert" -o "$W/tgt.h5" --no-progress -v 0

step "finetune (1 epoch)"
"$B/finetune" --init "$W/model/model.pt" --data "$W/tgt.h5" --index "$W/tgt/index.csv" --out "$W/ft" --epochs 1 --no-progress -v 0
[ -s "$W/ft/model.pt" ] || fail "finetune wrote no model"

step "eval instances + solve, every mode"
"$B/gen_instances" eval --map dense-warehouse -N 24 --per 2 --out "$W/eval" --seed 5 --no-progress

step "learned seed prior: dataset lns-log, train selector, expert --seed-prior"
"$B/dataset" lns-log --index "$W/tgt/index.csv" -o "$W/tgt-seed.h5" --seconds 1 --model "$W/ft/model.pt" \
  --no-progress -v 0
mkdir -p "$W/selectors/dense-warehouse/model"
"$B/train" selector --labels "$W/tgt-seed.h5" -o "$W/selectors/dense-warehouse/selector.json" -v 0
cp "$W"/ft/model.json "$W"/ft/model.h5 "$W"/ft/model.pt "$W/selectors/dense-warehouse/model/"
first=$(awk -F, 'NR == 2 { print $2 "," $3 "," $4 }' "$W/eval/index.csv")
IFS=, read -r emap escen eagents <<< "$first"
"$B/expert" -m "$W/eval/$emap" -i "$W/eval/$escen" -N "$eagents" -t 1 -o "$W/seed-prior.txt" \
  --seed-prior "$W/selectors" -v 0
grep -q "^selector=$W/selectors/dense-warehouse/selector.json$" "$W/seed-prior.txt" ||
  fail "result.txt does not name the seed prior used"
grep -q "^selector_signals=magat:$W/selectors/dense-warehouse/model" "$W/seed-prior.txt" ||
  fail "result.txt does not name the model beside the seed prior"
"$B/solve" check -m "$W/eval/$emap" -i "$W/eval/$escen" -N "$eagents" "$W/seed-prior.txt" > /dev/null ||
  fail "invalid solution with the seed prior"
for mode in lagat lacam lacam-star cspibt; do
  "$B/solve" --index "$W/eval/index.csv" --out "$W/solve-$mode" --mode "$mode" --model "$W/ft/model.pt" \
    -t 2 --jobs 1 --no-progress -v 0
  [ -s "$W/solve-$mode/results.csv" ] || fail "$mode: no results.csv"
done

step "solve check on every solution written"
n=0
for f in "$W"/pre/expert/solutions/*.txt "$W"/solve-*/results/*/*.txt; do
  [ -e "$f" ] || continue
  id=$(basename "$f" .txt)
  id=${id%%.*}
  for d in pre tgt eval; do
    row=$(awk -F, -v id="$id" 'NR>1 && $1==id' "$W/$d/index.csv")
    [ -n "$row" ] && break
  done
  [ -n "$row" ] || continue
  map=$(echo "$row" | cut -d, -f2)
  scen=$(echo "$row" | cut -d, -f3)
  agents=$(echo "$row" | cut -d, -f4)
  grep -q '^solved=1' "$f" || continue
  "$B/solve" check -m "$W/$d/$map" -i "$W/$d/$scen" -N "$agents" "$f" > /dev/null || fail "invalid: $f"
  n=$((n + 1))
done
[ "$n" -ge 12 ] || fail "only $n solutions checked"
echo "e2e: $n solutions checked, all valid"
