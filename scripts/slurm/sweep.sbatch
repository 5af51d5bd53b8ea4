#!/usr/bin/env bash
# SLURM batch script for a sharded `bogie sweep`: one array task = one shard, plus the merge job.
#
# Shard mode (default; an array task, ids 1..N): task i of N runs
#   "$BOGIE" sweep "$SCENARIO" $GRID_ARGS --compute "$COMPUTE" --out "$OUT/shard_i"
#            --shard i/N --jobs $SLURM_CPUS_PER_TASK --no-plots
# i.e. the grid points whose index is i-1 mod N, on the task's CPUs.
# Merge mode (MODE=merge; one plain job, submitted with --dependency=afterok:<array job id>):
#   "$BOGIE" sweep merge "$OUT"/shard_1 ... "$OUT"/shard_N --out "$OUT/merged"
#
# Parameters come as environment variables (sbatch --export, or the caller's environment, which
# sbatch exports by default):
#   SCENARIO   scenario YAML (required), relative to the submit folder or absolute
#   OUT        output folder (required); must be on a file system that every node sees
#   GRID_ARGS  the remaining sweep options as one string, split at whitespace (no globbing):
#              e.g. "--model reference --grid parameters.k1_N_per_m=1500000:500000:3500000"
#   COMPUTE    what to compute at each point (required; e.g. linear-critical-speed)
#   BOGIE      the bogie binary (default build/bogie, relative to the submit folder = repo root)
#   NSHARDS    number of shards N (default $SLURM_ARRAY_TASK_COUNT); set it when resubmitting
#              only some array ids (e.g. --array=3) so that shard 3 stays 3/N
#   MODE       shard (default) | merge
#   BOGIE_DATA_DIR  passed through; defaults to data/ of the submit folder when that exists
# The job runs in the folder sbatch was called from ($SLURM_SUBMIT_DIR): call it from the repo root.
#
# Easiest: scripts/slurm/submit.sh (array + dependent merge job in one go). By hand, from the repo root:
#   export SCENARIO=examples/scenarios/straight.yaml OUT=$PWD/out/sweep NSHARDS=8 \
#          COMPUTE=linear-critical-speed \
#          GRID_ARGS="--model reference --grid parameters.k1_N_per_m=1500000:500000:3500000"
#   mkdir -p "$OUT/logs"
#   jid=$(sbatch --parsable --export=ALL --array=1-$NSHARDS --cpus-per-task=4 --partition=compute \
#                --output="$OUT/logs/%x-%A_%a.out" scripts/slurm/sweep.sbatch)
#   sbatch --export=ALL,MODE=merge --dependency=afterok:${jid%%;*} --kill-on-invalid-dep=yes \
#          --partition=compute --output="$OUT/logs/%x-%j.out" --job-name=bogie-merge \
#          scripts/slurm/sweep.sbatch
# On a real cluster choose the partition (--partition=..., or SBATCH_PARTITION), the CPUs per
# shard (--cpus-per-task=K: the shard runs K points at a time; --jobs follows it), a time limit
# (--time=HH:MM:SS, long enough for the slowest shard) and memory (--mem-per-cpu=, ~1 GB is ample).
# A failed shard can be rerun alone: sbatch --array=i with the same OUT and NSHARDS (the sweep
# resumes in its folder); then submit the merge job again.
#
#SBATCH --job-name=bogie-sweep
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --nodes=1
set -euo pipefail

cd "${SLURM_SUBMIT_DIR:-.}"
BOGIE=${BOGIE:-build/bogie}
MODE=${MODE:-shard}
: "${OUT:?OUT (output folder) is not set; see the header of scripts/slurm/sweep.sbatch}"
if [[ -z ${BOGIE_DATA_DIR:-} && -d data ]]; then
    BOGIE_DATA_DIR=$PWD/data
    export BOGIE_DATA_DIR
fi

echo "sweep.sbatch: mode $MODE, job ${SLURM_JOB_ID:-?} (array ${SLURM_ARRAY_JOB_ID:-none}" \
     "task ${SLURM_ARRAY_TASK_ID:-none}) on $(hostname), $(date -Is), in $PWD" >&2

case $MODE in
shard)
    : "${SCENARIO:?SCENARIO (scenario YAML) is not set}"
    : "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N (or MODE=merge)}"
    nshards=${NSHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
    read -r -a grid <<<"${GRID_ARGS:-}"  # split at whitespace, no globbing
    : "${COMPUTE:?COMPUTE (the quantities, e.g. linear-critical-speed) is not set}"
    compute=(--compute "$COMPUTE")
    set -x
    exec "$BOGIE" sweep "$SCENARIO" "${grid[@]}" "${compute[@]}" \
        --out "$OUT/shard_${SLURM_ARRAY_TASK_ID}" \
        --shard "${SLURM_ARRAY_TASK_ID}/${nshards}" \
        --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plots
    ;;
merge)
    shards=()
    if [[ -n ${NSHARDS:-} ]]; then
        for ((i = 1; i <= NSHARDS; i++)); do shards+=("$OUT/shard_$i"); done
    else
        shards=("$OUT"/shard_*)
    fi
    for d in "${shards[@]}"; do
        if [[ ! -d $d ]]; then echo "sweep.sbatch: missing shard folder $d" >&2; exit 1; fi
    done
    set -x
    exec "$BOGIE" sweep merge "${shards[@]}" --out "$OUT/merged"
    ;;
*)
    echo "sweep.sbatch: MODE must be shard or merge, not '$MODE'" >&2
    exit 2
    ;;
esac
