#!/usr/bin/env bash
# Prints what a Makefile.pipeline run will do and roughly how long each stage takes
# on this machine (make -f Makefile.pipeline plan; `all` prints it first). The times
# are estimates from the profile: the expert is anytime, so an instance takes its
# first limit, and some the later ones (weights 1, 0.1, 0.03, 0.01: on dense-warehouse
# 7%, 2% and 0.5% of 1,000 instances needed the 5, 15 and 60 s limits); fine-tuning runs at about RATE agent-samples/s
# (2,700 measured on a 2-core AVX2 VM in fp32, ~11,000 with AVX-512 bf16: docs/model.md)
# over about 140 agent-steps per agent and instance (dense-warehouse's measurement).
# usage: pipeline-plan.sh VAR=value ... (Makefile.pipeline passes its variables)
set -euo pipefail
for a in "$@"; do declare "${a%%=*}=${a#*=}"; done
RATE=${RATE:-2700}
count() { awk -F, '{ print NF }' <<< "$1"; }
mean() { awk -F, '{ s = 0; for (i = 1; i <= NF; i++) s += $i; print s / NF }' <<< "$1"; }
fmt() {  # seconds -> "N s" / "N min" / "N h"
  awk -v s="$1" 'BEGIN { if (s < 90) printf "%.0f s", s; else if (s < 5400) printf "%.0f min", s / 60; else printf "%.1f h", s / 3600 }'
}
# expected seconds of the staged limits per instance
staged=$(awk -F, '{ split("1 0.1 0.03 0.01", w, " "); s = 0; for (i = 1; i <= NF && i <= 4; i++) s += w[i] * $i; print s }' <<< "$TIMEOUTS")
nmaps=$(wc -w <<< "$MAPS")
jobs=${JOBS:-1}
echo "lagat pipeline: profile $PROFILE, $nmaps map(s) ($MAPS), outputs in $OUT, $jobs jobs"
pre=$OUT/pretrain/model/model.pt
if [ "$BASE_MODEL" = "$pre" ]; then
  t=$(awk -v n="$PRETRAIN_COUNT" -v l="$staged" -v j="$jobs" 'BEGIN { print n * l / j }')
  echo "  pre-train: $PRETRAIN_COUNT instances, expert ($TIMEOUTS s) ~$(fmt "$t"), then train"
  epochs=${TRAIN_EPOCHS:-3}
  echo "             $epochs epochs (minutes for tiny and quick, days on a CPU for paper)"
else
  echo "  pre-train: none; fine-tuning starts from $BASE_MODEL (PRETRAIN=1 trains one)"
fi
tgt=$(awk -v n="$TARGET_COUNT" -v l="$staged" -v j="$jobs" 'BEGIN { print n * l / j }')
ft=$(awk -v n="$TARGET_COUNT" -v a="$(mean "$TARGET_AGENTS")" -v e="$FINETUNE_EPOCHS" -v r="$RATE" \
  'BEGIN { print n * a * 140 * e / r }')
runs=$(awk -v a="$(count "$EVAL_AGENTS")" -v p="$EVAL_PER" -v m="$(count "$MODES")" 'BEGIN { print a * p * m }')
sv=$(awk -v r="$runs" -v t="$SOLVE_TIME" 'BEGIN { print r * t }')
echo "  per map:   $TARGET_COUNT target instances (agents $TARGET_AGENTS), expert ($TIMEOUTS s) ~$(fmt "$tgt")"
echo "             finetune $FINETUNE_EPOCHS epoch(s) ~$(fmt "$ft") at ~$RATE agent-samples/s"
echo "             solve $runs runs ($MODES on agents $EVAL_AGENTS x $EVAL_PER, $SOLVE_TIME s each) ~$(fmt "$sv"), report"
total=$(awk -v m="$nmaps" -v a="$tgt" -v b="$ft" -v c="$sv" 'BEGIN { print m * (a + b + c) }')
echo "  in all:    ~$(fmt "$total") for the maps one after another (make -j2 runs two side by side)"
