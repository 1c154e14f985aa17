#!/usr/bin/env bash
# The installed package, as ctest runs it (tests/CMakeLists.txt):
#   install_test.sh install  BUILD_DIR PREFIX
#       a fresh `cmake --install BUILD_DIR --prefix PREFIX`, and the files the layout promises
#   install_test.sh consumer PREFIX CONSUMER_SRC CXX [SANITIZE]
#       configure tests/consumer against PREFIX alone, with the lookups of everything a
#       control-computer consumer (model, planning, control) must not need disabled; build it,
#       run its closed loop, and check its link line and loaded libraries. Exits 77 (skipped) when SANITIZE is ON:
#       the sanitizer flags and runtime are not passed to an outside project.
#   install_test.sh plant_consumer PREFIX CONSUMER_SRC CXX [SANITIZE]
#       the same for tests/consumer/plant (COMPONENTS plant: the static libraries' private
#       dependencies, MuJoCo's included, found by the package), run on the installed PERA's URDF
#   install_test.sh examples PREFIX EXAMPLES_SRC CXX [SANITIZE]
#       examples/own_simulator (docs/cpp_api.md: COMPONENTS scenario io) against PREFIX: the
#       installed scenario's controller in its own RK4 loop and in a MuJoCo loop of its own must
#       track within 0.05 rad after the settle time, and a run folder of the installed pera must
#       read back with the summary's figure
#   install_test.sh command  PREFIX
#       the installed pera, run from a folder outside any source tree, finds its data
#   install_test.sh python   PREFIX PYTHON SITE_DIR
#       the installed Python module (PREFIX/SITE_DIR/pera.*.so), imported by PYTHON from a
#       folder outside any source tree, runs a scenario and finds the installed data
set -euo pipefail

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# A scratch folder outside the source and build trees: resolve_urdf() searches a scenario's
# parent folders, and the source tree's assets/ must not be what a run finds.
scratch() {
  local dir
  dir=$(mktemp -d "${TMPDIR:-/tmp}/pera_install_test.XXXXXX")
  for d in "$dir" $(cd "$dir" && while [ "$PWD" != / ]; do cd ..; echo "$PWD"; done); do
    [ ! -e "$d/assets/pera/pera.urdf" ] || fail "$d/assets/pera/pera.urdf is above $dir"
  done
  echo "$dir"
}

mode=${1:?mode}
shift
case "$mode" in
install)
  build=${1:?build dir} prefix=${2:?prefix}
  rm -rf "$prefix"
  cmake --install "$build" --prefix "$prefix" >/dev/null
  for f in bin/pera lib/cmake/pera/peraConfig.cmake lib/cmake/pera/peraConfigVersion.cmake \
    include/pera/model/equations_of_motion.hpp include/pera/control/passivity_controller.hpp \
    include/pera/common/bounded_file.hpp include/pera/planning/trajectory.hpp \
    include/pera/analysis/torque_certificate.hpp \
    include/pera/urdf/robot_description.hpp include/pera/plant/model_plant.hpp \
    share/pera/assets/pera/pera.urdf share/pera/tools/plot_run.py \
    share/pera/tools/slurm_sweep.sh share/pera/tools/parallel_sweep.sh \
    share/pera/configs/paper_simulation.yaml; do
    [ -f "$prefix/$f" ] || fail "not installed: $f"
  done
  # Nothing private leaks: every header installed includes (in quotes) installed headers only.
  headers=$(mktemp)
  find "$prefix/include" -name '*.hpp' | sort >"$headers"
  while read -r header; do
    for inc in $(sed -n 's/^#include "\(.*\)".*/\1/p' "$header"); do
      [ -f "$prefix/include/$inc" ] || [ -f "$(dirname "$header")/$inc" ] ||
        fail "${header#"$prefix"/} includes $inc, which is not installed"
    done
  done <"$headers"
  rm -f "$headers"
  echo "installed into $prefix"
  ;;

