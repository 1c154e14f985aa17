#!/usr/bin/env python3
"""Figures of a pera run folder, like the seed paper's Figs. 3-5.

    plot_run.py RUN_DIR [--trajectory FILE] [--width PX --height PX --dpi DPI]

Reads RUN_DIR/trajectory.csv, or the file --trajectory names in RUN_DIR (trajectory.npy for a
run with output.format: npy; pera passes it), and the torque limits from RUN_DIR/summary.yaml,
and writes
RUN_DIR/figures/joints.png (q solid, q_d dashed), errors.png (e per joint on axes scaled to
its data, the metrics.error_threshold band (0.05 rad by default) where it is in range, and a
last panel of |e| on a log scale with the threshold) and torques.png (applied torque, motor
limits as grey dashed lines). --report-axes prints each error panel's y limits (the tests read
them). Needs matplotlib; Debian's
python3-matplotlib works with /usr/bin/python3 (the pera command finds a python that has it).
Each file is written to a temporary name and renamed, like every run file.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402
from figure_file import first_match, save_png  # noqa: E402  (next to this script)

# The tracking bound the paper's experiments are judged by [rad] (docs/pera_models.md: 0.05 rad is a
# robust bound on the physical chain): metrics.error_threshold's default.
ERROR_BAND_RAD = 0.05
# The linear panels' half-height over the largest |e| of the joint: the data fills 90 % of it.
HEADROOM = 1.1


def read_columns(path):
    if path.endswith(".npy"):
        import numpy  # matplotlib's own dependency

        table = numpy.load(path, allow_pickle=False)
        if table.dtype.names is None:
            raise ValueError("not a structured array (pera writes one field a column)")
        return {name: table[name].tolist() for name in table.dtype.names}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = {name: [] for name in header}
        for row in reader:
            for name, value in zip(header, row):
                cols[name].append(float(value))
    return cols


def torque_limits(run_dir):
    """limit_Nm from summary.yaml, or None (the file is ours: one flow list on one line)."""
    return first_match(os.path.join(run_dir, "summary.yaml"), r"\s*limit_Nm:\s*\[(.*)\]",
                       lambda v: [float(x) for x in v.split(",")], None)


def scenario_name(run_dir):
    """The scenario's name from summary.yaml, else the folder's name."""
    return first_match(os.path.join(run_dir, "summary.yaml"), r'scenario:\s*"(.*)"', str,
                       os.path.basename(os.path.normpath(run_dir)))


def error_threshold(run_dir):
    """metrics.error_threshold from the run's scenario.yaml (pera writes it there when the
    scenario sets it), else the default."""
    return first_match(os.path.join(run_dir, "scenario.yaml"), r"\s+error_threshold:\s*([^\s#]+)",
                       float, ERROR_BAND_RAD)


def oscillations(run_dir):
    """Per joint, the frequency [Hz] of an oscillation summary.yaml names (its oscillation
    section: `oscillates` true), else None; [] without that section."""
    path = os.path.join(run_dir, "summary.yaml")
    flags = first_match(path, r"\s+oscillates:\s*\[(.*)\]",
                        lambda v: [x.strip() == "true" for x in v.split(",")], None)
    freqs = first_match(path, r"\s+frequency_Hz:\s*\[(.*)\]",
                        lambda v: [float(x) for x in v.split(",")], None)
    if flags is None or freqs is None or len(flags) != len(freqs):
        return []
    return [fr if on else None for on, fr in zip(flags, freqs)]


def error_figure(t, cols, n, threshold, size, title, oscillating=()):
    """The error panels: e_i on its own scale, the band only where it is in range (a 1e-5 rad
    error on +-0.05 rad axes is a flat line), then |e| of every joint on a log scale."""
    fig, axes = panels(n + 1, *size, title)
    report = []
    for i, ax in enumerate(axes[:n], start=1):
        e = cols[f"e{i}_rad"]
        ax.plot(t, e, "-", color="C0", lw=1.2, label=f"$e_{i} = q_{i} - q_{{d{i}}}$")
        half = HEADROOM * max((abs(x) for x in e if math.isfinite(x)), default=0.0)
        half = half if half > 0 else threshold
        band = threshold <= half
        if band:
            for sign in (1, -1):
                ax.axhline(sign * threshold, color="0.5", ls="--", lw=1.0)
        ax.set_ylim(-half, half)
        ax.set_ylabel(f"$e_{i}$ [rad]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
        if i <= len(oscillating) and oscillating[i - 1] is not None:
            # A band filled by a limit cycle is not tracking error: say what it is.
            ax.text(0.01, 0.95, f"oscillates at {oscillating[i - 1]:.3g} Hz after the settle time",
                    transform=ax.transAxes, va="top", color="C3", fontsize="small",
                    bbox=dict(facecolor="white", edgecolor="C3", alpha=0.8))
        report.append(("e%d" % i, ax.get_ylim(), band))
    log_ax = axes[n]
    for i in range(1, n + 1):
        log_ax.plot(t, [abs(x) for x in cols[f"e{i}_rad"]], "-", lw=1.0, label=f"$|e_{i}|$")
    log_ax.axhline(threshold, color="0.5", ls="--", lw=1.0)
    log_ax.set_yscale("log", nonpositive="mask")
    log_ax.set_ylabel("|e| [rad]")
    log_ax.grid(True, which="both", alpha=0.3)
    log_ax.legend(loc="upper right", fontsize="small", ncol=min(n, 4))
    report.append(("|e|", log_ax.get_ylim(), True))
    axes[0].set_title(f"dashed: $\\pm${threshold:g} rad (metrics.error_threshold), where in range",
                      fontsize="small")
    axes[-1].set_xlabel("t [s]")
    return fig, report


def joint_count(cols):
    n = 0
    while f"q{n + 1}_rad" in cols:
        n += 1
    return n


def save(fig, path, dpi):
    save_png(fig, path, dpi)
    plt.close(fig)


def panels(n, width, height, dpi, title):
    fig, axes = plt.subplots(n, 1, sharex=True, figsize=(width / dpi, height / dpi), dpi=dpi)
    if n == 1:
        axes = [axes]
    fig.suptitle(title)
    return fig, axes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--trajectory", default="trajectory.csv",
                    help="the recorded rows' file in RUN_DIR (trajectory.csv or trajectory.npy)")
    ap.add_argument("--width", type=int, default=1200, help="pixels")
    ap.add_argument("--height", type=int, default=900, help="pixels")
    ap.add_argument("--dpi", type=int, default=100)
    ap.add_argument("--report-axes", action="store_true", help="print the error panels' y limits")
    args = ap.parse_args()

    if os.path.basename(args.trajectory) != args.trajectory:
        sys.exit(f"plot_run.py: --trajectory names a file in RUN_DIR, not {args.trajectory}")
    csv_path = os.path.join(args.run_dir, args.trajectory)
    try:
        cols = read_columns(csv_path)
    except (OSError, StopIteration, ValueError) as e:
        sys.exit(f"plot_run.py: cannot read {csv_path}: {e}")
    n = joint_count(cols)
    if n == 0 or not cols["t_s"]:
        sys.exit(f"plot_run.py: {csv_path} has no joint columns or no rows")
    missing = [f"{stem}{i}_{unit}" for stem, unit in (("q_d", "rad"), ("e", "rad"), ("u", "Nm"))
               for i in range(1, n + 1) if f"{stem}{i}_{unit}" not in cols]
    if missing:
        sys.exit(f"plot_run.py: {csv_path} has no {', '.join(missing)} (output.columns left them "
                 "out; the figures plot q, q_d, e and u)")
    t = cols["t_s"]
    out_dir = os.path.join(args.run_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    if os.path.islink(out_dir) or not os.path.isdir(out_dir):
        # Never written through: a symlinked subfolder could point anywhere (pera checks too).
        sys.exit(f"plot_run.py: {out_dir} is a symlink or not a folder: nothing written through it")
    name = scenario_name(args.run_dir)
    size = (args.width, args.height, args.dpi)

    fig, axes = panels(n, *size, f"{name}: joint angles")
    for i, ax in enumerate(axes, start=1):
        ax.plot(t, cols[f"q{i}_rad"], "-", color="C0", lw=1.4, label=f"$q_{i}$")
        ax.plot(t, cols[f"q_d{i}_rad"], "--", color="C3", lw=1.2, label=f"$q_{{d{i}}}$")
        ax.set_ylabel(f"$q_{i}$ [rad]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("t [s]")
    save(fig, os.path.join(out_dir, "joints.png"), args.dpi)

    fig, report = error_figure(t, cols, n, error_threshold(args.run_dir), size,
                               f"{name}: position errors", oscillations(args.run_dir))
    save(fig, os.path.join(out_dir, "errors.png"), args.dpi)
    if args.report_axes:
        for panel, (lo, hi), band in report:
            print("errors.png %s: ylim %r %r band %s" % (panel, lo, hi, "yes" if band else "no"))

    limits = torque_limits(args.run_dir)
    fig, axes = panels(n, *size, f"{name}: control torques")
    for i, ax in enumerate(axes, start=1):
        ax.plot(t, cols[f"u{i}_Nm"], "-", color="C0", lw=1.2, label=f"$u_{i}$")
        if limits and len(limits) >= i:
            for sign in (1, -1):
                ax.axhline(sign * limits[i - 1], color="0.5", ls="--", lw=1.0)
        ax.set_ylabel(f"$u_{i}$ [N m]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
    if limits:
        axes[0].set_title("dashed: motor limits", fontsize="small")
    axes[-1].set_xlabel("t [s]")
    save(fig, os.path.join(out_dir, "torques.png"), args.dpi)


if __name__ == "__main__":
    main()
