#!/usr/bin/env bash
# `make -f Makefile.pipeline CLUSTER=slurm DRY_RUN=1` needs no Slurm: it prints the job
# graph. Checks the graph for two maps, the GPU and partition settings, and that
# finished targets (and finished array parts) are left out, with their dependencies,
# and that by default no pre-training is submitted (the shipped model is the base).
# usage: dry_run_test.sh REPO
set -euo pipefail
REPO=$(cd "$1" && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$REPO"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
dry() { make -f Makefile.pipeline --no-print-directory CLUSTER=slurm DRY_RUN=1 OUT="$W/out" "$@"; }

g=$(dry MAPS="dense-warehouse my/site.map" SHARDS=4 GPUS=1 GPU_PARTITION=gpu PARTITION=cpu ACCOUNT=lab \
  PRETRAIN=1)
echo "$g" | head -5
[ "$(echo "$g" | grep -c '^J[0-9]*=\$(sbatch')" = 23 ] || fail "expected 23 jobs for two maps"
line() { echo "$g" | grep -- "--job-name=lagat:$1 " || fail "no job lagat:$1"; }
line expert-pretrain | grep -q -- '--array=0-3 .*--dependency=afterok:\$J1 ' || fail "expert array"
line expert-pretrain | grep -q 'expert.shard-{task}-of-4.done' || fail "expert array target"
line train | grep -q -- '--gres=gpu:1 --partition=gpu ' || fail "train is not on the GPU partition"
line train | grep -q 'DEVICE=cuda ' || fail "train does not get --device cuda"
line finetune-site | grep -q -- '--dependency=afterok:\$J18:\$J5 ' || fail "finetune-site deps"
line solve-site | grep -q -- '--array=0-3 .*--dependency=afterok:\$J20:\$J19 ' || fail "solve-site"
line report-site | grep -q -- '--dependency=afterok:\$J22 ' || fail "report-site deps"
line gen-eval-site | grep -q -- '--partition=cpu ' || fail "cpu jobs are not on PARTITION"
echo "$g" | grep -q '^S=(.*--account=lab[ )]' || fail "ACCOUNT is not passed"
echo "$g" | grep -q '^V=(.*MAPS=dense-warehouse\\ my/site.map)' || fail "the jobs' make variables"
echo "$g" | grep -q '#   TIME_EXPERT    24:00:00' || fail "the settings are not printed"
[ ! -e "$W/out" ] || fail "a dry run wrote $W/out"

# finished work is left out: the pretrain instances and expert parts 0 and 2
mkdir -p "$W/out/pretrain/instances" "$W/out/pretrain/expert"
touch "$W/out/pretrain/instances/index.csv"
sleep 1
touch "$W/out/pretrain/expert/expert.shard-0-of-4.done" "$W/out/pretrain/expert/expert.shard-2-of-4.done"
g=$(dry MAPS=dense-warehouse SHARDS=4 PRETRAIN=1)
echo "$g" | grep -q '^# gen-pretrain: done' || fail "finished gen-pretrain is submitted"
echo "$g" | grep -q -- '--job-name=lagat:expert-pretrain .*--array=1,3 ' ||
  fail "the expert array is not just the parts left"
echo "$g" | grep -- '--job-name=lagat:expert-pretrain ' | grep -q -- '--dependency' &&
  fail "the expert array waits for a job that is not submitted"
[ "$(echo "$g" | grep -c '^J[0-9]*=\$(sbatch')" = 13 ] || fail "expected 13 jobs left"

# by default every map starts from the shipped pre-trained model: no pre-training jobs
g=$(dry MAPS=my/site.map)
[ "$(echo "$g" | grep -c '^J[0-9]*=\$(sbatch')" = 9 ] || fail "expected 9 jobs from the shipped model"
echo "$g" | grep -q '^# pre-training: none, every map is fine-tuned from models/magat-2k/model.pt' ||
  fail "the shipped model is not the base"
echo "$g" | grep -- '--job-name=lagat:finetune-site ' | grep -q -- '--dependency=afterok:\$J4 ' ||
  fail "finetune-site should wait for its data only"

if make -f Makefile.pipeline CLUSTER=pbs > "$W/err" 2>&1; then fail "CLUSTER=pbs accepted"; fi
grep -q 'the one cluster supported is slurm' "$W/err" || fail "CLUSTER=pbs: $(cat "$W/err")"
echo "dry run test: passed"