consumer | plant_consumer)
  prefix=${1:?prefix} src=${2:?consumer source} cxx=${3:?compiler} sanitize=${4:-OFF}
  case "$sanitize" in ON | on | TRUE | true | 1)
    echo "skipped: sanitizer build (flags not passed to the outside project)"
    exit 77
    ;;
  esac
  work=$(scratch)
  trap 'rm -rf "$work"' EXIT
  if [ "$mode" = plant_consumer ]; then
    env -u CMAKE_PREFIX_PATH cmake -S "$src" -B "$work/build" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/configure.log" 2>&1 ||
      { cat "$work/configure.log"; fail "the plant consumer does not configure"; }
    cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
    "$work/build/pera_plant_consumer" "$prefix/share/pera/assets/pera/pera.urdf" ||
      fail "the plant consumer's run"
    exit 0
  fi
  # Only the prefix is searched; pkg-config (urdfdom, Bullet), assimp and yaml-cpp cannot be
  # found at all, so a package that needs them for model, planning and control fails to
  # configure.
  env -u CMAKE_PREFIX_PATH -u PKG_CONFIG_PATH cmake -S "$src" -B "$work/build" \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_Bullet=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON >"$work/configure.log" 2>&1 ||
    { cat "$work/configure.log"; fail "the consumer does not configure"; }
  cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
  link="$work/build/CMakeFiles/pera_consumer.dir/link.txt"
  if grep -Eio 'bullet|libmujoco|-lmujoco|yaml|assimp|urdfdom|pera_urdf|pera_plant|pera_analysis|pera_app' "$link"; then
    fail "the consumer's link line has more than pera_model, pera_planning and pera_control:" \
      "$(cat "$link")"
  fi
  if ldd "$work/build/pera_consumer" | grep -Ei 'bullet|libmujoco|yaml|assimp|urdf'; then
    fail "the consumer loads a library it does not use"
  fi
  "$work/build/pera_consumer" || fail "the consumer's closed loop"
  ;;

examples)
  prefix=${1:?prefix} src=${2:?examples source} cxx=${3:?compiler} sanitize=${4:-OFF}
  case "$sanitize" in ON | on | TRUE | true | 1)
    echo "skipped: sanitizer build (flags not passed to the outside project)"
    exit 77
    ;;
  esac
  work=$(scratch)
  trap 'rm -rf "$work"' EXIT
  env -u CMAKE_PREFIX_PATH cmake -S "$src" -B "$work/build" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/configure.log" 2>&1 ||
    { cat "$work/configure.log"; fail "the examples do not configure"; }
  cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
  configs="$prefix/share/pera/configs"
  # The error after the settle time, below the bound (0.05 rad: docs/cpp_api.md has the
  # measured values, about a tenth of it).
  check_error() {
    local what=$1 output=$2 error
    echo "$what: $output"
    error=$(sed -n 's/^max_error_after_settle_rad: \([^ ]*\).*/\1/p' <<<"$output")
    [ -n "$error" ] || fail "$what printed no max_error_after_settle_rad"
    awk -v e="$error" 'BEGIN { exit !(e == e + 0 && e < 0.05) }' ||
      fail "$what: max |q - q_d| after settle $error rad, not below 0.05 rad"
  }
  # A bad override is the loader's one-line error naming the key, exit 1.
  if "$work/build/own_loop" "$configs/paper_simulation.yaml" controller.alpha=[1,2] \
    >/dev/null 2>"$work/bad.err"; then
    fail "own_loop ran a scenario with a 2-entry alpha on a 3-joint arm"
  fi
  [ "$(wc -l <"$work/bad.err")" -eq 1 ] && grep -q 'controller.alpha' "$work/bad.err" ||
    fail "own_loop's error is not one line naming controller.alpha: $(cat "$work/bad.err")"
  short=(duration=15 metrics.settle_time=5)
  out=$("$work/build/own_loop" "$configs/paper_simulation.yaml" "${short[@]}") || fail "own_loop"
  check_error own_loop "$out"
  # The bench's model plant beside it: the same equations, RK4 at another step.
  diff=$(sed -n 's/^max_difference_to_bench_plant_rad: //p' <<<"$out")
  awk -v d="$diff" 'BEGIN { exit !(d == d + 0 && d < 1e-6) }' ||
    fail "own_loop: its RK4 and the bench's model plant differ by $diff rad"
  out=$("$work/build/mujoco_loop" "$configs/bullet_urdf_model.yaml" "${short[@]}") ||
    fail "mujoco_loop"
  check_error mujoco_loop "$out"
  grep -q '^robot: pera, MuJoCo ' <<<"$out" || fail "mujoco_loop: not the PERA's URDF in MuJoCo"
  # The bench's MuJoCo plant on the same scenario, a second method (its own URDF preparation,
  # RK4 at 1 ms where the loop steps 0.1 ms): the same largest error to 1e-6 rad (measured
  # 0.0188923 rad in both).
  own=$(sed -n 's/^max_error_after_settle_rad: //p' <<<"$out")
  (cd "$work" && "$prefix/bin/pera" run "$configs/bullet_urdf_model.yaml" --out mujoco \
    --set plant.type=mujoco --set duration=15 --set metrics.settle_time=5 \
    --set output.snapshots.final=false --set output.figures=false --quiet) ||
    fail "pera run on the bench's MuJoCo plant"
  bench=$(sed -n 's/^  max_abs_after_settle_rad: \[\(.*\)\]/\1/p' "$work/mujoco/summary.yaml" |
    tr ',' '\n' | sort -g | tail -1)
  awk -v a="$own" -v b="$bench" 'BEGIN { d = a - b; exit !(d < 1e-6 && d > -1e-6) }' ||
    fail "mujoco_loop: $own rad, the bench's MuJoCo plant $bench rad"
  # A run folder of the installed pera, read back: its joints, and the summary's figure equal
  # to the one computed from its rows.
  (cd "$work" && "$prefix/bin/pera" run "$configs/paper_simulation.yaml" --out run \
    --set duration=2 --set metrics.settle_time=1 --set output.snapshots.final=false \
    --set output.figures=false --quiet) || fail "pera run"
  out=$("$work/build/read_run" "$work/run") || fail "read_run"
  echo "read_run: $out"
  grep -q '^joints: shoulder_pitch shoulder_yaw elbow_pitch$' <<<"$out" ||
    fail "read_run: not the PERA's joints"
  read -r rows summary < <(sed -n 's/^max_error_after_settle_rad: \(.*\) (rows) \(.*\) (summary)/\1 \2/p' <<<"$out")
  [ -n "$rows" ] && [ "$rows" = "$summary" ] ||
    fail "read_run: the rows give $rows rad, the summary ${summary:-nothing}"
  ;;

