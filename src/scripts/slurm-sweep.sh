#!/usr/bin/env bash
# slurm-sweep.sh: an episervo sweep as a Slurm job array, one shard per array task, and a
# final merge. An example: adapt the #SBATCH lines (partition, account, time) to your cluster.
#
# Submit the array and the merge (the merge starts when every shard has finished):
#   bash src/scripts/slurm-sweep.sh --submit 16 config/sweeps/poses_analytic.yaml out/poses_analytic
# which runs, in effect:
#   sbatch --array=0-15 src/scripts/slurm-sweep.sh config/sweeps/poses_analytic.yaml out/poses_analytic
#   sbatch --dependency=afterok:<array job> src/scripts/slurm-sweep.sh --merge out/poses_analytic
#
# Each array task runs `episervo sweep SWEEP --out OUT/shard-<task id>`; episervo takes its shard
# from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT (I = ID - MIN of
# N = COUNT; use a contiguous --array=0-(N-1)) and runs the trials with id mod N = I on
# SLURM_CPUS_PER_TASK threads. Rows are flushed as trials finish, so a requeued or resubmitted
# task resumes where it stopped. The merge writes OUT/merged/{trials.csv,summary.json}, exactly
# what one unsharded `episervo sweep` writes.
#
# Environment: EPISERVO, the episervo binary [./build/episervo].
#
#SBATCH --job-name=episervo-sweep
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=500M
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

EPISERVO=${EPISERVO:-./build/episervo}
usage() {
  echo "usage: $0 --submit N SWEEP.yaml OUT | (as an array task) $0 SWEEP.yaml OUT | $0 --merge OUT" >&2
  exit 2
}

case "${1:-}" in
  --submit)
    [[ $# -eq 4 ]] || usage
    n=$2 sweep=$3 out=$4
    [[ "$n" =~ ^[1-9][0-9]*$ ]] || usage
    "$EPISERVO" sweep "$sweep" --check >/dev/null      # a bad sweep file fails here, not in N jobs
    mkdir -p "$out"
    array=$(sbatch --parsable --array="0-$((n - 1))" --export="ALL,EPISERVO=$EPISERVO" "$0" "$sweep" "$out")
    array=${array%%;*}
    merge=$(sbatch --parsable --dependency="afterok:$array" --job-name=episervo-merge \
                   --cpus-per-task=1 --time=00:15:00 --export="ALL,EPISERVO=$EPISERVO" "$0" --merge "$out")
    echo "submitted shards $array (array 0-$((n - 1))) and merge ${merge%%;*}; results in $out/merged"
    ;;
  --merge)
    [[ $# -eq 2 ]] || usage
    out=$2
    shopt -s nullglob
    shards=("$out"/shard-*)
    [[ ${#shards[@]} -gt 0 ]] || { echo "$0: no $out/shard-* directories" >&2; exit 2; }
    exec "$EPISERVO" merge "${shards[@]}" --out "$out/merged"
    ;;
  -*|"")
    usage
    ;;
  *)
    [[ $# -eq 2 ]] || usage
    sweep=$1 out=$2
    : "${SLURM_ARRAY_TASK_ID:?run this as a Slurm array task (sbatch --array=0-N-1), or use --submit}"
    exec "$EPISERVO" sweep "$sweep" --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-progress \
         --out "$out/shard-$SLURM_ARRAY_TASK_ID"
    ;;
esac
