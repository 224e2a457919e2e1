#!/usr/bin/python3
"""The dem step study (issue 26, part 3): dem's answers against run.dem.dt, from the sweep
directories of scenes/paper/dt_study.toml (one per packing, e.g. --set run.seed=N).

Usage: /usr/bin/python3 dt_table.py SWEEP_DIR... > dt_table.md
(also draws dt_answers.png beside this script: four answers against the step, mean +- sd)

For each case group (velocity_single, thrust_IV_0.8, thrust_IV_0.25) and step: each answer's
mean over the packings +- its standard deviation, and the mean paired difference from the
paper's step (the same packing at dt = 3.2e-6 s) against the spread over packings there.
"""
import csv
import json
import math
import os
import statistics
import sys

PAPER_DT = 3.2e-6
D_INT = 0.016  # m
BLOCKS = [(1.0, 5.0), (5.0, 10.0), (10.0, 15.0), (15.0, 20.0)]  # s (the run skips 1 s)


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def velocity_answers(run):
    rows = rows_of(os.path.join(run, "intruders.csv"))
    out = {}
    for lo, hi in BLOCKS:
        drag = [float(r["drag_N"]) for r in rows if lo <= float(r["t_s"]) < hi + 1e-9]
        out["drag %g-%g s (N)" % (lo, hi)] = statistics.fmean(drag) if drag else math.nan
    s = json.load(open(os.path.join(run, "summary.json")))
    m = s["measures"]
    out["drag 1-20 s (N)"] = s["drag_mean_over_intruders_N"]
    out["Z, cell"] = m["network"]["cell"]["Z"]["mean"]
    out["Z, moving ROI"] = m["network"]["moving_roi"]["Z"]["mean"]
    out["load-bearing share of the force"] = m["chains"]["load_bearing_force_fraction"]["mean"]
    out["cavity area (mm^2)"] = 1e6 * m["cavity"]["intruder"]["cavity_area_m2"]["mean"]
    return out, s


def thrust_answers(run):
    s = json.load(open(os.path.join(run, "summary.json")))
    rows = rows_of(os.path.join(run, "intruders.csv"))
    last = {}
    for r in rows:
        last[r["id"]] = r
    ys = sorted(float(r["y_m"]) for r in last.values())
    out = {
        "time to the far wall (s)" if s["end_reason"] == "far_wall" else "time to the end (s)":
            s["simulated_time_s"],
        "final gap (Dy - d)/d": (ys[-1] - ys[0] - D_INT) / D_INT,
        "Z, cell": s["measures"]["network"]["cell"]["Z"]["mean"],
    }
    return out, s


def main(dirs):
    # (group, dt) -> seed -> answers
    table, ends, cost = {}, {}, {}
    for seed, sweep in enumerate(dirs, start=1):
        for name in sorted(os.listdir(sweep)):
            run = os.path.join(sweep, name)
            if "_dt=" not in name or not os.path.exists(os.path.join(run, "DONE")):
                continue
            group, dt = name.split("_dt=")
            dt = float(dt)
            answers, s = (velocity_answers if group.startswith("velocity") else thrust_answers)(run)
            table.setdefault((group, dt), {})[seed] = answers
            ends.setdefault((group, dt), []).append(s["end_reason"])
            cost.setdefault((group, dt), []).append(s["wall_time_s"])
    if all(any(g == group for g, _ in table) for group, _, _ in PLOTTED):
        plot(table, os.path.join(os.path.dirname(os.path.abspath(__file__)), "dt_answers.png"))
    groups = sorted({g for g, _ in table})
    print("# dem's answers against the step\n")
    print("Mean over %d packings +- standard deviation; \"vs paper dt\": the mean over packings of"
          " the difference from the same packing at dt = 3.2e-6 s, in units of the standard"
          " deviation over packings at 3.2e-6 s (|x| > 1: outside the seed spread).\n" % len(dirs))
    for g in groups:
        dts = sorted(dt for gg, dt in table if gg == g)
        ref = table.get((g, PAPER_DT), {})
        keys = list(next(iter(table[(g, dts[0])].values())).keys())
        print("## %s\n" % g)
        print("| answer | " + " | ".join("dt = %g s" % dt for dt in dts) + " |")
        print("|---|" + "---|" * len(dts))
        for k in keys:
            cells = []
            ref_values = [ref[s][k] for s in ref if k in ref[s]]
            ref_sd = statistics.stdev(ref_values) if len(ref_values) > 1 else math.nan
            for dt in dts:
                by_seed = table[(g, dt)]
                v = [by_seed[s][k] for s in by_seed if k in by_seed[s]]
                text = "%.4g" % statistics.fmean(v)
                if len(v) > 1:
                    text += " +- %.2g" % statistics.stdev(v)
                if dt != PAPER_DT:
                    diffs = [by_seed[s][k] - ref[s][k] for s in by_seed if s in ref and k in ref[s]]
                    if diffs and ref_sd > 0:
                        text += " (%+.1f)" % (statistics.fmean(diffs) / ref_sd)
                cells.append(text)
            print("| %s | %s |" % (k, " | ".join(cells)))
        print("| end | " + " | ".join(
            ", ".join(sorted(set(ends[(g, dt)]))) for dt in dts) + " |")
        print("| wall time per case (s, median) | " + " | ".join(
            "%.0f" % statistics.median(cost[(g, dt)]) for dt in dts) + " |\n")


PLOTTED = [("velocity_single", "drag 1-20 s (N)", "V = 2.7 mm/s: drag, 1-20 s (N)"),
           ("velocity_single", "load-bearing share of the force", "V = 2.7 mm/s: load-bearing share"),
           ("thrust_IV_0.25", "time to the far wall (s)", "0.25 N duo: time to the far wall (s)"),
           ("thrust_IV_0.25", "final gap (Dy - d)/d", "0.25 N duo: final gap (Dy - d)/d")]


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
    for ax, (group, key, title) in zip(axes.flat, PLOTTED):
        dts = sorted(dt for g, dt in table if g == group)
        for seed in sorted({s for dt in dts for s in table[(group, dt)]}):
            ax.plot([dt * 1e6 for dt in dts], [table[(group, dt)][seed][key] for dt in dts],
                    "o-", alpha=0.5, label="packing %d" % seed)
        means = [statistics.fmean(v[key] for v in table[(group, dt)].values()) for dt in dts]
        ax.plot([dt * 1e6 for dt in dts], means, "ks-", lw=2, label="mean")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("run.dem.dt (us)")
        ax.axvline(PAPER_DT * 1e6, color="grey", ls=":")
    axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
