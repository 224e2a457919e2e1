"""The report's PNG plots (matplotlib, Agg backend). Each names its series, engine and run
length in its title. A plot whose cases are absent from the sweep is not drawn."""

from __future__ import annotations

import io
import math
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .files import FRAME_LIMIT, BoundedReadError, read_bytes_bounded  # noqa: E402
from .model import Sweep  # noqa: E402
from .row import TRANSVERSE_PAIR  # noqa: E402
from .stats import mean_sd  # noqa: E402
from .table import over_seeds  # noqa: E402


def _finite(*values) -> bool:
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)


def describe(sweep: Sweep, rows: list[dict]) -> str:
    """'series X, engine box2d, runs 0.2 s' for plot titles."""
    engines = sorted({str(r["engine"]) for r in rows if r.get("engine")})
    lengths = [r["run_length_s"] for r in rows if _finite(r.get("run_length_s"))]
    if not lengths:
        length = "no run finished"
    elif max(lengths) - min(lengths) < 1e-9:
        length = f"runs {min(lengths):.3g} s"
    else:
        length = f"runs {min(lengths):.3g}-{max(lengths):.3g} s"
    return f"series {sweep.name}, engine {'/'.join(engines) or '?'}, {length}"


def _save(fig, path: Path, written: list[Path], dpi: int = 110) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    written.append(path)


ENGINE_COLOURS = {"box2d": "tab:blue", "dem": "tab:red"}


def _by_engine(pts: list[dict]) -> list[tuple[str, list[dict]]]:
    engines = sorted({str(r.get("engine", "")) for r in pts})
    return [(e, [r for r in pts if str(r.get("engine", "")) == e]) for e in engines]


def _seeds_label(curve: list[dict]) -> str:
    seeds = sorted({seed for point in curve for seed in point["seeds"]}, key=lambda v: (len(v), v))
    return ", ".join(seeds)


def _reference_name(reference: dict) -> str:
    """"single intruder" for a single-intruder reference, else what the reference run is."""
    if reference.get("arrangement") == "single":
        return "single intruder"
    return f"reference {reference.get('case', '')} ({reference.get('arrangement', '')})"


def _reference_levels(references) -> list[tuple[str, list[dict]]]:
    finite = [r for r in references or () if _finite(r.get("drag_mean_N"))]
    return _by_engine(finite)


