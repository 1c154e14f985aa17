#!/usr/bin/env python3
"""The convergence of a pera tune folder.

    plot_tune.py TUNE_DIR

Reads TUNE_DIR/history.csv and writes TUNE_DIR/history.png: each evaluation's objective (the
worst case over the nominal run and the variations; infeasible evaluations grey) and the best
feasible one so far. Needs matplotlib (Debian's python3-matplotlib with /usr/bin/python3).
"""

import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402
from figure_file import save_png  # noqa: E402  (next to this script)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    with open(os.path.join(folder, "history.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    n = [int(r["evaluation"]) for r in rows]
    # An evaluation with a failed run has no objective (an empty cell): not plotted.
    y = [float(r["objective"]) if r["objective"] else float("nan") for r in rows]
    ok = [r["feasible"] == "1" for r in rows]
    best, b = [], float("inf")
    for v, good in zip(y, ok):
        if good:
            b = min(b, v)
        best.append(b if b < float("inf") else float("nan"))
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    ax.semilogy([i for i, g in zip(n, ok) if g], [v for v, g in zip(y, ok) if g], "o",
                markersize=3, label="feasible evaluation")
    ax.semilogy([i for i, g in zip(n, ok) if not g], [v for v, g in zip(y, ok) if not g], "o",
                color="0.7", markersize=3, label="infeasible (clamps, certificate or failure)")
    ax.semilogy(n, best, "-", color="C3", label="best feasible so far")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective, worst case over the runs [rad]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    save_png(fig, os.path.join(folder, "history.png"), 100)
    plt.close(fig)


if __name__ == "__main__":
    main()
