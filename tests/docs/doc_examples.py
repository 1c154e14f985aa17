#!/usr/bin/env python3
"""Every example of the README and docs/ runs (issue: documented examples that cannot rot).

The fenced blocks marked sh, yaml or python are the examples; unmarked blocks are diagrams,
formulas and output excerpts, and other languages are file listings. Each example is run the
way a reader would, from a folder that looks like the repository (symlinks to configs/,
assets/, tools/, tests/, docs/, python/ and build/ pointing at this build), so that the paths
in the docs work as written:

  sh       the block as a bash script (set -e), after the block's setup commands (below)
  yaml     a sweep file (base + parameters): `pera sweep` checks every grid point, then runs
           run 0 only (--shard 0/N with N above the run count) so that a long sweep is tested
           in seconds, and that run must complete; a scenario fragment (top-level scenario sections only): merged into
           configs/paper_simulation.yaml and checked with `pera check`
  python   the file's python blocks in order, as one program (a later block continues an
           earlier one, as a reader types them), with the module of this build

A block that installs packages, starts services or runs longer than a minute is listed in
EXEMPT with the reason; an exemption whose block is gone fails the test, as does a new block
that is neither runnable nor exempt.

  doc_examples.py --source DIR --build DIR --pera PERA [--python-module DIR]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

# (file, the block's first line) -> why it is not run here.
EXEMPT = {
    ("README.md", "tools/bootstrap.sh && build/app/pera run configs/bullet_experiment.yaml"):
        "installs packages with apt-get and builds the project: .ci/run runs it on a fresh clone",
    ("README.md", "ctest --test-dir build --output-on-failure -j2"):
        "is the test suite itself (.ci/run runs it)",
    ("docs/benchmarks.md", "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release"):
        "builds the project (minutes)",
    ("docs/benchmarks.md", "build/tests/pera_bench                                   # all (about 30 s)"):
        "runs every benchmark: over a minute on a loaded machine, and a speed figure, not a check",
    ("docs/benchmarks.md", "build/tests/mujoco_yardstick              # timing, then the same-chain check"):
        "a timing yardstick, built only with the optional benchmarks",
    ("docs/benchmarks.md", "tools/bench_whole_run.sh [BUILD_DIR] [N]    # defaults: build 10"):
        "times ten whole runs (a benchmark, minutes)",
    ("docs/fuzzing.md", "tools/fuzz_loader.sh                                   # each target 30 s, as CI"):
        "builds a separate clang fuzzing tree and fuzzes for minutes: .ci/run runs it",
    ("docs/cpp_api.md", "cmake --install build --prefix /opt/pera"):
        "installs into /opt and builds the examples against it: install_examples "
        "(tests/consumer/install_test.sh examples) does exactly this in a scratch prefix",
    ("docs/install.md", "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release"):
        "builds and installs into /opt: the install tests (tests/consumer) do it into the build tree",
    ("docs/python.md", "/usr/bin/python3 -m venv --system-site-packages ~/venvs/pera   # sees Debian's numpy, pandas"):
        "makes a venv in the home folder and pip-installs into it: the python_venv_install test "
        "(python/tests/venv_install_test.sh) does exactly this in a temporary folder",
    ("docs/rendering.md", "build/app/pera render runs/paper_simulation                 # the snapshots the scenario asks for"):
        "renders 900-frame sequences and videos (minutes under the sanitizers): the render "
        "tests (tests/render/video_cli_test.cpp) cover each form",
    ("docs/sweep_scale_out.md", "tools/slurm_sweep.sh --tasks 16 my_sweep.yaml /shared/sweeps/my_sweep -- --partition=short --time=30"):
        "needs a Slurm cluster: tests/scale_out runs the script on a loopback cluster",
    ("docs/sweep_scale_out.md", "tools/parallel_sweep.sh --tasks 4 my_sweep.yaml out/my_sweep"):
        "needs GNU parallel and ssh hosts: tests/scale_out runs the script with local shards",
    ("docs/loop_analysis.md", "coupled_loop:"):
        "an excerpt of the summary.yaml a run writes, not an input (tests/scenario/"
        "coupled_loop_test.cpp checks those lines)",
    ("docs/torque_certificate.md", 'scenario: "paper_simulation"'):
        "an excerpt of a certificate file pera writes, with elisions ([...]), not an input",
}

# (file, the block's first line) -> shell commands run first (what the text before it did).
SETUP = {
    ("docs/rendering.md", "/usr/bin/python3 tools/plot_run.py runs/paper_simulation"):
        "build/app/pera run configs/paper_simulation.yaml --quiet --set output.figures=false "
        "--set output.snapshots.final=false",
}

EXAMPLE_LANGUAGES = ("sh", "yaml", "python")
TIMEOUT_S = 300  # a hang detector: the slowest example takes seconds (minutes under ASan)


def blocks(source):
    """(file, line, language, text) of every fenced block of the README and docs/."""
    files = ["README.md"] + sorted(
        os.path.join("docs", f) for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md"))
    out = []
    for f in files:
        text = open(os.path.join(source, f), encoding="utf-8").read()
        for m in re.finditer(r"^```(\w*)\n(.*?)^```", text, re.S | re.M):
            out.append((f, text[: m.start()].count("\n") + 1, m.group(1), m.group(2)))
    return out


def first_line(text):
    return text.splitlines()[0].rstrip() if text.strip() else ""


def make_mirror(source, build, where):
    os.makedirs(where)
    for name in ("configs", "assets", "tools", "tests", "docs", "python"):
        os.symlink(os.path.join(source, name), os.path.join(where, name))
    os.symlink(build, os.path.join(where, "build"))


def run(cmd, cwd, env, what):
    r = subprocess.run(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                       text=True, timeout=TIMEOUT_S)
    if r.returncode != 0:
        return "%s: exit %d\n--- stdout\n%s--- stderr\n%s" % (what, r.returncode, r.stdout[-3000:],
                                                            r.stderr[-3000:])
    return None


SCENARIO_SECTIONS = None


def scenario_sections(pera, env):
    """The top-level words of the scenario schema (pera check --keys), once."""
    global SCENARIO_SECTIONS
    if SCENARIO_SECTIONS is None:
        out = subprocess.run([pera, "check", "--keys"], env=env, capture_output=True, text=True,
                             check=True).stdout
        SCENARIO_SECTIONS = {line.split()[0].split(".")[0].split("[")[0]
                             for line in out.splitlines() if line and not line.startswith(" ")}
    return SCENARIO_SECTIONS


def yaml_example(f, line, text, mirror, pera, env):
    doc = yaml.safe_load(text)
    if not isinstance(doc, dict):
        return "%s:%d: a yaml block that is not a mapping" % (f, line)
    name = "%s_%d" % (f.replace("/", "_").replace(".md", ""), line)
    folder = os.path.join(mirror, "examples")  # beside configs/: "../configs/x.yaml" resolves
    os.makedirs(folder, exist_ok=True)
    if "base" in doc and "parameters" in doc:
        path = os.path.join(folder, name + ".yaml")
        open(path, "w", encoding="utf-8").write(text)
        out = os.path.join(mirror, "sweeps", name)
        err = run([pera, "sweep", path, "--quiet", "--shard", "0/100000000", "--out", out],
                  mirror, env, "%s:%d: pera sweep (run 0 only)" % (f, line))
        if err:
            return err
        # The exit code says the sweep ran; the example must also make a run that completes
        # (a draw outside a key's range is an invalid run, and exit 0 all the same).
        record = open(os.path.join(out, "records", "run_0000000.txt"), encoding="utf-8").read()
        if "\nstatus\tcompleted\n" not in record:
            return "%s:%d: the sweep's run 0 did not complete:\n%s" % (f, line, record[:2000])
        return None
    sections = scenario_sections(pera, env)
    unknown = [k for k in doc if k not in sections]
    if unknown:
        return "%s:%d: a yaml block that is neither a sweep file nor scenario sections (%s)" % (
            f, line, ", ".join(unknown))
    base = yaml.safe_load(open(os.path.join(mirror, "configs", "paper_simulation.yaml")))
    base.update(doc)
    path = os.path.join(mirror, "configs_" + name + ".yaml")
    # Written beside configs/, with the base's relative paths kept working.
    yaml.safe_dump(base, open(path, "w", encoding="utf-8"), sort_keys=False)
    shutil.move(path, os.path.join(folder, name + ".yaml"))
    return run([pera, "check", os.path.join(folder, name + ".yaml")], mirror, env,
               "%s:%d: pera check of the fragment merged into paper_simulation.yaml" % (f, line))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--pera", required=True)
    ap.add_argument("--python-module", default="")
    ap.add_argument("--python", default="/usr/bin/python3")
    args = ap.parse_args()

    mirror = tempfile.mkdtemp(prefix="pera_doc_examples_")
    work = os.path.join(mirror, "repo")
    make_mirror(os.path.abspath(args.source), os.path.abspath(args.build), work)
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    env.pop("DISPLAY", None)

    failures, ran, exempt_seen = [], 0, set()
    python_by_file = {}
    for f, line, lang, text in blocks(args.source):
        if lang not in EXAMPLE_LANGUAGES:
            continue
        key = (f, first_line(text))
        if key in EXEMPT:
            exempt_seen.add(key)
            print("exempt  %s:%d (%s)" % (f, line, EXEMPT[key]))
            continue
        if lang == "python":
            python_by_file.setdefault(f, []).append((line, text))
            continue
        if key in SETUP:
            err = run(["bash", "-e", "-c", SETUP[key]], work, env, "%s:%d: setup" % (f, line))
            if err:
                failures.append(err)
                continue
        if lang == "sh" and "build/python" in text and not args.python_module:
            # A command that imports the module of this build: the sanitizer build has none.
            print("not run %s:%d sh: this build has no python module" % (f, line))
            continue
        if lang == "sh":
            err = run(["bash", "-e", "-o", "pipefail", "-c", text], work, env, "%s:%d: sh" % (f, line))
        else:
            err = yaml_example(f, line, text, work, args.pera, env)
        ran += 1
        print("%s  %s:%d %s" % ("FAILED" if err else "ok    ", f, line, lang))
        if err:
            failures.append(err)

    # A synopsis block (every line a `pera ...` form, as the README's command list): each
    # command's --help exits 0 and names every option the synopsis shows for it.
    for f, line, lang, text in blocks(args.source):
        forms = [l.split("(")[0].strip() for l in text.splitlines() if l.strip()]
        if lang or not forms or not all(l.startswith("pera ") for l in forms):
            continue
        for form in forms:
            words = form.split()
            if words[1].startswith("-"):
                continue  # pera --help, ...: the top-level help
            command = words[1:3] if words[1:3] == ["sweep", "merge"] else words[1:2]
            help_run = subprocess.run([args.pera] + command + ["--help"], env=env,
                                      capture_output=True, text=True, timeout=TIMEOUT_S)
            options = set(re.findall(r"--[a-z][a-z-]*", form)) - {"--help"}
            missing = sorted(o for o in options if o not in help_run.stdout)
            ran += 1
            ok = help_run.returncode == 0 and not missing
            print("%s  %s:%d synopsis: %s" % ("ok    " if ok else "FAILED", f, line, form))
            if not ok:
                failures.append("%s:%d: `pera %s --help` (exit %d) does not name %s" % (
                    f, line, " ".join(command), help_run.returncode, ", ".join(missing)))

    for f, parts in python_by_file.items():
        lines = ", ".join(str(line) for line, _ in parts)
        if not args.python_module:
            # The sanitizer build has no module (a plain python3 cannot load ASan code); the
            # Release build runs these.
            print("not run %s:%s python: this build has no python module" % (f, lines))
            continue
        penv = dict(env, PYTHONPATH=args.python_module)
        err = run([args.python, "-c", "\n".join(text for _, text in parts)], work, penv,
                  "%s: python blocks at lines %s, as one program" % (f, lines))
        ran += 1
        print("%s  %s:%s python" % ("FAILED" if err else "ok    ", f, lines))
        if err:
            failures.append(err)

    for key in sorted(set(EXEMPT) - exempt_seen):
        failures.append("exempt block no longer in the docs (remove it from EXEMPT): %s: %s" % key)
    for key in sorted(set(SETUP) - {(f, first_line(t)) for f, _, _, t in blocks(args.source)}):
        failures.append("setup for a block no longer in the docs: %s: %s" % key)

    shutil.rmtree(mirror, ignore_errors=True)
    print("%d examples ran, %d exempt, %d failed" % (ran, len(exempt_seen), len(failures)))
    for f in failures:
        print("\n" + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