def drag_vs_separation(sweep, rows, out, written, references=()):
    """Mean drag per intruder against (Dy - d_int)/d_int, per engine. A series run on one seed
    plots each case with its blocked standard error; on several seeds, every seed's value (small
    markers) and the mean over the seeds with their sample standard deviation. Single-intruder
    references: one level per run, or per engine the mean over its seeds with a +/- sd band."""
    pts = [r for r in rows if r.get("arrangement") == "type_IV" and r.get("mode") == "velocity"
           and _finite(r.get("gap_d"), r.get("drag_mean_N"))]
    if not pts:
        return
    pts.sort(key=lambda r: r["gap_d"])
    if len({round(r["gap_d"], 9) for r in pts}) == 1 and len(pts) > 1:
        drag_by_case(sweep, pts, out, written, references)  # a series at one separation
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for engine, sel in _by_engine(pts):
        lengths = sorted({f"{r['run_length_s']:.3g}" for r in sel if _finite(r.get("run_length_s"))})
        colour = ENGINE_COLOURS.get(engine)
        curve = over_seeds(sel, "gap_d", "drag_mean_N")
        if max(point["n"] for point in curve) == 1:
            ax.errorbar([r["gap_d"] for r in sel], [r["drag_mean_N"] for r in sel],
                        yerr=[r["drag_stderr_N"] if _finite(r["drag_stderr_N"]) else 0 for r in sel],
                        fmt="o-", capsize=3, color=colour,
                        label=f"duo, mean over the two intruders ({engine}, {'/'.join(lengths)} s)")
            continue
        ax.plot([point["x"] for point in curve for _ in point["values"]],
                [v for point in curve for v in point["values"]], ".", color=colour, alpha=0.45,
                label=f"duo, each seed ({engine})")
        ax.errorbar([point["x"] for point in curve], [point["mean"] for point in curve],
                    yerr=[point["sd"] if _finite(point["sd"]) else 0 for point in curve],
                    fmt="o-", capsize=3, color=colour,
                    label=f"duo, mean ± sd over seeds {_seeds_label(curve)} ({engine}, "
                    f"{'/'.join(lengths)} s)")
    for engine, levels in _reference_levels(references):
        colour = ENGINE_COLOURS.get(str(engine), "k")
        if len(levels) == 1:
            reference = levels[0]
            level, err = reference["drag_mean_N"], reference.get("drag_stderr_N", math.nan)
            label = (f"{_reference_name(reference)} ({reference['engine']}, {reference['run_length_s']:.3g} s"
                     + (f", seed {reference['seed']})" if reference.get("seed", "") != "" else ")"))
        else:
            level, err = mean_sd([r["drag_mean_N"] for r in levels])
            lengths = sorted({f"{r['run_length_s']:.3g}" for r in levels if _finite(r.get("run_length_s"))})
            seeds = ", ".join(str(r.get("seed", "?")) for r in levels)
            names = sorted({_reference_name(r) for r in levels})
            label = (f"{' / '.join(names)}, mean ± sd over seeds {seeds} ({engine}, "
                     f"{'/'.join(lengths)} s)")
        ax.axhline(level, color=colour, ls="--", label=label)
        if _finite(err):
            ax.axhspan(level - err, level + err, color=colour, alpha=0.1)
    ax.set_xlabel(r"$(\Delta y - d_{int})/d_{int}$")
    ax.set_ylabel("mean drag per intruder (N)")
    ax.set_title("Drag vs separation\n" + describe(sweep, pts), fontsize=9)
    ax.legend(fontsize=7)
    _save(fig, out / "drag_vs_separation.png", written)


def drag_by_case(sweep, pts, out, written, references=()):
    """drag_by_case.png: the mean drag per intruder of every case (blocked standard error) for
    a series whose cases share one separation (the sensitivity runs), with the references."""
    pts = sorted(pts, key=lambda r: (str(r.get("engine", "")), str(r.get("case", ""))))
    fig, ax = plt.subplots(figsize=(max(6.4, 1.2 * len(pts) + 2), 4.4))
    x = list(range(len(pts)))
    for i, r in enumerate(pts):
        ax.errorbar([i], [r["drag_mean_N"]],
                    yerr=[r["drag_stderr_N"] if _finite(r.get("drag_stderr_N")) else 0], fmt="o",
                    capsize=3, color=ENGINE_COLOURS.get(str(r.get("engine", ""))))
    for reference in references or ():
        if not _finite(reference.get("drag_mean_N")):
            continue
        colour = ENGINE_COLOURS.get(str(reference.get("engine")), "k")
        level, err = reference["drag_mean_N"], reference.get("drag_stderr_N", math.nan)
        ax.axhline(level, color=colour, ls="--",
                   label=f"{_reference_name(reference)} ({reference['engine']}, "
                   f"{reference['run_length_s']:.3g} s)")
        if _finite(err):
            ax.axhspan(level - err, level + err, color=colour, alpha=0.1)
    ax.set_xticks(x)
    ax.set_xticklabels([f"{r['case']}\n({r.get('engine', '')}, {r['run_length_s']:.3g} s)"
                        for r in pts], fontsize=7)
    ax.set_ylabel("mean drag per intruder (N)")
    ax.set_title(f"Drag per case, (Dy - d_int)/d_int = {pts[0]['gap_d']:.3g}\n"
                 + describe(sweep, pts), fontsize=9)
    if references:
        ax.legend(fontsize=7)
    _save(fig, out / "drag_by_case.png", written)


