"""The measured quantities of a run (network, chains, cavity): their CSV columns, summary.json
entries and units, read from quantities.json, which granbox generates from its own table
(src/measure/quantities.cpp; `granbox quantities --json`). The report finds a quantity here
instead of spelling its path."""

from __future__ import annotations

import json
from pathlib import Path

_DATA = json.loads(Path(__file__).with_name("quantities.json").read_text())


def _row(group: str, summary: str) -> dict:
    for q in _DATA["groups"][group]["quantities"]:
        if q["summary"] == summary and summary:
            return q
    raise KeyError(f"no summary quantity {group}.{summary} in quantities.json")


def summary_path(group: str, summary: str, where: str = "") -> list[str]:
    """Where the time average of a quantity lies in summary.json, e.g.
    summary_path("network", "Z", "moving_roi") == ["measures", "network", "moving_roi", "Z"];
    `where` is the region (per-region groups) or the intruder role (per-intruder groups)."""
    _row(group, summary)
    path = ["measures", group]
    if _DATA["groups"][group]["scope"] != "cell":
        path.append(where)
    return path + [summary]


def unit(group: str, summary: str) -> str:
    """The SI unit of a quantity ("1": a pure number or a count)."""
    return _row(group, summary)["unit"]


def regions() -> list[str]:
    """The regions of the per-region groups, as summary.json names them."""
    return list(_DATA["regions"]["names"])
