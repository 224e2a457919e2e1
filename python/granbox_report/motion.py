"""How a group moves under constant thrust, from a run's intruders.csv: the distance it
covered, its mean and median speed, the share of samples in motion (stick-slip), the creep
speed at the end of the run and the crossing time it implies (docs/results/README.md,
"Thrust regime map", states the definitions). Works on any Table (model.py) of intruders.csv
columns; its median and standard error are stats.py's."""

from __future__ import annotations

import math

from .stats import median, standard_error

# The last part of a run whose mean speed is its creep speed: this share of the run,
# cut into this many blocks for the standard error.
CREEP_WINDOW_SHARE = 0.25
CREEP_BLOCKS = 4

MOTION_COLUMNS = ["travel_m", "mean_speed_m_s", "median_speed_m_s", "moving_share", "last_motion_s",
                  "creep_speed_m_s", "creep_speed_stderr_m_s", "crossing_s",
                  "crossing_stderr_s", "crossing"]


def _number(value) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def group_track(table) -> tuple[list[float], list[float], list[float], list[float]]:
    """Per sample: time, the group's mean x, its leading x and its largest intruder speed."""
    names = table.names()
    if not {"t_s", "id", "x_m", "vx_m_s", "vy_m_s"} <= set(names):
        return [], [], [], []
    by_time: dict[float, list[tuple[float, float]]] = {}
    order: list[float] = []
    for t, x, vx, vy in zip(table.columns["t_s"], table.columns["x_m"],
                            table.columns["vx_m_s"], table.columns["vy_m_s"]):
        if t not in by_time:
            by_time[t] = []
            order.append(t)
        by_time[t].append((x, math.hypot(vx, vy)))
    count = max(len(v) for v in by_time.values())
    times, mean_x, lead_x, top_speed = [], [], [], []
    for t in order:
        rows = by_time[t]
        if len(rows) != count:
            continue  # a sample cut short by an interrupted run
        times.append(t)
        mean_x.append(sum(x for x, _ in rows) / count)
        lead_x.append(max(x for x, _ in rows))
        top_speed.append(max(s for _, s in rows))
    return times, mean_x, lead_x, top_speed


def motion(table, end_reason: str, slip_speed: float, wall_x: float) -> dict:
    """The motion columns of one thrust run (NaN where the run has no value):

    - travel_m: the group's mean x at the end less at the start;
    - mean_speed_m_s: travel_m over the run's length; median_speed_m_s: the median over the
      samples of the group's centroid speed along x (its mean x, differenced);
    - moving_share: the share of sample intervals in which some intruder moved at or above
      the plate's slip speed v' (basal.threshold_speed): 1 for a steady run, less in stick-slip;
    - last_motion_s: the end of the last sample interval in motion (a stalled run stopped then);
    - creep_speed_m_s (± stderr): the mean x speed over the last CREEP_WINDOW_SHARE of the run
      (blocked in CREEP_BLOCKS blocks);
    - crossing_s and crossing: "reached" (the run ended at the far wall: its length),
      "implied" (capped while moving: its length plus the leading intruder's distance left to
      wall_x over the creep speed, ± from the creep speed's stderr), "stalled" (no crossing).
    """
    values = {k: math.nan for k in MOTION_COLUMNS}
    values["crossing"] = ""
    times, mean_x, lead_x, top_speed = group_track(table)
    if len(times) < 2:
        return values
    length = times[-1] - times[0]
    travel = mean_x[-1] - mean_x[0]
    values["travel_m"] = travel
    values["mean_speed_m_s"] = travel / length if length > 0 else math.nan
    steps = [(mean_x[k + 1] - mean_x[k]) / (times[k + 1] - times[k])
             for k in range(len(times) - 1) if times[k + 1] > times[k]]
    values["median_speed_m_s"] = median(steps) if steps else math.nan
    if math.isfinite(slip_speed):
        moving = [max(top_speed[k], top_speed[k + 1]) >= slip_speed for k in range(len(times) - 1)]
        values["moving_share"] = sum(moving) / len(moving)
        last = [k for k, m in enumerate(moving) if m]
        values["last_motion_s"] = times[last[-1] + 1] if last else times[0]
    # The creep speed over the last part of the run, in blocks.
    start = times[-1] - CREEP_WINDOW_SHARE * length
    first = next(k for k, t in enumerate(times) if t >= start)
    window = list(range(first, len(times)))
    if len(window) >= 2 * CREEP_BLOCKS:
        edges = [window[round(j * (len(window) - 1) / CREEP_BLOCKS)] for j in range(CREEP_BLOCKS + 1)]
        blocks = [(mean_x[b] - mean_x[a]) / (times[b] - times[a]) for a, b in zip(edges, edges[1:])]
        values["creep_speed_m_s"] = ((mean_x[window[-1]] - mean_x[window[0]])
                                     / (times[window[-1]] - times[window[0]]))
        values["creep_speed_stderr_m_s"] = standard_error(blocks)
    if end_reason == "far_wall":
        values["crossing_s"], values["crossing_stderr_s"] = length, 0.0
        values["crossing"] = "reached"
    elif end_reason == "stalled":
        values["crossing"] = "stalled"
    elif end_reason == "duration":
        v, dv = values["creep_speed_m_s"], values["creep_speed_stderr_m_s"]
        left = wall_x - lead_x[-1]
        if math.isfinite(v) and v > 0 and math.isfinite(wall_x):
            values["crossing_s"] = times[-1] + left / v
            values["crossing_stderr_s"] = left * dv / (v * v) if math.isfinite(dv) else math.nan
            values["crossing"] = "implied"
        else:
            values["crossing"] = "not moving"
    return values
