# shellcheck shell=bash
# What scripts/slurm_synthesis.sh and scripts/slurm_benchmark.sh share (sourced, not run): a job
# over one catalog split into a Slurm job array, task i of N working with `--shard i/N` on a copy
# of the catalog of its own, and a merge job, started once every task has finished (afterok),
# that folds the copies back into the catalog.
#
# Slurm runs a batch script from a copy in its spool folder, so the array and merge jobs find the
# repository through ROSE_REPO, which rose_slurm_submit exports; a script starts with
#   cd "${ROSE_REPO:-$(dirname "$0")/..}" && source scripts/slurm_common.sh

# rose_slurm_copy CATALOG KIND INDEX TASKS: the copy task INDEX of TASKS works on. KIND keeps the
# copies of one kind of job (synthesis: shard, benchmark: bench-shard) from those of another.
rose_slurm_copy() { echo "$1.$2-$3-of-$4"; }

# rose_slurm_task_copy CATALOG KIND TASKS: this array task's copy, made if it is not there yet.
# A requeued task keeps its copy and resumes; a fresh one starts from the catalog (SQLite's online
# backup when the sqlite3 shell is there, else a copy of the closed file).
rose_slurm_task_copy() {
  local catalog=$1 kind=$2 tasks=$3
  local index=${SLURM_ARRAY_TASK_ID:?"--task runs inside a Slurm array task"}
  local copy
  copy=$(rose_slurm_copy "$catalog" "$kind" "$index" "$tasks")
  if [ ! -f "$copy" ]; then
    if command -v sqlite3 >/dev/null; then sqlite3 "$catalog" ".backup '$copy.partial'"
    else cp "$catalog" "$copy.partial"; fi
    mv "$copy.partial" "$copy"
  fi
  echo "$copy"
}

# rose_slurm_copies CATALOG KIND TASKS: every task's copy, one a line, for the merge.
rose_slurm_copies() {
  local i
  for ((i = 0; i < $3; i++)); do rose_slurm_copy "$1" "$2" "$i" "$3"; done
}

# rose_slurm_jobs OPTIONS...: "--jobs C" with the cores the task was given, unless the options
# name --jobs themselves.
rose_slurm_jobs() {
  [[ " $* " == *" --jobs "* ]] || echo "--jobs ${SLURM_CPUS_PER_TASK:-0}"
}

# rose_slurm_check NAME CATALOG TASKS TOOL: what a submission needs, else a usage error (exit 2)
# saying what is wrong.
rose_slurm_check() {
  local name=$1 catalog=$2 tasks=$3 tool=$4
  [[ "$tasks" =~ ^[1-9][0-9]{0,5}$ ]] ||
    { echo "$name: TASKS '$tasks' is not a number from 1 to 999999" >&2; exit 2; }
  [ -f "$catalog" ] || { echo "$name: no catalog $catalog (run rose-synth index first)" >&2; exit 2; }
  [ -x "$tool" ] || { echo "$name: $tool is not built (scripts/build $(basename "$tool"))" >&2; exit 2; }
}

# rose_slurm_submit SCRIPT JOB_NAME LOG_FOLDER CATALOG TASKS TASK_ARGS...: submits the array
# (SCRIPT --task TASK_ARGS...) and the merge that waits for it (SCRIPT --merge CATALOG TASKS).
rose_slurm_submit() {
  local script=$1 name=$2 logs=$3 catalog=$4 tasks=$5 array
  shift 5
  mkdir -p "$logs"
  array=$(sbatch --parsable --export="ALL,ROSE_REPO=$PWD" --job-name="$name" \
    --array="0-$((tasks - 1))" --output="$logs/slurm-%A_%a.log" "$script" --task "$@")
  sbatch --parsable --export="ALL,ROSE_REPO=$PWD" --job-name="$name-merge" \
    --dependency="afterok:$array" --output="$logs/slurm-merge-%j.log" \
    "$script" --merge "$catalog" "$tasks"
  echo "submitted array $array ($tasks tasks) and its merge"
}