def network_vs_separation(sweep, rows, out, written):
    """Z and rho (whole cell and moving region of interest) against the separation, per engine;
    on several seeds, the mean over the seeds with their sample standard deviation."""
    pts = [r for r in rows if r.get("mode") == "velocity" and r.get("arrangement") == "type_IV"
           and _finite(r.get("gap_d"), r.get("Z_cell"))]
    if not pts:
        return
    pts.sort(key=lambda r: r["gap_d"])
    groups = _by_engine(pts)
    several = False
    fig, (az, ar) = plt.subplots(1, 2, figsize=(9, 3.8))
    for engine, sel in groups:
        tag = f", {engine}" if len(groups) > 1 else ""
        for region, style in (("cell", "o-"), ("moving_roi", "s--")):
            kw = {"color": ENGINE_COLOURS.get(engine)} if len(groups) > 1 else {}
            for axis, quantity in ((az, "Z"), (ar, "rho")):
                curve = over_seeds(sel, "gap_d", f"{quantity}_{region}")
                several = several or any(point["n"] > 1 for point in curve)
                sd = [point["sd"] if _finite(point["sd"]) else 0 for point in curve]
                axis.errorbar([point["x"] for point in curve], [point["mean"] for point in curve],
                              yerr=sd if any(sd) else None, fmt=style, capsize=2,
                              label=region.replace("_", " ") + tag, **kw)
    for a, name in ((az, "coordination number Z"), (ar, r"fabric anisotropy $\rho$")):
        a.set_xlabel(r"$(\Delta y - d_{int})/d_{int}$")
        a.set_ylabel(name + (" (mean ± sd over seeds)" if several else ""))
        a.legend(fontsize=8)
    fig.suptitle("Z and rho vs separation\n" + describe(sweep, pts), fontsize=9)
    _save(fig, out / "network_vs_separation.png", written)


def final_vs_initial_separation(sweep, rows, out, written):
    pts = [r for r in rows if r.get("mode") == "thrust" and r.get("arrangement") in TRANSVERSE_PAIR
           and _finite(r.get("gap_d"), r.get("final_gap_d"))]
    if not pts:
        return
    groups = _by_engine(pts)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for engine, by_engine in groups:
        for arrangement, marker in (("type_I", "^"), ("type_II", "v"), ("type_III", "D"),
                                    ("type_IV", "o")):
            sel = [r for r in by_engine if r["arrangement"] == arrangement]
            if sel:
                kw = {"color": ENGINE_COLOURS.get(engine), "mfc": "none" if engine == "dem" else
                      ENGINE_COLOURS.get(engine)} if len(groups) > 1 else {}
                ax.plot([r["gap_d"] for r in sel], [r["final_gap_d"] for r in sel], marker,
                        ls="none", label=arrangement.replace("_", " ")
                        + (f", {engine}" if len(groups) > 1 else ""), **kw)
    ax.axhline(1.0, color="k", ls="--", label=r"$(\Delta y_f - d_{int})/d_{int} = 1$")
    lo = min(0.0, min(r["gap_d"] for r in pts))
    hi = max(r["gap_d"] for r in pts)
    ax.plot([lo, hi], [lo, hi], color="0.6", lw=0.8, label="separation kept")
    ax.set_xlabel(r"initial $(\Delta y - d_{int})/d_{int}$")
    ax.set_ylabel(r"final $(\Delta y_f - d_{int})/d_{int}$")
    ax.set_title("Final vs initial transverse separation (thrust)\n" + describe(sweep, pts),
                 fontsize=9)
    ax.legend(fontsize=7)
    _save(fig, out / "final_vs_initial_separation.png", written)


