"""`pip install .` of the Python package pera (docs/python.md): setuptools with a build_ext that
runs CMake for the extension's target (pera_python) alone, and a build_py that puts the data the
module reads (the PERA's URDF and meshes, the example scenarios) inside the package, in
pera/share/pera, where the module looks first (common/src/resource_paths.cpp).

PERA_BUILD_DIR=<a configured CMake build folder>: build the target there (with its ccache and
objects: seconds when it is up to date) instead of configuring a fresh one in build-pip/cmake
(minutes). CMAKE_ARGS: more -D options for a fresh one; CMAKE_BUILD_PARALLEL_LEVEL: its jobs.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
# setuptools' scratch folder: beside a given build folder, else build-pip/ (git ignores
# /build*/), never the CMake folder build/ itself.
SCRATCH = (Path(os.environ["PERA_BUILD_DIR"]).resolve() / "pip"
           if os.environ.get("PERA_BUILD_DIR") else ROOT / "build-pip")
SCRATCH.mkdir(parents=True, exist_ok=True)


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(\w+ VERSION ([0-9.]+)", text).group(1)


def cmake_build_dir():
    given = os.environ.get("PERA_BUILD_DIR")
    if given:
        build = Path(given).resolve()
        if not (build / "CMakeCache.txt").is_file():
            sys.exit(f"PERA_BUILD_DIR={given}: not a configured CMake build folder")
        return build
    build = SCRATCH / "cmake"
    if not (build / "CMakeCache.txt").is_file():
        args = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                "-DPERA_BUILD_PYTHON=ON", "-DPERA_BUILD_TESTS=OFF", "-DPERA_BUILD_BENCHMARKS=OFF",
                f"-DPython3_EXECUTABLE={os.path.realpath(sys.executable)}"]
        if shutil.which("ninja"):
            args += ["-G", "Ninja"]
        if shutil.which("ccache"):
            args += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
        args += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.run(args, check=True)
    return build


class CMakeBuildExt(build_ext):
    """Builds pera._pera with the project's CMake and copies it where setuptools wants it."""

    def build_extension(self, ext):
        build = cmake_build_dir()
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build), "--target", "pera_python", "-j", jobs],
                       check=True)
        built = build / "python" / "pera" / ("_pera" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            sys.exit(f"{built}: not built (a build folder for another Python?)")
        dest = Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, dest)


class BuildPyWithData(build_py):
    """The package's Python files, and the data it reads in pera/share/pera."""

    def run(self):
        super().run()
        share = Path(self.build_lib) / "pera" / "share" / "pera"
        for folder in ("assets/pera", "configs"):
            dest = share / folder
            if dest.exists():
                shutil.rmtree(dest)
            shutil.copytree(ROOT / folder, dest)


setup(
    version=project_version(),
    packages=["pera"],
    package_dir={"pera": "python/pera"},
    package_data={"pera": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("pera._pera", sources=[])],
    cmdclass={"build_ext": CMakeBuildExt, "build_py": BuildPyWithData},
    options={"build": {"build_base": str(SCRATCH / "setuptools")},
             "egg_info": {"egg_base": str(SCRATCH)}},
    zip_safe=False,
)
