#!/usr/bin/env bash
# Submit a sharded `bogie sweep` to SLURM: an array of N shard jobs (scripts/slurm/sweep.sbatch),
# then a merge job that starts only when every shard has succeeded (--dependency=afterok) and
# writes OUT/merged. Run it from the repo root (the jobs run in the folder it is called from).
#
# Usage:
#   scripts/slurm/submit.sh [SBATCH-OPTION=VALUE...] SCENARIO OUT N -- SWEEP-ARGS...
# SBATCH-OPTIONs (in --opt=value form, before SCENARIO) go to both sbatch calls; the merge job
# always runs on 1 CPU. SWEEP-ARGS are the options of `bogie sweep` other than --out, --shard,
# --jobs and --no-plots (which sweep.sbatch sets); a --compute X among them is passed as COMPUTE.
# Arguments must not contain whitespace (they travel in one environment variable, GRID_ARGS).
# Example (on a real cluster: pick the partition, the CPUs per shard and a time limit):
#   scripts/slurm/submit.sh --partition=compute --cpus-per-task=4 --time=02:00:00 \
#       examples/scenarios/straight.yaml out/k1-sweep 8 -- \
#       --model reference --grid parameters.k1_N_per_m=1500000:500000:3500000 \
#       --compute linear-critical-speed --set analysis.speeds_mps=100:0.5:130
# OUT must be on a file system that all nodes see; OUT/logs gets the jobs' output, OUT/shard_i
# the shards, OUT/merged the result. Environment: BOGIE (default build/bogie of the repo holding
# this script), BOGIE_DATA_DIR (passed through), SBATCH_* variables (read by sbatch itself).
# Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout (messages go to stderr). Follow with
#   squeue -j ARRAY_JOB_ID,MERGE_JOB_ID ;  scontrol show job MERGE_JOB_ID
set -euo pipefail

usage() {
    sed -n '5,11p' "$0" | sed 's/^# \{0,3\}//' >&2
    exit 2
}

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)

sbatch_opts=()
while [[ $# -gt 0 && $1 == -* && $1 != -- ]]; do
    case $1 in
    -h | --help) usage ;;
    --*=*) sbatch_opts+=("$1") ;;
    *) echo "submit.sh: sbatch options go in --opt=value form: $1" >&2; usage ;;
    esac
    shift
done
[[ $# -ge 3 ]] || usage
scenario=$1 out=$2 n=$3
shift 3
if [[ $# -gt 0 ]]; then
    [[ $1 == -- ]] || usage
    shift
fi
[[ $n =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: N must be a positive integer, not '$n'" >&2; exit 2; }
[[ -f $scenario ]] || { echo "submit.sh: no scenario file $scenario" >&2; exit 1; }

compute=${COMPUTE:-}
grid=()
while [[ $# -gt 0 ]]; do
    case $1 in
    --compute) [[ $# -ge 2 ]] || usage; compute=$2; shift 2 ;;
    --compute=*) compute=${1#--compute=}; shift ;;
    --out | --out=* | --shard | --shard=* | --jobs | --jobs=* | -j | --no-plots)
        echo "submit.sh: $1 is set by sweep.sbatch; leave it out" >&2; exit 2 ;;
    *)
        if [[ $1 =~ [[:space:]] ]]; then
            echo "submit.sh: argument with whitespace is not supported: '$1'" >&2; exit 2
        fi
        grid+=("$1"); shift ;;
    esac
done

[[ -n $compute ]] || { echo "submit.sh: give --compute QUANTITY[,...] among the sweep's arguments" >&2; exit 2; }

BOGIE=${BOGIE:-$repo/build/bogie}
[[ $BOGIE == /* ]] || BOGIE=$PWD/$BOGIE
[[ -x $BOGIE ]] || { echo "submit.sh: $BOGIE is not executable (build first, or set BOGIE)" >&2; exit 1; }
[[ $out == /* ]] || out=$PWD/$out
mkdir -p "$out/logs"

SCENARIO=$scenario OUT=$out NSHARDS=$n COMPUTE=$compute GRID_ARGS="${grid[*]}"
export BOGIE SCENARIO OUT NSHARDS COMPUTE GRID_ARGS
unset MODE

array=$(sbatch --parsable --export=ALL "${sbatch_opts[@]}" --array="1-$n" \
    --job-name=bogie-sweep --output="$out/logs/%x-%A_%a.out" "$here/sweep.sbatch")
array=${array%%;*}
echo "submit.sh: array job $array: $n shards of '$BOGIE sweep $scenario ${grid[*]}" \
     "${compute:+--compute $compute}' into $out/shard_1..$n" >&2
merge=$(sbatch --parsable --export=ALL,MODE=merge "${sbatch_opts[@]}" --cpus-per-task=1 \
    --dependency="afterok:$array" --kill-on-invalid-dep=yes \
    --job-name=bogie-merge --output="$out/logs/%x-%j.out" "$here/sweep.sbatch")
merge=${merge%%;*}
echo "submit.sh: merge job $merge (after all of $array succeed) into $out/merged" >&2
echo "$array $merge"
