#!/usr/bin/env bash
# Submits the lagat lifecycle as Slurm jobs chained with --dependency=afterok
# (docs/cluster.md). Called by `make -f Makefile.pipeline CLUSTER=slurm ...`, which
# passes its variables (BIN OUT PROFILE SHARDS ... MAPS) as VAR=value arguments;
# every job runs one target of Makefile.pipeline with the same variables
# (scripts/slurm/task.sh), so a job does exactly what the local run does for it.
#
#   pretrain: gen -> expert (array over SHARDS) -> merge -> pack -> train (GPU if GPUS>0),
#             only with PRETRAIN=1 (or no shipped model): else maps start from PRETRAINED
#   per map:  target gen -> expert (array) -> merge -> pack -> finetune (after train)
#             eval gen -> solve (array, after finetune) -> merge -> report
#
# Jobs whose target is already built are not submitted (nor waited for), and of an
# array only the parts not done yet, so after a failure the same command resubmits
# just what is left, and every stage resumes. The cluster settings are environment
# variables (or VAR=value arguments); DRY_RUN=1 prints them and the sbatch lines
# without submitting anything.
set -euo pipefail
cd "$(dirname "$0")/../.."
# not the calling make's flags (jobserver, overrides): the jobs get the variables explicitly
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES

make_vars=()
for a in "$@"; do
  case $a in
    *=*)
      declare "${a%%=*}=${a#*=}"
      [ "${a%%=*}" = MAPS ] || make_vars+=("$a")
      ;;
    *) echo "submit.sh: expected VAR=value, got '$a' (run it through make -f Makefile.pipeline CLUSTER=slurm)" >&2; exit 64 ;;
  esac
done
: "${OUT:?OUT is not set (run through make -f Makefile.pipeline CLUSTER=slurm)}"
: "${MAPS:?MAPS is not set}"
: "${SHARDS:=8}"

# ---- cluster settings (defaults)
PARTITION=${PARTITION:-}          # empty: the cluster's default partition
ACCOUNT=${ACCOUNT:-}              # empty: the user's default account
QOS=${QOS:-}
CPUS=${CPUS:-4}                   # CPUs per job and array task (expert --jobs, torch threads)
MEM=${MEM:-}                      # --mem per job, e.g. 8G; empty: the partition's default
GPUS=${GPUS:-0}                   # >0: train and finetune get --gres=gpu:GPUS and --device cuda
GPU_PARTITION=${GPU_PARTITION:-$PARTITION}
ARRAY_MAX=${ARRAY_MAX:-}          # most array tasks running at once (--array=...%N); empty: no limit
GRACE=${GRACE:-300}               # s before the time limit: stop, keep progress, requeue
MAX_REQUEUES=${MAX_REQUEUES:-3}   # requeues at the time limit per job
TIME_GEN=${TIME_GEN:-01:00:00}
TIME_EXPERT=${TIME_EXPERT:-24:00:00}  # per array task
TIME_MERGE=${TIME_MERGE:-00:30:00}
TIME_PACK=${TIME_PACK:-04:00:00}
TIME_TRAIN=${TIME_TRAIN:-48:00:00}
TIME_FINETUNE=${TIME_FINETUNE:-24:00:00}
TIME_SOLVE=${TIME_SOLVE:-24:00:00}    # per array task
TIME_REPORT=${TIME_REPORT:-00:30:00}
LOGS=${LOGS:-$OUT/logs}
SBATCH_FLAGS=${SBATCH_FLAGS:-}    # anything else for every sbatch line
DRY_RUN=${DRY_RUN:-0}
FORCE=${FORCE:-0}                 # submit although jobs of this OUT are still queued

PRE=$OUT/pretrain
MAKE_CMD=(make -f Makefile.pipeline --no-print-directory)
comment="lagat:$(cd "$(dirname "$OUT")" 2> /dev/null && pwd || dirname "$OUT")/$(basename "$OUT")"

# true when make has nothing to do for the target
built() { "${MAKE_CMD[@]}" -q "${make_vars[@]}" MAPS="$MAPS" "$1" > /dev/null 2>&1; }

