#!/usr/bin/python3
"""The decisive constant-velocity series: the drag reduction against the single intruder.

Reads the run directories of a sweep of scenes/paper/velocity_decisive.toml (or of its
long-cell twin velocity_decisive_long.toml): cases named CASE_seed=N, CASE one of single,
gap_0, gap_0.5, gap_1.5, gap_2, gap_5. Only completed runs are used (DONE, and summary.json
with status "completed"; an interrupted run is left out until it has been resumed).

    /usr/bin/python3 docs/results/decisive.py OUT_DIR SWEEP_DIR [SWEEP_DIR...]

For every run, from its intruders.csv (one row per intruder per sample):
  - the drag per intruder over each sample interval: the mean over the group of drag_mean_N
    (the drag averaged over every step of the interval);
  - the whole-run mean: every interval from run.drag_skip (5 s) to the end of the run (100 s or
    the stop at the far wall), as the paper averages; it equals the run's own
    drag_mean_over_intruders_N in summary.json;
  - windowed means over 5-20, 20-40, 40-60, 60-80 s and 80 s to the end;
  - the drag against the distance from the group's front (the largest x + r_int) to the +x wall,
    in 10 mm bins.
The drag reduction of a case is mean_pair / mean_single - 1 over the packings that ran, with
its standard error from both means' (sample sd / sqrt(n)) and Welch's t = (mean_pair -
mean_single) / sqrt(SE_pair^2 + SE_single^2). The seed does not pair the runs: the duo has
about 12 fewer grains than the single intruder at the same phi, and the random placement then
differs grain for grain (packing.txt). The per-seed ratio F_pair(s) / F_single(s) - 1 is given
beside it for reference only.

Writes OUT_DIR/runs.csv (one row per run), OUT_DIR/decisive.md (the tables),
OUT_DIR/drag_vs_gap.png (whole-run and 5-20 s means against the gap, each packing and the mean
± SE, the single intruder's band), OUT_DIR/drag_vs_wall_distance.png.
Exit 2 on a directory that is not a sweep of these cases.
"""
from __future__ import annotations

import csv
import json
import math
import re
import sys
import tomllib
from collections import defaultdict
from pathlib import Path

CASES = ("single", "gap_0", "gap_0.5", "gap_1.5", "gap_2", "gap_5")
GAP = {"gap_0": 0.0, "gap_0.5": 0.5, "gap_1.5": 1.5, "gap_2": 2.0, "gap_5": 5.0}
WINDOWS = ((5.0, 20.0), (20.0, 40.0), (40.0, 60.0), (60.0, 80.0), (80.0, math.inf))
BIN_M = 0.01


def window_name(w: tuple[float, float]) -> str:
    return f"{w[0]:g}-{'end' if math.isinf(w[1]) else f'{w[1]:g}'}s"


def mean_se(values: list[float]) -> tuple[float, float, float]:
    """Mean, sample sd and standard error of the mean (nan where undefined)."""
    n = len(values)
    if n == 0:
        return math.nan, math.nan, math.nan
    m = sum(values) / n
    if n < 2:
        return m, math.nan, math.nan
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, sd, sd / math.sqrt(n)


