"""granbox_report.load_run / load_sweep on real run directories made by granbox sweep.

Run by ctest (python_report_test) with GRANBOX = the granbox binary and PYTHONPATH = python/.
"""

import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

from granbox_report import load_run, load_sweep, load_sweeps

GRANBOX = os.environ.get("GRANBOX", "granbox")
D_INT = 0.016  # the default intruder diameter, m (paper-setup.md)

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


def granbox(*args, cwd):
    return subprocess.run([GRANBOX, *args], cwd=cwd, capture_output=True, text=True)


class LoadSweepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="granbox_pyreport_"))
        (cls.tmp / "base.toml").write_text(BASE)
        done = granbox("prepare", "base.toml", "-o", "good.packing", cwd=cls.tmp)
        assert done.returncode == 0, done.stderr
        # A packing with one grain outside the cell: that run fails at step 0.
        lines = (cls.tmp / "good.packing").read_text().splitlines()
        k = next(i for i, line in enumerate(lines) if line.startswith("small "))
        parts = lines[k].split()
        parts[1] = "0.5"
        lines[k] = " ".join(parts)
        (cls.tmp / "bad.packing").write_text("\n".join(lines) + "\n")
        (cls.tmp / "series.toml").write_text(BASE + """
[[sweep.case]]
name = "narrow"
intruders.dy_d = 1.5
[[sweep.case]]
name = "wide"
intruders.dy_d = 2.5
[[sweep.case]]
name = "broken"
prep.packing_file = "bad.packing"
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
        self.assertIn("left the cell", sweep.case("broken").log.read_text())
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

    def test_several_sweeps_make_one_table(self):
        both = load_sweeps([self.tmp / "sw", self.tmp / "sw" / "wide"])
        self.assertEqual([c.name for c in both.cases],
                         ["pytiny/narrow", "pytiny/wide", "pytiny/broken", "pytiny/never",
                          "pytiny/wide"])
        self.assertEqual([c.index for c in both.cases], [1, 2, 3, 4, 5])
        rows = both.table()
        self.assertEqual(rows[1]["drag_mean_N"], rows[4]["drag_mean_N"])
        self.assertEqual(load_sweeps([self.tmp / "sw"]).cases[0].name, "narrow")

    def test_not_a_sweep(self):
        with self.assertRaises(FileNotFoundError):
            load_sweep(self.tmp)


if __name__ == "__main__":
    unittest.main()
