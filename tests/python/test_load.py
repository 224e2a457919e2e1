"""granbox_report.load (the reader) and model.py's Run, Case and Sweep on real run
directories made by granbox sweep, and copies of them made corrupt; check_manifest against what
granbox sweep writes."""

import contextlib
import csv
import io
import json
import math
import shutil
import unittest
from pathlib import Path

from granbox_report import SweepFormatError, load_run, load_sweep, load_sweeps
from granbox_report.load import check_manifest
from granbox_report.report import main as report_main
from granbox_report.table import drag_windows, over_seeds
from report_testing import (D_INT, TinySweepTestCase, granbox, manifest_variants, read_rows,
                            value_columns)


class LoadSweepTest(TinySweepTestCase):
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