command)
  prefix=${1:?prefix}
  work=$(scratch)
  trap 'rm -rf "$work"' EXIT
  cd "$work"
  quiet_run=(--set output.snapshots.final=false --set output.figures=false --quiet)
  "$prefix/bin/pera" run "$prefix/share/pera/configs/paper_simulation.yaml" --out paper \
    "${quiet_run[@]}" || fail "pera run paper_simulation.yaml"
  grep -q '^status: completed' paper/summary.yaml || fail "paper_simulation did not complete"

  # A Bullet scenario without plant.urdf takes the PERA's: the installed one.
  sed '/^  urdf: /d' "$prefix/share/pera/configs/bullet_paper_model.yaml" >bullet.yaml
  ! grep -q 'urdf:' bullet.yaml || fail "bullet.yaml still names a URDF"
  "$prefix/bin/pera" run bullet.yaml --out bullet --set duration=0.5 \
    --set metrics.settle_time=0.1 "${quiet_run[@]}" || fail "pera run bullet.yaml"
  grep -q '^status: completed' bullet/summary.yaml || fail "the Bullet run did not complete"

  # The lookup is relative to the binary: a moved copy still finds its data, and finds nothing
  # once its URDF is gone (so it was never the source tree's that was read).
  cp -a "$prefix" moved
  moved/bin/pera check bullet.yaml >/dev/null || fail "a moved install does not find its URDF"
  rm moved/share/pera/assets/pera/pera.urdf
  if moved/bin/pera check bullet.yaml >/dev/null 2>&1; then
    fail "pera found a URDF that is not the installed one"
  fi
  echo "the installed pera ran from $work with its own data"
  ;;

python)
  prefix=${1:?prefix} python=${2:?python} site=${3:?site dir}
  ls "$prefix/$site"/pera/_pera.cpython-*.so >/dev/null 2>&1 ||
    fail "not installed: $site/pera/_pera.*.so"
  for f in __init__.py __init__.pyi py.typed; do
    [ -f "$prefix/$site/pera/$f" ] || fail "not installed: $site/pera/$f"
  done
  work=$(scratch)
  trap 'rm -rf "$work"' EXIT
  cd "$work"
  sed '/^  urdf: /d' "$prefix/share/pera/configs/bullet_paper_model.yaml" >bullet.yaml
  cat >check.py <<'PY'
import os, sys
import pera
prefix = os.path.realpath(sys.argv[1])
assert os.path.realpath(pera.__file__).startswith(prefix + os.sep), pera.__file__
run = pera.run(pera.load_scenario(os.path.join(prefix, "share/pera/configs/paper_simulation.yaml"),
                                  {"duration": 1, "metrics.settle_time": 0.5}))
assert run.status == "completed" and run.summary["ticks"] == 1001, run.summary
# bullet.yaml names no URDF: the module takes the PERA's from share/pera beside it.
bullet = pera.run(pera.load_scenario("bullet.yaml", {"duration": 0.2, "metrics.settle_time": 0.1}))
assert bullet.status == "completed", bullet.summary
print("the installed module ran from", os.getcwd())
PY
  PYTHONPATH="$prefix/$site" "$python" check.py "$prefix" || fail "the installed module"
  # A moved copy finds its own data, and nothing once its URDF is gone (so the URDF read was the
  # installed one, not the source tree's).
  cp -a "$prefix" moved
  rm moved/share/pera/assets/pera/pera.urdf
  if PYTHONPATH="moved/$site" "$python" -c 'import pera; pera.load_scenario("bullet.yaml")' \
    2>moved.err; then
    fail "the module found a URDF that is not the installed one"
  fi
  grep -q "ValueError: bullet.yaml:.*plant.urdf: URDF file .* not found" moved.err ||
    fail "the moved module failed for another reason: $(cat moved.err)"
  ;;

*) fail "unknown mode $mode" ;;
esac
