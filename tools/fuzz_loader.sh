#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan; cmake -DPERA_FUZZ=ON) into build-fuzz/ and
# runs each for a fixed time on a copy of its committed corpus, so that the repository is never
# written (docs/fuzzing.md): the scenario loader's (scenario_loader_fuzz), then the sweep and
# tune file readers' (sweep_file_fuzz, tune_file_fuzz). Prints per target the executions,
# exec/s, the corpus growth and the peak memory; exits 1 if any target has a finding, whose
# input is kept in its findings folder (printed, with the command that runs it again).
#
#   tools/fuzz_loader.sh                       30 s each (what .ci/run runs)
#   FUZZ_SECONDS=600 tools/fuzz_loader.sh      longer
#   FUZZ_TARGETS=sweep_file_fuzz tools/fuzz_loader.sh     one target (or a space-separated list)
#   BUILD_DIR=... FUZZ_CXX=clang++-14 tools/fuzz_loader.sh
#
# Needs clang and its libFuzzer runtime (Debian: clang-14 libclang-rt-14-dev; .ci/run installs
# them), plus the project's own packages (tools/bootstrap.sh).
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-"$here/build-fuzz"}
seconds=${FUZZ_SECONDS:-30}
all_targets=(scenario_loader_fuzz sweep_file_fuzz tune_file_fuzz)
read -r -a targets <<<"${FUZZ_TARGETS:-${all_targets[*]}}"
for t in "${targets[@]}"; do
  case " ${all_targets[*]} " in
    *" $t "*) ;;
    *)
      echo "fuzz_loader: unknown target '$t' (expected: ${all_targets[*]})" >&2
      exit 1
      ;;
  esac
done

cxx=${FUZZ_CXX:-}
if [ -z "$cxx" ]; then
  for c in clang++ clang++-14; do
    if command -v "$c" >/dev/null; then cxx=$c && break; fi
  done
fi
if [ -z "$cxx" ]; then
  echo "fuzz_loader: clang++ not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
runtime="$("$cxx" --print-runtime-dir 2>/dev/null)/libclang_rt.fuzzer-$(uname -m).a"
if [ ! -f "$runtime" ]; then
  echo "fuzz_loader: libFuzzer's runtime $runtime not found" \
    "(Debian: apt-get install libclang-rt-14-dev)" >&2
  exit 1
fi

cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$cxx" \
  -DPERA_FUZZ=ON ${CMAKE_ARGS:-}
# A PERA_FUZZ build's targets are the fuzz targets and what they link, nothing else.
cmake --build "$build_dir" --parallel "$(nproc)" --target "${targets[@]}"

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# No allocation stacks (the caller's options still win): yaml-cpp has no frame pointers, so the
# fast unwinder records a garbage stack per allocation and ASan's stack store grows without bound
# (~2 kB per input, a false out-of-memory in a long run), at a third of the time. Running the
# saved input again without this option gives a finding's allocation and free stacks.
export ASAN_OPTIONS="malloc_context_size=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"

# Copies the files given into the corpus folder $1, each name prefixed with $2.
seed() {
  local corpus=$1 prefix=$2
  shift 2
  for f in "$@"; do cp "$f" "$corpus/$prefix$(basename "$f")"; done
}

found=()
# Runs target $1 in its folder $2 (corpus/, findings/, log.txt) with the options after them.
# The seeds are copied: libFuzzer adds the inputs it finds to its first corpus folder.
fuzz() {
  local target=$1 run_dir=$2
  shift 2
  local seeds status=0 start=$SECONDS elapsed
  seeds=$(find "$run_dir/corpus" -type f | wc -l)
  "$build_dir/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 \
    -artifact_prefix="$run_dir/findings/" -print_final_stats=1 "$@" "$run_dir/corpus" \
    2>"$run_dir/log.txt" || status=$?
  elapsed=$((SECONDS - start))
  stat() { sed -n "s/^stat::$1: *//p" "$run_dir/log.txt"; }
  if [ "$status" -ne 0 ]; then
    # The finding: what the target or the sanitizer printed, the stack, the saved input.
    grep -a -v -E '^#[0-9]+\s+(NEW|REDUCE|pulse)' "$run_dir/log.txt" | tail -n 60
  fi
  # The loader's line as it always was; the others name their target.
  local name=""
  [ "$target" = scenario_loader_fuzz ] || name="$target: "
  echo "fuzz_loader: $name$(stat number_of_executed_units) inputs in ${elapsed} s" \
    "($(stat average_exec_per_sec) exec/s), corpus $seeds -> $(find "$run_dir/corpus" -type f | wc -l)" \
    "files, peak RSS $(stat peak_rss_mb) MB"
  if [ "$status" -ne 0 ]; then
    echo "fuzz_loader: FINDING (exit $status): the input is in $run_dir/findings/;" \
      "reproduce with $build_dir/tests/fuzz/$target FILE (log: $run_dir/log.txt)" >&2
    found+=("$target")
  fi
}

# Each target's folder made afresh: its corpus the committed seeds, with (for the loader) the
# example scenarios and the bad scenarios of the tests, (for the readers) the tests' sweep or
# tune files. Those name their base relative to themselves: in the scratch folder most find
# none, which exercises the "base scenario" error; the seeds that name base.yaml get further.
for target in "${targets[@]}"; do
  case $target in
    scenario_loader_fuzz)
      run_dir=$build_dir/fuzz
      rm -rf "$run_dir/corpus"
      mkdir -p "$run_dir/corpus" "$run_dir/findings"
      seed "$run_dir/corpus" "" "$here"/tests/fuzz/corpus/*.yaml
      seed "$run_dir/corpus" configs_ "$here"/configs/*.yaml
      seed "$run_dir/corpus" bad_ "$here"/tests/scenarios/bad/*.yaml
      # -max_len: the example scenarios are under 2 kB. -timeout: a valid scenario takes ~5 ms
      # in this build; one over 2 s is a hang. -rss_limit_mb: the process stays near 500 MB
      # (most of it ASan's 256 MB quarantine); more is a finding (a scenario that allocates
      # without bound).
      fuzz "$target" "$run_dir" -max_len=4096 -timeout=2 -dict="$here/tests/fuzz/scenario.dict"
      ;;
    sweep_file_fuzz | tune_file_fuzz)
      kind=${target%%_file_fuzz}
      run_dir=$build_dir/fuzz/$target
      rm -rf "$run_dir/corpus"
      mkdir -p "$run_dir/corpus" "$run_dir/findings"
      seed "$run_dir/corpus" "" "$here/tests/fuzz/${kind}_corpus"/*.yaml
      seed "$run_dir/corpus" tests_ "$here/tests/${kind}s"/*.yaml
      # The reader's dictionary with the scenario's appended: a value or a variation may be a
      # whole scenario section.
      cat "$here/tests/fuzz/$kind.dict" "$here/tests/fuzz/scenario.dict" >"$run_dir/dict.txt"
      # -max_len: the example study files are under 1 kB. -timeout: an input is at most 64
      # (sweep) or 16 (tune) compiles of the base, well under 10 s (the targets skip larger
      # ones: their comments); one over 10 s is unbounded work.
      fuzz "$target" "$run_dir" -max_len=2048 -timeout=10 -dict="$run_dir/dict.txt"
      ;;
  esac
done

if [ ${#found[@]} -gt 0 ]; then
  echo "fuzz_loader: findings in ${found[*]}" >&2
  exit 1
fi