def read_run(directory: Path) -> dict | None:
    if not (directory / "summary.json").is_file() or not (directory / "DONE").is_file():
        return None
    summary = json.loads((directory / "summary.json").read_text())
    if summary.get("status") != "completed":
        return None
    scene = tomllib.loads((directory / "scene.toml").read_text())
    lx = float(scene["cell"]["Lx"])
    r_int = 0.5 * float(scene["intruders"]["diameter"])
    skip = float(scene["run"]["drag_skip"])
    interval = float(scene["run"]["sample_interval"])
    samples: dict[float, list[tuple[float, float]]] = defaultdict(list)
    with open(directory / "intruders.csv", newline="") as f:
        for row in csv.DictReader(f):
            samples[float(row["t_s"])].append((float(row["x_m"]), float(row["drag_mean_N"])))
    times = sorted(samples)
    series = []  # (t, drag per intruder, distance of the front to the +x wall)
    for t in times:
        group = samples[t]
        drag = sum(d for _, d in group) / len(group)
        front = max(x for x, _ in group) + r_int
        series.append((t, drag, lx - front))
    # Each sample closes an interval; those that start at or after drag_skip enter, as in the
    # run's own time average (docs/measurements.md), so "whole" is summary.json's figure.
    used = [s for s in series if s[0] - interval >= skip - 1e-9]
    if not used:
        return None
    whole = sum(s[1] for s in used) / len(used)
    own = summary.get("drag_mean_over_intruders_N")
    if own is not None and abs(whole - own) > 1e-3 * abs(own):
        print(f"warning: {directory}: whole-run drag {whole:.6g} N from intruders.csv, "
              f"{own:.6g} N in summary.json", file=sys.stderr)
    run = {
        "t_end_s": times[-1],
        "stop": summary.get("end_reason", ""),
        "whole": whole,
        "lx": lx,
        "bins": defaultdict(list),
    }
    for w in WINDOWS:
        inside = [s[1] for s in used if w[0] - 1e-9 <= s[0] - interval and s[0] <= w[1] + 1e-9]
        run[window_name(w)] = sum(inside) / len(inside) if inside else math.nan
    for _, drag, distance in used:
        run["bins"][math.floor(distance / BIN_M)].append(drag)
    return run


