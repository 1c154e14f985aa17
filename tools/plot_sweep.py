#!/usr/bin/env python3
"""Plots of a pera sweep folder.

    plot_sweep.py SWEEP_DIR [--report]

Reads SWEEP_DIR/runs.csv and writes into SWEEP_DIR/plots/:
  - <metric>_vs_<parameter>.png for each headline metric (the max |error| after settle and the
    largest command to limit ratio) against each numeric parameter that varies: one figure, a
    panel per joint (joint j against entry j of a vector parameter with one entry per joint),
    the points coloured by the other parameter (a colour a value for a grid of up to 8
    values, a colour scale for more); runs that did not complete left out;
  - error_histogram.png: the histogram of each run's max |error| after settle over the joints,
    with the sweep's pass bound (summary.yaml's error_threshold_rad, 0.05 rad by default).
--report prints what each figure shows (the tests read it).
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
from figure_file import first_match, save_png  # noqa: E402  (next to this script)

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
    save_png(fig, path, 100)
    plt.close(fig)


def safe(name):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_")


def error_threshold(folder):
    """The sweep's pass bound, as its summary.yaml says (error_threshold_rad), else 0.05."""
    return first_match(os.path.join(folder, "summary.yaml"), r"error_threshold_rad:\s*([^\s#]+)",
                       float, ERROR_BOUND_RAD)


def cell(text):
    return float(text) if text not in ("", "null", "~") else math.nan


def parameter_figure(header, rows, name, values, headline, cols, colour_by, colour_values, bound):
    """One figure for a parameter and a headline metric: a panel per joint, the metric of joint
    j against the parameter (a vector parameter's entry j when it has one per joint, else its
    value), points coloured by the other parameter: one colour a value for a grid of a few
    values, a colour scale for many (random draws)."""
    fig, axes = plt.subplots(len(cols), 1, sharex=False, squeeze=False,
                             figsize=(6.4, 1.2 + 2.0 * len(cols)))
    kind = "none"
    groups = None
    if colour_values is not None:
        keys = [tuple(v) for v in colour_values]
        distinct = sorted(set(keys))
        if len(distinct) <= 8:
            kind = "%d values" % len(distinct)
            groups = {k: [i for i, key in enumerate(keys) if key == k] for k in distinct}
        else:
            kind = "colour scale"
    width = len(values[0])
    for j, (ax, col) in enumerate(zip(axes[:, 0], cols)):
        entry = j if width == len(cols) else 0
        xs = [v[entry] for v in values]
        ys = [cell(r[col]) for r in rows]
        if groups is not None:
            for g, (key, idx) in enumerate(groups.items()):
                # 4 significant digits: a legend is for people (runs.csv has every digit).
                text = ", ".join("%.4g" % x for x in key)
                text = text if len(key) == 1 else "[%s]" % text
                ax.plot([xs[i] for i in idx], [ys[i] for i in idx], "o", markersize=3,
                        color="C%d" % g, label="%s = %s" % (colour_by, text))
        elif colour_values is not None:
            sc = ax.scatter(xs, ys, c=[v[0] for v in colour_values], s=9, cmap="viridis")
            fig.colorbar(sc, ax=ax, label=colour_by if len(colour_values[0]) == 1 else colour_by + "[0]")
        else:
            ax.plot(xs, ys, "o", markersize=3)
        if all(x > 0 for x in xs) and max(xs) / min(xs) > 20:
            ax.set_xscale("log")
        if headline.startswith("tracking_error"):
            # The bound where it is in range: drawn far above the points, it would flatten them.
            top = max((y for y in ys if math.isfinite(y)), default=0.0)
            if bound <= 1.5 * top:
                ax.axhline(bound, color="grey", linestyle="--", linewidth=1)
            else:
                ax.text(0.99, 0.95, "pass bound %g rad: above the axes" % bound,
                        transform=ax.transAxes, ha="right", va="top", fontsize="x-small",
                        color="0.4")
        ax.set_xlabel(name if width == 1 else "%s[%d]" % (name, entry))
        ax.set_ylabel(header[col].split(".")[-1], fontsize="small")
        ax.grid(True, alpha=0.3)
    if groups is not None:
        axes[0, 0].legend(fontsize="x-small")
    fig.suptitle(headline, fontsize="small")
    fig.tight_layout()
    return fig, kind


def main():
    args = [a for a in sys.argv[1:] if a != "--report"]
    report = len(args) != len(sys.argv) - 1
    if len(args) != 1:
        sys.exit(__doc__)
    folder = args[0]
    with open(os.path.join(folder, "runs.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader]
    status = header.index("status")
    # A vector parameter's column holds its flow text ("[1, 2, 3]"); the key[i] columns beside it
    # are its entries, one a column, and no parameters of their own.
    params = [(p, name) for p, name in enumerate(header[1:status], start=1)
              if not (name.endswith("]") and name[:name.rfind("[")] in header[1:status])]
    ok = [r for r in rows if r[status] == "completed"]
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    if os.path.islink(out) or not os.path.isdir(out):
        # Never written through: a symlinked subfolder could point anywhere (pera checks too).
        sys.exit(f"plot_sweep.py: {out} is a symlink or not a folder: nothing written through it")

    bound = error_threshold(folder)
    numeric = {}
    for p, name in params:
        values = [numbers(r[p]) for r in ok]
        if not values or any(v is None for v in values) or len({len(v) for v in values}) != 1:
            continue  # a word or a mapping: no axis to plot it on
        if len({tuple(v) for v in values}) < 2:
            continue  # one value: nothing varies along it
        numeric[name] = values
    for name, values in numeric.items():
        others = [o for o in numeric if o != name]
        colour_by = others[0] if others else None
        for headline in HEADLINES:
            cols = [i for i, h in enumerate(header) if h.startswith(headline + "[")]
            if not cols:
                continue
            fig, kind = parameter_figure(header, ok, name, values, headline, cols, colour_by,
                                         numeric.get(colour_by), bound)
            path = os.path.join(out, "%s_vs_%s.png" % (safe(headline), safe(name)))
            save(fig, path)
            if report:
                print("%s: %d panels, x %s, colour %s" % (os.path.basename(path), len(cols), name,
                                                        "%s (%s)" % (colour_by, kind) if colour_by else "none"))

    errors = []
    for r in ok:
        js = [float(r[i]) for i, h in enumerate(header)
              if h.startswith("tracking_error.max_abs_after_settle_rad[") and r[i] not in ("", "null")]
        if js:
            errors.append(max(js))
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    if errors:
        ax.hist(errors, bins=min(50, max(5, len(errors) // 5)))
    ax.axvline(bound, color="grey", linestyle="--", linewidth=1, label="%g rad" % bound)
    ax.set_xlabel("max |error| after settle over the joints [rad]")
    ax.set_ylabel("runs")
    ax.set_title("%d of %d runs completed" % (len(ok), len(rows)))
    ax.legend()
    fig.tight_layout()
    save(fig, os.path.join(out, "error_histogram.png"))


if __name__ == "__main__":
    main()
