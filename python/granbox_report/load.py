"""load_run / load_sweep: granbox run and sweep directories read into the model (model.py:
Run, Case, Sweep), their files checked (a run whose files cannot be trusted is corrupt, a
sweep.json that describes no sweep is refused). Builds on files, values and model; the names
of the model are importable from here as before (``from granbox_report.load import Table``)."""

from __future__ import annotations

import json
import math
import re
import tomllib
from dataclasses import replace
from pathlib import Path, PurePosixPath

from .files import (CSV_LIMIT, JSON_LIMIT, SCENE_LIMIT, SWEEP_JSON_LIMIT, BoundedReadError,
                    check_path, read_csv_columns, read_text_bounded)
# UnknownCaseError: importable from here as before (Sweep.select raises it).
from .model import Case, Run, Sweep, Table, UnknownCaseError  # noqa: F401
from .values import drag_samples, finite_number, is_count


def read_csv(path: str | Path) -> Table:
    """A granbox CSV file (numbers only) as a Table; an absent file gives an empty one. Read
    line by line (files.read_csv_columns): a BoundedReadError (a ValueError) where it is not a
    regular file, is larger than files.CSV_LIMIT or has a line longer than
    files.CSV_LINE_LIMIT."""
    return Table(read_csv_columns(path))


def _error_text(e: Exception) -> str:
    """"Permission denied" for an OSError, else the exception's message."""
    return e.strerror if isinstance(e, OSError) and e.strerror else str(e)


def read_json_file(path: Path, limit: int = JSON_LIMIT,
                   what: str = "a JSON file") -> tuple[object, str]:
    """(the JSON value of a file, "") or (None, what is wrong with it): "missing", "empty",
    "truncated (...)", "not JSON (...)", "unreadable (...)", or a refusal of files.py ("is a
    FIFO, not a regular file", "is 30 GiB where a summary.json is at most 64 MiB": `what` is
    the file's kind in those words, `limit` its most bytes)."""
    value, problem, _ = _read_json_checked(path, limit, what)
    return value, problem


def _read_json_checked(path: Path, limit: int, what: str) -> tuple[object, str, bool]:
    """read_json_file, and whether the file was refused (not a regular file, too large)."""
    try:
        text = read_text_bounded(path, limit, what)
    except FileNotFoundError:
        return None, "missing", False
    except BoundedReadError as e:
        return None, e.reason, True
    except (OSError, UnicodeDecodeError) as e:
        return None, f"unreadable ({_error_text(e)})", False
    if not text.strip():
        return None, "empty", False
    try:
        return json.loads(text), "", False
    except json.JSONDecodeError as e:
        if e.pos >= len(text.rstrip()) or e.msg.startswith("Unterminated string"):
            return None, f"truncated (the JSON ends unfinished after {len(text)} bytes)", False
        return None, f"not JSON ({e.msg} at line {e.lineno}, column {e.colno})", False


# The statuses a run writes in its summary.json (src/app/run_loop.cpp).
SUMMARY_STATUSES = ("completed", "failed", "interrupted")


# The scene keys the report places a case by; a resolved scene.toml has every key.
SCENE_KEYS = (("run", "engine"), ("run", "seed"), ("intruders", "arrangement"),
              ("intruders", "diameter"), ("driving", "mode"))


def read_scene(path: Path) -> tuple[dict, str]:
    """(the resolved scene.toml, "") or ({}, what is wrong: "missing", "not TOML (...)", "lacks
    intruders.diameter ...", "is a FIFO, not a regular file", "is 9 MiB where a scene.toml is
    at most 8 MiB")."""
    try:
        scene = tomllib.loads(read_text_bounded(path, SCENE_LIMIT, "a scene.toml"))
    except FileNotFoundError:
        return {}, "missing"
    except BoundedReadError as e:
        return {}, e.reason
    except (OSError, UnicodeDecodeError) as e:
        return {}, f"unreadable ({_error_text(e)})"
    except tomllib.TOMLDecodeError as e:
        return {}, f"not TOML ({e})"
    lacking = [".".join(k) for k in SCENE_KEYS
               if not isinstance(scene.get(k[0]), dict) or k[1] not in scene[k[0]]]
    if lacking:
        return {}, f"lacks {', '.join(lacking)} (a resolved scene.toml has every key)"
    return scene, ""


