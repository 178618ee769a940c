#!/usr/bin/env bash
# The body of every Slurm job of the lagat pipeline (scripts/slurm/submit.sh,
# docs/cluster.md): runs its command, one make target of Makefile.pipeline, with
# "{task}" in the arguments replaced by the array task's id and JOBS set to the
# CPUs Slurm gave the job.
#
# Slurm's warning signal (sbatch --signal=B:USR1@GRACE: USR1 to this script GRACE
# seconds before the time limit) stops the stage (SIGTERM to its process group:
# train and finetune keep their last checkpoint, expert and solve their finished
# instances) and requeues the job, which then resumes where it stopped; at most
# LAGAT_MAX_REQUEUES times (default 3). Any other failure fails the job: Slurm
# cancels its dependents, and rerunning the submit command resubmits what is not done.
set -uo pipefail

args=()
for a in "$@"; do args+=("${a//\{task\}/${SLURM_ARRAY_TASK_ID:-0}}"); done
[ ${#args[@]} -gt 0 ] || { echo "usage: $0 COMMAND..." >&2; exit 64; }
export JOBS=${SLURM_CPUS_PER_TASK:-$(nproc)}
max=${LAGAT_MAX_REQUEUES:-3}
restarts=${SLURM_RESTART_COUNT:-0}
job=${SLURM_JOB_ID:-}
say() { echo "[lagat $(date +%FT%T)] $*"; }
say "job ${job:-(none)}${SLURM_ARRAY_TASK_ID:+ (array task $SLURM_ARRAY_TASK_ID)} on" \
  "$(hostname -s), run $((restarts + 1)), $JOBS CPUs: ${args[*]}"

warned=0
child=
on_warning() {
  warned=1
  say "the time limit is near (USR1): stopping the stage"
  [ -n "$child" ] && { kill -TERM -- "-$child" 2> /dev/null || kill -TERM "$child" 2> /dev/null; }
}
trap on_warning USR1

set -m  # the command gets a process group of its own, so the warning reaches all of it
"${args[@]}" &
child=$!
set +m
while :; do
  wait "$child"
  rc=$?
  kill -0 "$child" 2> /dev/null || break  # wait returned for the trap: the stage still runs
done

if [ "$warned" = 1 ]; then
  # make exits at once on SIGTERM; the stage it ran (train saving its state, say) may not
  # have: wait for the whole process group before the requeue kills what is left of it
  for _ in $(seq 600); do
    kill -0 -- "-$child" 2> /dev/null || break
    sleep 0.1
  done
  if [ -n "$job" ] && [ "$restarts" -lt "$max" ]; then
    say "requeueing job $job (run $((restarts + 2)) resumes where this one stopped)"
    scontrol requeue "$job" && exit 0
    say "scontrol requeue failed"
  else
    say "stopped at the time limit $restarts times already (LAGAT_MAX_REQUEUES=$max): giving up"
  fi
  exit 1
fi
say "exit status $rc"
exit "$rc"
