#!/usr/bin/env bash
# The package installed the Python way (docs/python.md): a fresh venv that sees the system's
# packages (numpy, pandas, pytest, setuptools), `pip install --no-build-isolation --no-index .`
# in the source tree (setup.py building the extension in BUILD_DIR, given as PERA_BUILD_DIR: an
# up-to-date target costs seconds, not a fresh CMake build's minutes), then, from a folder outside
# both trees and with no PYTHONPATH, the library API's tests on the installed package and a check
# that it reads the data it carries.
#
#   venv_install_test.sh PYTHON SOURCE_DIR BUILD_DIR
set -euo pipefail

python=$1
source=$(cd "$2" && pwd)
build=$(cd "$3" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "venv_install_test: $*" >&2
  exit 1
}

"$python" -m venv --system-site-packages "$work/venv" || fail "python3 -m venv"
venv_python=$work/venv/bin/python
(cd "$source" && PERA_BUILD_DIR="$build" CMAKE_BUILD_PARALLEL_LEVEL=2 PIP_DISABLE_PIP_VERSION_CHECK=1 \
  "$work/venv/bin/pip" install --no-build-isolation --no-index . >"$work/pip.log" 2>&1) ||
  { cat "$work/pip.log" >&2; fail "pip install failed (its output above)"; }

mkdir "$work/elsewhere"
cd "$work/elsewhere"
unset PYTHONPATH
export PYTHONDONTWRITEBYTECODE=1 PERA_SOURCE_DIR="$source"

# The installed package, not the source's or the build folder's.
package=$("$venv_python" -c 'import os, pera; print(os.path.dirname(pera.__file__))')
case "$package" in
  "$work/venv/"*) ;;
  *) fail "import pera found $package, not the venv's package" ;;
esac
[ -f "$package/share/pera/assets/pera/pera.urdf" ] || fail "the package carries no pera.urdf"

"$venv_python" -m pytest -q -p no:cacheprovider "$source/python/tests/test_library_api.py" ||
  fail "the library API's tests on the installed package"

# A scenario that names no URDF loads the package's pera.urdf: without it, no longer.
check='import pera
pera.load_scenario_mapping({"duration": 0.01, "plant": {"type": "bullet", "model": "urdf"},
    "controller": {"type": "saturated", "model": "urdf", "gains": "auto"},
    "trajectory": {"type": "hold", "q": [0, 0, 0.5]}, "initial_state": {"q": [0, 0, 0.5]}})'
"$venv_python" -c "$check" || fail "a scenario naming no URDF did not find the package's"
rm "$package/share/pera/assets/pera/pera.urdf"
if "$venv_python" -c "$check" 2>"$work/err.txt"; then
  fail "the package's URDF was removed, yet the scenario still loaded one"
fi
grep -q "not found" "$work/err.txt" || { cat "$work/err.txt" >&2; fail "unexpected error"; }
echo "venv_install_test: ok ($package)"