def _finite_entry(entry, key: str, samples_needed: int) -> bool:
    """Whether entry[key] is a finite number, or may be absent of data (fewer samples than
    samples_needed: granbox writes 0 there)."""
    samples = entry.get("samples") if isinstance(entry, dict) else None
    if is_count(samples) and samples < samples_needed:
        return True
    return isinstance(entry, dict) and math.isfinite(finite_number(entry.get(key)))


def summary_problems(summary: dict, complete: bool) -> list[str]:
    """What is wrong with a summary.json that parsed: the status and end_reason every summary
    has; with DONE, the status "completed" and the fields of a completed run (engine, run
    length, a finite drag for every intruder)."""
    status = summary.get("status")
    if "status" not in summary:
        return ["summary.json lacks status (every run writes completed, failed or interrupted)"]
    if status not in SUMMARY_STATUSES:
        return [f"summary.json: status {json.dumps(status)} is none of "
                f"{', '.join(SUMMARY_STATUSES)}"]
    if not isinstance(summary.get("end_reason"), str):
        return ["summary.json lacks end_reason (text: why the run ended)"]
    if not complete:
        return []
    if status != "completed":
        return [f"summary.json says status {json.dumps(status)} but DONE exists (a run writes DONE "
                "only when it completed)"]
    problems = []
    if not summary["end_reason"]:
        problems.append("summary.json: end_reason is empty (a completed run says why it ended)")
    if not isinstance(summary.get("engine"), str) or not summary["engine"]:
        problems.append("summary.json lacks engine")
    if not math.isfinite(finite_number(summary.get("simulated_time_s"))):
        problems.append("summary.json: simulated_time_s is not a finite number")
    problems += _drag_problems(summary)
    return problems


def _drag_problems(summary: dict) -> list[str]:
    """What is wrong with a completed summary's drag: one entry per intruder with a finite
    drag_mean_N and drag_stderr_N, and a finite drag_mean_over_intruders_N (each may be 0 with
    no samples, as granbox writes it then)."""
    entries = summary.get("intruder")
    if not isinstance(entries, list) or not entries:
        return ["summary.json lacks the intruder drag entries (\"intruder\": one per intruder)"]
    problems = []
    count = summary.get("intruders")
    if is_count(count) and count != len(entries):
        problems.append(f"summary.json: {len(entries)} intruder drag entries for {count} "
                        "intruders")
    for k, entry in enumerate(entries):
        for key, needed in (("drag_mean_N", 1), ("drag_stderr_N", 2)):
            if not _finite_entry(entry, key, needed):
                value = entry.get(key) if isinstance(entry, dict) else entry
                problems.append(f"summary.json: intruder {k} {key} is {json.dumps(value)} "
                                "(a finite number)")
    samples = drag_samples(summary)
    for key, needed in (("drag_mean_over_intruders_N", 1),
                        ("drag_mean_over_intruders_stderr_N", 2)):
        if not (samples is not None and samples < needed) and \
                not math.isfinite(finite_number(summary.get(key))):
            problems.append(f"summary.json: {key} is {json.dumps(summary.get(key))} (a finite "
                            "number)")
    return problems


def origin_problems(summary: dict, scene: dict, case: dict | None = None) -> list[str]:
    """Where a summary.json that parsed is not the run's: written by another engine than the
    one its scene.toml (run.engine) or its sweep's case entry (sweep.json "engine") runs it
    on, or from another scene than the case's (both summary.json and the case entry have
    "scene_identity" and they differ). Each check needs both sides: an older run without
    scene_identity, or a summary without engine, skips it."""
    problems = []
    engine = summary.get("engine")
    run_section = scene.get("run") if isinstance(scene, dict) else None
    scene_engine = run_section.get("engine") if isinstance(run_section, dict) else None
    case_engine = case.get("engine") if isinstance(case, dict) else None
    if isinstance(engine, str) and engine:
        if isinstance(case_engine, str) and case_engine and case_engine != engine:
            problems.append(f"summary.json was written by a {engine} run; the sweep runs this "
                            f"case on {case_engine}")
        if isinstance(scene_engine, str) and scene_engine and scene_engine != engine:
            problems.append(f"summary.json was written by a {engine} run; its scene.toml runs "
                            f"on {scene_engine} (run.engine)")
    if isinstance(case, dict) and "scene_identity" in case and "scene_identity" in summary \
            and summary["scene_identity"] != case["scene_identity"]:
        def shown(v):
            return v if isinstance(v, str) else json.dumps(v)
        problems.append(f"summary.json is from another scene (scene identity "
                        f"{shown(summary['scene_identity'])}; the sweep's case is "
                        f"{shown(case['scene_identity'])})")
    return problems


