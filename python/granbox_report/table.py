"""The report's table: one row per case of a sweep, written as CSV and Markdown."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import TYPE_CHECKING

from .motion import MOTION_COLUMNS, motion
from .quantities import summary_path
from .values import drag_samples, is_count
from .values import finite_number as _number

if TYPE_CHECKING:  # the type only: load.py imports this module
    from .load import Case

# The pair of intruders whose transverse separation the study follows, per arrangement.
TRANSVERSE_PAIR = {"type_I": "trailer_lower-trailer_upper", "type_II": "leader_lower-leader_upper",
                   "type_III": "leader-trailer", "type_IV": "lower-upper"}


def _get(d: dict | None, *keys, default=math.nan):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def _stat(d: dict | None, *keys) -> float:
    """The mean of a summary's time average ({"mean", "stderr", "samples", ...}); NaN where it
    has no samples (granbox writes a mean of 0 then) or no finite mean."""
    stat = _get(d, *keys, default=None)
    if not isinstance(stat, dict) or stat.get("samples") == 0:
        return math.nan
    return _number(stat.get("mean"))


def _section(scene: dict, name: str) -> dict:
    section = scene.get(name, {})
    return section if isinstance(section, dict) else {}


def transverse_pair(case: Case) -> dict | None:
    """The summary's pair record (initial/final dx, dy) that the arrangement is about."""
    arrangement = _section(case.run.scene, "intruders").get("arrangement", "")
    pairs = _get(case.run.summary, "measures", "trajectories", "pairs", default=[])
    wanted = TRANSVERSE_PAIR.get(arrangement)
    for p in pairs if isinstance(pairs, list) else []:
        if isinstance(p, dict) and p.get("name") == wanted:
            return p
    return None


# The columns a run's summary gives: empty (NaN, "") in the row of a case that is not
# completed, so that a failed, interrupted, missing or corrupt case has no value to average.
MEASURED_COLUMNS = ["phi", "run_length_s", "drag_mean_N", "drag_stderr_N", "Z_cell", "N_cell",
                    "rho_cell", "Z_moving_roi", "N_moving_roi", "rho_moving_roi", "final_dx_d",
                    "final_dy_d", "final_gap_d", "pattern", "time_to_final_s", "wall_time_s"]


def case_row(case: Case) -> dict:
    """Every column of the report for one case: what it is (from its manifest entry and
    scene), then its values from summary.json. A case that is not completed ("failed",
    "interrupted", "incomplete", "not started", "corrupt") has empty values (NaN) and its
    "reason" says why; a completed one has NaN where its summary holds no value."""
    run = case.run
    scene = run.scene
    intr = _section(scene, "intruders")
    d = _number(intr.get("diameter"))
    row: dict = {"case": case.name, "status": case.status, "reason": run.reason,
                 "series": case.series, "series_case": case.local_name or case.name,
                 # The case apart from its seed: the same group on several seeds or engines.
                 "group": " ".join([case.series] + [f"{k}={v}" for k, v in sorted(case.values.items())
                                                    if k != "run.seed"])}
    for key, value in case.values.items():
        row[key] = value
    row.update({
        "engine": case.engine,
        "arrangement": intr.get("arrangement", ""),
        "mode": _section(scene, "driving").get("mode", ""),
        "dx_d": _number(intr.get("dx")) / d,
        "dy_d": _number(intr.get("dy")) / d,
        "gap_d": (_number(intr.get("dy")) - d) / d,  # (Dy - d_int) / d_int
    })
    measured = {k: "" if k == "pattern" else math.nan for k in MEASURED_COLUMNS}
    if case.status == "completed":
        measured.update(_measured(case, d))
    end_reason = ""
    if case.status in ("completed", "failed", "interrupted"):
        end_reason = str(_get(run.summary, "end_reason", default=""))
    # The columns in the report's order: the per-intruder drags after the mean drag.
    per_intruder = [k for k in measured if k not in MEASURED_COLUMNS]
    row["phi"] = measured["phi"]
    row["seed"] = _section(scene, "run").get("seed", "")
    row["run_length_s"] = measured["run_length_s"]
    row["end_reason"] = end_reason
    for k in MEASURED_COLUMNS[2:4] + per_intruder + MEASURED_COLUMNS[4:]:
        row[k] = measured[k]
    if row["mode"] == "thrust":
        row.update(_motion(case, end_reason))
    return row


