# shellcheck shell=bash
# What scripts/slurm_synthesis.sh and scripts/slurm_benchmark.sh share (sourced, not run): a job
# over one catalog split into a Slurm job array, task i of N working with `--shard i/N` on a copy
# of the catalog of its own, and a merge job, started once every task has finished (afterok),
# that folds the copies back into the catalog and removes them.
#
# Slurm runs a batch script from a copy in its spool folder, so the array and merge jobs find the
# repository through ROSE_REPO, which rose_slurm_submit exports; a script starts with
#   cd "${ROSE_REPO:-$(dirname "$0")/..}" && source scripts/slurm_common.sh

# rose_slurm_help SCRIPT: the script's header comment (line 2 up to the first line that is not a
# comment), without the comment marks.
rose_slurm_help() { sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$1"; }

# rose_slurm_copy CATALOG KIND JOB INDEX TASKS: the copy task INDEX of TASKS of array job JOB
# works on. KIND keeps the copies of one kind of job (synthesis: shard, benchmark: bench-shard)
# from those of another; JOB keeps one job's from another's: a requeued task keeps its
# SLURM_ARRAY_JOB_ID and resumes from its copy, a new job never picks up an old one's.
rose_slurm_copy() { echo "$1.job-$3.$2-$4-of-$5"; }

# rose_slurm_task_copy CATALOG KIND TASKS: this array task's copy, made if it is not there yet
# (SQLite's online backup when the sqlite3 shell is there, else a copy of the closed file).
rose_slurm_task_copy() {
  local catalog=$1 kind=$2 tasks=$3
  local index=${SLURM_ARRAY_TASK_ID:?"--task runs inside a Slurm array task (SLURM_ARRAY_TASK_ID)"}
  local job=${SLURM_ARRAY_JOB_ID:?"--task runs inside a Slurm array task (SLURM_ARRAY_JOB_ID)"}
  local copy quoted
  copy=$(rose_slurm_copy "$catalog" "$kind" "$job" "$index" "$tasks")
  if [ ! -f "$copy" ]; then
    if command -v sqlite3 >/dev/null; then
      # A dot-command's '...' argument has no escapes (a ' ends it); "..." takes \\ and \".
      quoted=${copy//\\/\\\\} quoted=${quoted//\"/\\\"}
      sqlite3 "$catalog" ".backup \"$quoted.partial\""
    else cp "$catalog" "$copy.partial"; fi
    mv "$copy.partial" "$copy"
  fi
  echo "$copy"
}

# rose_slurm_jobs OPTIONS...: "--jobs C" with the cores the task was given, unless the options
# name --jobs themselves (--jobs N or --jobs=N).
rose_slurm_jobs() {
  local option
  for option; do case $option in --jobs|--jobs=*) return 0 ;; esac; done
  echo "--jobs ${SLURM_CPUS_PER_TASK:-0}"
}

# rose_slurm_run COMMAND...: runs an array task's tool. Exit 3 (some items failed) is a recorded
# outcome, not a failed task: the failures are in the task's copy and the merge folds them in, and
# a task that exits non-zero would hold the afterok merge back for good. Other codes stand.
rose_slurm_run() {
  local status=0
  "$@" || status=$?
  if [ "$status" -eq 3 ]; then
    echo "slurm: some items failed (exit 3); the failures are recorded in the copy and will be merged"
    return 0
  fi
  return "$status"
}

# rose_slurm_merge TOOL CATALOG KIND JOB TASKS: `TOOL merge` of array job JOB's copies into
# CATALOG, then (only once the merge has succeeded) the copies' removal.
rose_slurm_merge() {
  local tool=$1 catalog=$2 kind=$3 job=$4 tasks=$5 copy file
  [[ "$job" =~ ^[0-9]+$ ]] || { echo "slurm: --merge needs the array's job id, not '$job'" >&2; exit 2; }
  local copies=()
  mapfile -t copies < <(for ((i = 0; i < tasks; i++)); do
    rose_slurm_copy "$catalog" "$kind" "$job" "$i" "$tasks"; done)
  "$tool" merge --db "$catalog" "${copies[@]}"
  for copy in "${copies[@]}"; do
    for file in "$copy" "$copy-wal" "$copy-shm"; do
      if [ -e "$file" ]; then rm -f -- "$file" && echo "removed $file"; fi
    done
  done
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
# (SCRIPT --task TASK_ARGS...) and the merge that waits for it (SCRIPT --merge CATALOG TASKS JOB,
# JOB the array's id, which names the tasks' copies).
rose_slurm_submit() {
  local script=$1 name=$2 logs=$3 catalog=$4 tasks=$5 array merge
  shift 5
  mkdir -p "$logs"
  array=$(sbatch --parsable --export="ALL,ROSE_REPO=$PWD" --job-name="$name" \
    --array="0-$((tasks - 1))" --output="$logs/slurm-%A_%a.log" "$script" --task "$@")
  array=${array%%;*}  # --parsable prints "id" or "id;cluster"
  merge=$(sbatch --parsable --export="ALL,ROSE_REPO=$PWD" --job-name="$name-merge" \
    --dependency="afterok:$array" --output="$logs/slurm-merge-%j.log" \
    "$script" --merge "$catalog" "$tasks" "$array")
  echo "submitted array $array ($tasks tasks) and its merge ${merge%%;*}"
}
