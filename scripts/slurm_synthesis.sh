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
# e.g. SBATCH_PARTITION=cpu SBATCH_TIMELIMIT=4:00:00.
set -euo pipefail
cd "$(dirname "$0")/.."
tool=build/tools/rose-synth
shard_copy() { echo "$1.shard-$2-of-$3"; }

case "${1:-}" in
  --task)
    shift
    catalog=$1 out=$2 tasks=$3
    shift 3
    index=${SLURM_ARRAY_TASK_ID:?"--task runs inside a Slurm array task"}
    copy=$(shard_copy "$catalog" "$index" "$tasks")
    # A requeued task keeps its copy and resumes; a fresh one starts from the indexed catalog
    # (SQLite's online backup when the sqlite3 shell is there, else a copy of the closed file).
    if [ ! -f "$copy" ]; then
      if command -v sqlite3 >/dev/null; then sqlite3 "$catalog" ".backup '$copy.partial'"
      else cp "$catalog" "$copy.partial"; fi
      mv "$copy.partial" "$copy"
    fi
    # As many workers as the task was given cores, unless the options say otherwise.
    jobs=()
    [[ " $* " == *" --jobs "* ]] || jobs=(--jobs "${SLURM_CPUS_PER_TASK:-0}")
    exec "$tool" run --db "$copy" --out "$out" --shard "$index/$tasks" --quiet "${jobs[@]}" "$@"
    ;;
  --merge)
    catalog=$2 tasks=$3
    copies=()
    for ((i = 0; i < tasks; i++)); do copies+=("$(shard_copy "$catalog" "$i" "$tasks")"); done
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
[[ "$tasks" =~ ^[1-9][0-9]{0,5}$ ]] || { echo "slurm_synthesis: TASKS '$tasks' is not a number from 1 to 999999" >&2; exit 2; }
[ -f "$catalog" ] || { echo "slurm_synthesis: no catalog $catalog (run rose-synth index first)" >&2; exit 2; }
[ -x "$tool" ] || { echo "slurm_synthesis: $tool is not built (scripts/build rose-synth)" >&2; exit 2; }
array=$(sbatch --parsable --job-name=rose-synth --array="0-$((tasks - 1))" \
  --output="$out/slurm-%A_%a.log" "$0" --task "$catalog" "$out" "$tasks" "$@")
sbatch --parsable --job-name=rose-merge --dependency="afterok:$array" \
  --output="$out/slurm-merge-%j.log" "$0" --merge "$catalog" "$tasks"
echo "submitted array $array ($tasks tasks) and its merge"
