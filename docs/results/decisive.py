#!/usr/bin/python3
"""The decisive constant-velocity series: the drag reduction against the single intruder.

Reads the run directories of a sweep of scenes/paper/velocity_decisive.toml (or of its
long-cell twin velocity_decisive_long.toml): cases named CASE_seed=N, CASE one of single,
gap_0, gap_0.5, gap_1.5, gap_2, gap_5. Only completed runs are used (DONE, and summary.json
with status "completed"; an interrupted run is left out until it has been resumed).

    /usr/bin/python3 docs/results/decisive.py OUT_DIR [--prior DIR] SWEEP_DIR [SWEEP_DIR...]

--prior DIR: the results of runs whose directories are gone (an earlier OUT_DIR, committed):
its runs.csv (whole-run and windowed means per run), wall_bins.csv (per run, the drag in each
10 mm bin of the distance to the wall) and legacy_bins.csv (bins kept only as means over
packings, for runs whose per-run bins were not recorded: each row cell, case, bin, the mean
and the runs it averages). A run found in a SWEEP_DIR replaces the prior row of the same cell,
case and seed; a run in legacy_bins.csv cannot be replaced (its bins cannot be taken out of
the mean), and is an error. Every run's bins are written to OUT_DIR/wall_bins.csv and the
legacy means are carried to OUT_DIR/legacy_bins.csv, so OUT_DIR serves as the next --prior.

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


def read_prior(prior: Path, runs: dict, legacy: dict) -> None:
    names = ["whole"] + [window_name(w) for w in WINDOWS]
    with open(prior / "runs.csv", newline="") as f:
        for row in csv.DictReader(f):
            key = (row["case"], int(row["seed"]), row["cell"])
            run = {"t_end_s": float(row["t_end_s"]), "stop": "", "prior": True,
                   "lx": float(row["cell"].rstrip("m")), "bins": defaultdict(list)}
            for n in names:
                run[n] = float(row[f"drag_{n}_N"])
            runs[key] = run
    if (prior / "wall_bins.csv").is_file():
        with open(prior / "wall_bins.csv", newline="") as f:
            for row in csv.DictReader(f):
                key = (row["case"], int(row["seed"]), row["cell"])
                if key in runs:
                    runs[key]["bins"][int(row["bin"])].append(float(row["drag_N"]))
    if (prior / "legacy_bins.csv").is_file():
        with open(prior / "legacy_bins.csv", newline="") as f:
            for row in csv.DictReader(f):
                seeds = tuple(int(x) for x in row["seeds"].split())
                legacy[(row["case"], row["cell"], int(row["bin"]))] = (float(row["drag_N"]), seeds)
                for seed in seeds:
                    run = runs.get((row["case"], seed, row["cell"]))
                    if run is not None and run["bins"]:
                        raise ValueError(f"{prior}: {row['case']} seed {seed} ({row['cell']}) has "
                                         "bins in both wall_bins.csv and legacy_bins.csv")
                    if run is not None:
                        run["legacy"] = True


def bin_means(runs: dict, legacy: dict, case: str, cell: str) -> dict[int, tuple[float, int]]:
    """Mean over packings of each run's mean drag per bin, and the number of runs: runs with
    their own bins, and the legacy means weighted by the runs they average."""
    sums: dict[int, list[float]] = defaultdict(lambda: [0.0, 0])
    for (c, s, ce), r in runs.items():
        if c == case and ce == cell:
            for b, v in r["bins"].items():
                sums[b][0] += sum(v) / len(v)
                sums[b][1] += 1
    for (c, ce, b), (mean, seeds) in legacy.items():
        if c == case and ce == cell:
            sums[b][0] += mean * len(seeds)
            sums[b][1] += len(seeds)
    return {b: (t / n, n) for b, (t, n) in sums.items() if n}


def main(argv: list[str]) -> int:
    args = list(argv[1:])
    prior = None
    if "--prior" in args:
        i = args.index("--prior")
        if i + 1 >= len(args):
            print("error: --prior needs a directory", file=sys.stderr)
            return 2
        prior = Path(args[i + 1])
        del args[i:i + 2]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(args[0])
    sweeps = args[1:]
    runs: dict[tuple[str, int, str], dict] = {}
    legacy: dict[tuple[str, str, int], tuple[float, tuple[int, ...]]] = {}
    if prior is not None:
        if not (prior / "runs.csv").is_file():
            print(f"error: {prior}: no runs.csv (not an earlier output of decisive.py)",
                  file=sys.stderr)
            return 2
        try:
            read_prior(prior, runs, legacy)
        except ValueError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    pattern = re.compile(r"^(.*)_seed=(\d+)$")
    for sweep in map(Path, sweeps):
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
                key = (m.group(1), int(m.group(2)), cell)
                if runs.get(key, {}).get("legacy"):
                    print(f"error: {d}: this run is among the legacy bins of {prior} and cannot "
                          "replace them", file=sys.stderr)
                    return 2
                runs[key] = run
    if not runs:
        print("error: no complete run of the decisive cases in " + " ".join(sweeps),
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

    order = sorted(runs.items(), key=lambda k: (k[0][2], CASES.index(k[0][0]), k[0][1]))
    with open(out / "wall_bins.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cell", "case", "seed", "bin", "distance_mm", "drag_N"])
        for (case, seed, cell), run in order:
            for b in sorted(run["bins"]):
                v = run["bins"][b]
                w.writerow([cell, case, seed, b, f"{b * 10}-{b * 10 + 10}", f"{sum(v) / len(v):.6g}"])
    if legacy:
        with open(out / "legacy_bins.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["cell", "case", "bin", "distance_mm", "drag_N", "seeds"])
            for (case, cell, b), (mean, seeds) in sorted(legacy.items(), key=lambda k: (k[0][1], CASES.index(k[0][0]), -k[0][2])):
                w.writerow([cell, case, b, f"{b * 10}-{b * 10 + 10}", f"{mean:.6g}", " ".join(map(str, seeds))])
    fresh = sum(1 for r in runs.values() if not r.get("prior"))
    source = ", ".join(Path(a).name for a in sweeps)
    if prior is not None:
        source += (f"; and {len(runs) - fresh} earlier runs whose directories are gone, from "
                   f"{prior.name}/runs.csv" + (" (their wall-distance bins from legacy_bins.csv: "
                   "means over packings rounded to 1 mN, as an earlier decisive.md gave them)"
                   if legacy else ""))
    lines = ["# The decisive constant-velocity series", "",
             f"Made by docs/results/decisive.py from the run directories ({source}). "
             "Drag per intruder in N; "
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
        means = {case: bin_means(runs, legacy, case, cell) for case in CASES}
        bins = sorted({b for m in means.values() for b in m}, reverse=True)
        for b in bins:
            row = []
            for case in CASES:
                v = means[case].get(b)
                row.append(f"{v[0]:.3f} ({v[1]})" if v else "-")
            lines.append(f"| {b * 10:.0f}-{b * 10 + 10:.0f} | " + " | ".join(row) + " |")
        lines.append("")
    if len(cells) > 1:
        base = "0.4m" if "0.4m" in cells else cells[0]
        for cell in (c for c in cells if c != base):
            lines += [f"## Lx = {cell} against Lx = {base}: the far wall's share", "",
                      "The same cases and travel in the longer cell, where the front stays far "
                      "from the +x wall; different packings (unpaired): mean_long / mean_short - 1 "
                      "with its standard error and Welch's t, per window. * one packing: its "
                      "uncertainty is the sd over packings of the other cell (the spread one run "
                      "has), not a standard error of its own.", "",
                      "| case | window | packings long, short | drag long (N) | drag short (N) | long / short - 1 | Welch t |",
                      "|---|---|---|---|---|---|---|"]
            for case in CASES:
                for n in names:
                    a = [r[n] for (c, s, ce), r in runs.items() if c == case and ce == cell and not math.isnan(r[n])]
                    b = [r[n] for (c, s, ce), r in runs.items() if c == case and ce == base and not math.isnan(r[n])]
                    if not a or not b:
                        continue
                    am, _, ase = mean_se(a)
                    bm, bsd, bse = mean_se(b)
                    # One packing has no spread of its own: the other cell's sd over packings
                    # stands for it (marked *).
                    borrowed = len(a) == 1 and not math.isnan(bsd)
                    ase = bsd if borrowed else (0.0 if math.isnan(ase) else ase)
                    bse = 0.0 if math.isnan(bse) else bse
                    rel = am / bm - 1
                    rse = math.hypot(ase / am, bse / bm) * (am / bm)
                    t = (am - bm) / math.hypot(ase, bse) if ase > 0 and bse > 0 else math.nan
                    lines.append(f"| {case} | {n} | {len(a)}, {len(b)} | {am:.4f} ± {ase:.4f}{'*' if borrowed else ''} | "
                                 f"{bm:.4f} ± {bse:.4f} | {100 * rel:+.1f} ± {100 * rse:.1f} % | {t:+.1f} |")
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
            m = bin_means(runs, legacy, case, cell)
            bins = sorted(m)
            if not bins:
                continue
            ys = [m[b][0] for b in bins]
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
