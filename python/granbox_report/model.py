"""What the report knows of runs and sweeps: a CSV file's columns (Table), a run directory
(Run), a case of a sweep (Case) and a sweep (Sweep), with what follows from them (a run's
status and reason, a case's engine, a sweep's selection of cases). load.py makes them from
directories and checks their files; nothing here parses or checks a file. A Run reads its
CSV files when asked (``run.intruders()``: files.py's bounded reader), and ``Sweep.table()``
gives the report's rows (row.py). Builds on files, values and row, never on the reader
(load.py) nor the tables (table.py), which build on it."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from .files import read_csv_columns
from .row import case_row
from .values import drag_samples


class Table:
    """The columns of a CSV file written by granbox (units in the column names)."""

    def __init__(self, columns: dict[str, list[float]]):
        self.columns = columns

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()), []))

    def names(self) -> list[str]:
        return list(self.columns)

    def column(self, name: str, **where: float) -> list[float]:
        """A column, optionally only the rows where other columns equal the given values
        (``column("drag_N", id=1)``)."""
        values = self.columns[name]
        if not where:
            return list(values)
        keep = [all(self.columns[k][i] == v for k, v in where.items()) for i in range(len(values))]
        return [v for v, k in zip(values, keep) if k]

    def rows(self) -> list[dict[str, float]]:
        names = self.names()
        return [dict(zip(names, row)) for row in zip(*(self.columns[n] for n in names))]


@dataclass
class Run:
    """One run directory (``granbox run ... -o DIR``)."""

    path: Path
    scene: dict          # the resolved scene.toml ({} when absent or unreadable)
    summary: dict | None  # summary.json, None before the run has written one (or unreadable)
    complete: bool       # DONE exists: the run says it completed
    problems: list[str] = field(default_factory=list)  # why its files cannot be trusted:
                         # "summary.json truncated (...)", "scene.toml missing", ...

    @property
    def status(self) -> str:
        """"completed", "failed", "interrupted" (resumable), "incomplete" (started, no summary
        or no DONE: running or killed), "not started" (only the scene) or "corrupt" (a file
        that is unreadable or contradicts the others: ``problems`` says which)."""
        if self.problems:
            return "corrupt"
        if self.complete:
            return "completed"
        if self.summary:
            status = self.summary.get("status", "unknown")
            return "incomplete" if status == "completed" else status  # no DONE: not done
        if (self.path / "intruders.csv").exists() or (self.path / "packing.txt").exists():
            return "incomplete"
        return "not started"

    @property
    def reason(self) -> str:
        """Why the run has no values in the report ("failed: runaway: ...", "corrupt:
        summary.json truncated (...)", "missing: no summary.json ...", "interrupted: signal"),
        or what a completed one lacks ("no drag samples ..."); "" for a complete run."""
        status = self.status
        end_reason = str((self.summary or {}).get("end_reason", ""))
        if status == "corrupt":
            return "corrupt: " + "; ".join(self.problems)
        if status == "completed":
            return "" if drag_samples(self.summary) != 0 else \
                "no drag samples after run.drag_skip (drag left empty)"
        if status in ("failed", "interrupted"):
            return f"{status}: {end_reason}" if end_reason else status
        if status == "incomplete":
            if self.summary:
                return ("missing: no DONE (summary.json says completed: running on, or stopped "
                        "before DONE)")
            return "missing: no summary.json (running, or killed before it wrote one)"
        if not self.path.is_dir():
            return "missing: no run directory"
        return "missing: no summary.json (not started)"

    def intruders(self) -> Table:
        """intruders.csv: t_s, id, position, velocity, forces, drag_N, drag_mean_N per sample."""
        return self.table("intruders")

    def network(self) -> Table:
        """network.csv: Z, N, fabric anisotropy per sample for the cell and the two ROIs."""
        return self.table("network")

    def trajectories(self) -> Table:
        """trajectories.csv: separations of every intruder pair per sample."""
        return self.table("trajectories")

    def table(self, name: str) -> Table:
        """Any CSV file of the run directory by name (``run.table("chains")``); an absent one
        gives an empty Table (files.read_csv_columns)."""
        return Table(read_csv_columns(self.path / f"{name}.csv"))

    def frames(self) -> list[Path]:
        """The PNG movie frames the run wrote (output.frames_interval), in time order."""
        return sorted((self.path / "frames").glob("*.png"))


class UnknownCaseError(ValueError):
    """``Sweep.select`` was given a case name the sweep does not have."""


@dataclass
class Case:
    """One case of a sweep: its name, the values it sets over the base scene, its run."""

    index: int                # 1-based, the order of the series (Slurm array task id)
    name: str
    values: dict              # dotted scene key -> value, as written in the series
    run: Run
    attempts: list = field(default_factory=list)  # logs/<case>.json: one entry per attempt
    log: Path | None = None   # logs/<case>.log: what the runs printed
    series: str = ""          # the series the case belongs to
    local_name: str = ""      # its name within that series (name has a series prefix in
                              # load_sweeps); the same case on two engines shares both

    @property
    def engine(self) -> str:
        """The engine the case runs on (its summary, else its resolved scene)."""
        return str((self.run.summary or {}).get("engine")
                   or self.run.scene.get("run", {}).get("engine", ""))

    @property
    def status(self) -> str:
        return self.run.status


@dataclass
class Sweep:
    """A sweep directory (``granbox sweep SERIES -o DIR``)."""

    path: Path
    manifest: dict            # sweep.json
    cases: list[Case]

    @property
    def name(self) -> str:
        return self.manifest.get("series", self.path.name)

    def case(self, name: str) -> Case:
        for c in self.cases:
            if c.name == name:
                return c
        raise KeyError(name)

    def incomplete(self) -> list[Case]:
        """The cases that are not complete (failed, interrupted, not started, ...)."""
        return [c for c in self.cases if c.status != "completed"]

    def select(self, names: list[str]) -> "Sweep":
        """The named cases only, in series order (``granbox report --cases A,B``, the report
        of a sweep run with ``granbox sweep --cases``). A name is a case's name within its
        series (``gap_1.5``, not ``duo_velocity_dy@dem/gap_1.5``); an unknown one is an
        UnknownCaseError (a ValueError) that lists the names there are."""
        wanted = list(dict.fromkeys(names))
        known = list(dict.fromkeys(c.local_name or c.name for c in self.cases))
        unknown = [n for n in wanted if n not in known]
        if unknown:
            raise UnknownCaseError(f"--cases: no case named {', '.join(unknown)} "
                                   f"(the cases: {', '.join(known)})")
        cases = [replace(c, index=k + 1) for k, c in
                 enumerate(c for c in self.cases if (c.local_name or c.name) in wanted)]
        manifest = dict(self.manifest)
        manifest["cases"] = [{"index": c.index, "name": c.name, "values": c.values}
                             for c in cases]
        return Sweep(path=self.path, manifest=manifest, cases=cases)

    def table(self) -> list[dict]:
        """One row per case: values, engine, run length, drag, Z, N, rho, separations,
        pattern, times (row.case_row; the columns are described in docs/sweep.md)."""
        return [case_row(c) for c in self.cases]
