"""granbox_report.load_run / load_sweep on real run directories made by granbox sweep.

Run by ctest (python_report_test) with GRANBOX = the granbox binary and PYTHONPATH = python/.
"""

import contextlib
import csv
import io
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

from granbox_report import SweepFormatError, load_run, load_sweep, load_sweeps
from granbox_report.load import check_manifest
from granbox_report.motion import motion
from granbox_report.report import main as report_main
from granbox_report.table import (drag_windows, engine_pairs, f_survival, over_seeds, seed_spread,
                                  series_variation)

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


class LoadSweepTest(unittest.TestCase):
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

    def test_cases_in_series_order_with_values_and_status(self):
        self.assertEqual(self.sweep_run.returncode, 1, self.sweep_run.stderr)  # "broken" failed
        sweep = load_sweep(self.tmp / "sw")
        self.assertEqual(sweep.name, "pytiny")
        self.assertEqual([c.name for c in sweep.cases], ["narrow", "wide", "broken", "never"])
        self.assertEqual([c.index for c in sweep.cases], [1, 2, 3, 4])
        self.assertEqual(sweep.case("narrow").values, {"intruders.dy_d": 1.5})
        self.assertEqual([c.status for c in sweep.cases],
                         ["completed", "completed", "failed", "not started"])
        self.assertEqual([c.name for c in sweep.incomplete()], ["broken", "never"])
        self.assertEqual(len(sweep.case("broken").attempts), 2)
        self.assertIn("runaway", sweep.case("broken").log.read_text())
        with self.assertRaises(KeyError):
            sweep.case("nope")

    def test_run_reads_scene_summary_and_time_series(self):
        run = load_run(self.tmp / "sw" / "wide")
        self.assertTrue(run.complete)
        self.assertAlmostEqual(run.scene["intruders"]["dy"], 2.5 * D_INT, places=12)
        summary = json.loads((run.path / "summary.json").read_text())
        self.assertEqual(run.summary, summary)
        with (run.path / "intruders.csv").open() as f:
            rows = list(csv.DictReader(f))
        table = run.intruders()
        self.assertEqual(len(table), len(rows))
        self.assertEqual(table.names(), list(rows[0].keys()))
        self.assertEqual(table.column("drag_N", id=1),
                         [float(r["drag_N"]) for r in rows if float(r["id"]) == 1])
        self.assertAlmostEqual(max(table.column("t_s")), summary["simulated_time_s"], places=6)
        self.assertEqual(len(table.rows()), len(rows))
        self.assertGreater(len(run.network()), 0)
        self.assertEqual(len(run.table("nonexistent")), 0)

    def test_table_rows_hold_the_summaries(self):
        sweep = load_sweep(self.tmp / "sw")
        rows = {r["case"]: r for r in sweep.table()}
        for name, dy_d in (("narrow", 1.5), ("wide", 2.5)):
            s = json.loads((self.tmp / "sw" / name / "summary.json").read_text())
            self.assertEqual(rows[name]["drag_mean_N"], s["drag_mean_over_intruders_N"])
            self.assertEqual(rows[name]["Z_cell"], s["measures"]["network"]["cell"]["Z"]["mean"])
            self.assertEqual(rows[name]["engine"], "box2d")
            self.assertAlmostEqual(rows[name]["gap_d"], dy_d - 1.0, places=9)
            self.assertAlmostEqual(rows[name]["run_length_s"], 0.15, places=6)
        self.assertEqual(rows["broken"]["status"], "failed")
        self.assertTrue(rows["broken"]["end_reason"].startswith("runaway"))
        self.assertTrue(math.isnan(rows["never"]["drag_mean_N"]))

    def test_a_run_directory_is_a_sweep_of_one(self):
        sweep = load_sweep(self.tmp / "sw" / "narrow")
        self.assertEqual(len(sweep.cases), 1)
        self.assertEqual(sweep.cases[0].status, "completed")

    def test_a_case_directory_keeps_its_case(self):
        # A case directory of a sweep is that case: its name, values and series from the
        # sweep's manifest, so that the same case from several sweeps (seeds) is one group
        # and two cases of one series are two.
        narrow = load_sweep(self.tmp / "sw" / "narrow").cases[0]
        self.assertEqual((narrow.name, narrow.values, narrow.series),
                         ("narrow", {"intruders.dy_d": 1.5}, "pytiny"))
        self.assertEqual(len(narrow.attempts), 1)
        rows = load_sweeps([self.tmp / "sw" / "narrow", self.tmp / "sw" / "wide"]).table()
        self.assertEqual([r["group"] for r in rows],
                         ["pytiny intruders.dy_d=1.5", "pytiny intruders.dy_d=2.5"])
        whole = {r["case"]: r["group"] for r in load_sweep(self.tmp / "sw").table()}
        self.assertEqual(whole["narrow"], rows[0]["group"])
        # A run directory outside any sweep knows no values: the scene's name is its group.
        bare = self.tmp / "bare_run"
        shutil.copytree(self.tmp / "sw" / "narrow", bare, dirs_exist_ok=True)
        case = load_sweep(bare).cases[0]
        self.assertEqual((case.name, case.values, case.series), ("bare_run", {}, "pytiny"))

    def test_a_thrust_map_series_gets_the_motion_columns_and_the_map(self):
        # The product form over the thrust: two groups x two thrusts, 0.1 s each on box2d.
        tmp = self.tmp / "map"
        tmp.mkdir()
        (tmp / "map.toml").write_text(BASE.replace("velocity = 7.5e-3", "mode = \"thrust\"")
                                      .replace("duration = 0.15", "duration = 0.1\nstop_at_far_wall = true")
                                      .replace("sample_interval = 0.05", "sample_interval = 0.01")
                                      + """[sweep]
parameter = "driving.thrust"
values = [0.05, 0.4]
[[sweep.case]]
name = "single"
intruders.arrangement = "single"
[[sweep.case]]
name = "IV"
""")
        done = granbox("sweep", "map.toml", "-o", "sw", "--jobs", "2", cwd=tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        done = granbox("report", "sw", "-o", "rep", cwd=tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = {r["case"]: r for r in read_rows(tmp / "rep" / "cases.csv")}
        self.assertEqual(sorted(rows), ["IV_thrust=0.05", "IV_thrust=0.4", "single_thrust=0.05",
                                        "single_thrust=0.4"])
        for name, row in rows.items():
            self.assertEqual(row["status"], "completed", name)
            self.assertIn(row["crossing"], ("reached", "implied", "stalled", "not moving"), name)
            self.assertTrue(math.isfinite(float(row["travel_m"])), name)
            self.assertGreaterEqual(float(row["moving_share"]), 0.0, name)
        # More thrust, farther in the same time (both groups, from rest).
        for group in ("single", "IV"):
            self.assertGreater(float(rows[f"{group}_thrust=0.4"]["travel_m"]),
                               float(rows[f"{group}_thrust=0.05"]["travel_m"]), group)
        self.assertTrue((tmp / "rep" / "thrust_map.png").stat().st_size > 0)
        self.assertTrue((tmp / "rep" / "separation_time_series.png").stat().st_size > 0)
        # The report names the sweep directory relative to itself, not by this machine's path.
        self.assertNotIn(str(tmp), (tmp / "rep" / "report.md").read_text())

    def test_report_of_named_cases(self):
        sweep = load_sweep(self.tmp / "sw").select(["wide", "narrow"])
        self.assertEqual([(c.index, c.name) for c in sweep.cases], [(1, "narrow"), (2, "wide")])
        two = load_sweeps([self.tmp / "sw", self.tmp / "sw" / "wide"]).select(["wide"])
        # The sweep ran one case ("broken") on dem: its label names both engines.
        self.assertEqual([c.name for c in two.cases], ["pytiny@box2d+dem/wide", "pytiny@box2d/wide"])
        with self.assertRaises(ValueError):
            load_sweep(self.tmp / "sw").select(["wide", "nope"])
        done = granbox("report", "sw", "--cases", "wide,narrow", "-o", "sel", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        with (self.tmp / "sel" / "cases.csv").open() as f:
            self.assertEqual([r["case"] for r in csv.DictReader(f)], ["narrow", "wide"])
        self.assertNotIn("Cases not complete", (self.tmp / "sel" / "report.md").read_text())
        for bad in ("nope", "wide,,narrow", ""):
            out = f"sel_bad_{len(bad)}"
            done = granbox("report", "sw", "--cases", bad, "-o", out, cwd=self.tmp)
            self.assertEqual(done.returncode, 2, (bad, done.stderr))
            self.assertEqual(done.stderr.count("error:"), 1, done.stderr)
            self.assertFalse((self.tmp / out).exists(), bad)
        done = granbox("report", "sw", "--cases", "nope", "-o", "sel_bad", cwd=self.tmp)
        self.assertIn("narrow, wide, broken, never", done.stderr)

    def test_several_sweeps_make_one_table(self):
        both = load_sweeps([self.tmp / "sw", self.tmp / "sw" / "wide"])
        # The same series twice: series@engines (the sweep ran "broken" on dem), then the case
        # directory on box2d alone.
        self.assertEqual([c.name for c in both.cases],
                         ["pytiny@box2d+dem/narrow", "pytiny@box2d+dem/wide",
                          "pytiny@box2d+dem/broken", "pytiny@box2d+dem/never",
                          "pytiny@box2d/wide"])
        # The same series twice on the same engine: series@engine, then "#2".
        twice = load_sweeps([self.tmp / "sw" / "wide", self.tmp / "sw" / "narrow"])
        self.assertEqual([c.name for c in twice.cases],
                         ["pytiny@box2d/wide", "pytiny@box2d#2/narrow"])
        self.assertEqual([c.local_name for c in both.cases],
                         ["narrow", "wide", "broken", "never", "wide"])
        self.assertEqual([c.index for c in both.cases], [1, 2, 3, 4, 5])
        rows = both.table()
        self.assertEqual(rows[1]["drag_mean_N"], rows[4]["drag_mean_N"])
        self.assertEqual(load_sweeps([self.tmp / "sw"]).cases[0].name, "narrow")

    def test_the_same_series_on_two_engines_side_by_side(self):
        # The narrow and wide cases again, on box2d and on dem, sampled every 0.01 s.
        (self.tmp / "two.toml").write_text(BASE.replace("sample_interval = 0.05",
                                                        "sample_interval = 0.01")
                                           .replace('name = "pytiny"', 'name = "pytwo"')
                                           + NARROW_AND_WIDE)
        for engine in ("box2d", "dem"):
            done = granbox("sweep", "two.toml", "-o", f"two_{engine}", "--engine", engine,
                           "--jobs", "2", cwd=self.tmp)
            self.assertEqual(done.returncode, 0, done.stderr)
        both = load_sweeps([self.tmp / "two_box2d", self.tmp / "two_dem"])
        self.assertEqual([c.name for c in both.cases],
                         ["pytwo@box2d/narrow", "pytwo@box2d/wide", "pytwo@dem/narrow",
                          "pytwo@dem/wide"])
        self.assertEqual([c.engine for c in both.cases], ["box2d", "box2d", "dem", "dem"])
        pairs = engine_pairs(both.table())
        self.assertEqual([(p["series"], p["case"], p["engine"]) for p in pairs],
                         [("pytwo", "narrow", "box2d"), ("pytwo", "wide", "box2d")])
        for p in pairs:
            b = json.loads((self.tmp / "two_box2d" / p["case"] / "summary.json").read_text())
            d = json.loads((self.tmp / "two_dem" / p["case"] / "summary.json").read_text())
            db, dd = b["drag_mean_over_intruders_N"], d["drag_mean_over_intruders_N"]
            self.assertEqual(p["drag_mean_N_box2d"], db)
            self.assertEqual(p["drag_mean_N_dem"], dd)
            self.assertAlmostEqual(p["drag_mean_N_rel"], (db - dd) / abs(dd), places=12)
            eb = b["drag_mean_over_intruders_stderr_N"]
            ed = d["drag_mean_over_intruders_stderr_N"]
            self.assertGreater(math.hypot(eb, ed), 0)
            self.assertAlmostEqual(p["drag_diff_in_stderr"], (db - dd) / math.hypot(eb, ed),
                                   places=9)
            zb = b["measures"]["network"]["cell"]["Z"]["mean"]
            zd = d["measures"]["network"]["cell"]["Z"]["mean"]
            self.assertAlmostEqual(p["Z_cell_rel"], (zb - zd) / abs(zd), places=12)
            self.assertEqual(p["pattern_box2d"], b["measures"]["pattern"])
            self.assertEqual(p["pattern_dem"], d["measures"]["pattern"])
            self.assertEqual(p["same_pattern"],
                             b["measures"]["pattern"] == d["measures"]["pattern"])
        # One engine alone: nothing to pair.
        self.assertEqual(engine_pairs(load_sweep(self.tmp / "two_dem").table()), [])
        # The report writes them (engines.csv, a section of report.md).
        done = granbox("report", "two_box2d", "two_dem", "-o", "two_report", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        with (self.tmp / "two_report" / "engines.csv").open() as f:
            written = list(csv.DictReader(f))
        self.assertEqual([r["case"] for r in written], ["narrow", "wide"])
        self.assertEqual(float(written[0]["drag_mean_N_rel"]), pairs[0]["drag_mean_N_rel"])
        md = (self.tmp / "two_report" / "report.md").read_text()
        self.assertIn("## box2d against dem", md)
        self.assertIn("pytwo/wide", md)
        self.assertNotIn("## Spread over seeds", md)  # one seed each

        # The same cases on a second packing (seed 2) on box2d: the spread over the seeds;
        # the pairs stay seed by seed (dem has seed 1 only).
        done = granbox("sweep", "two.toml", "-o", "two_box2d_s2", "--set", "run.seed=2",
                       "--jobs", "2", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        three = load_sweeps([self.tmp / "two_box2d", self.tmp / "two_dem",
                             self.tmp / "two_box2d_s2"])
        rows = three.table()
        self.assertEqual(len(engine_pairs(rows)), 2)
        spread = seed_spread(rows)
        self.assertEqual([(d["group"], d["engine"], d["seeds"], d["n"]) for d in spread],
                         [(f"pytwo intruders.dy_d={v}", "box2d", "1 2", 2) for v in (1.5, 2.5)])
        for d, name in zip(spread, ("narrow", "wide")):
            drags = [json.loads((self.tmp / sw / name / "summary.json").read_text())
                     ["drag_mean_over_intruders_N"] for sw in ("two_box2d", "two_box2d_s2")]
            self.assertAlmostEqual(d["drag_mean_N_mean"], sum(drags) / 2, places=12)
            self.assertAlmostEqual(d["drag_mean_N_sd"], abs(drags[0] - drags[1]) / math.sqrt(2),
                                   places=12)
        # The curve that drag_vs_separation plots on several seeds: per separation the mean and
        # sd over the two box2d packings; dem (one seed) gives one value per separation.
        box2d_curve = over_seeds([r for r in rows if r["engine"] == "box2d"], "gap_d", "drag_mean_N")
        self.assertEqual([(round(p["x"], 12), p["n"]) for p in box2d_curve], [(0.5, 2), (1.5, 2)])
        for p, d in zip(box2d_curve, spread):
            self.assertAlmostEqual(p["mean"], d["drag_mean_N_mean"], places=12)
            self.assertAlmostEqual(p["sd"], d["drag_mean_N_sd"], places=12)
        dem_curve = over_seeds([r for r in rows if r["engine"] == "dem"], "gap_d", "drag_mean_N")
        self.assertEqual([p["n"] for p in dem_curve], [1, 1])
        self.assertTrue(all(math.isnan(p["sd"]) for p in dem_curve))
        # Cases that differ in more than the seed stay apart at the same x.
        other = [dict(r, group="another scene", seed=9) for r in rows if r["engine"] == "box2d"]
        self.assertEqual([p["n"] for p in over_seeds(
            [r for r in rows if r["engine"] == "box2d"] + other, "gap_d", "drag_mean_N")],
            [2, 2, 2, 2])
        done = granbox("report", "two_box2d", "two_dem", "two_box2d_s2", "-o", "three_report",
                       cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("## Spread over seeds", (self.tmp / "three_report" / "report.md").read_text())
        [v] = [v for v in series_variation(rows) if v["quantity"] == "drag_mean_N"]
        self.assertEqual((v["engine"], v["cases"], v["runs"]), ("box2d", 2, 4))
        self.assertTrue((self.tmp / "three_report" / "variation.csv").exists())
        for png in ("drag_vs_separation.png", "network_vs_separation.png"):
            self.assertGreater((self.tmp / "three_report" / png).stat().st_size, 1000)
        self.assertTrue((self.tmp / "three_report" / "seeds.csv").exists())

        # dem run shorter (0.1 s against box2d's 0.15 s): the drags are also set side by side
        # over the window both ran, (drag_skip, 0.1], from the runs' intruders.csv.
        done = granbox("sweep", "two.toml", "-o", "two_dem_short", "--engine", "dem",
                       "--set", "run.duration=0.1", "--jobs", "2", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        short = load_sweeps([self.tmp / "two_box2d", self.tmp / "two_dem_short"])
        pairs = engine_pairs(short.table(), cases=short.cases)
        self.assertEqual([p["case"] for p in pairs], ["narrow", "wide"])
        for p in pairs:
            skip = load_run(self.tmp / "two_dem_short" / p["case"]).scene["run"]["drag_skip"]
            self.assertLess(skip, 0.1)
            self.assertEqual(p["common_window_s"], f"{skip:g}-0.1")
            for engine, sw in (("box2d", "two_box2d"), ("dem", "two_dem_short")):
                with (self.tmp / sw / p["case"] / "intruders.csv").open() as f:
                    samples = [(float(x["t_s"]), float(x["drag_mean_N"]))
                               for x in csv.DictReader(f)]
                times = sorted({t for t, _ in samples if skip < t <= 0.1 + 1e-9})
                self.assertGreater(len(times), 2)
                per_time = [sum(v for t, v in samples if t == tt) /
                            sum(1 for t, _ in samples if t == tt) for tt in times]
                self.assertAlmostEqual(p[f"drag_common_N_{engine}"],
                                       sum(per_time) / len(per_time), places=14)
            # The dem run's own window is the common one: its summary's drag, to the
            # precision of the sample means; box2d's summary covers 0.05 s more.
            d = json.loads((self.tmp / "two_dem_short" / p["case"] / "summary.json").read_text())
            self.assertAlmostEqual(p["drag_common_N_dem"], d["drag_mean_over_intruders_N"],
                                   places=9)
            self.assertAlmostEqual(p["drag_common_N_rel"],
                                   (p["drag_common_N_box2d"] - p["drag_common_N_dem"])
                                   / abs(p["drag_common_N_dem"]), places=12)
        # A run length a few ns short of the duration (the sum of its steps) keeps the last
        # sample in the common window.
        rows = short.table()
        for r in rows:
            if r["engine"] == "dem":
                r["run_length_s"] -= 5e-9
        for p, q in zip(engine_pairs(rows, cases=short.cases), pairs):
            self.assertEqual(p["common_window_s"], q["common_window_s"])
            self.assertEqual(p["drag_common_N_box2d"], q["drag_common_N_box2d"])
            self.assertEqual(p["drag_common_N_dem"], q["drag_common_N_dem"])
        done = granbox("report", "two_box2d", "two_dem_short", "-o", "short_report",
                       cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("| common window (s) |",
                      (self.tmp / "short_report" / "report.md").read_text())
        with (self.tmp / "short_report" / "engines.csv").open() as f:
            written = list(csv.DictReader(f))
        self.assertEqual(float(written[1]["drag_common_N_box2d"]), pairs[1]["drag_common_N_box2d"])
        # Runs of the same length: no extra columns in the Markdown.
        heads = [line for line in (self.tmp / "two_report" / "report.md").read_text().splitlines()
                 if line.startswith("| case | seed | drag box2d / dem")]
        self.assertEqual(len(heads), 1)
        self.assertNotIn("common window", heads[0])

    def test_drag_in_time_windows(self):
        sweep = load_sweep(self.tmp / "sw")
        rows = drag_windows(sweep.cases, [0.0, 0.1, 0.15, 1.0])
        self.assertEqual([r["case"] for r in rows], ["narrow", "wide"])  # the completed ones
        for r in rows:
            with (self.tmp / "sw" / r["case"] / "intruders.csv").open() as f:
                samples = [(float(x["t_s"]), float(x["drag_mean_N"])) for x in csv.DictReader(f)]
            def window(a, b):
                times = sorted({t for t, _ in samples if a < t <= b + 1e-9})
                per_time = [sum(v for t, v in samples if t == tt) /
                            sum(1 for t, _ in samples if t == tt) for tt in times]
                return sum(per_time) / len(per_time)
            self.assertAlmostEqual(r["drag_0-0.1s_N"], window(0.0, 0.1), places=14)
            self.assertAlmostEqual(r["drag_0.1-0.15s_N"], window(0.1, 0.15), places=14)
            self.assertTrue(math.isnan(r["drag_0.15-1s_N"]))  # the run ended at 0.15 s
            self.assertAlmostEqual(r["run_length_s"], 0.15, places=9)
            # Over the run's own averaging window the table is the summary's drag, which the
            # run computed from every step itself.
            run = load_run(self.tmp / "sw" / r["case"])
            skip = run.scene["run"]["drag_skip"]
            whole = drag_windows([sweep.case(r["case"])], [skip, 0.15])[0]
            self.assertAlmostEqual(whole[f"drag_{skip:g}-0.15s_N"],
                                   run.summary["drag_mean_over_intruders_N"], places=9)
        done = granbox("report", "sw", "--windows", "0,0.1,0.15", "-o", "win", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertTrue((self.tmp / "win" / "windows.csv").exists())
        self.assertIn("## Drag in time windows", (self.tmp / "win" / "report.md").read_text())
        bad = granbox("report", "sw", "--windows", "0.1,0.05", "-o", "win2", cwd=self.tmp)
        self.assertEqual(bad.returncode, 2, bad.stderr)
        self.assertIn("increasing", bad.stderr)

    def test_a_series_at_one_separation_plots_drag_per_case(self):
        # Sensitivity-like: two cases at the same separation that differ in the drive.
        (self.tmp / "sens.toml").write_text(BASE.replace('name = "pytiny"', 'name = "pysens"') + """
[[sweep.case]]
name = "slow"
driving.velocity = 5e-3
[[sweep.case]]
name = "fast"
""")
        done = granbox("sweep", "sens.toml", "-o", "sens", "--jobs", "2", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        done = granbox("report", "sens", "--reference", "sw/narrow", "-o", "sens_report",
                       cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        out = self.tmp / "sens_report"
        self.assertGreater((out / "drag_by_case.png").stat().st_size, 1000)
        self.assertFalse((out / "drag_vs_separation.png").exists())
        text = (out / "report.md").read_text()
        self.assertIn("drag_by_case.png", text)
        # The reference here is a duo run, not a single intruder, and the report says so.
        self.assertIn("Reference run, case narrow (type_IV) (`sw/narrow`)", text)
        self.assertNotIn("Single-intruder reference", text)

    def test_a_case_that_did_not_complete_has_no_values(self):
        # Failed (a runaway at step 0: its summary holds 0 drag, Z and N), interrupted, stopped
        # between its summary and DONE, never run: empty values, and status and reason say why.
        sw = self.tmp / "sw_states"
        shutil.copytree(self.tmp / "sw", sw)
        summary = json.loads((sw / "wide" / "summary.json").read_text())
        summary.update(status="interrupted", end_reason="signal")  # as SIGTERM leaves it
        (sw / "wide" / "summary.json").write_text(json.dumps(summary, indent=2))
        (sw / "wide" / "DONE").unlink()
        (sw / "narrow" / "DONE").unlink()
        done = granbox("report", "sw_states", "-o", "states_report", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = {r["case"]: r for r in read_rows(self.tmp / "states_report" / "cases.csv")}
        expected = {"narrow": ("incomplete", "missing: no DONE"),
                    "wide": ("interrupted", "interrupted: signal"),
                    "broken": ("failed", "failed: runaway: "),
                    "never": ("not started", "missing: no run directory")}
        for name, (status, reason) in expected.items():
            row = rows[name]
            self.assertEqual(row["status"], status, name)
            self.assertTrue(row["reason"].startswith(reason), (name, row["reason"]))
            for column in value_columns(row):
                self.assertEqual(row[column], "", (name, column))
        # report.md: the same empty cells, the reason, no run length reached.
        md = (self.tmp / "states_report" / "report.md").read_text()
        table = markdown_rows(md)
        for name in expected:
            for column in ("drag_mean_N", "Z_cell", "N_cell", "run_length_s"):
                self.assertEqual(table[name][column], "", (name, column))
        self.assertIn("run lengths reached (simulated time): none.", md)
        self.assertIn("- `broken`: failed after 2 attempt(s): runaway: ", md)
        self.assertRegex(md, r"- `wide`: interrupted( after 1 attempt\(s\))?: signal")
        self.assertRegex(md, r"- `never`: not started( after 1 attempt\(s\))?: missing: no run "
                             "directory")
        # Nothing of theirs is averaged: no window drag, no point of a curve.
        sweep = load_sweep(sw)
        self.assertEqual(drag_windows(sweep.cases, [0.0, 0.15]), [])
        self.assertEqual(over_seeds(sweep.table(), "gap_d", "drag_mean_N"), [])
        # Beside completed cases (the sweep itself): they keep their values, the failed case's
        # per-intruder drag columns are empty too.
        done = granbox("report", "sw", "-o", "states_whole_report", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        whole = {r["case"]: r for r in read_rows(self.tmp / "states_whole_report" / "cases.csv")}
        self.assertEqual(whole["wide"]["reason"], "")
        self.assertEqual(float(whole["wide"]["drag_mean_N"]), summary["drag_mean_over_intruders_N"])
        self.assertIn("drag_lower_N", whole["broken"])
        for name in ("broken", "never"):
            for column in value_columns(whole[name]):
                self.assertEqual(whole[name][column], "", (name, column))
        table = markdown_rows((self.tmp / "states_whole_report" / "report.md").read_text())
        self.assertEqual(table["broken"]["drag_lower_N"], "")
        self.assertNotEqual(table["wide"]["drag_lower_N"], "")

    def _variants_sweep(self, name, variants):
        """A sweep directory whose cases are copies of the completed case "wide", each changed
        by one function of its run directory, with a sweep.json as granbox sweep writes it."""
        sw = self.tmp / name
        sw.mkdir()
        manifest = json.loads((self.tmp / "sw" / "sweep.json").read_text())
        wide = next(c for c in manifest["cases"] if c["name"] == "wide")
        manifest["cases"] = []
        for k, (case, change) in enumerate(variants.items()):
            shutil.copytree(self.tmp / "sw" / "wide", sw / case)
            change(sw / case)
            manifest["cases"].append(dict(wide, index=k + 1, name=case, run_dir=case))
        (sw / "sweep.json").write_text(json.dumps(manifest, indent=2))
        return sw

    def test_a_corrupt_run_directory_is_reported_corrupt_not_completed(self):
        def summary_edit(edit):
            def change(run_dir):
                s = json.loads((run_dir / "summary.json").read_text())
                edit(s)
                (run_dir / "summary.json").write_text(json.dumps(s, indent=2))  # NaN as NaN
            return change

        def text(file, content):
            return lambda run_dir: (run_dir / file).write_text(content(run_dir / file))

        def remove(file):
            return lambda run_dir: (run_dir / file).unlink()

        variants = {  # case -> (change of the completed run directory, what the reason says)
            "truncated": (text("summary.json", lambda p: p.read_text()[:len(p.read_text()) // 2]),
                          "summary.json truncated"),
            "not_json": (text("summary.json", lambda p: "drag = 0.1\n"), "summary.json not JSON"),
            "empty": (text("summary.json", lambda p: ""), "summary.json empty"),
            "a_list": (text("summary.json", lambda p: "[1, 2]\n"), "summary.json is a JSON list"),
            "no_status": (summary_edit(lambda s: s.pop("status")), "summary.json lacks status"),
            "no_end_reason": (summary_edit(lambda s: s.pop("end_reason")),
                              "summary.json lacks end_reason"),
            "no_drag": (summary_edit(lambda s: s.pop("intruder")),
                        "summary.json lacks the intruder drag entries"),
            "null_drag": (summary_edit(lambda s: s.update(drag_mean_over_intruders_N=None)),
                          "drag_mean_over_intruders_N is null"),
            "nan_drag": (summary_edit(lambda s: s["intruder"][1].update(drag_mean_N=math.nan)),
                         "intruder 1 drag_mean_N is NaN"),
            "done_but_failed": (summary_edit(lambda s: s.update(status="failed")),
                                'says status "failed" but DONE exists'),
            "done_no_summary": (remove("summary.json"), "no summary.json (DONE exists)"),
            "no_scene": (remove("scene.toml"), "scene.toml missing"),
            "bad_scene": (text("scene.toml", lambda p: p.read_text()[:40] + "\n[run\n"),
                          "scene.toml not TOML"),
            "good": (lambda run_dir: None, None),
        }
        sw = self._variants_sweep("sw_corrupt", {k: v[0] for k, v in variants.items()})
        sweep = load_sweep(sw)
        for case in sweep.cases:
            expected = variants[case.name][1]
            if expected is None:
                self.assertEqual((case.status, case.run.reason), ("completed", ""))
                continue
            self.assertEqual(case.status, "corrupt", case.name)
            self.assertTrue(case.run.reason.startswith("corrupt: "), case.run.reason)
            self.assertIn(expected, case.run.reason, case.name)
        self.assertEqual(len(sweep.incomplete()), len(variants) - 1)
        # Only the good copy is averaged: windows, curves.
        self.assertEqual([r["case"] for r in drag_windows(sweep.cases, [0.0, 0.15])], ["good"])
        self.assertEqual([p["n"] for p in over_seeds(sweep.table(), "gap_d", "drag_mean_N")], [1])
        done = granbox("report", "sw_corrupt", "-o", "corrupt_report", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = {r["case"]: r for r in read_rows(self.tmp / "corrupt_report" / "cases.csv")}
        wide = json.loads((self.tmp / "sw" / "wide" / "summary.json").read_text())
        self.assertEqual(float(rows["good"]["drag_mean_N"]), wide["drag_mean_over_intruders_N"])
        for name, (_, expected) in variants.items():
            if expected is None:
                continue
            self.assertEqual(rows[name]["status"], "corrupt", name)
            self.assertIn(expected, rows[name]["reason"], name)
            for column in value_columns(rows[name]):
                self.assertEqual(rows[name][column], "", (name, column))
        md = (self.tmp / "corrupt_report" / "report.md").read_text()
        self.assertIn("- `truncated`: corrupt: summary.json truncated", md)
        self.assertIn(f"{len(variants) - 1} case(s) not completed are left out of the plots", md)

    def test_a_completed_run_without_drag_samples_has_no_drag(self):
        # granbox writes a drag of 0 (with "samples": 0) when no sample interval began after
        # run.drag_skip, and a single intruder's time_to_final_s of 0 (no pair): no values.
        (self.tmp / "nodrag.toml").write_text(NO_DRAG_SAMPLES)
        done = granbox("run", "nodrag.toml", "-o", "nodrag", "-q", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        summary = json.loads((self.tmp / "nodrag" / "summary.json").read_text())
        self.assertEqual(summary["intruder"][0]["samples"], 0)
        self.assertEqual(summary["measures"]["network"]["cell"]["Z"]["samples"], 0)
        done = granbox("report", "nodrag", "-o", "nodrag_report", cwd=self.tmp)
        self.assertEqual(done.returncode, 0, done.stderr)
        [row] = read_rows(self.tmp / "nodrag_report" / "cases.csv")
        self.assertEqual(row["status"], "completed")
        self.assertEqual(row["reason"], "no drag samples after run.drag_skip (drag left empty)")
        for column in ("drag_mean_N", "drag_stderr_N", "drag_intruder_N",
                       "drag_intruder_stderr_N", "time_to_final_s", "Z_cell", "N_cell",
                       "rho_moving_roi"):
            self.assertEqual(row[column], "", column)
        self.assertAlmostEqual(float(row["run_length_s"]), 0.15, places=6)
        self.assertEqual(float(row["wall_time_s"]), summary["wall_time_s"])

    def test_a_sweep_json_that_describes_no_sweep_is_refused(self):
        good = json.loads((self.tmp / "sw" / "sweep.json").read_text())
        check_manifest(self.tmp / "sw" / "sweep.json", good)  # the real one passes
        for name, (content, says) in manifest_variants(good).items():
            sw = self.tmp / f"manifest_{name}"
            shutil.copytree(self.tmp / "sw", sw)
            (sw / "sweep.json").write_text(content if isinstance(content, str) else
                                           json.dumps(content, indent=2))
            with self.assertRaises(SweepFormatError, msg=name):
                load_sweep(sw)
            done = granbox("report", sw.name, "-o", f"{sw.name}_report", cwd=self.tmp)
            self.assertEqual(done.returncode, 2, (name, done.stderr))
            lines = done.stderr.splitlines()
            self.assertEqual(len(lines), 1, (name, done.stderr))
            self.assertTrue(lines[0].startswith(f"error: {sw.name}/sweep.json: "), lines[0])
            self.assertIn(says, lines[0], name)
            self.assertRegex(lines[0], r" \(expected .+\)$", name)
            self.assertFalse((self.tmp / f"{sw.name}_report").exists(), name)
            self.assertFalse((sw / "report").exists(), name)
        # A case directory is read with its sweep's sweep.json: a bad one is refused too.
        done = granbox("report", "manifest_other_format/narrow", "-o", "case_report",
                       cwd=self.tmp)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("manifest_other_format/sweep.json: format", done.stderr)
        self.assertFalse((self.tmp / "case_report").exists())
        # So is a reference, before anything is written.
        for reference in ("manifest_empty_object", "no_such_dir"):
            out = self.tmp / f"ref_report_{reference}"
            done = granbox("report", "sw", "-o", out.name, "--reference", reference,
                           cwd=self.tmp)
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertEqual(len(done.stderr.splitlines()), 1, done.stderr)
            self.assertTrue(done.stderr.startswith(f"error: {reference}"), done.stderr)
            self.assertFalse(out.exists(), reference)
            stderr = io.StringIO()
            with contextlib.redirect_stderr(stderr):
                code = report_main([str(self.tmp / "sw"), "-o", str(out), "--reference",
                                    str(self.tmp / reference)])
            self.assertEqual((code, len(stderr.getvalue().splitlines())), (2, 1), stderr.getvalue())
            self.assertFalse(out.exists(), reference)

    def test_not_a_sweep(self):
        with self.assertRaises(FileNotFoundError):
            load_sweep(self.tmp)


class SeriesVariationTest(unittest.TestCase):
    """The analysis of variance against analytic results (no runs needed)."""

    def test_f_survival_against_closed_forms_and_tables(self):
        for d in (1, 3, 10, 40):  # F(d, d) has its median at 1 (F and 1/F are alike)
            self.assertAlmostEqual(f_survival(1.0, d, d), 0.5, places=12)
        for f, d2 in ((0.3, 5), (2.0, 11), (7.5, 30)):  # F(2, d2): (1 + 2f/d2)^(-d2/2)
            self.assertAlmostEqual(f_survival(f, 2, d2), (1 + 2 * f / d2) ** (-d2 / 2), places=12)
        # F(1, d2) is t^2 with d2 degrees of freedom; t = 2.2281 is the two-sided 5 % point of
        # t(10) in the tables; the 5 % point of F(10, 11) is 2.854 in the tables (4 digits).
        self.assertAlmostEqual(f_survival(2.2281 ** 2, 1, 10), 0.05, places=4)
        self.assertAlmostEqual(f_survival(2.854, 10, 11), 0.05, places=3)
        self.assertEqual(f_survival(0.0, 3, 4), 1.0)

    def test_one_way_analysis_of_two_cases(self):
        def row(group, seed, drag, engine="box2d"):
            return {"status": "completed", "series": "s", "engine": engine, "group": group,
                    "case": f"{group}#{seed}", "seed": seed, "drag_mean_N": drag,
                    "final_gap_d": 1.0,
                    "Z_moving_roi": math.nan}
        rows = [row("A", 1, 1.0), row("A", 2, 3.0), row("B", 1, 4.0), row("B", 2, 6.0),
                row("B", 3, 5.0),
                row("C", 1, 9.0),                     # one seed: left out
                row("A", 1, 2.0, engine="dem")]       # another engine, one seed: left out
        # A quantity equal on every seed up to rounding has no spread over seeds: left out.
        rows[0]["final_gap_d"] = 1.0 + 2e-16
        [v] = series_variation(rows)  # final_gap_d has no spread over seeds, Z no values
        self.assertEqual((v["series"], v["engine"], v["quantity"], v["cases"], v["runs"]),
                         ("s", "box2d", "drag_mean_N", 2, 5))
        # Means 2 (A: 1, 3) and 5 (B: 4, 6, 5), grand mean 19/5 = 3.8: between SS
        # 2*1.8^2 + 3*1.2^2 = 10.8 on 1 df; within SS 2 + 2 = 4 on 3 df; F = 10.8/(4/3) = 8.1.
        self.assertAlmostEqual(v["F"], 8.1, places=12)
        self.assertEqual((v["df1"], v["df2"]), (1, 3))
        self.assertAlmostEqual(v["between_sd"], math.sqrt(4.5), places=12)  # sd of 2 and 5
        self.assertAlmostEqual(v["within_sd"], math.sqrt(4 / 3), places=12)
        # F(1, 3) = t(3)^2, and P(|t(3)| > t) = 1 - (2/pi) (atan(u) + u/(1 + u^2)), u = t/sqrt(3).
        u = math.sqrt(8.1) / math.sqrt(3)
        self.assertAlmostEqual(v["p"], 1 - 2 / math.pi * (math.atan(u) + u / (1 + u * u)),
                               places=10)
        self.assertTrue(math.isnan(v["F_blocked"]))  # A on seeds 1, 2; B on 1, 2, 3

    def test_seeds_as_blocks(self):
        # Three cases on the same two seeds. Case means 2, 5, 3.5; seed means 7/3, 14/3; grand
        # 3.5. Residuals +-1/6 (A, B) and -+1/3 (C): error SS 1/3 on 2 df. Cases: SS 9 on 2 df,
        # F = 4.5 / (1/6) = 27; seeds: SS 3 * 2 * (7/6)^2 = 49/6 on 1 df, F = 49.
        rows = [{"status": "completed", "series": "s", "engine": "box2d", "group": g,
                 "case": f"{g}#{seed}", "seed": seed, "drag_mean_N": y}
                for g, ys in (("A", (1.0, 3.0)), ("B", (4.0, 6.0)), ("C", (2.0, 5.0)))
                for seed, y in zip((1, 2), ys)]
        [v] = series_variation(rows, quantities=["drag_mean_N"])
        self.assertEqual(v["blocked_df2"], 2)
        self.assertAlmostEqual(v["F_blocked"], 27.0, places=10)
        self.assertAlmostEqual(v["F_seeds"], 49.0, places=10)
        self.assertAlmostEqual(v["p_blocked"], 1 / 28, places=12)  # F(2, 2): 1/(1 + f)
        self.assertAlmostEqual(v["p_seeds"], 1 - 7 / math.sqrt(51), places=10)  # t(2), t = 7


def track(times, xs, speeds=None, ids=1):
    """An intruders.csv Table of `ids` intruders side by side at the given x(t)."""
    from granbox_report.load import Table
    cols = {"t_s": [], "id": [], "x_m": [], "y_m": [], "vx_m_s": [], "vy_m_s": []}
    for k, (t, x) in enumerate(zip(times, xs)):
        v = speeds[k] if speeds else 0.0
        for i in range(ids):
            cols["t_s"].append(t)
            cols["id"].append(i)
            cols["x_m"].append(x)
            cols["y_m"].append(0.1 * i)
            cols["vx_m_s"].append(v)
            cols["vy_m_s"].append(0.0)
    return Table(cols)


class ThrustMotionTest(unittest.TestCase):
    """motion.py against tracks whose answers are known by hand."""

    def test_steady_motion_to_the_far_wall(self):
        times = [0.01 * k for k in range(101)]
        t = track(times, [0.1 + 0.2 * s for s in times], [0.2] * 101, ids=2)
        m = motion(t, "far_wall", 5e-4, 0.368)
        self.assertAlmostEqual(m["travel_m"], 0.2, places=12)
        self.assertAlmostEqual(m["mean_speed_m_s"], 0.2, places=12)
        self.assertAlmostEqual(m["median_speed_m_s"], 0.2, places=9)
        self.assertEqual(m["moving_share"], 1.0)
        self.assertAlmostEqual(m["creep_speed_m_s"], 0.2, places=9)
        self.assertAlmostEqual(m["creep_speed_stderr_m_s"], 0.0, places=9)
        self.assertEqual(m["crossing"], "reached")
        self.assertAlmostEqual(m["crossing_s"], 1.0, places=12)

    def test_stick_slip_capped_run_implies_a_crossing(self):
        # 1 mm slips every second (one sample in ten moves), 40 s, capped.
        times = [0.1 * k for k in range(401)]
        xs, vs = [], []
        x = 0.1
        for k in range(401):
            moving = k % 10 == 1
            x += 1e-3 if moving else 0.0
            xs.append(x)
            vs.append(1e-2 if moving else 0.0)
        m = motion(track(times, xs, vs), "duration", 5e-4, 0.368)
        self.assertAlmostEqual(m["travel_m"], 0.040, places=12)
        self.assertAlmostEqual(m["mean_speed_m_s"], 1e-3, places=12)
        self.assertEqual(m["median_speed_m_s"], 0.0)
        # An interval moves when a sample at either end moves: 2 in 10.
        self.assertAlmostEqual(m["moving_share"], 0.2, places=12)
        self.assertAlmostEqual(m["last_motion_s"], 39.2, places=9)
        self.assertAlmostEqual(m["creep_speed_m_s"], 1e-3, delta=1e-4)
        left = 0.368 - xs[-1]
        self.assertEqual(m["crossing"], "implied")
        self.assertAlmostEqual(m["crossing_s"], 40.0 + left / m["creep_speed_m_s"], places=9)
        self.assertGreater(m["crossing_stderr_s"], 0.0)

    def test_a_stalled_run_has_no_crossing(self):
        times = [0.1 * k for k in range(61)]
        xs = [0.1 + min(t, 1.0) * 0.02 for t in times]
        vs = [0.02 if t < 1.0 else 0.0 for t in times]
        m = motion(track(times, xs, vs), "stalled", 5e-4, 0.368)
        self.assertEqual(m["crossing"], "stalled")
        self.assertTrue(math.isnan(m["crossing_s"]))
        self.assertAlmostEqual(m["travel_m"], 0.02, places=12)
        self.assertAlmostEqual(m["last_motion_s"], 1.0, places=9)
        self.assertEqual(m["creep_speed_m_s"], 0.0)

    def test_a_table_without_the_columns_gives_no_values(self):
        from granbox_report.load import Table
        m = motion(Table({}), "far_wall", 5e-4, 0.368)
        self.assertTrue(math.isnan(m["travel_m"]))
        self.assertEqual(m["crossing"], "")


class ManifestCheckTest(unittest.TestCase):
    """check_manifest against what granbox sweep writes (no runs needed)."""

    GOOD = {"format": "granbox-sweep 1", "series": "pytiny", "source": "/x/series.toml",
            "form": "cases", "overrides": [], "engine": "", "granbox": "/x/granbox",
            "cases": [{"index": 1, "name": "narrow", "values": {"intruders.dy_d": 1.5},
                       "engine": "box2d", "threads": 1, "run_dir": "narrow"},
                      {"index": 2, "name": "wide", "values": {"intruders.dy_d": 2.5},
                       "engine": "box2d", "threads": 1, "run_dir": "wide"}]}

    def test_every_variant_is_refused_with_what_is_wrong_and_expected(self):
        check_manifest(Path("sw/sweep.json"), self.GOOD)
        for name, (content, says) in manifest_variants(self.GOOD).items():
            if isinstance(content, str):
                continue  # file contents: read_manifest's (the test above, on files)
            with self.assertRaises(SweepFormatError, msg=name) as caught:
                check_manifest(Path("sw/sweep.json"), content)
            message = str(caught.exception)
            self.assertTrue(message.startswith("sw/sweep.json: "), message)
            self.assertIn(says, message, name)
            self.assertRegex(message, r" \(expected .+\)$", name)


if __name__ == "__main__":
    unittest.main()
