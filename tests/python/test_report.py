"""granbox report (report.py, plots.py) end to end on real sweeps made by granbox sweep: the
files it writes, what a case that did not complete shows, --cases, the plots a series gets."""

import csv
import json
import math
import shutil
import unittest

from granbox_report import load_sweep, load_sweeps
from granbox_report.table import drag_windows, over_seeds
from report_testing import (BASE, NO_DRAG_SAMPLES, TinySweepTestCase, granbox, markdown_rows,
                            read_rows, value_columns)


class ReportTest(TinySweepTestCase):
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


if __name__ == "__main__":
    unittest.main()