def main(argv: list[str]) -> int:
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(argv[1])
    runs: dict[tuple[str, int, str], dict] = {}
    pattern = re.compile(r"^(.*)_seed=(\d+)$")
    for sweep in map(Path, argv[2:]):
        if not (sweep / "sweep.json").is_file():
            print(f"error: {sweep}: not a sweep directory (no sweep.json)", file=sys.stderr)
            return 2
        for d in sorted(p for p in sweep.iterdir() if p.is_dir()):
            m = pattern.match(d.name)
            if not m or m.group(1) not in CASES:
                continue
            run = read_run(d)
            if run is not None:
                cell = f"{run['lx']:g}m"
                runs[(m.group(1), int(m.group(2)), cell)] = run
    if not runs:
        print("error: no complete run of the decisive cases in " + " ".join(argv[2:]),
              file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    names = ["whole"] + [window_name(w) for w in WINDOWS]
    with open(out / "runs.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cell", "case", "seed", "t_end_s", "drag_whole_N"] +
                   [f"drag_{n}_N" for n in names[1:]])
        for (case, seed, cell), run in sorted(runs.items(), key=lambda k: (k[0][2], CASES.index(k[0][0]), k[0][1])):
            w.writerow([cell, case, seed, f"{run['t_end_s']:.2f}"] +
                       [f"{run[n]:.6g}" for n in names])

    lines = ["# The decisive constant-velocity series", "",
             "Made by docs/results/decisive.py from the run directories "
             f"({', '.join(Path(a).name for a in argv[2:])}). Drag per intruder in N; "
             "'whole' is every sample interval from 5 s to the end of the run; ± is a standard "
             "error (sd / sqrt(n) over the packings); against the single intruder: "
             "mean_pair / mean_single - 1 with its standard error and Welch's t (the seed does "
             "not pair the runs: see decisive.py).", ""]
    cells = sorted({k[2] for k in runs})
    for cell in cells:
        lines += [f"## Cell Lx = {cell}", ""]
        for n in names:
            lines += [f"### Mean drag over {n}", "",
                      "| case | packings | drag (N), mean ± SE | sd | vs single: mean_pair / mean_single - 1 | Welch t | runs below the single mean | per-seed ratio - 1, mean ± SE |",
                      "|---|---|---|---|---|---|---|---|"]
            single = {s: r[n] for (c, s, ce), r in runs.items() if c == "single" and ce == cell}
            sm, _, sse = mean_se(list(single.values()))
            for case in CASES:
                values = {s: r[n] for (c, s, ce), r in runs.items() if c == case and ce == cell}
                if not values:
                    continue
                m, sd, se = mean_se(list(values.values()))
                if case == "single":
                    lines.append(f"| single | {len(values)} | {m:.4f} ± {se:.4f} | {sd:.4f} | - | - | - | - |")
                    continue
                paired = [values[s] / single[s] - 1 for s in values if s in single]
                pm, _, pse = mean_se(paired)
                below = sum(1 for v in values.values() if v < sm)
                um = m / sm - 1
                use = math.hypot(se / m, sse / sm) * (m / sm)
                t = (m - sm) / math.hypot(se, sse) if se > 0 and sse > 0 else math.nan
                lines.append(f"| {case} | {len(values)} | {m:.4f} ± {se:.4f} | {sd:.4f} | "
                             f"{100 * um:+.1f} ± {100 * use:.1f} % | {t:+.1f} | {below} of {len(values)} | "
                             f"{100 * pm:+.1f} ± {100 * pse:.1f} % |")
            lines.append("")
        lines += ["### Drag against the distance from the front to the +x wall", "",
                  "Mean over packings of each run's mean drag per intruder in 10 mm bins of "
                  "that distance (from 5 s on).", "",
                  "| distance (mm) | " + " | ".join(CASES) + " |",
                  "|---|" + "---|" * len(CASES)]
        bins = sorted({b for (c, s, ce), r in runs.items() if ce == cell for b in r["bins"]}, reverse=True)
        for b in bins:
            row = []
            for case in CASES:
                v = [sum(r["bins"][b]) / len(r["bins"][b]) for (c, s, ce), r in runs.items()
                     if c == case and ce == cell and b in r["bins"]]
                row.append(f"{sum(v) / len(v):.3f} ({len(v)})" if v else "-")
            lines.append(f"| {b * 10:.0f}-{b * 10 + 10:.0f} | " + " | ".join(row) + " |")
        lines.append("")
    (out / "decisive.md").write_text("\n".join(lines) + "\n")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("warning: no matplotlib: tables only", file=sys.stderr)
        return 0
    for cell in cells:
        suffix = "" if cell == "0.4m" else f"_{cell}"
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=False)
        for ax, n, title in ((axes[0], "whole", "whole run (5 s to the end)"),
                             (axes[1], window_name(WINDOWS[0]), "5-20 s")):
            single = [r[n] for (c, s, ce), r in runs.items() if c == "single" and ce == cell]
            sm, ssd, sse = mean_se(single)
            ax.axhspan(sm - ssd, sm + ssd, color="0.9", label="single intruder, mean ± sd")
            ax.axhspan(sm - sse, sm + sse, color="0.75", label="single intruder, mean ± SE")
            ax.axhline(sm, color="0.4", lw=1)
            xs, ms, ses = [], [], []
            for case, gap in GAP.items():
                v = [r[n] for (c, s, ce), r in runs.items() if c == case and ce == cell]
                if not v:
                    continue
                ax.plot([gap] * len(v), v, "o", color="tab:blue", alpha=0.35, ms=4)
                m, _, se = mean_se(v)
                xs.append(gap); ms.append(m); ses.append(se if not math.isnan(se) else 0)
            ax.errorbar(xs, ms, yerr=ses, fmt="s-", color="tab:red", capsize=4,
                        label="pair, mean ± SE over packings")
            ax.set_xlabel("(Dy - d_int) / d_int")
            ax.set_ylabel("drag per intruder (N)")
            ax.set_title(f"{title}, Lx = {cell}, {len(single)} packings")
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / f"drag_vs_gap{suffix}.png", dpi=120)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        for case in CASES:
            bins = sorted({b for (c, s, ce), r in runs.items() if c == case and ce == cell for b in r["bins"]})
            if not bins:
                continue
            ys = []
            for b in bins:
                v = [sum(r["bins"][b]) / len(r["bins"][b]) for (c, s, ce), r in runs.items()
                     if c == case and ce == cell and b in r["bins"]]
                ys.append(sum(v) / len(v))
            ax.plot([(b + 0.5) * BIN_M * 1000 for b in bins], ys, "o-" if case == "single" else ".-",
                    lw=2 if case == "single" else 1, color="k" if case == "single" else None, label=case)
        ax.set_xlabel("distance from the front to the +x wall (mm)")
        ax.set_ylabel("drag per intruder (N), mean over packings")
        ax.invert_xaxis()
        ax.set_title(f"Lx = {cell}")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / f"drag_vs_wall_distance{suffix}.png", dpi=120)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