def csv_problems(path: Path) -> list[str]:
    """The CSV files of a run directory that the report would refuse to read: not a regular
    file ("intruders.csv is a FIFO, not a regular file") or larger than files.CSV_LIMIT. Only
    stat'ed, never opened or read."""
    problems = []
    try:
        names = sorted(p.name for p in path.glob("*.csv"))
    except OSError:
        return []
    for name in names:
        reason = check_path(path / name, CSV_LIMIT, "a CSV file")
        if reason:
            problems.append(f"{name} {reason}")
    return problems


def run_problems(path: Path, complete: bool, scene_problem: str, summary,
                 summary_problem: str, scene: dict | None = None,
                 case: dict | None = None) -> list[str]:
    """Why a run directory's files cannot be trusted ([] when they can): a scene.toml, a
    summary.json unreadable or contradicting DONE, a summary.json written by another run than
    the scene's or the sweep's case entry's (``origin_problems``; `case`: the entry of
    sweep.json, None for a run on its own), a CSV file the report would refuse. A run that has
    not written its summary yet is not corrupt for lacking it (it is running, killed or not
    started)."""
    problems = []
    ran = complete or summary_problem != "missing"
    if scene_problem and (scene_problem != "missing" or ran):
        problems.append(f"scene.toml {scene_problem}")
    if summary_problem == "missing":
        if complete:
            problems.append("no summary.json (DONE exists)")
    elif summary_problem:
        problems.append(f"summary.json {summary_problem}")
    elif not isinstance(summary, dict):
        problems.append(f"summary.json is a JSON {type(summary).__name__}, not an object")
    else:
        problems += summary_problems(summary, complete)
        problems += origin_problems(summary, scene or {}, case)
    return problems + csv_problems(path)


def load_run(path: str | Path, case: dict | None = None) -> Run:
    """Reads a run directory: its resolved scene, summary and completion marker, and what is
    wrong with them (``Run.problems``: a corrupt run has no values in the report). `case`: the
    run's entry in its sweep's sweep.json, which its summary must agree with (engine, scene
    identity); None for a run on its own."""
    path = Path(path)
    scene, scene_problem = read_scene(path / "scene.toml")
    summary, summary_problem = read_json_file(path / "summary.json", JSON_LIMIT,
                                              "a summary.json")
    complete = (path / "DONE").exists()
    return Run(path=path, scene=scene, summary=summary if isinstance(summary, dict) else None,
               complete=complete,
               problems=run_problems(path, complete, scene_problem, summary, summary_problem,
                                     scene, case))


class SweepFormatError(ValueError):
    """A sweep.json that cannot be read or describes no sweep: ``granbox report`` refuses it
    (exit 2, nothing written). The message is "PATH: what is wrong (what is expected)"."""

    def __init__(self, path: Path, what: str, expected: str):
        super().__init__(f"{path}: {what} (expected {expected})")


MANIFEST_FORMAT = "granbox-sweep 1"
MANIFEST_EXPECTED = (f'a sweep manifest as granbox sweep writes it: {{"format": '
                     f'"{MANIFEST_FORMAT}", "series": NAME, "cases": [{{"index", "name", '
                     '"values", "engine", "threads", "run_dir"}, ...]}')
# A case name (docs/sweep.md, "Series files"): it names the case's run directory.
CASE_NAME = re.compile(r"[A-Za-z0-9_=+][A-Za-z0-9._=+-]{0,99}")
CASE_NAME_RULE = "1-100 characters of A-Z a-z 0-9 . _ = + -, not starting with . or -"


def read_manifest(path: Path) -> dict:
    """A sweep directory's sweep.json, checked against what granbox sweep writes
    (``check_manifest``); SweepFormatError where it is unreadable or describes no sweep."""
    manifest, problem = read_json_file(path, SWEEP_JSON_LIMIT, "a sweep.json")
    if problem:
        raise SweepFormatError(path, problem, MANIFEST_EXPECTED)
    check_manifest(path, manifest)
    return manifest


