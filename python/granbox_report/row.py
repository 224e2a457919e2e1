"""The report's row of one case: what the case is (its manifest entry and scene), then its
values from summary.json, and for a thrust case the motion columns (motion.py) from its
intruders.csv. ``model.Sweep.table()`` and ``table.py`` build on it; it imports no module of
the package that reads or holds runs (a case is anything with the attributes of a
``model.Case``), so that the model can give its rows without an import circle."""

from __future__ import annotations

import math

from .motion import MOTION_COLUMNS, motion
from .quantities import summary_path
from .values import drag_samples, is_count
from .values import finite_number as _number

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


def transverse_pair(case) -> dict | None:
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


def case_row(case) -> dict:
    """Every column of the report for one case (a model.Case): what it is (from its manifest
    entry and scene), then its values from summary.json. A case that is not completed
    ("failed", "interrupted", "incomplete", "not started", "corrupt") has empty values (NaN)
    and its "reason" says why; a completed one has NaN where its summary holds no value."""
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


def _motion(case, end_reason: str) -> dict:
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


def _measured(case, d: float) -> dict:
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
