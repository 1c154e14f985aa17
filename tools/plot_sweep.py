#!/usr/bin/env python3
"""Plots of a pera sweep folder.

    plot_sweep.py SWEEP_DIR

Reads SWEEP_DIR/runs.csv and writes into SWEEP_DIR/plots/:
  - <metric>_vs_<parameter>.png for each headline metric (the max |error| after settle and the
    largest command to limit ratio, per joint) against each numeric parameter (a vector
    parameter gets one plot per entry), failed runs left out;
  - error_histogram.png: the histogram of each run's max |error| after settle over the joints,
    with the 0.05 rad bound.
Needs matplotlib (Debian's python3-matplotlib works with /usr/bin/python3). Each file is written
to a temporary name and renamed.
"""

import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402

ERROR_BOUND_RAD = 0.05
HEADLINES = ("tracking_error.max_abs_after_settle_rad", "torque.max_command_to_limit")


def numbers(text):
    """The numbers of a parameter value: '3' -> [3.0], '[1, 2]' -> [1.0, 2.0], else None."""
    t = text.strip()
    if t.startswith("[") and t.endswith("]"):
        t = t[1:-1]
    try:
        return [float(x) for x in t.split(",")] if t else None
    except ValueError:
        return None


def save(fig, path):
    tmp = path + ".tmp"
    fig.savefig(tmp, dpi=100, format="png", metadata={"Software": None})
    plt.close(fig)
    os.replace(tmp, path)


def safe(name):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    with open(os.path.join(folder, "runs.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader]
    status = header.index("status")
    params = header[1:status]
    ok = [r for r in rows if r[status] == "completed"]
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    if os.path.islink(out) or not os.path.isdir(out):
        # Never written through: a symlinked subfolder could point anywhere (pera checks too).
        sys.exit(f"plot_sweep.py: {out} is a symlink or not a folder: nothing written through it")

    metric_cols = [i for i, h in enumerate(header) if h.split("[")[0] in HEADLINES]
    for p, name in enumerate(params, start=1):
        values = [numbers(r[p]) for r in ok]
        if not values or any(v is None for v in values) or len({len(v) for v in values}) != 1:
            continue  # a word or a mapping: no axis to plot it on
        for entry in range(len(values[0])):
            xs = [v[entry] for v in values]
            if len(set(xs)) < 2:
                continue
            label = name if len(values[0]) == 1 else "%s[%d]" % (name, entry)
            for m in metric_cols:
                ys = [float(r[m]) if r[m] not in ("", "null") else math.nan for r in ok]
                fig, ax = plt.subplots(figsize=(6.4, 4.0))
                ax.plot(xs, ys, "o", markersize=3)
                if all(x > 0 for x in xs) and max(xs) / min(xs) > 20:
                    ax.set_xscale("log")
                if header[m].startswith("tracking_error"):
                    ax.axhline(ERROR_BOUND_RAD, color="grey", linestyle="--", linewidth=1)
                ax.set_xlabel(label)
                ax.set_ylabel(header[m])
                ax.grid(True, alpha=0.3)
                fig.tight_layout()
                save(fig, os.path.join(out, "%s_vs_%s.png" % (safe(header[m]), safe(label))))

    errors = []
    for r in ok:
        js = [float(r[i]) for i, h in enumerate(header)
              if h.startswith("tracking_error.max_abs_after_settle_rad[") and r[i] not in ("", "null")]
        if js:
            errors.append(max(js))
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    if errors:
        ax.hist(errors, bins=min(50, max(5, len(errors) // 5)))
    ax.axvline(ERROR_BOUND_RAD, color="grey", linestyle="--", linewidth=1, label="0.05 rad")
    ax.set_xlabel("max |error| after settle over the joints [rad]")
    ax.set_ylabel("runs")
    ax.set_title("%d of %d runs completed" % (len(ok), len(rows)))
    ax.legend()
    fig.tight_layout()
    save(fig, os.path.join(out, "error_histogram.png"))


if __name__ == "__main__":
    main()