def thrust_drag_per_intruder(sweep, rows, out, written):
    pts = [r for r in rows if r.get("mode") == "thrust" and _finite(r.get("drag_mean_N"))]
    if not pts:
        return
    roles = []
    for r in pts:
        for k in r:
            if k.startswith("drag_") and k.endswith("_N") and not k.endswith("_stderr_N") \
                    and k not in ("drag_mean_N", "drag_stderr_N") and k not in roles:
                roles.append(k)
    fig, ax = plt.subplots(figsize=(max(6.4, 0.5 * len(pts) * max(1, len(roles))), 4.4))
    width = 0.8 / max(1, len(roles))
    for j, key in enumerate(roles):
        xs = [i + (j - (len(roles) - 1) / 2) * width for i in range(len(pts))]
        ys = [r.get(key, math.nan) for r in pts]
        es = [r.get(key[:-2] + "_stderr_N", 0) for r in pts]
        es = [e if _finite(e) else 0 for e in es]
        ax.bar(xs, ys, width, yerr=es, capsize=2, label=key[5:-2].replace("_", " "))
    ax.set_xticks(range(len(pts)))
    ax.set_xticklabels([r["case"] for r in pts], rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("mean drag (N)")
    ax.set_title("Drag per intruder under thrust (leaders vs trailers)\n" + describe(sweep, pts),
                 fontsize=9)
    ax.legend(fontsize=8)
    _save(fig, out / "thrust_drag_per_intruder.png", written)


def _group_label(r: dict) -> str:
    """single / type IV (0, 1.88) / type III (2.5, 1.25): the group apart from its thrust."""
    if r.get("arrangement") == "single":
        return "single"
    return f"{r.get('arrangement', '').replace('_', ' ')} ({r['dx_d']:.3g}, {r['dy_d']:.3g})"


def thrust_map(sweep, rows, out, written):
    """The thrust regime map, when the cases sweep driving.thrust: per group (and seed,
    engine), against the thrust per intruder, the crossing time (reached: filled; implied
    by the creep speed of a capped run: open, ± its error; stalled: a cross at the bottom),
    the distance covered, the drag over the thrust and the final transverse separation."""
    pts = [r for r in rows if r.get("mode") == "thrust" and _finite(r.get("driving.thrust"))]
    if len({r["driving.thrust"] for r in pts}) < 2:
        return
    curves: dict[tuple, list[dict]] = {}
    for r in pts:
        curves.setdefault((_group_label(r), r.get("engine", ""), r.get("seed", "")), []).append(r)
    labels = sorted({k[0] for k in curves})
    colours = {g: f"C{k % 10}" for k, g in enumerate(labels)}
    several = len({k[1:] for k in curves}) > 1
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.2))
    (ax_t, ax_x), (ax_f, ax_s) = axes
    finite_t = [r["crossing_s"] for r in pts if _finite(r.get("crossing_s"))]
    stall_y = min(finite_t) / 3 if finite_t else 0.1
    for (group, engine, seed), curve in sorted(curves.items()):
        curve.sort(key=lambda r: r["driving.thrust"])
        f = [r["driving.thrust"] for r in curve]
        name = group + (f", {engine} seed {seed}" if several else "")
        kw = {"color": colours[group]}
        reached = [r for r in curve if r.get("crossing") == "reached"]
        implied = [r for r in curve if r.get("crossing") == "implied"]
        stalled = [r for r in curve if r.get("crossing") in ("stalled", "not moving")]
        line = [r for r in curve if _finite(r.get("crossing_s"))]
        ax_t.plot([r["driving.thrust"] for r in line], [r["crossing_s"] for r in line], "-",
                  lw=0.8, **kw)
        ax_t.plot([r["driving.thrust"] for r in reached], [r["crossing_s"] for r in reached],
                  "o", label=name, **kw)
        if implied:
            ax_t.errorbar([r["driving.thrust"] for r in implied],
                          [r["crossing_s"] for r in implied],
                          yerr=[r["crossing_stderr_s"] if _finite(r.get("crossing_stderr_s"))
                                else 0 for r in implied], fmt="o", mfc="none", capsize=2, **kw)
        ax_t.plot([r["driving.thrust"] for r in stalled], [stall_y] * len(stalled), "x", **kw)
        ax_x.plot(f, [r["travel_m"] for r in curve], "o-", lw=0.8, label=name, **kw)
        ax_f.plot(f, [r["drag_mean_N"] / r["driving.thrust"] for r in curve], "o-", lw=0.8,
                  label=name, **kw)
        if group != "single":
            ax_s.plot(f, [r["final_gap_d"] for r in curve], "o-", lw=0.8, label=name, **kw)
    ax_t.set_yscale("log")
    ax_t.set_ylabel("time to the far wall (s)")
    ax_t.set_title("crossing time: reached (filled), implied by the creep (open);\n"
                   "x at the bottom: stalled", fontsize=9)
    ax_x.set_ylabel("distance covered by the group (m)")
    ax_x.set_title("distance covered (to the far wall, the stall or the cap)", fontsize=9)
    ax_f.set_ylabel("mean drag / thrust")
    ax_f.ticklabel_format(axis="y", useOffset=False)
    ax_f.set_title("drag against the thrust", fontsize=9)
    ax_s.axhline(1.0, color="k", ls="--", lw=0.8)
    ax_s.set_ylabel(r"final $(\Delta y_f - d_{int})/d_{int}$")
    ax_s.set_title("final transverse separation (dashed: the paper's 1)", fontsize=9)
    for ax in axes.flat:
        ax.set_xscale("log")
        ax.set_xlabel("thrust per intruder (N)")
        ax.grid(alpha=0.3, which="both")
    ax_x.legend(fontsize=7)
    fig.suptitle("Thrust regime map\n" + describe(sweep, pts), fontsize=10)
    fig.tight_layout()
    _save(fig, out / "thrust_map.png", written)


