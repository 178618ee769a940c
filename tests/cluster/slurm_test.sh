#!/usr/bin/env bash
# The pipeline on a real Slurm: a one-node cluster on this machine
# (scripts/slurm/local-cluster.sh) runs the tiny profile submitted by
# `make -f Makefile.pipeline CLUSTER=slurm` as job arrays (2 shards); the job graph
# itself is dry_run_test.sh's. Checks:
# - the merged tables (expert.csv, results.csv) match a local run row for row (all
#   but the timing columns) and the trained models are byte-identical;
# - the train job, warned of its time limit (USR1, as sbatch --signal sends it),
#   stops, is requeued and resumes from its checkpoint (same model as the local run);
# - a second submission is refused while the first one's jobs are queued;
# - a solve array task killed midway (SIGKILL to its stage) fails its chain; the same
#   make command then resubmits only that part and what follows, and the rerun skips
#   the instances the killed run had finished;
# - the daemons it started are stopped again (by pid).
# usage: slurm_test.sh REPO BIN_DIR WORK_DIR    exit 77: skipped (Slurm cannot run here)
set -euo pipefail
REPO=$(cd "$1" && pwd)
B=$(cd "$2" && pwd)
W=$3
SKIP=77
LIMIT=${SLURM_TEST_LIMIT:-420}  # s for the whole cluster part
T0=$(date +%s)