if [ "$DRY_RUN" = 1 ]; then
  echo "# lagat on Slurm (dry run: nothing is submitted)"
  echo "# maps: $MAPS; profile ${PROFILE:-quick}; $SHARDS shards; outputs in $OUT, logs in $LOGS"
  for v in PARTITION ACCOUNT QOS CPUS MEM GPUS GPU_PARTITION ARRAY_MAX GRACE MAX_REQUEUES \
    TIME_GEN TIME_EXPERT TIME_MERGE TIME_PACK TIME_TRAIN TIME_FINETUNE TIME_SOLVE TIME_REPORT \
    SBATCH_FLAGS; do
    printf '#   %-14s %s\n' "$v" "${!v:-(default)}"
  done
else
  command -v sbatch > /dev/null || { echo "submit.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 1; }
  if [ "$FORCE" != 1 ]; then
    queued=$(squeue -h -u "$(id -un)" -o '%k %i %j' 2> /dev/null | awk -v c="$comment" '$1 == c' || true)
    if [ -n "$queued" ]; then
      echo "submit.sh: jobs of $OUT are still queued or running (FORCE=1 submits anyway):" >&2
      echo "$queued" | sed 's/^/  /' >&2
      exit 1
    fi
  fi
  mkdir -p "$LOGS"
fi

# What every job shares: sbatch options and the make variables.
common=(--parsable --comment="$comment" --cpus-per-task="$CPUS" --open-mode=append --requeue
  --signal="B:USR1@$GRACE" --kill-on-invalid-dep=yes --export="ALL,LAGAT_MAX_REQUEUES=$MAX_REQUEUES")
[ -n "$ACCOUNT" ] && common+=(--account="$ACCOUNT")
[ -n "$QOS" ] && common+=(--qos="$QOS")
[ -n "$MEM" ] && common+=(--mem="$MEM")
# shellcheck disable=SC2206
[ -n "$SBATCH_FLAGS" ] && common+=($SBATCH_FLAGS)
vars=("${make_vars[@]}" MAPS="$MAPS")

# An argument as shell text: bare when that is safe, else quoted.
word() { if [[ $1 =~ ^[A-Za-z0-9_=,./:@%+{}-]+$ ]]; then printf '%s' "$1"; else printf '%q' "$1"; fi; }
words() { local a out=(); for a in "$@"; do out+=("$(word "$a")"); done; echo "${out[*]}"; }
if [ "$DRY_RUN" = 1 ]; then
  echo "S=($(words "${common[@]}"))"
  echo "V=($(words "${vars[@]}"))"
fi

njobs=0
# submit_job NAME TIME KIND DEPS ARRAY TARGET: one sbatch (KIND cpu or gpu; ARRAY empty or
# a task list); the job id in $id ("\$Jn" in a dry run)
submit_job() {
  local name=$1 time=$2 kind=$3 deps=$4 array=$5 target=$6
  local own=(--job-name="lagat:$name" --time="$time") extra=()
  if [ "$kind" = gpu ] && [ "$GPUS" -gt 0 ]; then
    own+=(--gres="gpu:$GPUS")
    [ -n "$GPU_PARTITION" ] && own+=(--partition="$GPU_PARTITION")
    extra+=(DEVICE=cuda)
  elif [ -n "$PARTITION" ]; then
    own+=(--partition="$PARTITION")
  fi
  if [ -n "$array" ]; then
    own+=(--array="$array${ARRAY_MAX:+%$ARRAY_MAX}" --output="$LOGS/$name-%A_%a.log")
  else
    own+=(--output="$LOGS/$name-%j.log")
  fi
  [ -n "$deps" ] && own+=(--dependency="afterok:${deps// /:}")
  njobs=$((njobs + 1))
  if [ "$DRY_RUN" = 1 ]; then
    id="\$J$njobs"
    echo "J$njobs=\$(sbatch \"\${S[@]}\" $(words "${own[@]}" | sed 's/\\\$J/$J/g') scripts/slurm/task.sh" \
      "$(words "${MAKE_CMD[@]}") \"\${V[@]}\" $(words "${extra[@]}" "$target"))"
  else
    id=$(sbatch "${common[@]}" "${own[@]}" scripts/slurm/task.sh "${MAKE_CMD[@]}" "${vars[@]}" \
      "${extra[@]}" "$target")
    id=${id%%;*}
    echo "submitted $name: job $id${array:+ (array $array)}"
  fi
}

submit() {  # NAME TIME KIND DEPS TARGET
  id=""
  if built "$5"; then
    echo "# $1: done ($5)"
    return
  fi
  submit_job "$1" "$2" "$3" "$4" "" "$5"
}

submit_array() {  # NAME TIME DEPS STEM
  local todo=() i
  for ((i = 0; i < SHARDS; i++)); do
    built "$4.shard-$i-of-$SHARDS.done" || todo+=("$i")
  done
  id=""
  if [ ${#todo[@]} -eq 0 ]; then
    echo "# $1: all $SHARDS parts done"
    return
  fi
  local list
  list=$(ranges "${todo[@]}")
  submit_job "$1" "$2" cpu "$3" "$list" "$4.shard-{task}-of-$SHARDS.done"
}

deps() { echo "$*" | xargs; }

# 0 1 2 5 7 8 -> 0-2,5,7-8 (sbatch --array's notation)
ranges() {
  local out="" start=$1 prev=$1 i
  shift
  for i in "$@" ""; do
    if [ -n "$i" ] && [ "$i" = $((prev + 1)) ]; then prev=$i; continue; fi
    out+="${out:+,}$start"
    [ "$prev" != "$start" ] && out+="-$prev"
    start=$i
    prev=$i
  done
  echo "$out"
}  # the non-empty ids, space separated

# ---- pre-training, shared by every map (only when no shipped model is the base)
base=$("${MAKE_CMD[@]}" "${make_vars[@]}" MAPS="$MAPS" print-BASE_MODEL)
train=""
if [ "$base" = "$PRE/model/model.pt" ]; then
  submit gen-pretrain "$TIME_GEN" cpu "" "$PRE/instances/index.csv"
  gen=$id
  submit_array expert-pretrain "$TIME_EXPERT" "$gen" "$PRE/expert/expert"
  exp=$id
  submit merge-pretrain "$TIME_MERGE" cpu "$exp" "$PRE/expert/expert.done"
  mrg=$id
  submit pack-pretrain "$TIME_PACK" cpu "$mrg" "$PRE/data.h5"
  pack=$id
  submit train "$TIME_TRAIN" gpu "$pack" "$PRE/model/model.pt"
  train=$id
else
  echo "# pre-training: none, every map is fine-tuned from $base (PRETRAIN=1 pre-trains)"
fi

# ---- per target map
for m in $MAPS; do
  n=${m##*/}
  n=${n%.*}
  T=$OUT/$n
  submit "gen-target-$n" "$TIME_GEN" cpu "" "$T/target/index.csv"
  gen=$id
  submit_array "expert-$n" "$TIME_EXPERT" "$gen" "$T/target-expert/expert"
  exp=$id
  submit "merge-expert-$n" "$TIME_MERGE" cpu "$exp" "$T/target-expert/expert.done"
  mrg=$id
  submit "pack-$n" "$TIME_PACK" cpu "$mrg" "$T/target.h5"
  pack=$id
  submit "finetune-$n" "$TIME_FINETUNE" gpu "$(deps "$pack" "$train")" "$T/model/model.pt"
  ft=$id
  submit "gen-eval-$n" "$TIME_GEN" cpu "" "$T/eval/index.csv"
  ev=$id
  submit_array "solve-$n" "$TIME_SOLVE" "$(deps "$ev" "$ft")" "$T/solve/results"
  slv=$id
  submit "merge-solve-$n" "$TIME_MERGE" cpu "$slv" "$T/solve/results.done"
  mrg=$id
  submit "report-$n" "$TIME_REPORT" cpu "$mrg" "$T/solve/report.md"
done

if [ "$DRY_RUN" = 1 ]; then
  echo "# $njobs jobs"
elif [ "$njobs" = 0 ]; then
  echo "lagat: everything in $OUT is done; nothing submitted"
else
  echo "lagat: $njobs jobs submitted; logs in $LOGS; squeue -u $(id -un) shows them; rerun this command after a failure"
fi