def separation_time_series(sweep, rows, out, written, max_cases=48):
    """Dx(t) and Dy(t) of the pair each thrust case is about (trajectories.csv), per case."""
    by_name = {r["case"]: r for r in rows}
    cases = []
    for c in sweep.cases:
        r = by_name.get(c.name)
        if c.status != "completed" or not r or r.get("mode") != "thrust":
            continue
        pair = TRANSVERSE_PAIR.get(r.get("arrangement", ""))
        t = c.run.trajectories()
        if pair and {"t_s", pair + "_dx_m", pair + "_dy_m"} <= set(t.columns):
            cases.append((c, r, t, pair))
    if len(cases) < 1:
        return
    cases = cases[:max_cases]
    fig, (ax_x, ax_y) = plt.subplots(1, 2, figsize=(12, 4.8))
    for c, r, t, pair in cases:
        d = _intruder_diameter(c)
        times = t.column("t_s")
        line, = ax_y.plot(times, [v / d for v in t.column(pair + "_dy_m")], lw=0.8, label=c.name)
        ax_x.plot(times, [v / d for v in t.column(pair + "_dx_m")], lw=0.8, color=line.get_color())
    ax_y.axhline(2.0, color="k", ls="--", lw=0.8)
    ax_x.set_ylabel(r"$\Delta x / d_{int}$")
    ax_y.set_ylabel(r"$\Delta y / d_{int}$ (dashed: gap 1)")
    for ax in (ax_x, ax_y):
        ax.set_xlabel("t (s)")
        ax.set_xscale("symlog", linthresh=1.0)
        ax.grid(alpha=0.3)
    ax_y.legend(fontsize=6, ncol=2)
    fig.suptitle("Separation of the pair against time (thrust)\n" + describe(sweep, rows),
                 fontsize=9)
    fig.tight_layout()
    _save(fig, out / "separation_time_series.png", written)


def _intruder_diameter(case) -> float:
    """The case's intruder diameter, m (its resolved scene)."""
    try:
        return float(case.run.scene.get("intruders", {}).get("diameter"))
    except (TypeError, ValueError):
        return math.nan


