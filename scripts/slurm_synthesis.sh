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
#
#   scripts/slurm_synthesis.sh --task CATALOG OUT TASKS [options...]    (what each array task runs)
#   scripts/slurm_synthesis.sh --merge CATALOG TASKS                    (what the merge job runs)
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
    exec "$tool" run --db "$copy" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$tasks" --quiet \
      $(rose_slurm_jobs "$@") "$@"
    ;;
  --merge)
    catalog=$2 tasks=$3
    mapfile -t copies < <(rose_slurm_copies "$catalog" shard "$tasks")
    "$tool" merge --db "$catalog" "${copies[@]}"
    exec "$tool" status --db "$catalog"
    ;;
  -h|--help|"")
    sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

[ $# -ge 3 ] || { echo "slurm_synthesis: usage: $0 CATALOG OUT TASKS [run options...]" >&2; exit 2; }
catalog=$1 out=$2 tasks=$3
shift 3
rose_slurm_check slurm_synthesis "$catalog" "$tasks" "$tool"
rose_slurm_submit "$0" rose-synth "$out" "$catalog" "$tasks" "$catalog" "$out" "$tasks" "$@"
