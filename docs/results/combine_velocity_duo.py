#!/usr/bin/python3
"""The velocity duo's drag over 5-20 s on both engines, gathered from several reports.

The dem runs of the velocity duo ran over several sessions, and each session's report holds
the separations whose run directories were on its machine (docs/results/README.md). This
script reads those reports' tables (windows.csv and cases.csv, as `granbox report` wrote them;
no run directory is needed) and puts every separation and every single-intruder level in one
table and one plot:

    /usr/bin/python3 docs/results/combine_velocity_duo.py OUT_DIR REPORT_DIR...

The drag of a run over 5-20 s is its report's 5-20 s window (--windows 5,20,...), or the mean
of its 5-10, 10-15 and 15-20 s windows (--windows 5,10,15,20; the three windows hold the same
number of samples). The
standard error is given where the run's own averaging window is 5-20 s (the dem 20 s runs):
it is the report's blocked standard error of the mean drag. A case found in two reports must
have the same value in both (the same run), or the script stops with an error.

Writes OUT_DIR/curve.csv (one row per run), OUT_DIR/curve.md (the table by separation;
each packing's pair against the single intruder of the same seed and engine, and the mean of
that ratio over the packings; each packing's curve against its own widest gap),
OUT_DIR/drag_vs_separation.png, OUT_DIR/drag_against_own_single.png and
OUT_DIR/drag_against_widest_gap.png.
"""
from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from granbox_report.table import mean_sd  # noqa: E402  (the report's own mean and sample sd)


class InputError(Exception):
    """A report directory this script cannot read, or two reports that disagree (exit 2)."""


WINDOWS = ("drag_5-10s_N", "drag_10-15s_N", "drag_15-20s_N")
ENGINES = ("dem", "box2d")


def read_rows(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text: str | None) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def runs_of_report(report: Path) -> list[dict]:
    """One entry per run of the report: engine, seed, gap (None: single intruder), drag 5-20 s."""
    for name in ("windows.csv", "cases.csv"):
        if not (report / name).is_file():
            raise InputError(f"error: {report}: no {name} (not a granbox report made with "
                             "--windows)")
    cases = {r["case"]: r for r in read_rows(report / "cases.csv")}
    runs = []
    for w in read_rows(report / "windows.csv"):
        if "drag_5-20s_N" in w:
            values = [number(w["drag_5-20s_N"])]
        elif all(k in w for k in WINDOWS):
            values = [number(w[k]) for k in WINDOWS]
        else:
            raise InputError(f"error: {report / 'windows.csv'}: no 5-20 s window (made with "
                             f"neither --windows 5,10,15,20 nor 5,20,...; columns {', '.join(w)})")
        if not all(math.isfinite(v) for v in values):
            continue
        name = w["case"]
        row = cases.get(name, {})
        single = name.startswith("reference ") or "single" in name
        gap = None if single else number(row.get("gap_d"))
        if gap is not None and not math.isfinite(gap):
            continue
        if gap is not None:
            gap = round(gap, 6)  # 3.5000000000000004 in a case table is gap 3.5
        own_window = abs(number(row.get("run_length_s")) - 20.0) < 0.01  # its mean is over 5-20 s
        runs.append({
            "engine": w["engine"],
            "seed": int(float(w["seed"])),
            "gap_d": gap,
            "drag_5_20_N": sum(values) / len(values),
            "stderr_N": number(row.get("drag_stderr_N")) if own_window else math.nan,
            "report": report.name,
            "case": name,
        })
    return runs


def gather(reports: list[Path]) -> list[dict]:
    seen: dict[tuple, dict] = {}
    for report in reports:
        for run in runs_of_report(report):
            gap = run["gap_d"]
            key = (run["engine"], run["seed"], gap)
            if key in seen:
                first = seen[key]["drag_5_20_N"]
                if abs(first - run["drag_5_20_N"]) > 1e-9 * abs(first):
                    raise InputError(
                        f"error: {run['engine']} seed {run['seed']} "
                        f"{'single' if gap is None else f'gap {gap:g}'}: {first} in "
                        f"{seen[key]['report']} but {run['drag_5_20_N']} in {run['report']} "
                        "(two different runs of one case)")
                continue
            seen[key] = run
    return sorted(seen.values(), key=lambda r: (r["gap_d"] is None, r["gap_d"] or 0.0,
                                                 r["engine"], r["seed"]))


