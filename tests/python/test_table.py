"""granbox_report.table (and row.py): the report's rows and tables on real sweeps made by
granbox sweep (the rows, the engines side by side, the spread over seeds, time windows), and the
analyses of variance of series_variation against results worked out by hand."""

import csv
import json
import math
import unittest

from granbox_report import load_run, load_sweep, load_sweeps
from granbox_report.table import (drag_windows, engine_pairs, over_seeds, seed_spread,
                                  series_variation)
from report_testing import BASE, NARROW_AND_WIDE, TinySweepTestCase, granbox


class TableTest(TinySweepTestCase):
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


class SeriesVariationTest(unittest.TestCase):
    """The analysis of variance against analytic results (no runs needed)."""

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


if __name__ == "__main__":
    unittest.main()
