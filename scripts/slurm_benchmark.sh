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
# Task i's copy is CATALOG.job-JOB.bench-shard-i-of-TASKS, JOB the array's job id: a requeued
# task resumes from it, another job never does; the merge removes the copies once merged. A task
# whose run exits 3 (some pairs failed) succeeds: the failures are in its copy and get merged.
#
#   scripts/slurm_benchmark.sh --task CATALOG TASKS [options...]   (each array task runs this)
#   scripts/slurm_benchmark.sh --merge CATALOG TASKS JOB           (the merge job runs this)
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
    rose_slurm_run "$tool" run --db "$copy" --shard "$SLURM_ARRAY_TASK_ID/$tasks" --quiet \
      $(rose_slurm_jobs "$@") "$@"
    exit 0
    ;;
  --merge)
    rose_slurm_merge "$tool" "$2" bench-shard "${4:-}" "$3"
    exec "$tool" list --db "$2"
    ;;
  -h|--help|"")
    rose_slurm_help "$0"
    exit 0
    ;;
esac

[ $# -ge 2 ] || { echo "slurm_benchmark: usage: $0 CATALOG TASKS --predictor P --name NAME [run options...]" >&2; exit 2; }
catalog=$1 tasks=$2
shift 2
[[ " $* " == *" --name"[\ =]* && " $* " == *" --predictor"[\ =]* ]] ||
  { echo "slurm_benchmark: give the run's --predictor and --name" >&2; exit 2; }
[[ " $* " == *" --force "* ]] && [ "$tasks" != 1 ] &&
  { echo "slurm_benchmark: --force is not supported sharded (a merge cannot start a benchmark over); give the run a new --name" >&2; exit 2; }
rose_slurm_check slurm_benchmark "$catalog" "$tasks" "$tool"
rose_slurm_submit "$0" rose-bench "${ROSE_SLURM_LOGS:-$(dirname "$catalog")}" "$catalog" "$tasks" \
  "$catalog" "$tasks" "$@"
