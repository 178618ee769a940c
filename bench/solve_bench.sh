#!/usr/bin/env bash
# solve benchmark (docs/solve.md, "Benchmark"): lagat vs lacam-star vs lacam on the paper's dense maps
# (the built-in layouts dense-warehouse, dense-room, dense-maze), SoC/LB and success
# per map and agent count.
#
#   bench/solve_bench.sh [--per 4] [--time 30] [--agents 64,128] [--out /tmp/lagat-solve-bench]
#       [--modes lagat,lacam-star,lacam] [--model models/magat-quick/model.pt] [--bin build/bin]
#       [--maps dense-warehouse,dense-room,dense-maze]
#       [--solve-args "--backend torch"]   extra solve flags (e.g. to compare inference backends)
# Full run (the issue's): --per 4 --time 30 --agents 64,128 (6 rows x 3 solvers x 4 x 30 s ~ 36 min).
# Prints one table (also OUT/bench.md); resumable (solve batch skips finished runs).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PER=4; TIME=30; AGENTS=64,128; OUT=/tmp/lagat-solve-bench; MODES=lagat,lacam-star,lacam
MODEL="$ROOT/models/magat-quick/model.pt"; BIN="$ROOT/build/bin"
MAPS="dense-warehouse,dense-room,dense-maze"; SOLVE_ARGS=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --per) PER="$2"; shift 2;; --time) TIME="$2"; shift 2;; --agents) AGENTS="$2"; shift 2;;
    --out) OUT="$2"; shift 2;; --modes) MODES="$2"; shift 2;; --model) MODEL="$2"; shift 2;;
    --bin) BIN="$2"; shift 2;; --maps) MAPS="$2"; shift 2;; --solve-args) SOLVE_ARGS="$2"; shift 2;;
    -h|--help) sed -n 2,13p "$0"; exit 0;;
    *) echo "solve_bench.sh: unknown argument '$1'" >&2; exit 2;;
  esac
done
PY=python3; [[ -x /usr/bin/python3 ]] && PY=/usr/bin/python3
IFS=',' read -ra MAP_LIST <<< "$MAPS"
csvs=()
for m in "${MAP_LIST[@]}"; do
  if [[ "$m" == *.map && ! -f "$m" ]]; then echo "solve_bench.sh: $m absent, skipped" >&2; continue; fi
  name="$(basename "$m" .map)"
  "$BIN/gen_instances" eval --map "$m" --agents "$AGENTS" --per "$PER" --out "$OUT/instances/$name" --no-progress -v 0
  "$BIN/solve" --index "$OUT/instances/$name/index.csv" --out "$OUT/runs/$name" --mode "$MODES" \
    --model "$MODEL" -t "$TIME" --no-progress -v 0 $SOLVE_ARGS
  csvs+=("$OUT/runs/$name/results.csv")
done
"$PY" - "$TIME" "${csvs[@]}" <<'PYEOF' | tee "$OUT/bench.md"
import csv, math, sys
from collections import defaultdict
limit, files = sys.argv[1], sys.argv[2:]
g = defaultdict(list)
for f in files:
    for r in csv.DictReader(open(f)):
        g[(r["map"], int(r["agents"]))].append(r)
solvers = sorted({r["solver"] for rs in g.values() for r in rs}, key=lambda s: (s != "lagat", s))
print(f"solve_bench: {limit} s per run; cells: success, mean SoC/LB over solved (first-solution ms)\n")
print("| map | agents | " + " | ".join(solvers) + " |")
print("|---|---|" + "---|" * len(solvers))
for (mp, n) in sorted(g):
    cells = []
    for s in solvers:
        rs = [r for r in g[(mp, n)] if r["solver"] == s]
        ok = [r for r in rs if r["solved"] == "1"]
        q = [int(r["soc"]) / max(1, int(r["soc_lb"])) for r in ok]
        t = [float(r["first_ms"]) for r in ok]
        cells.append(f"{len(ok)}/{len(rs)} " + (f"{sum(q)/len(q):.2f} ({sum(t)/len(t):.0f} ms)" if q else "—"))
    print(f"| {mp} | {n} | " + " | ".join(cells) + " |")
PYEOF
