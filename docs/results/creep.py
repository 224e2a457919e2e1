#!/usr/bin/python3
"""The 0.1 N gap-2 duo near the yield thrust: box2d's creep against dem's stop.

Reads runs of scenes/paper/thrust_map.toml's case IV_dy3.0_thrust=0.1 (sweep directories or
run directories), each given as LABEL=DIR, and writes OUT_DIR/creep.md (one row per run) and
OUT_DIR/creep_travel.png (the group's front against time, every run).

    /usr/bin/python3 docs/results/creep.py OUT_DIR LABEL=DIR [LABEL=DIR...]

Per run, from intruders.csv (one row per intruder per sample) and summary.json:
  - travel: the distance the group's front (the largest intruder x) has moved since t = 0, at
    0.3, 1, 5, 20 and 100 s (where the run got that far) and at its end;
  - creep speed: (front(t_end) - front(1 s)) / (t_end - 1 s), the mean speed after the lunge;
    over the last fifth of the run too, to see whether it slows;
  - moving share after 1 s: the sample intervals after 1 s in which the front moved faster
    than v' = 5e-4 m/s (the basal threshold speed);
  - the mean drag per intruder (summary.json, from run.drag_skip on) and the wall time.
A directory is a sweep directory when it holds sweep.json: its run IV_dy3.0_thrust=0.1 is used.
Exit 2 on a directory without that run.
"""
from __future__ import annotations

import csv
import json
import sys
from collections import defaultdict
from pathlib import Path

CASE = "IV_dy3.0_thrust=0.1"
V_PRIME = 5e-4  # m/s
MARKS = (0.3, 1.0, 5.0, 20.0, 100.0)


def front_series(run: Path) -> list[tuple[float, float]]:
    samples: dict[float, list[float]] = defaultdict(list)
    with open(run / "intruders.csv", newline="") as f:
        for row in csv.DictReader(f):
            samples[float(row["t_s"])].append(float(row["x_m"]))
    return [(t, max(samples[t])) for t in sorted(samples)]


def at(series: list[tuple[float, float]], t: float) -> float:
    return min(series, key=lambda s: abs(s[0] - t))[1]


def main(argv: list[str]) -> int:
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(argv[1])
    runs = []
    for arg in argv[2:]:
        label, _, path = arg.partition("=")
        d = Path(path)
        if (d / "sweep.json").is_file():
            d = d / CASE
        if not (d / "intruders.csv").is_file() or not (d / "summary.json").is_file():
            print(f"error: {arg}: no run of {CASE} there (intruders.csv, summary.json)",
                  file=sys.stderr)
            return 2
        runs.append((label, d))
    out.mkdir(parents=True, exist_ok=True)
    lines = ["# The 0.1 N gap-2 duo near the yield thrust: travel and creep", "",
             f"Made by docs/results/creep.py ({CASE} of scenes/paper/thrust_map.toml). Travel: "
             "the group's front since t = 0, mm. Creep speed: mean speed of the front after "
             "1 s (and over the last fifth of the run). Moving share: sample intervals after 1 s "
             "with the front faster than v' = 0.5 mm/s.", "",
             "| run | engine | seed | end (s) | end reason | travel at " +
             ", ".join(f"{m:g}" for m in MARKS) + " s (mm) | travel at end (mm) | creep after 1 s (mm/s) | last fifth (mm/s) | moving share after 1 s | drag (N) | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    series_all = []
    for label, d in runs:
        s = front_series(d)
        summary = json.loads((d / "summary.json").read_text())
        x0, t_end = s[0][1], s[-1][0]
        marks = " / ".join(f"{1000 * (at(s, m) - x0):.1f}" for m in MARKS if m <= t_end + 1e-9)
        creep = (s[-1][1] - at(s, 1.0)) / (t_end - 1.0) if t_end > 1.0 else float("nan")
        t4 = 1.0 + 0.8 * (t_end - 1.0)
        late = (s[-1][1] - at(s, t4)) / (t_end - t4) if t_end > 1.0 else float("nan")
        after = [(a, b) for a, b in zip(s, s[1:]) if a[0] >= 1.0 - 1e-9]
        moving = sum(1 for a, b in after if (b[1] - a[1]) / (b[0] - a[0]) > V_PRIME)
        share = moving / len(after) if after else float("nan")
        scene = (d / "scene.toml").read_text()
        engine = "box2d" if 'engine = "box2d"' in scene else "dem"
        seed = next((line.split("=")[1].split("#")[0].strip() for line in scene.splitlines()
                     if line.strip().startswith("seed")), "?")
        lines.append(f"| {label} | {engine} | {seed} | {t_end:.2f} | {summary.get('end_reason', '')} | "
                     f"{marks} | {1000 * (s[-1][1] - x0):.1f} | {1000 * creep:.2f} | {1000 * late:.2f} | "
                     f"{share:.2f} | {summary.get('drag_mean_over_intruders_N', float('nan')):.4f} | "
                     f"{summary.get('wall_time_s', float('nan')):.0f} |")
        series_all.append((label, engine, [(t, 1000 * (x - x0)) for t, x in s]))
    (out / "creep.md").write_text("\n".join(lines) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("warning: no matplotlib: table only", file=sys.stderr)
        return 0
    fig, ax = plt.subplots(figsize=(10, 4.2))
    for label, engine, s in series_all:
        ax.plot([p[0] for p in s], [p[1] for p in s], "-" if engine == "dem" else "--",
                lw=2 if engine == "dem" else 1.2, label=label)
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("travel of the group's front (mm)")
    ax.set_title("gap-2 duo at F_T = 0.1 N per intruder (dem solid, box2d dashed)")
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(out / "creep_travel.png", dpi=120)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
