#!/usr/bin/env bash
# The bad-input matrix (docs/reliability.md): every stage's CLI given malformed
# files and flags. Each case must exit non-zero without a signal, print one line
# that names the file (and line, where there is one) and the problem, print no
# crash report, and leave no temporary or half-written file behind.
#   bad_inputs.sh SRC_DIR BIN_DIR WORK
# Cases whose stage binary is not built (train, finetune without torch) are
# skipped and counted; the script fails when any case fails.
set -uo pipefail
src=$(cd "$1" && pwd)
bin=$(cd "$2" && pwd)
work=$3
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
fx=$work/fixtures
mkdir -p "$fx"

# --- fixtures: a few valid instances on the built-in dense-maze, solved, packed
(
  cd "$fx" || exit 1
  "$bin/gen_instances" target --map dense-maze --count 3 -N 4,8 --out ins --seed 1 --no-progress -v 0 &&
    "$bin/expert" --index ins/index.csv --out exp --timeouts 1 --no-progress -v 0 &&
    "$bin/dataset" pack --index ins/index.csv --solutions exp -o store.h5 -v 0 &&
    "$bin/gen_instances" layout dense-warehouse -o warehouse.map -v 0
) > "$work/fixtures.log" 2>&1 || {
  echo "FAIL: could not build the fixtures (see $work/fixtures.log)"
  cat "$work/fixtures.log"
  exit 1
}
MAP=$fx/ins/maps/dense-maze.map
SCEN=$fx/ins/scens/target-000000.scen # 4 agents
SOL=$fx/exp/solutions/target-000000.txt
MODEL=$src/models/magat-quick

# Malformed files, each made once.
printf 'type octile\nheight x\nwidth 4\nmap\n....\n' > "$fx/bad-header.map"
printf 'type octile\nheight 2\nwidth 4\nmap\n....\n..\n' > "$fx/short-row.map"
printf 'type octile\nheight 3\nwidth 3\nmap\n...\n.?.\n...\n' > "$fx/bad-char.map"
printf 'type octile\nheight 1\nwidth 3\nmap\n@@@\n' > "$fx/no-free-cell.map"
: > "$fx/empty.map"
printf 'version 1\n0\tdense-maze.map\t21\t21\t1\t1\n' > "$fx/short-line.scen"
printf 'version 1\n0\tdense-maze.map\t21\t21\tx\t1\t2\t2\t3\n' > "$fx/not-int.scen"
# the first obstacle of the map (x y), for a start placed on it
read -r ox oy < <(tail -n +5 "$MAP" | awk '{ i = index($0, "@"); if (i) { print i - 1, NR - 1; exit } }')
printf 'version 1\n0\tdense-maze.map\t21\t21\t%d\t%d\t2\t2\t3\n' "$ox" "$oy" > "$fx/on-obstacle.scen"
printf 'version 1\n0\tdense-maze.map\t21\t21\t99\t1\t2\t2\t3\n' > "$fx/off-map.scen"
sed 's/\t21\t21\t/\t32\t32\t/' "$SCEN" > "$fx/other-map.scen"
head -2 "$SCEN" > "$fx/one-agent.scen"
sed -n '2p' "$SCEN" | sed 'p' | sed '1i version 1' > "$fx/dup-start.scen"
mk_index() {  # mk_index NAME ROW...: an index.csv in the instances folder
  { echo "id,map,scen,agents,seed,kind"; for r in "${@:2}"; do echo "$r"; done; } > "$fx/ins/$1"
}
mk_index ragged.csv "a,maps/dense-maze.map,scens/target-000000.scen,4,0"
mk_index neg-agents.csv "a,maps/dense-maze.map,scens/target-000000.scen,-3,0,target"
mk_index dup-id.csv "a,maps/dense-maze.map,scens/target-000000.scen,4,0,target" \
  "a,maps/dense-maze.map,scens/target-000001.scen,8,0,target"
