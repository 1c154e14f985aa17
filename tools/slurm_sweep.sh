#!/usr/bin/env bash
# Runs a sweep on a Slurm cluster: a job array of N tasks, task K running
# `pera sweep SWEEP --shard K/N --out OUT/shard_K`, then a merge job that starts once every task
# has succeeded (--dependency=afterok) and runs `pera sweep merge OUT/shard_0 ... --out
# OUT/merged`. OUT/merged then holds exactly the bytes one `pera sweep SWEEP` process writes
# (runs.csv, summary.yaml, worst.yaml, plots/). docs/sweep_scale_out.md says more.
#
#   tools/slurm_sweep.sh [--tasks N] [--pera PATH] SWEEP.yaml OUT [-- SBATCH_ARG...]
#
# OUT must be on a file system the compute nodes share with this machine.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: tools/slurm_sweep.sh [--tasks N] [--pera PATH] SWEEP.yaml OUT [-- SBATCH_ARG...]

Submits a sweep as a Slurm job array of N tasks (task K: pera sweep SWEEP --shard K/N
--out OUT/shard_K) and a merge job that runs after all of them succeeded
(pera sweep merge OUT/shard_* --out OUT/merged). Prints the two job ids and returns.

  --tasks N     array tasks, that is shards (default 4)
  --pera PATH   the pera binary the jobs run (default: the build tree's or installed pera
                next to this script, else pera on PATH); it must exist on the compute nodes
  -- ARGS...    passed to both sbatch calls (--partition=..., --time=..., --cpus-per-task=C;
                each task runs C sweep threads, 1 without --cpus-per-task)

OUT:
  OUT/shard_K/            task K's run records (a rerun of this script resumes them)
  OUT/merged/             runs.csv, summary.yaml, worst.yaml, plots/ once the merge job is done
  OUT/jobs/*.sbatch       the two batch scripts, as submitted
  OUT/logs/               the tasks' and the merge job's output

Exit codes: 0 submitted, 1 bad arguments or sbatch refused.
EOF
}

fail() {
  echo "slurm_sweep: $*" >&2
  exit 1
}

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tasks=4
pera=
positional=()
sbatch_args=()
while [[ $# -gt 0 ]]; do
  case $1 in
  -h | --help)
    usage
    exit 0
    ;;
  --tasks | -n)
    [[ $# -ge 2 ]] || fail "$1 needs a number"
    tasks=$2
    shift 2
    ;;
  --tasks=*) tasks=${1#--tasks=} && shift ;;
  --pera)
    [[ $# -ge 2 ]] || fail "--pera needs a path"
    pera=$2
    shift 2
    ;;
  --pera=*) pera=${1#--pera=} && shift ;;
  --)
    shift
    sbatch_args=("$@")
    break
    ;;
  -*) fail "unknown option '$1' (see --help)" ;;
  *)
    positional+=("$1")
    shift
    ;;
  esac
done
[[ ${#positional[@]} -eq 2 ]] || fail "needs SWEEP.yaml and OUT (see --help)"
sweep=${positional[0]} out=${positional[1]}
[[ $tasks =~ ^[1-9][0-9]*$ ]] || fail "--tasks needs a positive whole number, not '$tasks'"
[[ -f $sweep ]] || fail "$sweep: no such sweep file"
[[ -n $out ]] || fail "OUT must not be empty"
command -v sbatch >/dev/null ||
  fail "sbatch not found: this script needs a Slurm client (Debian package slurm-client)"

# The pera binary: given, else the source tree's build, else the installed one next to
# share/pera/tools, else PATH's.
if [[ -z $pera ]]; then
  for candidate in "$here/../build/app/pera" "$here/../../../bin/pera"; do
    if [[ -x $candidate ]]; then
      pera=$candidate
      break
    fi
  done
  [[ -n $pera ]] || pera=$(command -v pera) || fail "no pera binary found: give --pera PATH"
fi
[[ -x $pera && ! -d $pera ]] || fail "$pera: not an executable pera binary"

# Absolute paths: the jobs run elsewhere (another node, another working directory).
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
pera=$(abs "$pera")
sweep=$(abs "$sweep")
# A wrong binary should fail here, not after a queue wait.
help=$("$pera" sweep --help 2>/dev/null) || help=
if [[ $help != "pera sweep:"* ]]; then
  fail "$pera: does not run 'pera sweep --help' (not a pera binary with sweeps?)"
fi
mkdir -p "$out/jobs" "$out/logs" || fail "$out: cannot create the folder"
out=$(cd "$out" && pwd)

last=$((tasks - 1))
shard_dirs=()
for ((k = 0; k < tasks; ++k)); do shard_dirs+=("$out/shard_$k"); done

# The batch scripts: bash, every path quoted with printf %q; the $ in single quotes are the
# batch script's own expansions.
# shellcheck disable=SC2016
{
  echo '#!/usr/bin/env bash'
  echo '# One shard of the sweep: written by tools/slurm_sweep.sh, run as a Slurm array task.'
  echo 'set -euo pipefail'
  echo 'k=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (submit this with sbatch --array)}'
  echo "if [[ \${SLURM_ARRAY_TASK_COUNT:-$tasks} != $tasks ]]; then"
  echo "  echo \"shard \$k: the array has \$SLURM_ARRAY_TASK_COUNT tasks, not $tasks\" >&2"
  echo '  exit 1'
  echo 'fi'
  printf 'exec %q sweep %q --shard "$k/%d" --out %q"/shard_$k" \\\n' \
    "$pera" "$sweep" "$tasks" "$out"
  echo '  --threads "${SLURM_CPUS_PER_TASK:-1}"'
} >"$out/jobs/shard.sbatch"
{
  echo '#!/usr/bin/env bash'
  echo '# Joins the shards: written by tools/slurm_sweep.sh, run after every array task succeeded.'
  echo 'set -euo pipefail'
  printf 'exec %q sweep merge' "$pera"
  printf ' %q' "${shard_dirs[@]}"
  printf ' --out %q\n' "$out/merged"
} >"$out/jobs/merge.sbatch"

name=pera_$(basename "$sweep" .yaml)
array_id=$(sbatch --parsable --job-name="$name" --array="0-$last" \
  --output="$out/logs/shard_%A_%a.out" "${sbatch_args[@]}" "$out/jobs/shard.sbatch") ||
  fail "sbatch refused the job array"
array_id=${array_id%%;*} # --parsable prints "id;cluster" on a multi-cluster setup
# --kill-on-invalid-dep: a failed task cancels the merge instead of leaving it pending forever.
merge_id=$(sbatch --parsable --job-name="${name}_merge" --dependency="afterok:$array_id" \
  --kill-on-invalid-dep=yes --output="$out/logs/merge_%j.out" "${sbatch_args[@]}" \
  "$out/jobs/merge.sbatch") || {
  scancel "$array_id" 2>/dev/null || true
  fail "sbatch refused the merge job (the array $array_id is cancelled)"
}
merge_id=${merge_id%%;*}
echo "array job $array_id ($tasks tasks), merge job $merge_id"
echo "results: $out/merged/ when job $merge_id has completed (logs in $out/logs/)"