def _motion(case: Case, end_reason: str) -> dict:
    """The motion columns of a thrust case (motion.py); empty unless it completed."""
    if case.status != "completed":
        values = {k: math.nan for k in MOTION_COLUMNS}
        values["crossing"] = ""
        return values
    scene = case.run.scene
    wall_x = (_number(_section(scene, "cell").get("Lx"))
              - _number(_section(scene, "run").get("far_wall_distance")))
    slip = _number(_section(scene, "basal").get("threshold_speed"))
    return motion(case.run.intruders(), end_reason, slip, wall_x)


def _measured(case: Case, d: float) -> dict:
    """The values of a completed case's summary (NaN where it holds none: no samples, null)."""
    s = case.run.summary
    samples = drag_samples(s)  # None: the summary does not say
    values = {
        "phi": _number(_get(s, "packing_fraction")),
        "run_length_s": _number(_get(s, "simulated_time_s")),
        # No sample interval: granbox writes a mean of 0; one: a standard error of 0.
        "drag_mean_N": math.nan if samples == 0 else
        _number(_get(s, "drag_mean_over_intruders_N")),
        "drag_stderr_N": math.nan if samples is not None and samples < 2 else
        _number(_get(s, "drag_mean_over_intruders_stderr_N")),
    }
    roles = _get(s, "measures", "trajectories", "roles", default=[])
    roles = roles if isinstance(roles, list) else []
    for k, intruder in enumerate(_get(s, "intruder", default=[])):
        role = str(roles[k]) if k < len(roles) else f"intruder_{k}"
        samples = intruder.get("samples")
        values[f"drag_{role}_N"] = (math.nan if samples == 0 else
                                    _number(intruder.get("drag_mean_N")))
        values[f"drag_{role}_stderr_N"] = (math.nan if is_count(samples) and samples < 2 else
                                           _number(intruder.get("drag_stderr_N")))
    for region in ("cell", "moving_roi"):
        for q in ("Z", "N", "rho"):
            values[f"{q}_{region}"] = _stat(s, *summary_path("network", q, region))
    pair = transverse_pair(case)
    dx, dy = (_number(pair.get("final_dx_m")), _number(pair.get("final_dy_m"))) if pair else \
        (math.nan, math.nan)
    values.update({"final_dx_d": dx / d, "final_dy_d": dy / d, "final_gap_d": (dy - d) / d})
    pattern = _get(s, "measures", "pattern", default="")
    values["pattern"] = pattern if isinstance(pattern, str) else ""
    # A single intruder has no pair to settle: its time_to_final_s (0) is no value.
    pairs = _get(s, "measures", "trajectories", "pairs", default=[])
    values["time_to_final_s"] = (_number(_get(s, "measures", "trajectories", "time_to_final_s"))
                                 if isinstance(pairs, list) and pairs else math.nan)
    values["wall_time_s"] = _number(_get(s, "wall_time_s"))
    return values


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


def mean_sd(values: list[float]) -> tuple[float, float]:
    """The mean and the sample standard deviation (NaN for fewer than two values; both NaN for
    none)."""
    if not values:
        return math.nan, math.nan
    mean = sum(values) / len(values)
    sd = (math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
          if len(values) > 1 else math.nan)
    return mean, sd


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


def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        m2 = 2 * m
        for aa in (m * (b - m) * x / ((qam + m2) * (a + m2)),
                   -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))):
            d = 1.0 + aa * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + aa / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def betainc(a: float, b: float, x: float) -> float:
    """The regularized incomplete beta function I_x(a, b), 0 <= x <= 1."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
                     + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1.0 - x) / b


def f_survival(f: float, df1: float, df2: float) -> float:
    """P(F > f) for Fisher's F distribution with (df1, df2) degrees of freedom."""
    if not math.isfinite(f):
        return 0.0 if f > 0 else math.nan
    if f <= 0.0:
        return 1.0
    return betainc(df2 / 2.0, df1 / 2.0, df2 / (df2 + df1 * f))


VARIATION_QUANTITIES = ["drag_mean_N", "final_gap_d", "Z_moving_roi"]


