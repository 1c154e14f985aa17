#!/usr/bin/env python3
"""The figures show the data they are made of (issue: plots that read well).

1. A run whose errors are of the order of 1e-6 to 1e-5 rad on two joints (the paper's
   simulation started on its trajectory): each joint's error panel is scaled to that joint's
   largest |e|, read here from trajectory.csv (not from the plotting script): the half-height
   is between 1x and 1.5x of it, so the data fill at least two thirds of the panel; the
   0.05 rad band is drawn only on a panel it falls in; the log panel spans the data. With metrics.error_threshold set in range, the band is
   drawn.
2. A sweep over a vector and a scalar parameter: one figure per parameter and headline metric
   (a panel per joint), each coloured by the other parameter.

  figure_axes_test.py --pera PERA --source DIR [--python PYTHON]
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile


def fail(message):
    print("FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL, **kw)
    if r.returncode != 0:
        fail("%s: exit %d\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
    return r.stdout


def axes_report(python, source, run_dir):
    out = run([python, os.path.join(source, "tools/plot_run.py"), run_dir, "--report-axes"])
    panels = {}
    for line in out.splitlines():
        m = re.match(r"errors.png (\S+): ylim (\S+) (\S+) band (yes|no)", line)
        if m:
            panels[m.group(1)] = (float(m.group(2)), float(m.group(3)), m.group(4) == "yes")
    return panels


def largest_errors(run_dir):
    with open(os.path.join(run_dir, "trajectory.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    n = sum(1 for k in rows[0] if re.fullmatch(r"e\d+_rad", k))
    return [max(abs(float(r["e%d_rad" % i])) for r in rows) for i in range(1, n + 1)], rows


def check_run_figures(args, work):
    base = [args.pera, "run", os.path.join(args.source, "configs/paper_simulation.yaml"),
            "--quiet", "--set", "duration=5", "--set", "metrics.settle_time=0",
            "--set", "initial_state={q_offset_from_desired: [0, 0, 0], q_dot: [0, 0, 0]}",
            "--set", "output.figures=false", "--set", "output.snapshots.final=false"]
    small = os.path.join(work, "small_errors")
    run(base + ["--out", small])
    largest, rows = largest_errors(small)
    # Joints 1 and 3 stay within about 1e-6 and 3e-5 rad (joint 2 starts 0.03 rad behind: the
    # circle's first velocity is not the arm's): the case where +-0.05 rad axes show nothing.
    if not (min(largest) < 1e-4):
        fail("no joint's errors are small (%r): the test shows nothing" % largest)
    panels = axes_report(args.python, args.source, small)
    for i, e in enumerate(largest, start=1):
        lo, hi, band = panels["e%d" % i]
        # 1x: the data fit; 1.5x: they fill two thirds (the script leaves 10 % headroom).
        if not (abs(lo + hi) < 1e-15 and e <= hi <= 1.5 * e):
            fail("joint %d: largest |e| %.3g rad on axes %r..%r" % (i, e, lo, hi))
        if band != (0.05 <= hi):
            fail("joint %d: the 0.05 rad band %s on +-%.3g rad axes" % (
                i, "drawn" if band else "not drawn", hi))
    lo, hi, _ = panels["|e|"]
    smallest = min(abs(float(r["e%d_rad" % i])) for r in rows for i in range(1, len(largest) + 1)
                   if float(r["e%d_rad" % i]) != 0.0)
    if not (lo <= smallest and hi >= max(largest)):
        fail("the log panel %r..%r does not span the data %.3g..%.3g" % (lo, hi, smallest,
                                                                         max(largest)))
    # A symlink planted where a figure's temporary file once went: never written through (the
    # figures go to fresh exclusive names), and nothing is left behind.
    victim = os.path.join(work, "victim")
    with open(victim, "w") as f:
        f.write("precious")
    os.symlink(victim, os.path.join(small, "figures", "errors.png.tmp"))
    axes_report(args.python, args.source, small)
    if open(victim).read() != "precious":
        fail("a figure was written through a symlink in figures/")
    left = [f for f in os.listdir(os.path.join(small, "figures")) if f.startswith(".pera-tmp.")]
    if left:
        fail("temporary files left in figures/: %s" % left)
    # A threshold inside the data's range: drawn, where it is.
    threshold = 0.5 * max(largest)
    banded = os.path.join(work, "threshold_in_range")
    run(base + ["--out", banded, "--set", "metrics.error_threshold=%r" % threshold])
    panels = axes_report(args.python, args.source, banded)
    joint = largest.index(max(largest)) + 1
    if not panels["e%d" % joint][2]:
        fail("joint %d: a threshold of %.3g rad inside +-%.3g rad is not drawn" % (
            joint, threshold, panels["e%d" % joint][1]))
    print("run figures: largest |e| %s rad, panels %s" % (
        ["%.3g" % e for e in largest], {k: "%.3g" % v[1] for k, v in panels.items()}))


def check_sweep_figures(args, work):
    folder = os.path.join(work, "sweep")
    run([args.pera, "sweep", os.path.join(args.source, "tests/sweeps/paper_grid.yaml"), "--quiet",
         "--out", folder])
    out = run([args.python, os.path.join(args.source, "tools/plot_sweep.py"), folder, "--report"])
    lines = sorted(out.splitlines())
    want = sorted([
        "torque.max_command_to_limit_vs_controller.alpha.png: 3 panels, x controller.alpha, "
        "colour plant.parameters.I3 (6 values)",
        "torque.max_command_to_limit_vs_plant.parameters.I3.png: 3 panels, x "
        "plant.parameters.I3, colour controller.alpha (2 values)",
        "tracking_error.max_abs_after_settle_rad_vs_controller.alpha.png: 3 panels, x "
        "controller.alpha, colour plant.parameters.I3 (6 values)",
        "tracking_error.max_abs_after_settle_rad_vs_plant.parameters.I3.png: 3 panels, x "
        "plant.parameters.I3, colour controller.alpha (2 values)",
    ])
    if lines != want:
        fail("the sweep's figures:\n  %s\nnot\n  %s" % ("\n  ".join(lines), "\n  ".join(want)))
    pngs = sorted(f for f in os.listdir(os.path.join(folder, "plots")) if f.endswith(".png"))
    if len(pngs) != 5:  # the four above and the histogram, not one a vector entry and joint
        fail("plots/ holds %d figures: %s" % (len(pngs), pngs))
    print("sweep figures: %d" % len(pngs))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pera", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--python", default="/usr/bin/python3")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="pera_figure_axes_")
    try:
        check_run_figures(args, work)
        check_sweep_figures(args, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