step() { echo "== $(date +%T) $*"; }
skip() {
  echo "SKIP: $*"
  exit $SKIP
}
dump() {
  [ -n "${SLURM_CONF:-}" ] && squeue -o '%i %j %T %r' 2> /dev/null | head -30 >&2 || true
  for f in "$W"/slurm/logs/*.log; do
    [ -e "$f" ] || continue
    echo "--- $f" >&2
    tail -n 8 "$f" >&2
  done
}
fail() {
  echo "FAIL: $*" >&2
  dump
  echo "FAIL: $*" >&2
  exit 1
}
elapsed() { echo $(($(date +%s) - T0)); }

if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null ||
  ! command -v sbatch > /dev/null || ! command -v munged > /dev/null; then
  if [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null; then
    step "installing Debian's slurmctld, slurmd, slurm-client and munge"
    bash "$REPO/scripts/install-deps.sh" --slurm > "$W.apt.log" 2>&1 ||
      skip "scripts/install-deps.sh --slurm could not install Slurm (see $W.apt.log)"
  else
    skip "Slurm is not installed, and this user cannot install it (not root, or no apt-get)"
  fi
fi
[ "$(id -u)" = 0 ] || skip "the one-node cluster runs slurmctld and slurmd as root"

rm -rf "$W"
mkdir -p "$W"
C=$W/daemons
cd "$REPO"
PIPE=(make -f Makefile.pipeline --no-print-directory PROFILE=tiny BIN="$B" MAPS=dense-warehouse)
CLUSTER_VARS=(CLUSTER=slurm SHARDS=2 CPUS=1 OUT="$W/slurm")

step "local run of the tiny profile"
"${PIPE[@]}" OUT="$W/local" > "$W/local.log" 2>&1 || {
  tail -20 "$W/local.log"
  fail "the local run failed"
}

step "starting a one-node cluster"
set +e
env_line=$("$REPO/scripts/slurm/local-cluster.sh" start "$C")
rc=$?
set -e
[ $rc = 2 ] && skip "the Slurm daemons cannot start here (see $C/*.log)"
[ $rc = 0 ] || fail "local-cluster.sh start exited $rc"
trap '"$REPO/scripts/slurm/local-cluster.sh" stop "$C" || true' EXIT
eval "$env_line"
sinfo

step "submitting the tiny profile as job arrays"
"${PIPE[@]}" "${CLUSTER_VARS[@]}" | tee "$W/submit1.log"
grep -q 'submitted solve-dense-warehouse: job [0-9]* (array 0-1)' "$W/submit1.log" ||
  fail "no solve array of 2 tasks submitted"
if "${PIPE[@]}" "${CLUSTER_VARS[@]}" > "$W/submit-again.log" 2>&1; then
  fail "a second submission was accepted while the first one's jobs are queued"
fi
grep -q "jobs of $W/slurm are still queued or running" "$W/submit-again.log" ||
  fail "the second submission did not say why it refused: $(cat "$W/submit-again.log")"

S=$W/slurm
M=$S/dense-warehouse
# the eval ids of solve shard 0 (index rows 0, 2, 4, ...)
shard0_ids() { awk -F, 'NR > 1 && (NR - 2) % 2 == 0 { print $1 }' "$M/eval/index.csv"; }
lacam_files_of_shard0() {
  local n=0 id
  for id in $(shard0_ids); do [ -e "$M/solve/results/lacam/$id.txt" ] && n=$((n + 1)); done
  echo $n
}
job_state() { squeue -h -j "$1" -o '%T' 2> /dev/null | head -1; }
# empty only when squeue answers (a busy slurmctld must not end a wait early)
queue_empty() {
  local q
  q=$(squeue -h -o %i 2> /dev/null) || return 1
  [ -z "$q" ]
}

warned="" released="" killed="" finished_at_kill=0
# Watches the first submission: warns the train job once it has a checkpoint, releases
# it when requeued, and stops solve shard 0 right after its first result, then kills it.
watch_first() {
  while ! queue_empty; do
    [ "$(elapsed)" -lt "$LIMIT" ] || fail "the first submission did not finish in ${LIMIT} s"
    if [ -z "$warned" ] && [ -e "$S/pretrain/model/checkpoint.pt" ] && [ ! -e "$S/pretrain/model/model.pt" ]; then
      warned=$(squeue -h -n lagat:train -t RUNNING -o %i | head -1)
      if [ -n "$warned" ]; then
        step "train job $warned has its epoch-1 checkpoint: USR1 (the time-limit warning)"
        scancel --batch --signal=USR1 "$warned"
      fi
    fi
    if [ -n "$warned" ] && [ -z "$released" ] && [ "$(job_state "$warned")" = PENDING ]; then
      # Slurm holds a requeued job back for about two minutes; 10 s is enough for the node
      # to clean up its last run (sooner, the restart fails: "Job credential revoked")
      step "train job $warned was requeued: releasing it in 10 s (Slurm waits 2 min)"
      scontrol update jobid="$warned" StartTime=now+10
      released=1
    fi
    if [ -z "$killed" ]; then
      pid=$(pgrep -f "^$B/solve --index $M/eval/index.csv .*--shard 0/2" | head -1 || true)
      if [ -n "$pid" ]; then
        # step the process in 10 ms slices until it has written a result, then kill it
        kill -STOP "$pid" 2> /dev/null || true
        while [ "$(lacam_files_of_shard0)" = 0 ] && kill -0 "$pid" 2> /dev/null; do
          kill -CONT "$pid" 2> /dev/null || true
          sleep 0.01
          kill -STOP "$pid" 2> /dev/null || true
        done
        finished_at_kill=$(lacam_files_of_shard0)
        kill -KILL "$pid" 2> /dev/null && killed=$pid
        step "killed solve shard 0 (pid $pid) with $finished_at_kill of its lacam results written"
      fi
    fi
    sleep 0.05
  done
}
watch_first
[ -n "$warned" ] || fail "the train job never ran with a checkpoint and without its model"
[ -n "$killed" ] || fail "solve shard 0 was never caught running"
[ "$finished_at_kill" -ge 1 ] || fail "solve shard 0 was killed before it finished an instance"
[ ! -e "$M/solve/results.done" ] || fail "the solve chain completed although a part was killed"
[ -e "$M/solve/results.shard-1-of-2.done" ] || fail "solve shard 1 did not complete"
grep -q "requeueing job $warned" "$S"/logs/train-*.log || fail "the train job was not requeued"
grep -q "stopped by signal 15 in epoch 2" "$S"/logs/train-*.log ||
  fail "train did not stop on the warning"
[ -s "$S/pretrain/model/model.pt" ] || fail "the requeued train job wrote no model"

step "rerunning the same command after the failure"
"${PIPE[@]}" "${CLUSTER_VARS[@]}" | tee "$W/submit2.log"
[ "$(grep -c '^submitted' "$W/submit2.log")" = 3 ] ||
  fail "the rerun should submit solve part 0, its merge and the report"
grep -q 'submitted solve-dense-warehouse: job [0-9]* (array 0)$' "$W/submit2.log" ||
  fail "the rerun did not resubmit just solve part 0"
grep -q '^# train: done' "$W/submit2.log" || fail "the rerun resubmitted train"
while ! queue_empty; do
  [ "$(elapsed)" -lt "$LIMIT" ] || fail "the rerun did not finish in ${LIMIT} s"
  sleep 0.5
done
[ -s "$M/solve/report.md" ] || fail "the rerun wrote no report"
rerun_log=$(ls -t "$S"/logs/solve-dense-warehouse-*_0.log | head -1)
skipped=$(grep -o '[0-9]* skipped (done before)' "$rerun_log" | tail -1 | cut -d' ' -f1)
[ -n "$skipped" ] && [ "$skipped" -ge "$finished_at_kill" ] ||
  fail "the rerun of solve part 0 skipped ${skipped:-no} tasks; $finished_at_kill were done"
step "the rerun skipped $skipped finished tasks of the killed part"

step "comparing the cluster's merged outputs with the local run"
same_rows() {  # FILE CUT_FIELDS: the table's non-timing columns are equal
  diff <(cut -d, -f"$2" "$W/local/$1") <(cut -d, -f"$2" "$S/$1") > /dev/null ||
    fail "$1 differs from the local run's: $(diff <(cut -d, -f"$2" "$W/local/$1") <(cut -d, -f"$2" "$S/$1") | head -4)"
  echo "  $1: $(($(wc -l < "$S/$1") - 1)) rows as in the local run"
}
same_rows pretrain/expert/expert.csv 1-7
same_rows dense-warehouse/target-expert/expert.csv 1-7
same_rows dense-warehouse/solve/results.csv 1-9,11,13
for f in pretrain/model/model.pt dense-warehouse/model/model.pt; do
  cmp -s "$W/local/$f" "$S/$f" || fail "$f differs from the local run's"
  echo "  $f: byte-identical to the local run's"
done
for f in pretrain/expert/expert.shard-0-of-2.csv dense-warehouse/solve/results.shard-1-of-2.csv; do
  [ -s "$S/$f" ] || fail "no shard table $f"
done
echo "slurm test: passed in $(elapsed) s"
