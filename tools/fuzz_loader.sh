#!/usr/bin/env bash
# Builds the scenario loader's libFuzzer target (clang, ASan + UBSan; cmake -DPERA_FUZZ=ON) into
# build-fuzz/ and runs it for a fixed time on a copy of the committed corpus, so that the
# repository is never written (docs/fuzzing.md). Prints the executions, exec/s and the corpus
# growth; exits 1 on a finding, whose input is kept in <build>/fuzz/findings/.
#
#   tools/fuzz_loader.sh                       30 s (what .ci/run runs)
#   FUZZ_SECONDS=600 tools/fuzz_loader.sh      longer
#   BUILD_DIR=... FUZZ_CXX=clang++-14 tools/fuzz_loader.sh
#
# Needs clang and its libFuzzer runtime (Debian: clang-14 libclang-rt-14-dev; .ci/run installs
# them), plus the project's own packages (tools/bootstrap.sh).
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-"$here/build-fuzz"}
seconds=${FUZZ_SECONDS:-30}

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
# A PERA_FUZZ build's default target is the fuzz target and what it links, nothing else.
cmake --build "$build_dir" --parallel "$(nproc)"

# The seeds: the committed corpus, the example scenarios and the bad scenarios of the tests,
# copied: libFuzzer adds the inputs it finds to its first corpus folder.
run_dir=$build_dir/fuzz
rm -rf "$run_dir/corpus"
mkdir -p "$run_dir/corpus" "$run_dir/findings"
for f in "$here"/tests/fuzz/corpus/*.yaml; do cp "$f" "$run_dir/corpus/"; done
for f in "$here"/configs/*.yaml; do cp "$f" "$run_dir/corpus/configs_$(basename "$f")"; done
for f in "$here"/tests/scenarios/bad/*.yaml; do cp "$f" "$run_dir/corpus/bad_$(basename "$f")"; done
seeds=$(find "$run_dir/corpus" -type f | wc -l)

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# No allocation stacks (the caller's options still win): yaml-cpp has no frame pointers, so the
# fast unwinder records a garbage stack per allocation and ASan's stack store grows without bound
# (~2 kB per input, a false out-of-memory in a long run), at a third of the time. Running the
# saved input again without this option gives a finding's allocation and free stacks.
export ASAN_OPTIONS="malloc_context_size=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
# -max_len: the example scenarios are under 2 kB. -timeout: a valid scenario takes ~5 ms in
# this build; one over 2 s is a hang. -rss_limit_mb: the process stays near 500 MB (most of it
# ASan's 256 MB quarantine); more is a finding (a scenario that allocates without bound).
status=0
start=$SECONDS
"$build_dir/tests/fuzz/scenario_loader_fuzz" -max_total_time="$seconds" -max_len=4096 \
  -timeout=2 -rss_limit_mb=2048 -dict="$here/tests/fuzz/scenario.dict" \
  -artifact_prefix="$run_dir/findings/" -print_final_stats=1 "$run_dir/corpus" \
  2>"$run_dir/log.txt" || status=$?
elapsed=$((SECONDS - start))

stat() { sed -n "s/^stat::$1: *//p" "$run_dir/log.txt"; }
if [ "$status" -ne 0 ]; then
  # The finding: what the target or the sanitizer printed, the stack, the saved input.
  grep -a -v -E '^#[0-9]+\s+(NEW|REDUCE|pulse)' "$run_dir/log.txt" | tail -n 60
fi
echo "fuzz_loader: $(stat number_of_executed_units) inputs in ${elapsed} s" \
  "($(stat average_exec_per_sec) exec/s), corpus $seeds -> $(find "$run_dir/corpus" -type f | wc -l)" \
  "files, peak RSS $(stat peak_rss_mb) MB"
if [ "$status" -ne 0 ]; then
  echo "fuzz_loader: FINDING (exit $status): the input is in $run_dir/findings/;" \
    "reproduce with $build_dir/tests/fuzz/scenario_loader_fuzz FILE (log: $run_dir/log.txt)" >&2
  exit 1
fi
