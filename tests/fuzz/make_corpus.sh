#!/usr/bin/env bash
# make_corpus.sh BIN_DIR [SHARED_DIR]: rebuilds the committed seed corpora in
# tests/fuzz/corpus/<target>/ from our own generators (the Release stage
# binaries in BIN_DIR) and, where present, ../shared's benchmark maps and lacam3
# fixtures. Seeds are small on purpose (libFuzzer mutates every byte).
set -euo pipefail
bin=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
shared=${2:-$here/../../../shared}
corpus=$here/corpus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$corpus"
mkdir -p "$corpus"/{movingai_map,pogema_map,scen,result,tables,model_json,store,seed_prior}

# Our instances on the scen/result fuzzers' fixed map (dense-maze), solved by the expert.
cd "$work"
"$bin/gen_instances" target --map dense-maze --count 4 -N 4,12 --out t --seed 3 --no-progress -v 0
"$bin/expert" --index t/index.csv --out e --timeouts 1 --no-progress -v 0
"$bin/dataset" pack --index t/index.csv --solutions e -o store.h5 -v 0
"$bin/solve" --index t/index.csv --out s --mode lacam -t 1 --no-progress -v 0
"$bin/gen_instances" pretrain --count 2 --maze-ratio 0.5 -N 4 --out p --seed 1 --no-progress -v 0
for layout in dense-warehouse empty-room dense-maze; do
  "$bin/gen_instances" layout "$layout" --out "layout-$layout.map" -v 0
done

for f in p/maps/*.map layout-*.map; do cp "$f" "$corpus/movingai_map/ours-$(basename "$f")"; done
cp t/scens/*.scen "$corpus/scen/"
for f in e/solutions/*.txt; do cp "$f" "$corpus/result/expert-$(basename "$f")"; done
cp t/index.csv "$corpus/tables/index.csv"
cp e/expert.csv "$corpus/tables/expert.csv"
cp s/results.csv "$corpus/tables/results.csv"
cp store.h5 "$corpus/store/dense-maze-4-episodes.h5"
for m in "$here"/../../models/*/model.json; do
  cp "$m" "$corpus/model_json/$(basename "$(dirname "$m")").json"
done
for m in "$here"/../../models/*/selector.json; do
  cp "$m" "$corpus/seed_prior/$(basename "$(dirname "$m")").json"
done

# The benchmark maps (the small ones) and lacam3's own result.txt.
if [ -d "$shared/maps" ]; then
  for f in "$shared"/maps/lagat/*.map "$shared"/maps/movingai/{empty-8-8,maze-32-32-2,random-32-32-10,room-32-32-4}.map; do
    cp "$f" "$corpus/movingai_map/shared-$(basename "$f")"
  done
  head -12 "$shared/maps/movingai/random-32-32-10-random-1.scen" > "$corpus/scen/shared-random-32-32-10-head.scen"
  cp "$shared/fixtures/lacam3_random-32-32-10_random-1_N100_t1.txt" "$corpus/result/"
fi
# POGEMA-style text: the same maps as '.'/'#' rows.
for f in "$corpus"/movingai_map/*.map; do
  tail -n +5 "$f" | tr '@OTW' '####' | tr 'GS' '..' > "$corpus/pogema_map/$(basename "${f%.map}").txt"
done
du -sh "$corpus"/*
