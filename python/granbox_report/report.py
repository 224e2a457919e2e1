"""granbox report: the table (CSV + Markdown) and the plots (PNG) of a sweep directory."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .files import BoundedReadError
from .load import SweepFormatError, load_sweep, load_sweeps
from .model import Sweep, UnknownCaseError
from .row import case_row
from .table import (drag_windows, engine_pairs, markdown_table, pairs_markdown, parse_windows,
                    seed_spread, series_variation, spread_markdown, variation_markdown,
                    windows_markdown, write_csv)


def reference_row(path: str | Sweep) -> dict | None:
    """The single-intruder level: a run directory, or the first completed case of a sweep
    (a path, or the sweep read from it)."""
    sweep = load_sweep(path) if not isinstance(path, Sweep) else path
    for case in sweep.cases:
        if case.status == "completed":
            return case_row(case)
    return None


def _shown(path) -> str:
    """A directory or file as the report names it: a relative path as given, an absolute one
    by its name, not by the machine the report was made on (sweep.json has the full path)."""
    p = Path(str(path).rstrip("/") or "/")
    return p.name or str(p) if p.is_absolute() else str(p)


def write_report(sweep_dirs: list[str], out_dir: str | None = None, frames: str | None = None,
                 reference: str | list[str] | None = None, granbox: str | None = None,
                 windows: list[float] | None = None, cases: list[str] | None = None) -> int:
    sweep = load_sweeps(sweep_dirs)
    if cases:
        sweep = sweep.select(cases)
    references = [reference] if isinstance(reference, str) else list(reference or [])
    # Every directory is read (and a bad one refused) before anything is written.
    reference_sweeps = {r: load_sweep(r) for r in references}
    out = Path(out_dir) if out_dir else sweep.path / "report"
    out.mkdir(parents=True, exist_ok=True)
    rows = sweep.table()
    value_keys: list[str] = []
    for c in sweep.cases:
        value_keys += [k for k in c.values if k not in value_keys]
    write_csv(rows, out / "cases.csv")
    pairs = engine_pairs(rows, cases=sweep.cases)
    if pairs:
        write_csv(pairs, out / "engines.csv")
    spread = seed_spread(rows)
    if spread:
        write_csv(spread, out / "seeds.csv")
    variation = series_variation(rows)
    if variation:
        write_csv(variation, out / "variation.csv")

    refs = [(r, reference_row(reference_sweeps[r])) for r in references]
    for path, row in refs:
        if row is None:
            print(f"warning: reference {path} has no completed run", file=sys.stderr)
    refs = [(path, row) for path, row in refs if row is not None]
    window_rows: list[dict] = []
    if windows:
        window_rows = drag_windows(sweep.cases, windows)
        for path, _ in refs:
            for r in drag_windows(reference_sweeps[path].cases[:1], windows):
                r["case"] = f"reference {Path(path).name}"
                window_rows.append(r)
        if window_rows:
            write_csv(window_rows, out / "windows.csv")
    plot_files, notes = [], []
    try:
        from . import plots  # noqa: PLC0415 (matplotlib is optional)
    except ImportError as e:
        notes.append(f"no plots: matplotlib is not importable ({e}); Debian: apt-get install "
                     "python3-matplotlib")
        print(f"warning: {notes[-1]}", file=sys.stderr)
    else:
        plot_files, plot_notes = plots.all_plots(sweep, rows, out, [r for _, r in refs], frames, granbox)
        for n in plot_notes:
            print(f"note: {n}", file=sys.stderr)
        notes += plot_notes

    lengths = sorted({f"{r['run_length_s']:.3g} s" for r in rows
                      if isinstance(r.get("run_length_s"), float) and r["run_length_s"] == r["run_length_s"]})
    md = [f"# Sweep {sweep.name}", "",
          f"Sweep director{'ies' if len(sweep_dirs) > 1 else 'y'} "
          f"{', '.join(f'`{_shown(d)}`' for d in sweep_dirs)}; series "
          f"{', '.join(f'`{_shown(p)}`' for p in str(sweep.manifest.get('source', '?')).split(', '))}"
          + (f", overrides {' '.join(sweep.manifest['overrides'])}" if sweep.manifest.get("overrides") else "")
          + ".", "",
          f"{len(sweep.cases)} cases; run lengths reached (simulated time): {', '.join(lengths) or 'none'}.",
          "Drag: time average over every step after run.drag_skip, ± blocked standard error. "
          "Z, N, rho: time averages (cell = whole cell, moving_roi = the square that moves with "
          "the intruders). final_dy_d: final transverse separation / d_int of the pair the "
          "arrangement is about. Every column: cases.csv.", ""]
    missing = sweep.incomplete()
    if missing:
        md += ["## Cases not complete", ""]
        for c in missing:
            attempts = len(c.attempts)
            reason = c.run.reason.removeprefix(f"{c.status}: ").removeprefix(c.status)
            md.append(f"- `{c.name}`: {c.status}" + (f" after {attempts} attempt(s)" if attempts else "")
                      + (f": {reason}" if reason else "")
                      + (f"; log `{c.log}`" if c.log else ""))
        md += ["", "Their rows in the table have no values (the reason column says why); "
               "no mean, plot or comparison takes them in."]
        md.append("")
    for path, ref in refs:
        # The reference is the single intruder in the study, but any run can be one (the
        # sensitivity series is set against the run it changes one thing in).
        what = ("Single-intruder reference" if ref.get("arrangement") == "single" else
                f"Reference run, case {ref.get('case', '')} ({ref.get('arrangement', '')})")
        md += [f"{what} (`{_shown(path)}`): {ref['drag_mean_N']:.4g} ± "
               f"{ref['drag_stderr_N']:.2g} N ({ref['engine']}, {ref['run_length_s']:.3g} s).", ""]
    md += ["## Cases", "", markdown_table(rows, value_keys)]
    if pairs:
        md += [f"## {pairs[0]['engine']} against {pairs[0]['reference']}", "",
               f"The {len(pairs)} case(s) completed on both engines (every column: engines.csv). "
               "rel = (other - reference)/|reference|; \"in stderr\": the drag difference in "
               "combined standard errors; run length: simulated time to the end condition "
               "(under thrust, the crossing time to the far wall); gap diff: difference of the "
               "final (Dy - d_int)/d_int. Where the two runs differ in length, the drag is also "
               "given over the window both ran (the latest drag_skip to the shorter run's "
               "end, from intruders.csv as in the time windows).", "", pairs_markdown(pairs)]
    if spread:
        md += ["## Spread over seeds", "",
               "The same case on several seeds (packings), per engine: mean ± sample standard "
               "deviation over the seeds (every column: seeds.csv). A difference between the "
               "engines larger than these spreads is the engine's, not the packing's.", "",
               spread_markdown(spread)]
    if variation:
        md += ["## Variation along the series against the spread over seeds", "",
               "Per series, engine and quantity, over the cases completed on two seeds or more: "
               "a one-way analysis of variance. \"sd between the cases\": the standard deviation "
               "of the cases' means over their seeds; \"sd over seeds\": the pooled standard "
               "deviation of one run about its case's mean; F: the ratio of their mean squares; "
               "p: the chance that the packings alone spread the cases' means this much (normal "
               "errors of equal spread). A small p (say below 0.05) says the cases differ beyond "
               "the packing; a large one, that this many seeds cannot tell them apart. Where "
               "every case ran on the same seeds, the seed is also taken as a second factor "
               "(a two-way analysis without interaction): packings made from one seed start from "
               "the same random draws, so a seed can shift every case together. \"Seeds as blocks\" "
               "tests the cases once that shift is taken out; \"seed effect\" tests the shift "
               "itself (every column: variation.csv).", "", variation_markdown(variation)]
    if window_rows:
        md += ["## Drag in time windows", "",
               "Mean drag per intruder (N) over each window (t0, t1] of simulated time: the "
               "mean over every step, from the sample intervals that end in it (intruders.csv), "
               "averaged over the intruders. A window a run ended inside covers what it ran "
               "(run length); every column: windows.csv.", "",
               windows_markdown(window_rows, windows)]
    if plot_files:
        md += ["## Plots", ""] + [f"![{p.stem}]({p.name})" for p in plot_files] + [""]
    if notes:
        md += ["## Notes", ""] + [f"- {n}" for n in notes] + [""]
    (out / "report.md").write_text("\n".join(md))
    print(f"report of {sweep.name}: {out / 'cases.csv'}, {out / 'report.md'}, "
          f"{len(plot_files)} plots; {len(missing)} of {len(sweep.cases)} cases not complete",
          file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="granbox report", description=__doc__)
    p.add_argument("sweep_dirs", nargs="+", help="sweep or run directories (one table)")
    p.add_argument("-o", "--output", help="report directory (default SWEEP_DIR/report)")
    p.add_argument("--frames", help="case whose frame strip is drawn (default: the first "
                                    "completed case)")
    p.add_argument("--reference", action="append", default=[],
                   help="run or sweep directory of the single-intruder reference (repeatable: "
                        "one level per engine)")
    p.add_argument("--granbox", help="granbox executable, to draw frames from snapshots")
    p.add_argument("--windows", help="edges of time windows, s, comma-separated (e.g. "
                                     "5,20,30,60,100): a table of the mean drag in each")
    p.add_argument("--cases", help="only these cases, comma-separated names within their "
                                   "series (e.g. gap_0.5,gap_1.5): the report of a sweep run "
                                   "with granbox sweep --cases")
    a = p.parse_args(argv)
    try:
        windows = parse_windows(a.windows) if a.windows else None
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    cases = [n.strip() for n in a.cases.split(",")] if a.cases is not None else None
    if cases is not None and (not cases or any(not n for n in cases)):
        print(f"error: --cases {a.cases!r}: a comma-separated list of case names", file=sys.stderr)
        return 2
    try:  # write_report selects the cases before it writes anything
        return write_report(a.sweep_dirs, a.output, a.frames, a.reference, a.granbox, windows,
                            cases)
    except (FileNotFoundError, UnknownCaseError, SweepFormatError, BoundedReadError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
