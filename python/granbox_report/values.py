"""The values of a summary.json as the report takes them: finite numbers or NaN, counts.
Imports nothing of the package, so that every module of it can build on it."""

from __future__ import annotations

import math


def finite_number(value) -> float:
    """A finite number as a float; NaN for anything else (null, NaN, text, true, absent)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return math.nan
    return float(value) if math.isfinite(value) else math.nan


def is_count(value) -> bool:
    """Whether a JSON value is a whole number (not true or false)."""
    return isinstance(value, int) and not isinstance(value, bool)


def drag_samples(summary: dict | None) -> int | None:
    """The drag sample intervals of a summary's time average (the fewest over its intruders):
    0 when the run ended before any interval after run.drag_skip (its drag 0.0 is no value);
    None where the summary does not say."""
    entries = (summary or {}).get("intruder")
    counts = [e.get("samples") for e in entries if isinstance(e, dict)] \
        if isinstance(entries, list) else []
    counts = [c for c in counts if is_count(c)]
    return min(counts) if counts and len(counts) == len(entries) else None
