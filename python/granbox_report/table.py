"""The report's tables over the rows of a sweep's cases (row.py: one row per case), written
as CSV and Markdown: the cases, the same case on two engines (engine_pairs), over seeds
(seed_spread, over_seeds), the variation along a series (series_variation, with stats.py's
analyses of variance) and the drag in time windows (drag_windows, from the runs' intruders.csv).
Builds on the model (model.py), never on the reader (load.py)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

from .model import Case
# The row of one case and the statistics were written here before row.py and stats.py held
# them: importable from here as before (``from granbox_report.table import f_survival``).
from .row import MEASURED_COLUMNS, TRANSVERSE_PAIR, case_row, transverse_pair  # noqa: F401
from .stats import betainc, blocked_anova, f_survival, mean_sd, one_way_anova  # noqa: F401


def _columns(rows: list[dict]) -> list[str]:
    names: list[str] = []
    for r in rows:
        for k in r:
            if k not in names:
                names.append(k)
    return names


def _text(value, digits: int = 4) -> str:
    if isinstance(value, float):
        if math.isnan(value):
            return ""
        return f"{value:.{digits}g}"
    return str(value)


def write_csv(rows: list[dict], path: Path) -> None:
    names = _columns(rows)
    with path.open("w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(names)
        for r in rows:
            w.writerow(["" if isinstance(r.get(n), float) and math.isnan(r[n]) else
                        (repr(r[n]) if isinstance(r.get(n), float) else r.get(n, ""))
                        for n in names])


MARKDOWN_COLUMNS = ["case", "status", "engine", "run_length_s", "end_reason", "drag_mean_N",
                    "Z_cell", "N_cell", "rho_cell", "Z_moving_roi", "N_moving_roi",
                    "rho_moving_roi", "final_dx_d", "final_dy_d", "pattern", "time_to_final_s",
                    "wall_time_s"]


def markdown_table(rows: list[dict], value_keys: list[str]) -> str:
    """The Markdown table: the swept values, then the study's columns (per-intruder drag
    columns included); every column is in the CSV."""
    names = _columns(rows)
    per_intruder = [n for n in names if n.startswith("drag_") and n not in MARKDOWN_COLUMNS
                    and n != "drag_stderr_N" and not n.endswith("_stderr_N")]
    # Why a case has no values, where one has none (every reason in full: cases.csv).
    reason = ["reason"] if any(r.get("reason") for r in rows) else []
    shown = ["case", "status"] + reason + value_keys + [c for c in MARKDOWN_COLUMNS[2:]
                                                        if c in names]
    at = shown.index("drag_mean_N") + 1 if "drag_mean_N" in shown else len(shown)
    shown[at:at] = per_intruder
    lines = ["| " + " | ".join(shown) + " |", "|" + "---|" * len(shown)]
    for r in rows:
        cells = []
        for n in shown:
            v = r.get(n, "")
            if n.startswith("drag_") and n.endswith("_N") and not n.endswith("_stderr_N"):
                err = r.get("drag_stderr_N" if n == "drag_mean_N" else n[:-2] + "_stderr_N",
                            math.nan)
                cells.append(_text(v) + ("" if _text(err) == "" or _text(v) == "" else
                                         " ± " + _text(err, 2)))
            elif n in ("end_reason", "reason") and len(str(v)) > 48:
                cells.append(str(v)[:47] + "…")  # the whole reason is in cases.csv
            else:
                cells.append(_text(v))
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(lines) + "\n"


def _rel(a, b) -> float:
    """(a - b) / |b|: the relative difference against the reference b."""
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in (a, b)) or b == 0:
        return math.nan
    return (a - b) / abs(b)


PAIR_QUANTITIES = ["drag_mean_N", "Z_cell", "Z_moving_roi", "rho_moving_roi", "run_length_s",
                   "final_gap_d"]


def engine_pairs(rows: list[dict], reference: str = "dem",
                 cases: list[Case] | None = None) -> list[dict]:
    """The cases run on two engines, side by side: one row per (series, case) completed on
    the reference engine and on another, with both values of PAIR_QUANTITIES, the relative
    difference (other - reference)/|reference| ("_rel"; final_gap_d: the plain difference,
    "_diff", a separation of 0 being meaningful), the drag difference in combined standard
    errors, and both patterns and end reasons.

    Each run's drag_mean_N is its own averaging window (run.drag_skip to its end), so two runs
    of different lengths (box2d for 30 s, dem for 20 s) are not compared like for like there.
    With ``cases`` (the Case of every row, by name) each pair also has the drag over the window
    both runs cover, (latest drag_skip, shorter run length]: "common_window_s" ("5-20") and
    drag_common_N_<engine>, drag_common_N_<reference>, drag_common_N_rel, computed from the
    runs' intruders.csv as in ``drag_windows``."""
    by_name = {c.name: c for c in cases or []}
    groups: dict[tuple, dict[str, dict]] = {}
    for r in rows:
        if r.get("status") == "completed" and r.get("engine"):
            key = (r.get("group", r["case"]), str(r.get("seed", "")))
            groups.setdefault(key, {})[str(r["engine"])] = r
    out = []
    for _, by_engine in groups.items():
        ref = by_engine.get(reference)
        if ref is None:
            continue
        for engine, other in sorted(by_engine.items()):
            if engine == reference:
                continue
            p = {"series": ref.get("series", ""), "case": ref.get("series_case", ref["case"]),
                 "seed": ref.get("seed", ""), "engine": engine, "reference": reference}
            for q in PAIR_QUANTITIES:
                a, b = other.get(q, math.nan), ref.get(q, math.nan)
                p[f"{q}_{engine}"], p[f"{q}_{reference}"] = a, b
                if q == "final_gap_d":
                    p[f"{q}_diff"] = a - b if all(isinstance(v, float) for v in (a, b)) else math.nan
                else:
                    p[f"{q}_rel"] = _rel(a, b)
            ea, eb = other.get("drag_stderr_N", math.nan), ref.get("drag_stderr_N", math.nan)
            combined = math.hypot(ea, eb) if all(isinstance(v, float) for v in (ea, eb)) else math.nan
            p["drag_diff_in_stderr"] = ((other["drag_mean_N"] - ref["drag_mean_N"]) / combined
                                        if isinstance(combined, float) and combined > 0
                                        else math.nan)
            p[f"pattern_{engine}"] = other.get("pattern", "")
            p[f"pattern_{reference}"] = ref.get("pattern", "")
            p["same_pattern"] = bool(p[f"pattern_{engine}"]) and \
                p[f"pattern_{engine}"] == p[f"pattern_{reference}"]
            p[f"end_reason_{engine}"] = other.get("end_reason", "")
            p[f"end_reason_{reference}"] = ref.get("end_reason", "")
            p[f"wall_time_s_{engine}"] = other.get("wall_time_s", math.nan)
            p[f"wall_time_s_{reference}"] = ref.get("wall_time_s", math.nan)
            ca, cb = by_name.get(other["case"]), by_name.get(ref["case"])
            if ca is not None and cb is not None:
                t0 = max(_drag_skip(ca), _drag_skip(cb))
                # A run's length is its summed steps (19.99999999832 s for 20 s of dem
                # steps): rounded to the microsecond, so the sample at 20 s is in the window.
                t1 = round(min(other.get("run_length_s", math.nan),
                               ref.get("run_length_s", math.nan)), 6)
                a = b = math.nan
                if t1 > t0:  # False for NaN too
                    a, b = window_drag(ca, t0, t1), window_drag(cb, t0, t1)
                    p["common_window_s"] = f"{_seconds(t0)}-{_seconds(t1)}"
                else:
                    p["common_window_s"] = ""
                p[f"drag_common_N_{engine}"], p[f"drag_common_N_{reference}"] = a, b
                p["drag_common_N_rel"] = _rel(a, b)
            out.append(p)
    return out