def fmt(v: float, digits: int = 4) -> str:
    return "" if not math.isfinite(v) else f"{v:.{digits}f}"


def plus_minus(run: dict | None) -> str:
    """ ± the run's standard error, where it has one."""
    return f" ± {fmt(run['stderr_N'])}" if run and math.isfinite(run["stderr_N"]) else ""


def pct(a: float, b: float) -> str:
    return "" if not (math.isfinite(a) and math.isfinite(b) and b) else f"{100 * (a - b) / b:+.1f} %"


def mean_se_pct(ratios: list[float]) -> str:
    """The mean of relative differences in per cent, ± its standard error where there are two."""
    m, sd = mean_sd(ratios)
    se = f" ± {100 * sd / math.sqrt(len(ratios)):.1f}" if len(ratios) > 1 else ""
    return f"{100 * m:+.1f}{se} %"


def write(runs: list[dict], out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "curve.csv", "w", newline="") as f:
        keys = ["gap_d", "engine", "seed", "drag_5_20_N", "stderr_N", "report", "case"]
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in runs:
            w.writerow({k: ("single" if k == "gap_d" and r[k] is None else r[k]) for k in keys})

    singles = {e: [r for r in runs if r["gap_d"] is None and r["engine"] == e] for e in ENGINES}
    levels = {e: mean_sd([r["drag_5_20_N"] for r in singles[e]]) for e in ENGINES}
    gaps = sorted({r["gap_d"] for r in runs if r["gap_d"] is not None})

    def value(engine, gap, seed=1):
        for r in runs:
            if r["engine"] == engine and r["gap_d"] == gap and r["seed"] == seed:
                return r
        return None

    def over_seeds(engine, gap):
        vals = [r["drag_5_20_N"] for r in runs if r["engine"] == engine and r["gap_d"] == gap]
        return len(vals), *mean_sd(vals)

    def single(engine, seed):
        for r in singles[engine]:
            if r["seed"] == seed:
                return r["drag_5_20_N"]
        return math.nan

    def all_seeds(engine, gap):
        n, m, sd = over_seeds(engine, gap)
        return ("", math.nan) if n < 2 else (f"{fmt(m)} ± {fmt(sd)} ({n})", m)

    lines = [
        "# The velocity duo over 5-20 s on both engines, every separation that ran on dem",
        "",
        "Gathered by combine_velocity_duo.py from the reports " +
        ", ".join(f"`{n}`" for n in sorted({r['report'] for r in runs})) + ".",
        "",
        "- Drag per intruder (N), the mean over 5-20 s: dem's 20 s runs, box2d's 30 s runs.",
        "- Seed 1 is one packing per separation, the same for both engines; ± is the dem run's "
        "blocked standard error.",
        "- \"single, seed 1\": against the single intruder on the seed-1 packing of the same engine; "
        "\"single, mean\": against the mean of the single intruder over the seeds below.",
        "- The last two columns: box2d over every seed the reports hold (mean ± sd over the seeds, "
        "their number), against box2d's single-intruder mean.",
        "",
        "| (Dy - d_int)/d_int | dem, seed 1 (N) | box2d, seed 1 (N) | box2d against dem | "
        "dem against its single, seed 1 | dem against its single, mean | box2d against its "
        "single, seed 1 | box2d, all seeds (N) | box2d all seeds against its single, mean |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for g in gaps:
        d, b = value("dem", g), value("box2d", g)
        dv = d["drag_5_20_N"] if d else math.nan
        bv = b["drag_5_20_N"] if b else math.nan
        de = plus_minus(d)
        text, bm = all_seeds("box2d", g)
        lines.append(f"| {g:g} | {fmt(dv)}{de} | {fmt(bv)} | {pct(bv, dv)} | "
                     f"{pct(dv, single('dem', 1))} | {pct(dv, levels['dem'][0])} | "
                     f"{pct(bv, single('box2d', 1))} | {text} | {pct(bm, levels['box2d'][0])} |")
    for e in ENGINES:
        seeds = ", ".join(f"seed {r['seed']} {fmt(r['drag_5_20_N'])}" for r in singles[e])
        m, s = levels[e]
        n = len(singles[e])
        lines.append("")
        lines.append(f"Single intruder, {e}: {seeds}; mean {fmt(m)} N" +
                     (f", sd {fmt(s)} N, standard error {fmt(s / math.sqrt(n))} N." if n > 1 else "."))
    # Each packing against its own single intruder: the pair and the single intruder of one
    # seed start from packings made by that seed, on the same engine.
    columns = [(e, r["seed"]) for e in ENGINES for r in singles[e]
               if any(p["engine"] == e and p["seed"] == r["seed"] and p["gap_d"] is not None
                      for p in runs)]
    if columns:
        lines += [
            "",
            "## Each packing against its own single intruder",
            "",
            "Drag per intruder of the pair over 5-20 s against the single intruder's on the packing "
            "of the same seed and engine (a packing is made from its seed with its intruders in "
            "place, so the pair and the single intruder of one seed share the granular "
            "preparation, not the grains' positions). Blank: that run is not in the reports.",
            "",
            "| (Dy - d_int)/d_int | " +
            " | ".join(f"{e} seed {s}: drag (N), against its single" for e, s in columns) + " |",
            "|---|" + "---|" * len(columns),
        ]
        for g in gaps:
            cells = []
            for e, s in columns:
                r = value(e, g, s)
                cells.append("" if r is None else
                             f"{fmt(r['drag_5_20_N'])}, {pct(r['drag_5_20_N'], single(e, s))}")
            lines.append(f"| {g:g} | " + " | ".join(cells) + " |")
        lines.append("| single | " + " | ".join(f"{fmt(single(e, s))}" for e, s in columns) + " |")
    # box2d against dem on each packing both engines ran (seed 1 is the first table's column)
    both = sorted({r["seed"] for r in runs if r["engine"] == "dem" and r["seed"] != 1} &
                  {r["seed"] for r in runs if r["engine"] == "box2d"})
    for s in both:
        lines += ["", f"## box2d against dem on the seed-{s} packings", "",
                  "| (Dy - d_int)/d_int | dem (N) | box2d (N) | box2d against dem |",
                  "|---|---|---|---|"]
        for g in gaps + [None]:
            d, b = value("dem", g, s), value("box2d", g, s)
            if d is None or b is None:
                continue
            lines.append(f"| {'single' if g is None else f'{g:g}'} | {fmt(d['drag_5_20_N'])}{plus_minus(d)} | "
                         f"{fmt(b['drag_5_20_N'])} | {pct(b['drag_5_20_N'], d['drag_5_20_N'])} |")
    # The pair against the single intruder over the packings: per packing the ratio to its own
    # single intruder, then their mean and standard error over the packings that hold both.
    paired = {e: [s for e2, s in columns if e2 == e] for e in ENGINES}
    if any(len(v) >= 2 for v in paired.values()):
        lines += [
            "",
            "## The pair against the single intruder, over the packings",
            "",
            "Per packing (seed), the pair's drag per intruder over 5-20 s against the single "
            "intruder's on the same seed and engine; then the mean of those ratios over the seeds "
            "that hold both runs, ± its standard error (sd / sqrt(n)), and the range. A gap with "
            "one seed gives that seed's figure alone.",
            "",
            "| (Dy - d_int)/d_int | " + " | ".join(
                f"{e}: seeds | {e}: pair against own single, mean ± se | {e}: range"
                for e in ENGINES if paired[e]) + " |",
            "|---|" + "---|---|---|" * sum(1 for e in ENGINES if paired[e]),
        ]
        for g in gaps:
            cells = []
            for e in ENGINES:
                if not paired[e]:
                    continue
                ratios = [(s, value(e, g, s)["drag_5_20_N"] / single(e, s) - 1.0)
                          for s in paired[e] if value(e, g, s) is not None]
                if not ratios:
                    cells += ["", "", ""]
                    continue
                rs = [r for _, r in ratios]
                cells += [", ".join(str(s) for s, _ in ratios), mean_se_pct(rs),
                          f"{100 * min(rs):+.1f} to {100 * max(rs):+.1f} %" if len(rs) > 1 else ""]
            lines.append(f"| {g:g} | " + " | ".join(cells) + " |")
    # The curve's shape on each packing: every gap against the widest gap of the same seed and
    # engine, which leaves the single intruder (and its spread over packings) out.
    if gaps:
        wide = gaps[-1]
        seeds_of = {e: sorted({r["seed"] for r in runs if r["engine"] == e and r["gap_d"] == wide})
                    for e in ENGINES}
        if any(len(v) >= 2 for v in seeds_of.values()):
            lines += [
                "",
                f"## The curve on each packing against its widest gap ({wide:g})",
                "",
                f"Per seed, the pair's drag per intruder over 5-20 s at each gap against the pair's "
                f"at gap {wide:g} on the same seed and engine; then the mean over the seeds that "
                "hold both runs, ± its standard error, and the seeds.",
                "",
                "| (Dy - d_int)/d_int | " + " | ".join(
                    f"{e}: against gap {wide:g}, mean ± se | {e}: per seed"
                    for e in ENGINES if seeds_of[e]) + " |",
                "|---|" + "---|---|" * sum(1 for e in ENGINES if seeds_of[e]),
            ]
            for g in gaps[:-1]:
                cells = []
                for e in ENGINES:
                    if not seeds_of[e]:
                        continue
                    ratios = [(s, value(e, g, s)["drag_5_20_N"] / value(e, wide, s)["drag_5_20_N"]
                               - 1.0) for s in seeds_of[e] if value(e, g, s) is not None]
                    if not ratios:
                        cells += ["", ""]
                        continue
                    cells += [mean_se_pct([r for _, r in ratios]),
                              ", ".join(f"{s}: {100 * r:+.1f} %" for s, r in ratios)]
                lines.append(f"| {g:g} | " + " | ".join(cells) + " |")
    (out / "curve.md").write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colours = {"dem": "tab:red", "box2d": "tab:blue"}
    for e, off in (("dem", 0.0), ("box2d", 0.04)):
        pts = [value(e, g) for g in gaps]
        xs = [g + off for g, p in zip(gaps, pts) if p]
        ys = [p["drag_5_20_N"] for p in pts if p]
        es = [p["stderr_N"] if math.isfinite(p["stderr_N"]) else 0.0 for p in pts if p]
        label = {"dem": "dem, 20 s runs (seed 1)", "box2d": "box2d, 30 s runs (seed 1)"}[e]
        ax.errorbar(xs, ys, yerr=es if any(es) else None, fmt="o-" if e == "dem" else "s--",
                    color=colours[e], capsize=3, label=label)
        if e == "dem":  # dem's other packings, where a report holds them
            for s in sorted({r["seed"] for r in runs if r["engine"] == e and r["seed"] != 1
                             and r["gap_d"] is not None}):
                pts = [(g, value(e, g, s)) for g in gaps]
                pts = [(g, r) for g, r in pts if r is not None]
                ax.errorbar([g - 0.04 for g, _ in pts], [r["drag_5_20_N"] for _, r in pts],
                            yerr=[r["stderr_N"] if math.isfinite(r["stderr_N"]) else 0.0
                                  for _, r in pts], fmt="o", mfc="none", color=colours[e],
                            capsize=2, label=f"dem, 20 s runs (seed {s})")
        if e == "box2d":
            stats = [(g, *over_seeds(e, g)) for g in gaps]
            stats = [t for t in stats if t[1] >= 2]
            if stats:
                ax.errorbar([t[0] + 2 * off for t in stats], [t[2] for t in stats],
                            yerr=[t[3] for t in stats], fmt="^:", color=colours[e], alpha=0.45,
                            capsize=2, label=f"box2d, mean ± sd of {max(t[1] for t in stats)} seeds")
        m, s = levels[e]
        if math.isfinite(m):
            n = len(singles[e])
            ax.axhline(m, color=colours[e], lw=1, ls=":",
                       label=f"{e} single intruder, mean of {n} seed{'s' if n > 1 else ''}")
            if math.isfinite(s):
                ax.axhspan(m - s, m + s, color=colours[e], alpha=0.08)
    ax.set_xlabel("(Dy - d_int)/d_int")
    ax.set_ylabel("mean drag per intruder, 5-20 s (N)")
    ax.set_title("duo_velocity_dy (type IV duo, V = 2.7 mm/s), drag over 5-20 s: dem 20 s and box2d\n"
                 "30 s runs on seed 1 (open: dem, other seeds), box2d over all seeds; band: single sd",
                 fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "drag_vs_separation.png", dpi=110)
    plt.close(fig)

    if gaps:  # each packing's curve against its own widest gap
        wide = gaps[-1]
        fig, ax = plt.subplots(figsize=(8.5, 4.5))
        markers = {1: "o", 2: "s", 3: "^"}
        pairs = sorted({(r["engine"], r["seed"]) for r in runs if r["gap_d"] == wide},
                       key=lambda t: (ENGINES.index(t[0]), t[1]))
        for i, (e, s) in enumerate(pairs):
            ref = value(e, wide, s)["drag_5_20_N"]
            pts = [(g, value(e, g, s)) for g in gaps]
            pts = [(g, r["drag_5_20_N"] / ref) for g, r in pts if r is not None]
            off = 0.03 * (i - (len(pairs) - 1) / 2)
            ax.plot([g + off for g, _ in pts], [v for _, v in pts], ls="-" if e == "dem" else "--",
                    marker=markers.get(s, "D"), color=colours[e], alpha=1.0 if e == "dem" else 0.55,
                    mfc="none" if s != 1 else colours[e], label=f"{e}, seed {s}")
        ax.axhline(1.0, color="k", lw=1, ls=":", label=f"the pair at gap {wide:g}, same packing")
        ax.set_xlabel("(Dy - d_int)/d_int")
        ax.set_ylabel(f"drag per intruder / the pair's at gap {wide:g}, 5-20 s")
        ax.set_title(f"duo_velocity_dy (type IV duo, V = 2.7 mm/s): each packing against its own "
                     f"gap {wide:g},\n5-20 s; dem 20 s runs, box2d 30 s runs", fontsize=9)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / "drag_against_widest_gap.png", dpi=110)
        plt.close(fig)

    if not columns:
        return
    fig, ax = plt.subplots(figsize=(8.5, 4.5))
    markers = {1: "o", 2: "s", 3: "^"}
    for i, (e, s) in enumerate(columns):
        ref = single(e, s)
        pts = [(g, value(e, g, s)) for g in gaps]
        pts = [(g, r["drag_5_20_N"] / ref) for g, r in pts if r is not None]
        off = 0.03 * (i - (len(columns) - 1) / 2)
        ax.plot([g + off for g, _ in pts], [v for _, v in pts], ls="-" if e == "dem" else "--",
                marker=markers.get(s, "D"), color=colours[e], alpha=1.0 if e == "dem" else 0.55,
                mfc="none" if s != 1 else colours[e], label=f"{e}, seed {s}")
    ax.axhline(1.0, color="k", lw=1, ls=":", label="the single intruder on the same packing")
    ax.set_xlabel("(Dy - d_int)/d_int")
    ax.set_ylabel("drag per intruder / single intruder's, 5-20 s")
    ax.set_title("duo_velocity_dy (type IV duo, V = 2.7 mm/s): each packing against its own single\n"
                 "intruder, 5-20 s; dem 20 s runs, box2d 30 s runs", fontsize=9)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "drag_against_own_single.png", dpi=110)
    plt.close(fig)


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print("usage: combine_velocity_duo.py OUT_DIR REPORT_DIR...", file=sys.stderr)
        return 2
    reports = [Path(p) for p in argv[1:]]
    for r in reports:
        if not r.is_dir():
            print(f"error: {r}: not a directory", file=sys.stderr)
            return 2
    try:
        runs = gather(reports)
    except InputError as e:
        print(e, file=sys.stderr)
        return 2
    write(runs, Path(argv[0]))
    print(f"{len(runs)} runs -> {argv[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