def check_manifest(path: Path, manifest) -> None:
    """SweepFormatError unless the manifest is a sweep: the format "granbox-sweep 1", a series
    name, optional source (text) and overrides (a list of text), and one or more cases
    (``_check_case``) with distinct names and run directories."""
    if not isinstance(manifest, dict):
        raise SweepFormatError(path, f"a JSON {_json_kind(manifest)}, not an object",
                               MANIFEST_EXPECTED)
    if manifest.get("format") != MANIFEST_FORMAT:
        what = ("no \"format\"" if "format" not in manifest else
                f"format {json.dumps(manifest['format'])} is not a granbox sweep")
        raise SweepFormatError(path, what, f'"format": "{MANIFEST_FORMAT}"')
    if not isinstance(manifest.get("series"), str) or not manifest["series"]:
        raise SweepFormatError(path, "no series name", '"series": the name of the series, text')
    if "source" in manifest and not isinstance(manifest["source"], str):
        raise SweepFormatError(path, "source is not text", '"source": the series file')
    overrides = manifest.get("overrides", [])
    if not isinstance(overrides, list) or not all(isinstance(o, str) for o in overrides):
        raise SweepFormatError(path, "overrides is not a list of text",
                               '"overrides": the --set arguments, e.g. ["run.duration=20"]')
    cases = manifest.get("cases")
    if not isinstance(cases, list) or not cases:
        raise SweepFormatError(path, "no cases" if not isinstance(cases, list) else "no case",
                               '"cases": a list of one entry or more per case of the series')
    names: set[str] = set()
    run_dirs: set[str] = set()
    for k, entry in enumerate(cases):
        _check_case(path, k, entry)
        for key, seen in (("name", names), ("run_dir", run_dirs)):
            if entry[key] in seen:
                raise SweepFormatError(path, f"case {k + 1}: {key} {json.dumps(entry[key])} again",
                                       f"each case its own {key}")
            seen.add(entry[key])


def _json_kind(value) -> str:
    return {list: "list", str: "string", bool: "boolean", type(None): "null",
            dict: "object"}.get(type(value), "number")


def _check_case(path: Path, k: int, entry) -> None:
    """SweepFormatError unless the k-th (0-based) case entry is as granbox sweep writes it:
    index k + 1, a case name, its values (an object), engine, threads and a run directory
    inside the sweep directory."""
    where = f"case {k + 1}"
    if not isinstance(entry, dict):
        raise SweepFormatError(path, f"{where} is a JSON {_json_kind(entry)}",
                               'an object {"index", "name", "values", "engine", "threads", '
                               '"run_dir"}')
    name = entry.get("name")
    if not isinstance(name, str) or not CASE_NAME.fullmatch(name) or name in ("logs", "report"):
        raise SweepFormatError(path, f"{where}: " + ("no name" if name is None else
                                                     f"name {json.dumps(name)} is not a case name"),
                               f'"name": {CASE_NAME_RULE}, not logs or report')
    where = f"case {k + 1} ({name})"
    if entry.get("index") != k + 1 or not is_count(entry.get("index")):
        raise SweepFormatError(path, f"{where}: index {json.dumps(entry.get('index'))}",
                               f'"index": {k + 1}, the cases numbered 1, 2, ... in order')
    if not isinstance(entry.get("values"), dict):
        raise SweepFormatError(path, f"{where}: values {json.dumps(entry.get('values'))}",
                               '"values": an object, scene key -> value')
    if not isinstance(entry.get("engine"), str) or not entry["engine"]:
        raise SweepFormatError(path, f"{where}: engine {json.dumps(entry.get('engine'))}",
                               '"engine": the engine\'s name, e.g. "box2d"')
    if not is_count(entry.get("threads")) or entry["threads"] < 1:
        raise SweepFormatError(path, f"{where}: threads {json.dumps(entry.get('threads'))}",
                               '"threads": a whole number >= 1')
    run_dir = entry.get("run_dir")
    parts = PurePosixPath(run_dir).parts if isinstance(run_dir, str) else ()
    if not parts or run_dir.startswith("/") or ".." in parts or "\\" in run_dir:
        raise SweepFormatError(path, f"{where}: run_dir {json.dumps(run_dir)} "
                               + ("is missing" if run_dir in (None, "") else
                                  "is not a directory inside the sweep directory"),
                               f'"run_dir": a relative path inside the sweep directory, as '
                               f'"{name}"')


