#!/usr/bin/env bash
# Synthesis of one catalog over a Slurm job array: task i of N works on its own copy of the
# catalog with `rose-synth run --shard i/N`, writing to the shared output folder; when every task
# has finished, `merge` folds the copies into the catalog. Same seed, same bytes: the result is
# the one a single machine would make, and a task that is killed or requeued resumes its share.
#
#   scripts/slurm_synthesis.sh CATALOG OUT TASKS [rose-synth run options...]
#
# submits the array and the merge (which waits for the array: afterok). Run it from the
# repository on a login node; every node must see CATALOG's folder and OUT at the same paths.
# Task i's copy is CATALOG.job-JOB.shard-i-of-TASKS, JOB the array's job id: a requeued task
# resumes from it, another job never does; the merge removes the copies once merged. A task whose
# run exits 3 (some items failed) succeeds: the failures are in its copy and get merged.
#
#   scripts/slurm_synthesis.sh --task CATALOG OUT TASKS [options...]   (each array task runs this)
#   scripts/slurm_synthesis.sh --merge CATALOG TASKS JOB               (the merge job runs this)
#
# Slurm options (partition, time, memory) come from the usual SBATCH_* environment variables,
# e.g. SBATCH_PARTITION=cpu SBATCH_TIMELIMIT=4:00:00. The shared steps: scripts/slurm_common.sh.
set -euo pipefail
cd "${ROSE_REPO:-$(dirname "$0")/..}"
source scripts/slurm_common.sh
tool=build/tools/rose-synth

case "${1:-}" in
  --task)
    catalog=$2 out=$3 tasks=$4
    shift 4
    copy=$(rose_slurm_task_copy "$catalog" shard "$tasks")
    # shellcheck disable=SC2046  # the --jobs option and its value are two words
    rose_slurm_run "$tool" run --db "$copy" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$tasks" \
      --quiet $(rose_slurm_jobs "$@") "$@"
    exit 0
    ;;
  --merge)
    rose_slurm_merge "$tool" "$2" shard "${4:-}" "$3"
    exec "$tool" status --db "$2"
    ;;
  -h|--help|"")
    rose_slurm_help "$0"
    exit 0
    ;;
esac

[ $# -ge 3 ] || { echo "slurm_synthesis: usage: $0 CATALOG OUT TASKS [run options...]" >&2; exit 2; }
catalog=$1 out=$2 tasks=$3
shift 3
rose_slurm_check slurm_synthesis "$catalog" "$tasks" "$tool"
rose_slurm_submit "$0" rose-synth "$out" "$catalog" "$tasks" "$catalog" "$out" "$tasks" "$@"
