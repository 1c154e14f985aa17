#!/usr/bin/env bash
# Runs a sweep as N shards with GNU parallel (on this machine, or on others with parallel's
# -S/--sshlogin and a shared file system), then merges them: shard K runs
# `pera sweep SWEEP --shard K/N --out OUT/shard_K`, and once all succeeded
# `pera sweep merge OUT/shard_0 ... --out OUT/merged` writes exactly the bytes one
# `pera sweep SWEEP` process writes. The layout is tools/slurm_sweep.sh's; docs/sweep_scale_out.md
# says more.
#
#   tools/parallel_sweep.sh [--tasks N] [--threads T] [--pera PATH] SWEEP.yaml OUT
#                           [-- PARALLEL_ARG...]
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: tools/parallel_sweep.sh [--tasks N] [--threads T] [--pera PATH] SWEEP.yaml OUT
                               [-- PARALLEL_ARG...]

Runs a sweep as N shards under GNU parallel (N at a time: parallel -j N), shard K being
pera sweep SWEEP --shard K/N --out OUT/shard_K, then, if every shard succeeded,
pera sweep merge OUT/shard_* --out OUT/merged.

  --tasks N     shards (default 4), all run at once unless a -j is passed to parallel
  --threads T   sweep threads of each shard (default 1)
  --pera PATH   the pera binary (default: the build tree's or installed pera next to this
                script, else pera on PATH)
  -- ARGS...    passed to parallel before the command (-j 2, -S host1,host2, --progress)

OUT:
  OUT/shard_K/          shard K's run records (a rerun resumes them)
  OUT/merged/           runs.csv, summary.yaml, worst.yaml, plots/
  OUT/logs/parallel.log parallel's job log (one line a shard: host, time, exit code)

Exit codes: 0 merged, 1 bad arguments, a shard failed, or the merge failed (a rerun resumes the
shards' recorded runs).
EOF
}

fail() {
  echo "parallel_sweep: $*" >&2
  exit 1
}

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tasks=4
threads=1
pera=
positional=()
parallel_args=()
while [[ $# -gt 0 ]]; do
  case $1 in
  -h | --help)
    usage
    exit 0
    ;;
  --tasks | -n | --threads | --pera)
    [[ $# -ge 2 ]] || fail "$1 needs a value"
    case $1 in
    --threads) threads=$2 ;;
    --pera) pera=$2 ;;
    *) tasks=$2 ;;
    esac
    shift 2
    ;;
  --tasks=*) tasks=${1#--tasks=} && shift ;;
  --threads=*) threads=${1#--threads=} && shift ;;
  --pera=*) pera=${1#--pera=} && shift ;;
  --)
    shift
    parallel_args=("$@")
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
[[ $threads =~ ^[1-9][0-9]*$ ]] || fail "--threads needs a positive whole number, not '$threads'"
[[ -f $sweep ]] || fail "$sweep: no such sweep file"
[[ -n $out ]] || fail "OUT must not be empty"
command -v parallel >/dev/null ||
  fail "parallel not found: this script needs GNU parallel (Debian package parallel)"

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

# Absolute paths: with -S the shards run on other machines, in another working directory.
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
pera=$(abs "$pera")
sweep=$(abs "$sweep")
help=$("$pera" sweep --help 2>/dev/null) || help=
if [[ $help != "pera sweep:"* ]]; then
  fail "$pera: does not run 'pera sweep --help' (not a pera binary with sweeps?)"
fi
mkdir -p "$out/logs" || fail "$out: cannot create the folder"
out=$(cd "$out" && pwd)

last=$((tasks - 1))
shard_dirs=()
for ((k = 0; k < tasks; ++k)); do shard_dirs+=("$out/shard_$k"); done

# -q quotes the command's words (paths with spaces, remote shells); --tag prefixes each output
# line with its shard. parallel's exit code is the number of shards that failed (up to 100),
# 101 for more, 255 for its own errors.
status=0
parallel -q --tag --joblog "$out/logs/parallel.log" -j "$tasks" "${parallel_args[@]}" \
  "$pera" sweep "$sweep" --shard "{}/$tasks" --out "$out/shard_{}" --threads "$threads" \
  ::: $(seq 0 "$last") || status=$?
if [[ $status -ge 1 && $status -le 100 ]]; then
  fail "$status of $tasks shards failed (their output is above, the job log in" \
    "$out/logs/parallel.log); rerun to resume"
elif [[ $status -ne 0 ]]; then
  fail "parallel failed (exit code $status, see $out/logs/parallel.log); rerun to resume"
fi
"$pera" sweep merge "${shard_dirs[@]}" --out "$out/merged" || fail "the merge failed"
