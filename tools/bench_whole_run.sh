#!/usr/bin/env bash
# Times the whole `pera run` of the paper simulation (30 s at 1 kHz, no pictures) against the
# whole MuJoCo process stepping the same chain 30 000 times with RK4 (mujoco_yardstick
# --process), and the closed-loop tick against a MuJoCo RK4 step. Best and median of N runs each,
# so that a loaded machine shows as a spread rather than as one unlucky number.
#
#   tools/bench_whole_run.sh [BUILD_DIR] [N]     defaults: build 10
#
# Needs BUILD_DIR/app/pera and BUILD_DIR/tests/mujoco_yardstick (Release build with the
# benchmarks, PERA_BUILD_BENCHMARKS). docs/benchmarks.md says what the figures mean.
set -euo pipefail
export LC_ALL=C  # a decimal point in EPOCHREALTIME and awk, whatever the user's locale

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
runs=${2:-10}
case $build in /*) ;; *) build=$root/$build ;; esac
pera=$build/app/pera
yardstick=$build/tests/mujoco_yardstick
for exe in "$pera" "$yardstick"; do
  if [[ ! -x $exe ]]; then
    echo "bench_whole_run: $exe is missing (cmake --build $build --target pera mujoco_yardstick)" >&2
    exit 1
  fi
done
if ! [[ $runs =~ ^[1-9][0-9]*$ ]]; then
  echo "bench_whole_run: N must be a positive whole number, not '$runs'" >&2
  exit 1
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scenario=$root/configs/paper_simulation.yaml
# No snapshots, no figures: the simulation and its files only, like the MuJoCo process.
no_pictures=(--set output.figures=false --set output.snapshots.final=false)
"$pera" check "$scenario" "${no_pictures[@]}" >/dev/null
pera_args=(run "$scenario" --out "$out/run" --quiet "${no_pictures[@]}")

# "wall cpu" seconds of the command after OUTPUT (its standard output goes to that file, its
# standard error to OUTPUT.err): bash's own `time`, no extra process. On a machine shared with
# other work the wall time includes waiting for a core; the CPU time (user + system) does not.
TIMEFORMAT='%3R %3U %3S'
wall_cpu() {
  local output=$1
  shift
  local real user sys
  read -r real user sys < <({ time "$@" >"$output" 2>"$output.err"; } 2>&1)
  awk -v r="$real" -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f %.3f\n", r, u + s }'
}

# "best median" of the numbers on standard input.
best_median() {
  sort -g | awk '{ v[NR] = $1 }
    END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%g %g\n", v[1], m }'
}

# The two processes alternate, so that a change in the machine's load hits both alike.
pera_wall=() pera_cpu=() tick_ns=() mujoco_wall=() mujoco_cpu=() step_us=() step_cpu_us=()
for ((i = 0; i < runs; ++i)); do
  read -r w c < <(wall_cpu "$out/pera.txt" "$pera" "${pera_args[@]}")
  pera_wall+=("$w") pera_cpu+=("$c")
  tick_ns+=("$(awk '$1 == "ns_per_tick:" { print $2 }' "$out/run/timing.yaml")")
  read -r w c < <(wall_cpu "$out/mujoco.txt" "$yardstick" --process)
  mujoco_wall+=("$w") mujoco_cpu+=("$c")
  step_us+=("$(awk '$1 == "us_per_step:" { print $2 }' "$out/mujoco.txt")")
  step_cpu_us+=("$(awk '$1 == "cpu_us_per_step:" { print $2 }' "$out/mujoco.txt")")
done

read -r pera_cpu_best pera_cpu_median < <(printf '%s\n' "${pera_cpu[@]}" | best_median)
read -r mujoco_cpu_best mujoco_cpu_median < <(printf '%s\n' "${mujoco_cpu[@]}" | best_median)
read -r step_cpu_best step_cpu_median < <(printf '%s\n' "${step_cpu_us[@]}" | best_median)
read -r pera_best pera_median < <(printf '%s\n' "${pera_wall[@]}" | best_median)
read -r tick_best tick_median < <(printf '%s\n' "${tick_ns[@]}" | best_median)
read -r mujoco_best mujoco_median < <(printf '%s\n' "${mujoco_wall[@]}" | best_median)
read -r step_best step_median < <(printf '%s\n' "${step_us[@]}" | best_median)

awk -v n="$runs" -v pb="$pera_best" -v pm="$pera_median" -v mb="$mujoco_best" \
  -v mm="$mujoco_median" -v pcb="$pera_cpu_best" -v pcm="$pera_cpu_median" \
  -v mcb="$mujoco_cpu_best" -v mcm="$mujoco_cpu_median" -v tb="$tick_best" -v tm="$tick_median" \
  -v sb="$step_best" -v sm="$step_median" -v scb="$step_cpu_best" -v scm="$step_cpu_median" 'BEGIN {
  printf "%d runs each, best and median (ratios: of the bests, of the medians)\n", n
  printf "whole processes, wall time:\n"
  printf "  pera run paper_simulation (no pictures):   %8.1f ms %8.1f ms\n", pb * 1e3, pm * 1e3
  printf "  mujoco_yardstick --process (30000 steps):  %8.1f ms %8.1f ms\n", mb * 1e3, mm * 1e3
  printf "  whole run / MuJoCo process:                %8.2f    %8.2f     (goal <= 1.0)\n",
    pb / mb, pm / mm
  printf "whole processes, CPU time (user + system):\n"
  printf "  pera run paper_simulation (no pictures):   %8.1f ms %8.1f ms\n", pcb * 1e3, pcm * 1e3
  printf "  mujoco_yardstick --process (30000 steps):  %8.1f ms %8.1f ms\n", mcb * 1e3, mcm * 1e3
  printf "  whole run / MuJoCo process:                %8.2f    %8.2f\n", pcb / mcb, pcm / mcm
  printf "one tick against one MuJoCo RK4 step, wall time:\n"
  printf "  closed-loop tick (timing.yaml ns_per_tick):%8.0f ns %8.0f ns\n", tb, tm
  printf "  MuJoCo RK4 step (us_per_step):             %8.0f ns %8.0f ns\n", sb * 1e3, sm * 1e3
  printf "  tick / MuJoCo step:                        %8.2f    %8.2f     (goal <= 0.3)\n",
    tb / (sb * 1e3), tm / (sm * 1e3)
  printf "  (MuJoCo step in CPU time: %.0f ns best, %.0f ns median)\n", scb * 1e3, scm * 1e3
}'
