"""What the tests of granbox_report share (not a test module: no test_ prefix): the granbox
binary ($GRANBOX), a tiny series and its sweep made by granbox sweep (TinySweepTestCase),
and readers of what the report writes. The tests are split by module of the package:
test_load.py, test_table.py, test_stats.py, test_motion.py, test_report.py, test_package.py
(and test_bounded_reads.py).

Run by ctest (python_report_test) with GRANBOX = the granbox binary and PYTHONPATH = python/.
"""

import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

GRANBOX = os.environ.get("GRANBOX", "granbox")

D_INT = 0.016  # the default intruder diameter, m (docs/physical-setup.md)

BASE = """name = "pytiny"
[cell]
Lx = 0.1
Ly = 0.1
[intruders]
arrangement = "type_IV"
dx = 0.0
dy_d = 2.0
[driving]
velocity = 7.5e-3
[run]
duration = 0.15
sample_interval = 0.05
"""

# Two cases of the tiny series: the transverse separation 1.5 and 2.5 d_int.
NARROW_AND_WIDE = """
[[sweep.case]]
name = "narrow"
intruders.dy_d = 1.5
[[sweep.case]]
name = "wide"
intruders.dy_d = 2.5
"""

# A single intruder whose run ends (0.15 s) before a drag sample interval starts after
# run.drag_skip (0.14 s; samples every 0.1 s): a completed run with no drag to average.
NO_DRAG_SAMPLES = """name = "pynodrag"
[cell]
Lx = 0.1
Ly = 0.1
[intruders]
arrangement = "single"
[driving]
velocity = 7.5e-3
[run]
duration = 0.15
sample_interval = 0.1
drag_skip = 0.14
"""

# The columns a run's summary gives: empty for a case that has no values.
VALUE_COLUMNS = ["phi", "run_length_s", "drag_mean_N", "drag_stderr_N", "Z_cell", "N_cell",
                 "rho_cell", "Z_moving_roi", "N_moving_roi", "rho_moving_roi", "final_dx_d",
                 "final_dy_d", "final_gap_d", "pattern", "time_to_final_s", "wall_time_s"]


def granbox(*args, cwd):
    return subprocess.run([GRANBOX, *args], cwd=cwd, capture_output=True, text=True)


def read_rows(path):
    with Path(path).open(newline="") as f:
        return list(csv.DictReader(f))


def value_columns(row):
    """The columns of a cases.csv row that hold a run's values (per-intruder drags included)."""
    return VALUE_COLUMNS + [k for k in row if k.startswith("drag_") and k not in VALUE_COLUMNS]


def markdown_rows(text):
    """The rows of report.md's case table as dicts, by column name."""
    lines = text[text.index("## Cases\n"):].splitlines()
    table = [line for line in lines if line.startswith("| ")]
    head = [c.strip() for c in table[0].strip("|").split(" | ")]
    return {cells[0]: dict(zip(head, cells)) for cells in
            ([c.strip() for c in line[1:-1].split(" | ")] for line in table[1:])}


def manifest_variants(good: dict) -> dict[str, tuple[object, str]]:
    """sweep.json contents that describe no sweep (the text, or a value written as JSON), with
    what the refusal says, made from a real manifest."""
    def case_edit(k, **change):
        m = json.loads(json.dumps(good))
        m["cases"][k].update(change)
        for key, value in change.items():
            if value is None:
                del m["cases"][k][key]
        return m

    def without(key):
        return {k: v for k, v in good.items() if k != key}

    return {
        "empty_object": ({}, 'no "format"'),
        "other_format": ({"format": "x"}, 'format "x" is not a granbox sweep'),
        "a_list": ([good], "a JSON list, not an object"),
        "no_series": (without("series"), "no series name"),
        "no_cases": (without("cases"), "no cases"),
        "zero_cases": (dict(good, cases=[]), "no case"),
        "case_not_object": (dict(good, cases=["narrow"]), "case 1 is a JSON string"),
        "no_name": (case_edit(1, name=None), "case 2: no name"),
        "bad_name": (case_edit(0, name="../up"), 'name "../up" is not a case name'),
        "no_run_dir": (case_edit(1, run_dir=None), "run_dir null is missing"),
        "escaping_run_dir": (case_edit(0, run_dir="../x"),
                             'run_dir "../x" is not a directory inside the sweep directory'),
        "absolute_run_dir": (case_edit(0, run_dir="/tmp"), "is not a directory inside"),
        "sweep_dir_itself": (case_edit(0, run_dir="."), "is not a directory inside"),
        "wrong_index": (case_edit(1, index=7), "case 2 (wide): index 7"),
        "values_not_object": (case_edit(0, values=[1.5]), "values [1.5]"),
        "no_engine": (case_edit(0, engine=None), "engine null"),
        "bad_threads": (case_edit(0, threads=0), "threads 0"),
        "same_name_twice": (case_edit(1, name="narrow"), 'case 2: name "narrow" again'),
        "overrides_not_list": (dict(good, overrides="run.duration=1"),
                               "overrides is not a list of text"),
        "truncated": (json.dumps(good)[:40], "truncated"),
        "empty_file": ("", "empty"),
        "not_json": ("cases: narrow, wide\n", "not JSON"),
    }


class TinySweepTestCase(unittest.TestCase):
    """A test case with the tiny series swept into its own temporary directory (cls.tmp/sw):
    the cases narrow and wide completed (box2d), broken failed (a runaway on dem), never not
    started (its run directory removed). cls.sweep_run: what granbox sweep returned."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="granbox_pyreport_"))
        (cls.tmp / "base.toml").write_text(BASE)
        done = granbox("prepare", "base.toml", "-o", "good.packing", cwd=cls.tmp)
        assert done.returncode == 0, done.stderr
        # A thrust of 500 N on dem takes the intruders past the grains' wave speed within
        # 1 ms: that run fails (runaway).
        (cls.tmp / "series.toml").write_text(BASE + NARROW_AND_WIDE + """[[sweep.case]]
name = "broken"
run.engine = "dem"
driving.mode = "thrust"
driving.thrust = 500.0
[[sweep.case]]
name = "never"
""")
        cls.sweep_run = granbox("sweep", "series.toml", "-o", "sw", "--jobs", "2", cwd=cls.tmp)
        shutil.rmtree(cls.tmp / "sw" / "never")  # as if never run

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)