mk_index missing-map.csv "a,maps/nosuch.map,scens/target-000000.scen,4,0,target"
mk_index missing-scen.csv "a,maps/dense-maze.map,scens/nosuch.scen,4,0,target"
mk_index too-many-agents.csv "a,maps/dense-maze.map,scens/target-000000.scen,40,0,target"
mk_index slash-id.csv "a/b,maps/dense-maze.map,scens/target-000000.scen,4,0,target"
printf 'id,map,scen\na,maps/dense-maze.map,scens/target-000000.scen\n' > "$fx/ins/no-agents-column.csv"
: > "$fx/ins/empty.csv"
head -c 300 "$SOL" > "$fx/truncated-result.txt"
sed 's/^solution=.*$/solution=/; /^[0-9]*:/d' "$SOL" > "$fx/no-steps-result.txt"
sed 's/^\(1:([0-9]*,[0-9]*)\),/1:(0,0),/' "$SOL" > "$fx/jump-result.txt"
sed 's/^soc=.*/soc=abc/' "$SOL" > "$fx/bad-field-result.txt"
echo "not hdf5" > "$fx/text.h5"
head -c 4096 "$fx/store.h5" > "$fx/truncated.h5"
mkdir -p "$fx/bad-json" "$fx/other-obs" "$fx/garbage-pt"
cp "$MODEL"/model.pt "$MODEL"/model.h5 "$fx/bad-json/" 2>/dev/null
echo '{"format_version": 1, "architecture": ' > "$fx/bad-json/model.json"
cp "$MODEL"/* "$fx/other-obs/"
sed -i 's/"r_obs": *[0-9]*/"r_obs": 7/' "$fx/other-obs/model.json"
cp "$MODEL/model.json" "$fx/garbage-pt/"
head -c 1000 /dev/urandom > "$fx/garbage-pt/model.pt"
cp "$fx/garbage-pt/model.pt" "$fx/garbage-pt/model.h5"
echo "a file" > "$fx/a-file"
mkdir -p "$fx/read-only" && chmod 555 "$fx/read-only"
# seed priors: one of another map (its fingerprint changed), one with a NaN weight
mkdir -p "$fx/prior"
cat > "$fx/prior/other-map.json" <<'JSON'
{"format": "lagat-seed-prior", "version": 1, "target_map": {"fingerprint": "3x3-0000000000000000", "name": "elsewhere.map"},
 "features": ["log_delay", "delay_ratio", "log_distance", "wait_share", "log_path_heat", "mean_degree", "corridor_share", "delay_rank", "log_goal_traffic"],
 "mean": [0, 0, 0, 0, 0, 0, 0, 0, 0], "scale": [1, 1, 1, 1, 1, 1, 1, 1, 1], "weights": [0, 0, 0, 0, 0, 0, 0, 0, 0],
 "bias": -3, "strength": 4, "training": {}}
JSON
sed 's/"weights": \[0, 0,/"weights": [0, NaN,/' "$fx/prior/other-map.json" > "$fx/prior/nan.json"