def series_variation(rows: list[dict], quantities=VARIATION_QUANTITIES) -> list[dict]:
    """Is the variation along a series larger than the spread over seeds? Per series, engine
    and quantity, over the cases of the series that completed on two seeds (packings) or more:
    a one-way analysis of variance. k cases, n runs; between_sd: the sample standard deviation
    of the cases' means over their seeds; within_sd: the pooled standard deviation over the
    seeds; F = (between mean square) / (within mean square) with (k - 1, n - k) degrees of
    freedom, and p = P(F' > F): the chance that the packings alone spread the cases this much
    (normal errors, the same spread for every case). Needs two cases or more and a spread over
    seeds above rounding (a pooled sd of more than 1e-9 of the values)."""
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
            k = len(samples)
            n = sum(len(v) for v in samples)
            if k < 2:
                continue
            means = [sum(v) / len(v) for v in samples]
            grand = sum(sum(v) for v in samples) / n
            ss_between = sum(len(v) * (m - grand) ** 2 for v, m in zip(samples, means))
            ss_within = sum(sum((x - m) ** 2 for x in v) for v, m in zip(samples, means))
            df1, df2 = k - 1, n - k
            scale = max(abs(grand), max(abs(m) for m in means))
            if ss_within <= (1e-9 * scale) ** 2 * df2:
                continue  # no spread over seeds (a quantity the scene fixes, up to rounding)
            f = (ss_between / df1) / (ss_within / df2)
            mean_of_means = sum(means) / k
            d = {"series": series, "engine": engine, "quantity": q, "cases": k, "runs": n,
                 "mean": grand,
                 "between_sd": math.sqrt(sum((m - mean_of_means) ** 2 for m in means) / df1),
                 "within_sd": math.sqrt(ss_within / df2),
                 "F": f, "df1": df1, "df2": df2, "p": f_survival(f, df1, df2)}
            d.update(_seeds_as_blocks(seeded, scale))
            out.append(d)
    return out


def _seeds_as_blocks(seeded_runs: list[list[tuple[str, float]]], scale: float) -> dict:
    """The same cases with the seed as a second factor, where every case ran on the same seeds
    (once each): a two-way analysis of variance without interaction. Packings made from one seed
    start from the same random draws (only the intruders' places differ), so a seed can shift
    every case together; taking that shift out leaves the residual spread. F_blocked with (k - 1, (k - 1)(b - 1)) degrees of freedom for
    the cases, F_seeds with (b - 1, (k - 1)(b - 1)) for the seeds; NaN where the seeds differ
    between the cases."""
    nan = {"blocked_df2": math.nan, "F_blocked": math.nan, "p_blocked": math.nan,
           "F_seeds": math.nan, "p_seeds": math.nan}
    seeds = sorted(seed for seed, _ in seeded_runs[0]) if seeded_runs else []
    if len(seeds) < 2 or len(set(seeds)) != len(seeds) or any(
            sorted(seed for seed, _ in runs) != seeds for runs in seeded_runs):
        return nan  # not every case on the same seeds, once each
    seeded = [dict(runs) for runs in seeded_runs]
    k, b = len(seeded), len(seeds)
    grand = sum(sum(c.values()) for c in seeded) / (k * b)
    case_means = [sum(c.values()) / b for c in seeded]
    seed_means = {s: sum(c[s] for c in seeded) / k for s in seeds}
    ss_cases = b * sum((m - grand) ** 2 for m in case_means)
    ss_seeds = k * sum((m - grand) ** 2 for m in seed_means.values())
    ss_error = sum((c[s] - m - seed_means[s] + grand) ** 2
                   for c, m in zip(seeded, case_means) for s in seeds)
    df_error = (k - 1) * (b - 1)
    if ss_error <= (1e-9 * scale) ** 2 * df_error:
        return nan
    ms_error = ss_error / df_error
    f_cases, f_seeds = ss_cases / (k - 1) / ms_error, ss_seeds / (b - 1) / ms_error
    return {"blocked_df2": df_error, "F_blocked": f_cases,
            "p_blocked": f_survival(f_cases, k - 1, df_error),
            "F_seeds": f_seeds, "p_seeds": f_survival(f_seeds, b - 1, df_error)}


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
