#!/usr/bin/python3
"""Plots of a `granbox compare` directory: both engines' drag series and trajectories.

Usage: /usr/bin/python3 scripts/plot_compare.py COMPARE_DIR [TITLE]
Reads COMPARE_DIR/{box2d,dem}/intruders.csv and writes COMPARE_DIR/drag.png (drag per
intruder against time, the per-sample-interval mean of every step, box2d and dem overlaid)
and COMPARE_DIR/trajectories.png (intruder paths in the cell). Needs Debian's
python3-matplotlib; `granbox compare` calls it through /usr/bin/python3.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ENGINES = (("box2d", "tab:blue"), ("dem", "tab:red"))


def read_intruders(path):
    """{id: {column: [values]}} from an intruders.csv."""
    series = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            k = int(float(row["id"]))
            d = series.setdefault(k, {})
            for key, value in row.items():
                d.setdefault(key, []).append(float(value))
    return series


def main(directory, scene=""):
    runs = {}
    for engine, _ in ENGINES:
        path = os.path.join(directory, engine, "intruders.csv")
        if os.path.exists(path):
            runs[engine] = read_intruders(path)
    if not runs:
        sys.exit("no intruders.csv under %s/box2d or %s/dem" % (directory, directory))
    ids = sorted({k for r in runs.values() for k in r})
    fig, axes = plt.subplots(len(ids), 1, figsize=(8, 2.6 * len(ids) + 0.6), squeeze=False,
                             sharex=True)
    for ax, k in zip(axes[:, 0], ids):
        for engine, colour in ENGINES:
            if engine in runs and k in runs[engine]:
                d = runs[engine][k]
                ax.plot(d["t_s"][1:], d["drag_mean_N"][1:], color=colour, lw=1.0, label=engine)
        ax.set_ylabel("drag, intruder %d (N)" % k)
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle("granbox compare %s: drag (mean over each sample interval)" % scene)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "drag.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 6))
    for engine, colour in ENGINES:
        for k, d in sorted(runs.get(engine, {}).items()):
            ax.plot(d["x_m"], d["y_m"], color=colour, lw=1.2,
                    label=engine if k == ids[0] else None)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    ax.set_title("intruder paths")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "trajectories.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(*sys.argv[1:])