def _case(sweep_dir: Path, manifest: dict, entry: dict, index: int) -> Case:
    """The case of a sweep's (checked) manifest entry: its run directory (checked against the
    entry: ``origin_problems``), attempts and log. A logs/<case>.json that is absent or not
    JSON gives no attempts; one the reader refuses (a FIFO, a device, too large) makes the
    case corrupt."""
    name = entry["name"]
    record, log_problem, refused = _read_json_checked(
        sweep_dir / "logs" / f"{name}.json", JSON_LIMIT, "a case log (logs/CASE.json)")
    attempts = record.get("attempts", []) if isinstance(record, dict) else []
    log = sweep_dir / "logs" / f"{name}.log"
    run = load_run(sweep_dir / entry["run_dir"], entry)
    if refused:
        run.problems.append(f"logs/{name}.json {log_problem}")
    return Case(index=index, name=name, values=dict(entry["values"]), run=run,
                attempts=list(attempts) if isinstance(attempts, list) else [],
                log=log if log.exists() else None, series=manifest["series"], local_name=name)


def load_sweep(path: str | Path) -> Sweep:
    """Reads a sweep directory. A run directory (no sweep.json) is read as a sweep of one
    case, so the report works on single runs too. A case directory of a sweep keeps its
    case's name, values and series (the sweep's manifest one level up), so that the same case
    from several sweeps (seeds) groups as in the sweep, and two cases of one series do not.
    A sweep.json (the directory's, or for a case directory its sweep's) that is unreadable or
    describes no sweep is a SweepFormatError (a ValueError)."""
    path = Path(path)
    if (path / "sweep.json").exists():
        manifest = read_manifest(path / "sweep.json")
        cases = [_case(path, manifest, entry, entry["index"]) for entry in manifest["cases"]]
        return Sweep(path=path, manifest=manifest, cases=cases)
    if not (path / "scene.toml").exists():
        raise FileNotFoundError(f"{path}: neither a sweep (sweep.json) nor a run (scene.toml)")
    full = path.absolute()
    if (full.parent / "sweep.json").exists():
        parent = read_manifest(full.parent / "sweep.json")
        entry = next((e for e in parent["cases"] if e["run_dir"] == full.name), None)
        if entry is not None:
            case = _case(full.parent, parent, entry, 1)
            case.run.path = path
            manifest = {"series": case.series, "form": "case",
                        "source": parent.get("source", str(path)),
                        "overrides": list(parent.get("overrides", [])),
                        "cases": [{"index": 1, "name": case.name, "values": case.values}]}
            return Sweep(path=path, manifest=manifest, cases=[case])
    run = load_run(path)
    manifest = {"series": str(run.scene.get("name", path.name)), "form": "run",
                "cases": [{"index": 1, "name": path.name, "values": {}}]}
    return Sweep(path=path, manifest=manifest,
                 cases=[Case(index=1, name=path.name, values={}, run=run,
                             series=manifest["series"], local_name=path.name)])


def _engines(sweep: Sweep) -> str:
    return "+".join(sorted({c.engine for c in sweep.cases if c.engine})) or "?"


def load_sweeps(paths: list[str | Path]) -> Sweep:
    """Several sweep (or run) directories as one sweep whose case names are prefixed by
    their series ("thrust_type_I/dx_d=5_dy_d=1.88"), e.g. every thrust type in one table.
    A series given more than once (the same cases on box2d and on dem) is prefixed by series
    and engine ("thrust_type_IV@dem/dy_d=1.88"), and "#2", "#3" are added where that is still
    the same; ``table.engine_pairs`` sets the same case on two engines side by side."""
    sweeps = [load_sweep(p) for p in paths]
    if len(sweeps) == 1:
        return sweeps[0]
    names = [s.name for s in sweeps]
    prefixes = [n if names.count(n) == 1 else f"{n}@{_engines(s)}" for n, s in zip(names, sweeps)]
    # Still the same (the same series on the same engine twice): "#2", "#3", ... from the second.
    prefixes = [p if prefixes[:k].count(p) == 0 else f"{p}#{prefixes[:k].count(p) + 1}"
                for k, p in enumerate(prefixes)]
    cases = []
    for sweep, prefix in zip(sweeps, prefixes):
        for case in sweep.cases:
            cases.append(replace(case, index=len(cases) + 1, name=f"{prefix}/{case.name}"))
    manifest = {"series": " + ".join(dict.fromkeys(names)),
                "source": ", ".join(dict.fromkeys(str(s.manifest.get("source", s.path))
                                                  for s in sweeps)),
                "overrides": sorted({o for s in sweeps for o in s.manifest.get("overrides", [])}),
                "cases": [{"index": c.index, "name": c.name, "values": c.values} for c in cases]}
    return Sweep(path=sweeps[0].path, manifest=manifest, cases=cases)
