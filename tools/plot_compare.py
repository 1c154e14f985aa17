#!/usr/bin/env python3
"""The figure of a pera comparison: two runs' errors overlaid, and their difference.

    plot_compare.py [--rows N] [--tolerance RAD] [--dpi DPI] -- OUT_DIR RUN_A RUN_B

Reads RUN_A/trajectory.csv and RUN_B/trajectory.csv (their first N rows: the rows `pera compare`
compared) and writes OUT_DIR/figures/compare_errors.png: a row per joint, on the left e_i of A
(solid) and of B (dashed), on the right |q_A,i - q_B,i| on a log scale with the tolerance
(dashed); a difference of exactly 0 has no point on a log scale, and a panel whose difference
is 0 throughout is linear and says so. Needs matplotlib (Debian's python3-matplotlib works with
/usr/bin/python3; pera compare finds a python that has it). The file is written to a temporary
name and renamed, like every file pera writes (figure_file.py).
"""

import argparse
import csv
import os
import sys
import warnings

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402
from figure_file import save_png  # noqa: E402  (next to this script)


def read_columns(path, rows):
    """t, and q and e per joint, of the first `rows` rows."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        n = 0
        while "q%d_rad" % (n + 1) in header:
            n += 1
        t_col = header.index("t_s")
        q_cols = [header.index("q%d_rad" % i) for i in range(1, n + 1)]
        e_cols = [header.index("e%d_rad" % i) for i in range(1, n + 1)]
        t, q, e = [], [[] for _ in range(n)], [[] for _ in range(n)]
        for k, row in enumerate(reader):
            if rows is not None and k >= rows:
                break
            t.append(float(row[t_col]))
            for j in range(n):
                q[j].append(float(row[q_cols[j]]))
                e[j].append(float(row[e_cols[j]]))
    return t, q, e


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("run_a")
    ap.add_argument("run_b")
    ap.add_argument("--rows", type=int, default=None, help="the rows compared")
    ap.add_argument("--tolerance", type=float, default=1e-9, help="rad")
    ap.add_argument("--dpi", type=int, default=100)
    args = ap.parse_args()
    # A run that stopped at its first row has one time: matplotlib widens the empty range itself.
    warnings.filterwarnings("ignore", message="Attempting to set identical")

    runs = []
    for run in (args.run_a, args.run_b):
        path = os.path.join(run, "trajectory.csv")
        try:
            runs.append(read_columns(path, args.rows))
        except (OSError, StopIteration, ValueError, IndexError) as err:
            sys.exit("plot_compare.py: cannot read %s: %s" % (path, err))
    (t, qa, ea), (_, qb, eb) = runs
    n = min(len(qa), len(qb))
    rows = min(len(t), len(runs[1][0]))
    if n == 0 or rows == 0:
        sys.exit("plot_compare.py: no joint columns or no rows to compare")
    t = t[:rows]
    out_dir = os.path.join(args.out_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    if os.path.islink(out_dir) or not os.path.isdir(out_dir):
        # Never written through: a symlinked subfolder could point anywhere (pera checks too).
        sys.exit("plot_compare.py: %s is a symlink or not a folder: nothing written through it"
                 % out_dir)

    fig, axes = plt.subplots(n, 2, sharex=True, squeeze=False,
                             figsize=(1200 / args.dpi, (250 * n + 120) / args.dpi), dpi=args.dpi)
    fig.suptitle("A: %s   B: %s" % (args.run_a, args.run_b), fontsize="medium")
    for j in range(n):
        left, right = axes[j]
        left.plot(t, ea[j][:rows], "-", color="C0", lw=1.2, label="A")
        left.plot(t, eb[j][:rows], "--", color="C3", lw=1.2, label="B")
        left.set_ylabel("$e_%d$ [rad]" % (j + 1))
        left.grid(True, alpha=0.3)
        left.legend(loc="upper right", fontsize="small")
        d = [abs(a - b) for a, b in zip(qa[j][:rows], qb[j][:rows])]
        right.plot(t, d, "-", color="C2", lw=1.0, label="$|q_A - q_B|$")
        right.axhline(args.tolerance, color="0.4", ls="--", lw=1.0, label="tolerance")
        if max(d) > 0.0:
            right.set_yscale("log", nonpositive="mask")
        else:
            right.text(0.5, 0.7, "q_A = q_B at every compared row", transform=right.transAxes,
                       ha="center", va="center")
        right.set_ylabel("$|q_{A,%d} - q_{B,%d}|$ [rad]" % (j + 1, j + 1))
        right.grid(True, which="both", alpha=0.3)
        right.legend(loc="upper right", fontsize="small")
    axes[0][0].set_title("tracking errors q - q_d", fontsize="small")
    axes[0][1].set_title("difference of the joint angles (dashed: %g rad)" % args.tolerance,
                         fontsize="small")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    save_png(fig, os.path.join(out_dir, "compare_errors.png"), args.dpi)
    plt.close(fig)


if __name__ == "__main__":
    main()