def _drag_skip(case: Case) -> float:
    """The start-up time the run left out of its averages (run.drag_skip of its scene)."""
    return float(case.run.scene.get("run", {}).get("drag_skip", 0.0))


def pairs_markdown(pairs: list[dict]) -> str:
    """The engines side by side as a Markdown table (every column: engines.csv)."""
    if not pairs:
        return ""
    e, ref = pairs[0]["engine"], pairs[0]["reference"]
    # Runs of different lengths: their drags are also shown over the window both cover.
    common = any(p.get("common_window_s") and not math.isclose(
        p[f"run_length_s_{p['engine']}"], p[f"run_length_s_{p['reference']}"], rel_tol=1e-6)
        for p in pairs)
    head = ["case", "seed", f"drag {e} / {ref} (N)", "drag rel", "in stderr",
            f"Z cell {e} / {ref}", "Z rel", f"run length {e} / {ref} (s)", "length rel",
            f"final gap {e} / {ref}", "gap diff", f"pattern {e} / {ref}"]
    if common:
        head += ["common window (s)", f"drag there {e} / {ref} (N)", "rel there"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for p in pairs:
        e, ref = p["engine"], p["reference"]

        def both(q, digits=4):
            return f"{_text(p[f'{q}_{e}'], digits)} / {_text(p[f'{q}_{ref}'], digits)}"

        def pct(v):
            return "" if not isinstance(v, float) or math.isnan(v) else f"{100 * v:+.1f} %"

        lines.append("| " + " | ".join([
            f"{p['series']}/{p['case']}" if p["series"] else p["case"], str(p["seed"]),
            both("drag_mean_N"), pct(p["drag_mean_N_rel"]), _text(p["drag_diff_in_stderr"], 2),
            both("Z_cell", 3), pct(p["Z_cell_rel"]), both("run_length_s", 3),
            pct(p["run_length_s_rel"]), both("final_gap_d", 3), _text(p["final_gap_d_diff"], 2),
            f"{p[f'pattern_{e}']} / {p[f'pattern_{ref}']}" + ("" if p["same_pattern"] else " **(differ)**"),
        ] + ([p.get("common_window_s", ""), both("drag_common_N") if "drag_common_N_rel" in p else "",
              pct(p.get("drag_common_N_rel"))] if common else [])) + " |")
    return "\n".join(lines) + "\n"


SPREAD_QUANTITIES = ["drag_mean_N", "run_length_s", "final_gap_d", "Z_cell", "Z_moving_roi"]


def over_seeds(rows: list[dict], x_key: str, y_key: str) -> list[dict]:
    """One point per case apart from its seed (the report's group: the same scene but for
    run.seed) of rows of one engine, at its x (e.g. gap_d): the values of y_key on every seed
    (packing) that has it, their number n, mean and sample standard deviation (NaN for one
    seed), and the seeds. Sorted by x; rows without a finite x or y are left out. Cases that
    differ in anything but the seed stay apart even at the same x. This is what a curve over a
    series run on several seeds plots."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        x, y = r.get(x_key), r.get(y_key)
        if isinstance(x, float) and isinstance(y, float) and math.isfinite(x) and math.isfinite(y):
            groups.setdefault((x, str(r.get("group", r.get("case", "")))), []).append(r)
    out = []
    for x, group in sorted(groups):
        sel = groups[(x, group)]
        values = [r[y_key] for r in sel]
        mean, sd = mean_sd(values)
        out.append({"x": x, "group": group, "n": len(values), "mean": mean, "sd": sd,
                    "values": values, "seeds": [str(r.get("seed", "")) for r in sel]})
    return out


def seed_spread(rows: list[dict]) -> list[dict]:
    """The same case on several seeds (packings), per engine: the number of seeds, mean and
    sample standard deviation of SPREAD_QUANTITIES, and the patterns with their counts. One
    row per (case apart from its seed, engine) completed on two seeds or more."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        if r.get("status") == "completed":
            groups.setdefault((r.get("group", r["case"]), str(r.get("engine", ""))), []).append(r)
    out = []
    for (group, engine), sel in groups.items():
        seeds = sorted({str(r.get("seed", "")) for r in sel})
        if len(seeds) < 2:
            continue
        first = sel[0]
        d = {"series": first.get("series", ""), "group": group, "engine": engine,
             "seeds": " ".join(seeds), "n": len(sel)}
        for key in ("dx_d", "dy_d", "gap_d"):
            d[key] = first.get(key, math.nan)
        for q in SPREAD_QUANTITIES:
            values = [r[q] for r in sel if isinstance(r.get(q), float) and math.isfinite(r[q])]
            d[f"{q}_mean"], d[f"{q}_sd"] = mean_sd(values)
        counts: dict[str, int] = {}
        for r in sel:
            counts[str(r.get("pattern", ""))] = counts.get(str(r.get("pattern", "")), 0) + 1
        d["patterns"] = ", ".join(f"{k} x{v}" for k, v in sorted(counts.items()))
        out.append(d)
    out.sort(key=lambda d: (d["group"], d["engine"]))
    return out


VARIATION_QUANTITIES = ["drag_mean_N", "final_gap_d", "Z_moving_roi"]


def series_variation(rows: list[dict], quantities=VARIATION_QUANTITIES) -> list[dict]:
    """Is the variation along a series larger than the spread over seeds? Per series, engine
    and quantity, over the cases of the series that completed on two seeds (packings) or more:
    a one-way analysis of variance (``stats.one_way_anova``). k cases, n runs; between_sd: the
    sample standard deviation of the cases' means over their seeds; within_sd: the pooled
    standard deviation over the seeds; F = (between mean square) / (within mean square) with
    (k - 1, n - k) degrees of freedom, and p = P(F' > F): the chance that the packings alone
    spread the cases this much (normal errors, the same spread for every case). Needs two
    cases or more and a spread over seeds above rounding (a pooled sd of more than 1e-9 of the
    values)."""
    groups: dict[tuple, dict[str, list[dict]]] = {}
    for r in rows:
        if r.get("status") == "completed":
            key = (str(r.get("series", "")), str(r.get("engine", "")))
            groups.setdefault(key, {}).setdefault(r.get("group", r["case"]), []).append(r)
    out = []
    for (series, engine), cases in sorted(groups.items()):
        for q in quantities:
            samples, seeded = [], []
            for sel in cases.values():
                kept = [r for r in sel if isinstance(r.get(q), float) and math.isfinite(r[q])]
                if len(kept) >= 2:
                    samples.append([r[q] for r in kept])
                    seeded.append([(str(r.get("seed", "")), r[q]) for r in kept])
            anova = one_way_anova(samples)
            if anova is None:
                continue  # fewer than two cases, or no spread over seeds (up to rounding)
            d = {"series": series, "engine": engine, "quantity": q, "cases": len(samples),
                 "runs": sum(len(v) for v in samples), **anova}
            d.update(_seeds_as_blocks(seeded))
            out.append(d)
    return out


def _seeds_as_blocks(seeded_runs: list[list[tuple[str, float]]]) -> dict:
    """The same cases with the seed as a second factor, where every case ran on the same seeds
    (once each): a two-way analysis of variance without interaction (``stats.blocked_anova``).
    Packings made from one seed start from the same random draws (only the intruders' places
    differ), so a seed can shift every case together; taking that shift out leaves the
    residual spread. F_blocked with (k - 1, (k - 1)(b - 1)) degrees of freedom for the cases,
    F_seeds with (b - 1, (k - 1)(b - 1)) for the seeds; NaN where the seeds differ between
    the cases."""
    nan = {"blocked_df2": math.nan, "F_blocked": math.nan, "p_blocked": math.nan,
           "F_seeds": math.nan, "p_seeds": math.nan}
    seeds = sorted(seed for seed, _ in seeded_runs[0]) if seeded_runs else []
    if len(seeds) < 2 or len(set(seeds)) != len(seeds) or any(
            sorted(seed for seed, _ in runs) != seeds for runs in seeded_runs):
        return nan  # not every case on the same seeds, once each
    anova = blocked_anova([dict(runs) for runs in seeded_runs], seeds)
    if anova is None:
        return nan
    return {"blocked_df2": anova["df_error"], "F_blocked": anova["F_groups"],
            "p_blocked": anova["p_groups"], "F_seeds": anova["F_blocks"],
            "p_seeds": anova["p_blocks"]}


def variation_markdown(variation: list[dict]) -> str:
    """series_variation as a Markdown table (every column: variation.csv)."""
    if not variation:
        return ""
    head = ["series", "engine", "quantity", "cases", "runs", "mean", "sd between the cases",
            "sd over seeds (pooled)", "F (df)", "p", "seeds as blocks: F (df)", "p",
            "seed effect: F, p"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for d in variation:
        blocked = ["", "", ""]
        if isinstance(d.get("F_blocked"), float) and math.isfinite(d["F_blocked"]):
            blocked = [f"{_text(d['F_blocked'], 3)} ({d['df1']}, {d['blocked_df2']})",
                       _text(d["p_blocked"], 2),
                       f"{_text(d['F_seeds'], 3)}, {_text(d['p_seeds'], 2)}"]
        lines.append("| " + " | ".join([
            d["series"], d["engine"], d["quantity"], str(d["cases"]), str(d["runs"]),
            _text(d["mean"], 4), _text(d["between_sd"], 2), _text(d["within_sd"], 2),
            f"{_text(d['F'], 3)} ({d['df1']}, {d['df2']})", _text(d["p"], 2)] + blocked) + " |")
    return "\n".join(lines) + "\n"


def spread_markdown(spread: list[dict]) -> str:
    """The spread over seeds as a Markdown table (every column: seeds.csv)."""
    if not spread:
        return ""
    head = ["case (apart from the seed)", "engine", "seeds", "drag (N)", "run length (s)",
            "final gap", "Z cell", "patterns"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for d in spread:
        def ms(q, digits=4):
            m, sd = d[f"{q}_mean"], d[f"{q}_sd"]
            return _text(m, digits) + ("" if _text(sd) == "" else " ± " + _text(sd, 2))
        lines.append("| " + " | ".join([d["group"], d["engine"], d["seeds"], ms("drag_mean_N"),
                                        ms("run_length_s", 3), ms("final_gap_d", 3),
                                        ms("Z_cell", 3), d["patterns"]]) + " |")
    return "\n".join(lines) + "\n"


def parse_windows(text: str) -> list[float]:
    """"5,20,30,60" -> [5.0, 20.0, 30.0, 60.0]: the edges of consecutive time windows, s.
    ValueError unless there are two or more finite, increasing times."""
    try:
        edges = [float(t) for t in text.split(",")]
    except ValueError:
        raise ValueError(f"--windows '{text}': allowed: increasing times in s, comma-separated "
                         "(e.g. 5,20,30,60)") from None
    if len(edges) < 2 or not all(math.isfinite(t) for t in edges) or any(
            b <= a for a, b in zip(edges, edges[1:])):
        raise ValueError(f"--windows '{text}': allowed: two or more increasing finite times in "
                         "s, comma-separated (e.g. 5,20,30,60)")
    return edges


def _seconds(t: float) -> str:
    return f"{t:g}"


def window_key(a: float, b: float) -> str:
    return f"drag_{_seconds(a)}-{_seconds(b)}s_N"


def _drag_samples(case: Case) -> dict[float, float] | None:
    """Sample time -> the drag per intruder over the sample interval ending then (intruders.csv
    drag_mean_N averaged over the intruders); None without intruders.csv or its columns. A
    sample whose time or drag is not a number is left out."""
    try:
        t = case.run.intruders()
    except (OSError, UnicodeDecodeError):
        return None
    if "t_s" not in t.columns or "drag_mean_N" not in t.columns:
        return None
    by_time: dict[float, list[float]] = {}
    for tt, v in zip(t.column("t_s"), t.column("drag_mean_N")):
        if math.isfinite(tt) and math.isfinite(v):
            by_time.setdefault(tt, []).append(v)
    return {tt: sum(v) / len(v) for tt, v in by_time.items()}


def _window_mean(means: dict[float, float], t0: float, t1: float) -> float:
    """The mean of the sample drags whose interval ends in (t0, t1]; NaN if none does."""
    values = [m for tt, m in means.items() if t0 < tt <= t1 + 1e-9]
    return sum(values) / len(values) if values else math.nan


def window_drag(case: Case, t0: float, t1: float) -> float:
    """The mean drag per intruder of one run over (t0, t1], as in ``drag_windows``; NaN where
    no sample interval ends in it."""
    return _window_mean(_drag_samples(case) or {}, t0, t1)


def drag_windows(cases: list[Case], edges: list[float]) -> list[dict]:
    """The mean drag per intruder in the time windows (edges[i], edges[i+1]] of every completed
    case: the mean of the sample intervals whose end lies in the window (intruders.csv
    drag_mean_N, itself the mean over every step of its interval), averaged over the
    intruders. A window the run did not reach is NaN; one it ended inside is the mean over the
    part it ran (run_length_s says where it ended)."""
    out = []
    for case in cases:
        if case.status != "completed":
            continue
        means = _drag_samples(case)
        if means is None:
            continue
        row = {"case": case.name, "engine": case.engine,
               "seed": case.run.scene.get("run", {}).get("seed", ""),
               "run_length_s": max(means) if means else math.nan}
        for a, b in zip(edges, edges[1:]):
            row[window_key(a, b)] = _window_mean(means, a, b)
        out.append(row)
    return out


def windows_markdown(rows: list[dict], edges: list[float]) -> str:
    """The drag in time windows as a Markdown table (every column: windows.csv)."""
    if not rows:
        return ""
    keys = [window_key(a, b) for a, b in zip(edges, edges[1:])]
    head = ["case", "engine", "seed", "run length (s)"] + [
        f"{_seconds(a)}-{_seconds(b)} s" for a, b in zip(edges, edges[1:])]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        lines.append("| " + " | ".join([str(r["case"]), str(r["engine"]), str(r["seed"]),
                                        _text(r["run_length_s"], 4)]
                                       + [_text(r[k], 4) for k in keys]) + " |")
    return "\n".join(lines) + "\n"