def drag_time_series(sweep, rows, out, written, max_cases=12):
    cases = [c for c in sweep.cases if c.status == "completed"
             and {"t_s", "drag_mean_N"} <= set(c.run.intruders().columns)]
    cases = cases[:max_cases]
    if not cases:
        return
    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    for c in cases:
        t = c.run.intruders()
        times = sorted(set(t.column("t_s")))
        # Mean over the intruders at each sample of drag_mean_N (the mean over the steps
        # since the previous sample).
        by_time: dict[float, list[float]] = {}
        for tt, v in zip(t.column("t_s"), t.column("drag_mean_N")):
            by_time.setdefault(tt, []).append(v)
        ax.plot(times, [sum(by_time[x]) / len(by_time[x]) for x in times], lw=0.9, label=c.name)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("drag, mean over intruders (N)")
    ax.set_title("Drag time series\n" + describe(sweep, rows), fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    _save(fig, out / "drag_time_series.png", written)


def frame_strip(sweep, rows, out, written, case_name=None, granbox=None, count=4):
    """A strip of `count` frames of one case: the run's own frames, or frames drawn from its
    snapshots with `granbox render`."""
    complete = [c for c in sweep.cases if c.status == "completed"]
    case = next((c for c in sweep.cases if c.name == case_name), None) if case_name else \
        (complete[0] if complete else None)
    if case is None:
        return f"no case {case_name!r} to draw" if case_name else None
    frames = case.run.frames()
    if not frames and granbox and (case.run.path / "snapshots").is_dir():
        target = out / "frames" / case.name.replace("/", "__")
        length = (case.run.summary or {}).get("simulated_time_s", 0) or 0
        every = max(length / (count - 1), 1e-9) if length else 0
        cmd = [granbox, "render", str(case.run.path), "-o", str(target), "--size", "480x480",
               "--follow", "--force"] + (["--every", repr(every)] if every else [])
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            return f"granbox render failed for {case.name}: {done.stderr.strip()[-300:]}"
        frames = sorted(target.glob("*.png"))
    if not frames:
        return f"case {case.name} has no frames nor snapshots to draw"
    step = max(1, (len(frames) - 1) // (count - 1)) if len(frames) > count else 1
    chosen = frames[::step][:count]
    images = []
    for f in chosen:  # read as every file of the report is (no FIFO, no huge file)
        try:
            images.append(plt.imread(io.BytesIO(read_bytes_bounded(f, FRAME_LIMIT,
                                                                   "a PNG frame"))))
        except (OSError, BoundedReadError) as e:
            return f"no frame strip for {case.name}: {e}"
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.2 * len(chosen), 3.6))
    axes = axes if len(chosen) > 1 else [axes]
    for a, f, image in zip(axes, chosen, images):
        a.imshow(image)
        a.set_axis_off()
        a.set_title(f.stem, fontsize=8)
    fig.suptitle(f"case {case.name}: frames\n" + describe(sweep, [r for r in rows
                                                                  if r["case"] == case.name]),
                 fontsize=9)
    _save(fig, out / f"frames_{case.name.replace('/', '__')}.png", written, dpi=60)
    return None


def all_plots(sweep: Sweep, rows: list[dict], out: Path, references=(), frames=None,
              granbox=None) -> tuple[list[Path], list[str]]:
    """Draws every plot that the sweep has cases for; returns (files, notes)."""
    written: list[Path] = []
    notes: list[str] = []
    # Plots show completed runs only; the others are listed in the table and report.md.
    rows = [r for r in rows if r.get("status") == "completed"]
    left_out = len(sweep.cases) - len(rows)
    if left_out:
        notes.append(f"{left_out} case(s) not completed are left out of the plots")
    if isinstance(references, dict):
        references = [references]
    drag_vs_separation(sweep, rows, out, written, references)
    network_vs_separation(sweep, rows, out, written)
    final_vs_initial_separation(sweep, rows, out, written)
    thrust_drag_per_intruder(sweep, rows, out, written)
    thrust_map(sweep, rows, out, written)
    separation_time_series(sweep, rows, out, written)
    drag_time_series(sweep, rows, out, written)
    note = frame_strip(sweep, rows, out, written, frames, granbox)
    if note:
        notes.append(note)
    return written, notes
