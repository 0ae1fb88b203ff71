#!/usr/bin/env bash
# A benchmark of one catalog over a Slurm job array: task i of N scores its share of the pairs on
# its own copy of the catalog with `rose-bench run --shard i/N`; when every task has finished,
# `rose-bench merge` folds the copies into the catalog: the items, counts and kept predictions a
# single run would have recorded (the peak memory is the largest task's). A task that is killed
# or requeued resumes its share.
#
#   scripts/slurm_benchmark.sh CATALOG TASKS --predictor P --name NAME [rose-bench run options...]
#
# submits the array and the merge (which waits for the array: afterok), logging beside CATALOG
# (or in ROSE_SLURM_LOGS). Run it from the repository on a login node; every node must see
# CATALOG's folder, the dataset and the renditions at the same paths. Then: rose-bench report.
# The copies (CATALOG.bench-shard-i-of-TASKS) stay for requeued tasks to resume from; remove them
# once merged, before the next job, which would otherwise resume from them too.
#
#   scripts/slurm_benchmark.sh --task CATALOG TASKS [options...]    (what each array task runs)
#   scripts/slurm_benchmark.sh --merge CATALOG TASKS                (what the merge job runs)
#
# Slurm options (partition, time, memory, GPUs) come from the usual SBATCH_* environment
# variables, e.g. SBATCH_PARTITION=gpu SBATCH_GPUS_PER_TASK=1. Shared steps: slurm_common.sh.
set -euo pipefail
cd "${ROSE_REPO:-$(dirname "$0")/..}"
source scripts/slurm_common.sh
tool=build/tools/rose-bench

case "${1:-}" in
  --task)
    catalog=$2 tasks=$3
    shift 3
    copy=$(rose_slurm_task_copy "$catalog" bench-shard "$tasks")
    # shellcheck disable=SC2046  # the --jobs option and its value are two words
    exec "$tool" run --db "$copy" --shard "$SLURM_ARRAY_TASK_ID/$tasks" --quiet \
      $(rose_slurm_jobs "$@") "$@"
    ;;
  --merge)
    catalog=$2 tasks=$3
    mapfile -t copies < <(rose_slurm_copies "$catalog" bench-shard "$tasks")
    "$tool" merge --db "$catalog" "${copies[@]}"
    exec "$tool" list --db "$catalog"
    ;;
  -h|--help|"")
    sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

[ $# -ge 2 ] || { echo "slurm_benchmark: usage: $0 CATALOG TASKS --predictor P --name NAME [run options...]" >&2; exit 2; }
catalog=$1 tasks=$2
shift 2
[[ " $* " == *" --name"[\ =]* && " $* " == *" --predictor"[\ =]* ]] ||
  { echo "slurm_benchmark: give the run's --predictor and --name" >&2; exit 2; }
rose_slurm_check slurm_benchmark "$catalog" "$tasks" "$tool"
rose_slurm_submit "$0" rose-bench "${ROSE_SLURM_LOGS:-$(dirname "$catalog")}" "$catalog" "$tasks" \
  "$catalog" "$tasks" "$@"
