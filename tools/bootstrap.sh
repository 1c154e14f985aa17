#!/usr/bin/env bash
# Installs the Debian packages the project needs (only the missing ones), then configures and
# builds into build/. Safe to run again: a second run installs nothing and rebuilds incrementally.
#
#   tools/bootstrap.sh            install + configure + build (Release)
#   BUILD_DIR=... tools/bootstrap.sh   build elsewhere
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-"$here/build"}

# One package a line, with what needs it. The Bullet and MuJoCo, rendering and plotting packages
# are for the physics plants, the off-screen renderer and the figures.
packages=(
  build-essential cmake pkg-config git  # toolchain
  libeigen3-dev                         # controller: linear algebra, AutoDiff
  libyaml-cpp-dev                       # app: scenario files
  libnlopt-cxx-dev                      # app: pera tune (COBYLA)
  libgtest-dev googletest               # tests
  libbenchmark-dev                      # benchmarks
  libbullet-dev                         # plant: Bullet multibody (double precision build)
  libmujoco-dev                         # plant: MuJoCo 2.2.2, the second engine (docs/engines.md)
  libassimp-dev liburdfdom-dev          # plant: robot description, meshes
  libosmesa6-dev libpng-dev             # app: off-screen rendering, PNG output
  libavcodec-dev libavformat-dev libswscale-dev  # app: MP4 videos (H.264 through libx264)
  libfreetype-dev fonts-dejavu-core     # app: text in snapshots
  python3-matplotlib                    # tools: figures
  pybind11-dev python3-dev              # python/: the module pera
  python3-numpy                         # python/: its arrays
  python3-pytest python3-yaml           # python/: its tests
  python3-pandas                        # python/: run.to_pandas(), the sweep's table
  python3-venv python3-setuptools python3-wheel python3-pip  # python/: pip install . (docs/python.md)
  clang-format                          # formatting check
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "bootstrap: all packages present"
fi

cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
cmake --build "$build_dir" --parallel "$(nproc)"
