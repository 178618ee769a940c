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

# The checks read $g from here-strings, not `echo "$g" | grep -q`: with pipefail, grep -q
# exiting at its first match can kill echo with SIGPIPE mid-write and fail the check.
g=$(dry MAPS="dense-warehouse my/site.map" SHARDS=4 GPUS=1 GPU_PARTITION=gpu PARTITION=cpu ACCOUNT=lab \
  PRETRAIN=1)
head -5 <<<"$g"
[ "$(grep -c '^J[0-9]*=\$(sbatch' <<<"$g")" = 23 ] || fail "expected 23 jobs for two maps"
line() { grep -- "--job-name=lagat:$1 " <<<"$g" || fail "no job lagat:$1"; }
line expert-pretrain | grep -q -- '--array=0-3 .*--dependency=afterok:\$J1 ' || fail "expert array"
line expert-pretrain | grep -q 'expert.shard-{task}-of-4.done' || fail "expert array target"
line train | grep -q -- '--gres=gpu:1 --partition=gpu ' || fail "train is not on the GPU partition"
line train | grep -q 'DEVICE=cuda ' || fail "train does not get --device cuda"
line finetune-site | grep -q -- '--dependency=afterok:\$J18:\$J5 ' || fail "finetune-site deps"
line solve-site | grep -q -- '--array=0-3 .*--dependency=afterok:\$J20:\$J19 ' || fail "solve-site"
line report-site | grep -q -- '--dependency=afterok:\$J22 ' || fail "report-site deps"
line gen-eval-site | grep -q -- '--partition=cpu ' || fail "cpu jobs are not on PARTITION"
grep -q '^S=(.*--account=lab[ )]' <<<"$g" || fail "ACCOUNT is not passed"
grep -q '^V=(.*MAPS=dense-warehouse\\ my/site.map)' <<<"$g" || fail "the jobs' make variables"
grep -q '#   TIME_EXPERT    24:00:00' <<<"$g" || fail "the settings are not printed"
[ ! -e "$W/out" ] || fail "a dry run wrote $W/out"

# finished work is left out: the pretrain instances and expert parts 0 and 2
mkdir -p "$W/out/pretrain/instances" "$W/out/pretrain/expert"
touch "$W/out/pretrain/instances/index.csv"
sleep 1
touch "$W/out/pretrain/expert/expert.shard-0-of-4.done" "$W/out/pretrain/expert/expert.shard-2-of-4.done"
g=$(dry MAPS=dense-warehouse SHARDS=4 PRETRAIN=1)
grep -q '^# gen-pretrain: done' <<<"$g" || fail "finished gen-pretrain is submitted"
grep -q -- '--job-name=lagat:expert-pretrain .*--array=1,3 ' <<<"$g" ||
  fail "the expert array is not just the parts left"
grep -- '--job-name=lagat:expert-pretrain ' <<<"$g" | grep -q -- '--dependency' &&
  fail "the expert array waits for a job that is not submitted"
[ "$(grep -c '^J[0-9]*=\$(sbatch' <<<"$g")" = 13 ] || fail "expected 13 jobs left"

# by default every map starts from the shipped pre-trained model: no pre-training jobs
g=$(dry MAPS=my/site.map)
[ "$(grep -c '^J[0-9]*=\$(sbatch' <<<"$g")" = 9 ] || fail "expected 9 jobs from the shipped model"
grep -q '^# pre-training: none, every map is fine-tuned from models/magat-2k/model.pt' <<<"$g" ||
  fail "the shipped model is not the base"
grep -- '--job-name=lagat:finetune-site ' <<<"$g" | grep -q -- '--dependency=afterok:\$J4 ' ||
  fail "finetune-site should wait for its data only"

if make -f Makefile.pipeline CLUSTER=pbs > "$W/err" 2>&1; then fail "CLUSTER=pbs accepted"; fi
grep -q 'the one cluster supported is slurm' "$W/err" || fail "CLUSTER=pbs: $(cat "$W/err")"
echo "dry run test: passed"