# --- the cases
pass=0 fail=0 skip=0
failures=()
# case NAME EXPECT -- STAGE ARGS...: EXPECT is an extended regex the one error
# line must match (the file, the line where there is one, and the problem); the
# line is on stderr, or on stdout for `solve check`'s verdict.
case_() {
  local name=$1 expect=$2
  shift 3
  local stage=$1
  shift
  if [ ! -x "$bin/$stage" ]; then
    skip=$((skip + 1))
    return
  fi
  local dir=$work/cases/$name
  mkdir -p "$dir"
  # root writes into a read-only folder anyway: those cases run as nobody.
  local as=()
  if [[ $name == *read-only* ]] && [ "$(id -u)" -eq 0 ]; then
    as=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  fi
  (cd "$dir" && ulimit -c 0 && timeout 120 "${as[@]}" "$bin/$stage" "$@" > stdout.txt 2> stderr.txt)
  local rc=$?
  local why=""
  if [ "$rc" -eq 0 ]; then
    why="exit 0"
  elif [ "$rc" -ge 124 ]; then
    why="exit $rc (signal or timeout)"
  elif grep -Eq 'AddressSanitizer|runtime error|terminate called|what\(\)|Segmentation|Aborted|std::|frame #' "$dir/stderr.txt"; then
    why="a crash report or an unhandled exception"
  elif [ "$(cat "$dir/stdout.txt" "$dir/stderr.txt" | grep -Ec -- "$expect")" -ne 1 ]; then
    why="no single line matching /$expect/"
  elif [ -n "$(find "$dir" "$fx" -name '*.tmp.*' -print -quit)" ]; then
    why="a temporary file was left: $(find "$dir" "$fx" -name '*.tmp.*' | head -1)"
  fi
  if [ -z "$why" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    failures+=("$name: $why; stderr: $(tail -3 "$dir/stderr.txt" | tr '\n' '|')")
  fi
}

I=$fx/ins
# gen_instances
case_ gen-missing-map "nosuch\.map.*(no such|not found|cannot open|neither)" -- gen_instances target --map "$fx/nosuch.map" --count 2 --out o
case_ gen-map-is-folder "fixtures' is neither a readable map file nor a built-in" -- gen_instances target --map "$fx" --count 2 --out o
case_ gen-bad-header "bad-header\.map:2" -- gen_instances target --map "$fx/bad-header.map" --count 2 --out o
case_ gen-short-row "short-row\.map:[0-9]+" -- gen_instances target --map "$fx/short-row.map" --count 2 --out o
case_ gen-bad-char "bad-char\.map:6" -- gen_instances target --map "$fx/bad-char.map" --count 2 --out o
case_ gen-empty-map "empty\.map" -- gen_instances target --map "$fx/empty.map" --count 2 --out o
case_ gen-no-free-cell "no-free-cell\.map" -- gen_instances target --map "$fx/no-free-cell.map" --count 2 --out o
case_ gen-count-zero "count" -- gen_instances target --map dense-maze --count 0 --out o
case_ gen-agents-beyond-map "agents|free cells" -- gen_instances target --map dense-maze --count 2 -N 5000 --out o
case_ gen-agents-zero "agents" -- gen_instances target --map dense-maze --count 2 -N 0 --out o
case_ gen-bad-size-range "size" -- gen_instances pretrain --count 2 --size 9:5 --out o
case_ gen-out-is-file "a-file" -- gen_instances target --map dense-maze --count 2 --out "$fx/a-file"
case_ gen-out-read-only "read-only" -- gen_instances target --map dense-maze --count 2 --out "$fx/read-only/o"
case_ gen-merge-no-shards "no.*shard|index\.shard" -- gen_instances merge-index "$fx"
# expert
case_ expert-missing-index "nosuch\.csv: cannot open" -- expert --index "$fx/nosuch.csv" --out o
case_ expert-empty-index "empty\.csv.*(empty|header)" -- expert --index "$I/empty.csv" --out o
case_ expert-ragged-index "ragged\.csv:2: expected 6 fields" -- expert --index "$I/ragged.csv" --out o
case_ expert-no-agents-column "no-agents-column\.csv: no column 'agents'" -- expert --index "$I/no-agents-column.csv" --out o
case_ expert-negative-agents "neg-agents\.csv:2: agents" -- expert --index "$I/neg-agents.csv" --out o
case_ expert-duplicate-id "dup-id\.csv:3: duplicate instance id" -- expert --index "$I/dup-id.csv" --out o
case_ expert-id-with-slash "slash-id\.csv:2: .*path separator" -- expert --index "$I/slash-id.csv" --out o
case_ expert-row-missing-map "nosuch\.map" -- expert --index "$I/missing-map.csv" --out o
case_ expert-row-missing-scen "nosuch\.scen" -- expert --index "$I/missing-scen.csv" --out o
case_ expert-row-too-many-agents "target-000000\.scen: asked for 40 agents" -- expert --index "$I/too-many-agents.csv" --out o
case_ expert-negative-limit "timeouts|time" -- expert --index "$I/index.csv" --out o -t -1
case_ expert-zero-limit "timeouts|time" -- expert --index "$I/index.csv" --out o -t 0
case_ expert-bad-shard "shard" -- expert --index "$I/index.csv" --out o --shard 3/2
case_ expert-out-read-only "read-only" -- expert --index "$I/index.csv" --out "$fx/read-only/o"
case_ expert-scen-short-line "short-line\.scen:2: expected" -- expert -m "$MAP" -i "$fx/short-line.scen" -N 1 -o r.txt
case_ expert-scen-not-int "not-int\.scen:2: coordinate 'x'" -- expert -m "$MAP" -i "$fx/not-int.scen" -N 1 -o r.txt
case_ expert-scen-on-obstacle "on-obstacle\.scen:2: .*obstacle" -- expert -m "$MAP" -i "$fx/on-obstacle.scen" -N 1 -o r.txt
case_ expert-scen-off-map "off-map\.scen:2: .*off the" -- expert -m "$MAP" -i "$fx/off-map.scen" -N 1 -o r.txt
case_ expert-scen-wrong-map "other-map\.scen:2: the scen is for a 32x32 map" -- expert -m "$MAP" -i "$fx/other-map.scen" -N 4 -o r.txt
case_ expert-scen-duplicate-start "dup-start\.scen:3: .*duplicates the start" -- expert -m "$MAP" -i "$fx/dup-start.scen" -N 2 -o r.txt
case_ expert-agents-beyond-scen "one-agent\.scen: asked for 4 agents, the file has only 1" -- expert -m "$MAP" -i "$fx/one-agent.scen" -N 4 -o r.txt
case_ expert-scen-map-is-warehouse "target-000000\.scen:2: the scen is for a 21x21 map" -- expert -m "$fx/warehouse.map" -i "$SCEN" -N 4 -o r.txt
# dataset
case_ dataset-pack-missing-solutions "nosuch" -- dataset pack --index "$I/index.csv" --solutions "$fx/nosuch" -o o.h5
case_ dataset-pack-bad-index "ragged\.csv:2" -- dataset pack --index "$I/ragged.csv" --solutions "$fx/exp" -o o.h5
case_ dataset-inspect-text "text\.h5: .*not an HDF5 file" -- dataset inspect "$fx/text.h5"
case_ dataset-inspect-truncated "truncated\.h5: " -- dataset inspect "$fx/truncated.h5"
case_ dataset-inspect-other-schema "model\.h5: " -- dataset inspect "$MODEL/model.h5"
case_ dataset-merge-missing-input "nosuch\.h5" -- dataset merge -o o.h5 "$fx/store.h5" "$fx/nosuch.h5"
case_ dataset-merge-out-read-only "read-only" -- dataset merge -o "$fx/read-only/o.h5" "$fx/store.h5"
# train, finetune
case_ dataset-lns-log-bad-index "ragged\.csv:2" -- dataset lns-log --index "$I/ragged.csv" -o o.h5
case_ train-selector-text-labels "text\.h5: .*not an HDF5 file" -- train selector --labels "$fx/text.h5" -o s.json
case_ train-selector-other-labels "store\.h5: not lagat seed labels" -- train selector --labels "$fx/store.h5" -o s.json
case_ expert-seed-prior-other-map "other-map\.json: a seed prior trained on map elsewhere\.map" -- expert -m "$MAP" -i "$SCEN" -N 4 -t 1 -o r.txt --seed-prior "$fx/prior/other-map.json"
case_ expert-seed-prior-nan "nan\.json: not a lagat seed prior: bad JSON at byte" -- expert -m "$MAP" -i "$SCEN" -N 4 -t 1 -o r.txt --seed-prior "$fx/prior/nan.json"
case_ expert-learned-without-prior "--refiner-seed-rule learned needs --seed-prior" -- expert -m "$MAP" -i "$SCEN" -N 4 -t 1 -o r.txt --refiner-seed-rule learned
case_ train-missing-data "nosuch\.h5" -- train --data "$fx/nosuch.h5" --out o --epochs 1
case_ train-text-data "text\.h5: .*not an HDF5 file" -- train --data "$fx/text.h5" --out o --epochs 1
case_ train-negative-lr "--lr: must be a positive number, got '-1'" -- train --data "$fx/store.h5" --out o --epochs 1 --lr -1
case_ finetune-missing-init "nosuch" -- finetune --init "$fx/nosuch/model.pt" --data "$fx/store.h5" --out o --epochs 1
case_ finetune-bad-json "bad-json/model\.json: not valid JSON" -- finetune --init "$fx/bad-json/model.pt" --data "$fx/store.h5" --out o --epochs 1
case_ finetune-other-architecture "other-obs/model\.json: parameter_count 763429 does not match its architecture" -- finetune --init "$fx/other-obs/model.pt" --data "$fx/store.h5" --out o --epochs 1
case_ finetune-garbage-weights "garbage-pt/model\.pt" -- finetune --init "$fx/garbage-pt/model.pt" --data "$fx/store.h5" --out o --epochs 1
# solve
case_ solve-negative-agents "--num: must be a positive number, got '-5'" -- solve -m "$MAP" -i "$SCEN" -N -5 -o r.txt --mode lacam
case_ solve-agents-beyond-scen "target-000000\.scen: asked for 40 agents" -- solve -m "$MAP" -i "$SCEN" -N 40 -o r.txt --mode lacam
case_ solve-zero-limit "time" -- solve -m "$MAP" -i "$SCEN" -N 4 -t 0 -o r.txt --mode lacam
case_ solve-unknown-mode "bogus" -- solve -m "$MAP" -i "$SCEN" -N 4 -o r.txt --mode bogus
case_ solve-missing-model "nosuch" -- solve -m "$MAP" -i "$SCEN" -N 4 -o r.txt --mode lagat --model "$fx/nosuch/model.pt"
case_ solve-other-observation "other-obs/model\.json: .*observations" -- solve -m "$MAP" -i "$SCEN" -N 4 -o r.txt --mode lagat --model "$fx/other-obs/model.pt"
case_ solve-garbage-weights "garbage-pt/model\.h5" -- solve -m "$MAP" -i "$SCEN" -N 4 -o r.txt --mode lagat --model "$fx/garbage-pt/model.pt"
case_ solve-check-truncated "truncated-result\.txt:[0-9]+" -- solve check -m "$MAP" -i "$SCEN" -N 4 "$fx/truncated-result.txt"
case_ solve-check-bad-field "bad-field-result\.txt: the file claims soc=abc" -- solve check -m "$MAP" -i "$SCEN" -N 4 "$fx/bad-field-result.txt"
case_ solve-check-jump "jump-result\.txt: jump at step 1, agent 0" -- solve check -m "$MAP" -i "$SCEN" -N 4 "$fx/jump-result.txt"
case_ solve-check-other-instance "target-000000\.txt: the file has agents=4 but the instance has 8" -- solve check -m "$MAP" -i "$fx/ins/scens/target-000001.scen" -N 8 "$SOL"
case_ solve-batch-missing-scen "nosuch\.scen" -- solve --index "$I/missing-scen.csv" --out o --mode lacam -t 1
case_ solve-out-read-only "read-only" -- solve -m "$MAP" -i "$SCEN" -N 4 -o "$fx/read-only/r.txt" --mode lacam -t 1

chmod 755 "$fx/read-only"
total=$((pass + fail))
echo "bad-input matrix: $total cases: $pass passed, $fail failed, $skip skipped (stage not built)"
for f in "${failures[@]}"; do echo "  FAIL $f"; done
[ "$fail" -eq 0 ]
