"""Trust at every boundary: every file the report reads goes through one bounded reader
(granbox_report/files.py), and a case of a sweep is checked against its sweep.json entry.

Fake run and sweep directories written here (no granbox binary needed): a FIFO, a device, a
socket, a sparse 30 GiB file where a summary.json, sweep.json, scene.toml, log or CSV file
should be; a summary.json from another engine's run or another scene.
"""

import contextlib
import csv
import io
import json
import os
import resource
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

import granbox_report
from granbox_report import BoundedReadError, SweepFormatError, load_run, load_sweep, read_csv
from granbox_report.files import (CSV_LINE_LIMIT, JSON_LIMIT, human_size, open_bounded,
                                  read_bytes_bounded, read_text_bounded)
from granbox_report.report import main as report_main

PROMPT_S = 20.0  # a read that takes longer hangs (a FIFO without a writer blocks forever)
CHILD_MEMORY = 1 << 30  # the address space of a child that loads a sweep: far more than it needs
PACKAGE_PARENT = str(Path(granbox_report.__file__).resolve().parent.parent)

SCENE = """name = "fake"
[run]
engine = "{engine}"
seed = 1
[intruders]
arrangement = "single"
diameter = 0.016
[driving]
mode = "velocity"
"""


def summary(engine="dem", **more):
    """A summary.json of a completed single-intruder run, as granbox writes its keys."""
    s = {"status": "completed", "end_reason": "duration", "engine": engine,
         "simulated_time_s": 0.15, "packing_fraction": 0.8, "intruders": 1,
         "intruder": [{"drag_mean_N": 0.1, "drag_stderr_N": 0.01, "samples": 3}],
         "drag_mean_over_intruders_N": 0.1, "drag_mean_over_intruders_stderr_N": 0.01}
    s.update(more)
    return s


def write_run(run_dir: Path, engine="dem", summary_engine=None, **summary_more) -> Path:
    """A completed run directory: scene.toml, summary.json, intruders.csv, DONE."""
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "scene.toml").write_text(SCENE.format(engine=engine))
    (run_dir / "summary.json").write_text(
        json.dumps(summary(summary_engine or engine, **summary_more), indent=2))
    (run_dir / "intruders.csv").write_text("t_s,id,drag_N,drag_mean_N\n0.1,0,0.1,0.1\n")
    (run_dir / "DONE").write_text("")
    return run_dir


def write_sweep(sweep_dir: Path, cases: dict[str, dict]) -> Path:
    """A sweep directory with one completed run per case; `cases`: name -> the changes of its
    sweep.json entry (engine "dem" unless given)."""
    sweep_dir.mkdir(parents=True)
    (sweep_dir / "logs").mkdir()
    entries = []
    for k, (name, change) in enumerate(cases.items()):
        entry = {"index": k + 1, "name": name, "values": {}, "engine": "dem", "threads": 1,
                 "run_dir": name}
        entry.update(change)
        entries.append(entry)
        write_run(sweep_dir / name)
        (sweep_dir / "logs" / f"{name}.json").write_text(json.dumps({"attempts": [{}]}))
    (sweep_dir / "sweep.json").write_text(json.dumps(
        {"format": "granbox-sweep 1", "series": "fake", "cases": entries}, indent=2))
    return sweep_dir


def read_rows(path):
    with Path(path).open(newline="") as f:
        return list(csv.DictReader(f))


def promptly(test: unittest.TestCase, fn, *args):
    """fn(*args) in a thread that must end within PROMPT_S: (its value, its exception)."""
    out = {}

    def call():
        try:
            out["value"] = fn(*args)
        except BaseException as e:  # noqa: BLE001 (handed to the test)
            out["error"] = e

    thread = threading.Thread(target=call, daemon=True)
    start = time.monotonic()
    thread.start()
    thread.join(PROMPT_S)
    test.assertFalse(thread.is_alive(), f"{fn.__name__}{args} still running after {PROMPT_S} s")
    test.assertLess(time.monotonic() - start, PROMPT_S)
    return out.get("value"), out.get("error")


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (CHILD_MEMORY, CHILD_MEMORY))


def load_in_child(test: unittest.TestCase, sweep_dir: Path) -> tuple[str, str]:
    """(status, reason) of the one case of load_sweep(sweep_dir), read by another python of at
    most CHILD_MEMORY of address space within PROMPT_S."""
    code = ("import json, sys; from granbox_report import load_sweep; "
            "[c] = load_sweep(sys.argv[1]).cases; print(json.dumps([c.status, c.run.reason]))")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [PACKAGE_PARENT] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    try:
        done = subprocess.run([sys.executable, "-c", code, str(sweep_dir)], capture_output=True,
                              text=True, timeout=PROMPT_S, env=env, preexec_fn=_limit_memory)
    except subprocess.TimeoutExpired:
        test.fail(f"load_sweep({sweep_dir}) still running after {PROMPT_S} s")
    test.assertEqual(done.returncode, 0, done.stderr)
    status, reason = json.loads(done.stdout)
    return status, reason


def sparse(path: Path, size: int, test: unittest.TestCase) -> None:
    """A sparse file of `size` bytes (no disk used); the test is skipped where the file system
    cannot hold one."""
    path.write_bytes(b"")
    try:
        os.truncate(path, size)
    except OSError as e:
        test.skipTest(f"no sparse file of {size} bytes here: {e}")


class BoundedReadTest(unittest.TestCase):
    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="granbox_bounded_"))

    def tearDown(self):
        for p in sorted(self.tmp.rglob("*"), key=lambda p: len(p.parts), reverse=True):
            if p.is_dir() and not p.is_symlink():
                p.rmdir()
            else:
                p.unlink()
        self.tmp.rmdir()

    def load_case(self, replace_summary, sweep_name="sw"):
        """A one-case sweep whose run's summary.json is replaced by replace_summary(path):
        (the case's status, its reason), loaded in a child process of bounded memory and time
        (a reader that read /dev/zero whole would take this one's memory)."""
        sw = write_sweep(self.tmp / sweep_name, {"only": {}})
        target = sw / "only" / "summary.json"
        target.unlink()
        replace_summary(target)
        return load_in_child(self, sw)

    # The reader itself.

    def test_a_regular_file_and_a_symlink_to_one_are_read(self):
        f = self.tmp / "a.json"
        f.write_bytes(b'{"a": 1}\r\n')
        (self.tmp / "link.json").symlink_to(f)
        self.assertEqual(read_bytes_bounded(self.tmp / "link.json", 64, "a test file"),
                         b'{"a": 1}\r\n')
        self.assertEqual(read_text_bounded(f, 64, "a test file"), '{"a": 1}\n')  # as read_text
        self.assertEqual(read_bytes_bounded(f, 10, "a test file"), b'{"a": 1}\r\n')  # at limit
        with self.assertRaises(FileNotFoundError):
            read_bytes_bounded(self.tmp / "absent", 64, "a test file")

    def test_a_file_larger_than_its_limit_is_refused_before_it_is_read(self):
        f = self.tmp / "a.json"
        f.write_bytes(b"x" * 11)
        with self.assertRaises(BoundedReadError) as e:
            read_bytes_bounded(f, 10, "a test file")
        self.assertEqual(e.exception.reason, "is 11 bytes where a test file is at most 10 bytes")
        self.assertEqual(str(e.exception), f"{f} is 11 bytes where a test file is at most 10 bytes")
        # Where the human units would read the same, the sizes are given in bytes.
        sparse(f, JSON_LIMIT + 1, self)
        with self.assertRaises(BoundedReadError) as e:
            read_bytes_bounded(f, JSON_LIMIT, "a summary.json")
        self.assertEqual(e.exception.reason, "is 67108865 bytes where a summary.json is at most "
                                             "67108864 bytes (64 MiB)")
        self.assertEqual([human_size(n) for n in (1, 812, 1536, 1000 << 10, 64 << 20, 30 << 30)],
                         ["1 byte", "812 bytes", "1.5 KiB", "1000 KiB", "64 MiB", "30 GiB"])

    @unittest.skipUnless(Path("/proc/self/status").is_file(), "no /proc")
    def test_a_file_that_grows_while_read_is_not_read_past_its_limit(self):
        # /proc files say size 0 and have more: the reader stops at limit + 1 bytes.
        self.assertEqual(os.stat("/proc/self/status").st_size, 0)
        with self.assertRaises(BoundedReadError) as e:
            read_bytes_bounded("/proc/self/status", 10, "a test file")
        self.assertEqual(e.exception.reason, "grew past 10 bytes while read, where a test file "
                                             "is at most 10 bytes")
        with open_bounded("/proc/self/status", 10, "a test file") as f:
            with self.assertRaises(BoundedReadError) as e:
                f.read()
        self.assertIn("grew past 10 bytes while read", str(e.exception))

    # summary.json, scene.toml, logs/<case>.json of a sweep's case.

    def test_a_fifo_summary_is_corrupt_and_read_promptly(self):
        self.assertEqual(self.load_case(os.mkfifo),
                         ("corrupt", "corrupt: summary.json is a FIFO, not a regular file"))
        # The report of it: written, the case corrupt, nothing hangs.
        out = self.tmp / "report"
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr):
            code, error = promptly(self, report_main, [str(self.tmp / "sw"), "-o", str(out)])
        self.assertIsNone(error)
        self.assertEqual(code, 0, stderr.getvalue())
        self.assertIn("- `only`: corrupt after 1 attempt(s): summary.json is a FIFO, not a "
                      "regular file", (out / "report.md").read_text())
        [row] = read_rows(out / "cases.csv")
        self.assertEqual((row["status"], row["reason"]),
                         ("corrupt", "corrupt: summary.json is a FIFO, not a regular file"))

    def test_a_summary_linked_to_dev_zero_is_corrupt(self):
        if not os.path.exists("/dev/zero"):
            self.skipTest("no /dev/zero")
        self.assertEqual(self.load_case(lambda p: p.symlink_to("/dev/zero")),
                         ("corrupt",
                          "corrupt: summary.json is a character device, not a regular file"))

    def test_a_socket_or_a_directory_summary_is_corrupt(self):
        def bind(p):
            s = socket.socket(socket.AF_UNIX)
            self.addCleanup(s.close)
            s.bind(str(p))
        if len(str(self.tmp / "sw" / "only" / "summary.json")) < 100:  # sun_path is short
            self.assertEqual(self.load_case(bind),
                             ("corrupt", "corrupt: summary.json is a socket, not a regular file"))
        self.assertEqual(self.load_case(os.mkdir, "sw_dir"),
                         ("corrupt", "corrupt: summary.json is a directory, not a regular file"))

    def test_a_sparse_30_gib_summary_is_corrupt_without_being_read(self):
        start = time.monotonic()
        case = self.load_case(lambda p: sparse(p, 30 << 30, self))
        self.assertLess(time.monotonic() - start, 10.0)  # a child python started and loaded
        self.assertEqual(case, ("corrupt", "corrupt: summary.json is 30 GiB where a summary.json "
                                           "is at most 64 MiB"))

    def test_a_scene_toml_too_large_or_a_fifo_is_corrupt(self):
        run = write_run(self.tmp / "run")
        (run / "scene.toml").unlink()
        sparse(run / "scene.toml", 9 << 20, self)
        self.assertEqual(load_run(run).reason,
                         "corrupt: scene.toml is 9 MiB where a scene.toml is at most 8 MiB")
        (run / "scene.toml").unlink()
        os.mkfifo(run / "scene.toml")
        loaded, error = promptly(self, load_run, run)
        self.assertIsNone(error)
        self.assertEqual(loaded.reason, "corrupt: scene.toml is a FIFO, not a regular file")

    def test_a_fifo_case_log_is_corrupt(self):
        sw = write_sweep(self.tmp / "sw", {"only": {}, "other": {}})
        (sw / "logs" / "only.json").unlink()
        os.mkfifo(sw / "logs" / "only.json")
        sweep, error = promptly(self, load_sweep, sw)
        self.assertIsNone(error)
        only, other = sweep.cases
        self.assertEqual(only.run.reason,
                         "corrupt: logs/only.json is a FIFO, not a regular file")
        self.assertEqual((other.status, other.run.reason, len(other.attempts)),
                         ("completed", "", 1))
        # A log that is not JSON gives no attempts, as before: not corrupt.
        (sw / "logs" / "only.json").unlink()
        (sw / "logs" / "only.json").write_text("attempt 1\n")
        only = load_sweep(sw).cases[0]
        self.assertEqual((only.status, only.attempts), ("completed", []))

    # sweep.json.

    def test_a_fifo_sweep_json_is_refused(self):
        sw = write_sweep(self.tmp / "sw", {"only": {}})
        (sw / "sweep.json").unlink()
        os.mkfifo(sw / "sweep.json")
        _, error = promptly(self, load_sweep, sw)
        self.assertIsInstance(error, SweepFormatError)
        self.assertTrue(str(error).startswith(f"{sw / 'sweep.json'}: is a FIFO, not a regular "
                                              "file (expected a sweep manifest"), str(error))
        # The case directory is read with its sweep's sweep.json: refused too.
        _, error = promptly(self, load_sweep, sw / "only")
        self.assertIsInstance(error, SweepFormatError)
        self.assertIn("sweep.json: is a FIFO, not a regular file", str(error))
        # granbox report: exit 2, one line, nothing written.
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr):
            code, error = promptly(self, report_main, [str(sw), "-o", str(self.tmp / "out")])
        self.assertIsNone(error)
        self.assertEqual(code, 2)
        self.assertEqual(stderr.getvalue().splitlines(),
                         [f"error: {sw / 'sweep.json'}: is a FIFO, not a regular file (expected "
                          + stderr.getvalue().split("(expected ", 1)[1].rstrip("\n")])
        self.assertFalse((self.tmp / "out").exists())

    def test_a_sweep_json_too_large_is_refused(self):
        sw = write_sweep(self.tmp / "sw", {"only": {}})
        sparse(sw / "sweep.json", 100 << 20, self)
        with self.assertRaises(SweepFormatError) as e:
            load_sweep(sw)
        self.assertIn("sweep.json: is 100 MiB where a sweep.json is at most 64 MiB",
                      str(e.exception))

    # CSV files.

    def test_a_fifo_csv_is_a_clear_error_and_its_run_corrupt(self):
        run = write_run(self.tmp / "run")
        (run / "intruders.csv").unlink()
        os.mkfifo(run / "intruders.csv")
        _, error = promptly(self, read_csv, run / "intruders.csv")
        self.assertIsInstance(error, BoundedReadError)
        self.assertEqual(str(error), f"{run / 'intruders.csv'} is a FIFO, not a regular file")
        loaded, error = promptly(self, load_run, run)
        self.assertIsNone(error)
        self.assertEqual(loaded.reason, "corrupt: intruders.csv is a FIFO, not a regular file")
        _, error = promptly(self, loaded.intruders)
        self.assertIsInstance(error, BoundedReadError)

    def test_a_csv_is_streamed_and_bounded(self):
        run = write_run(self.tmp / "run")
        self.assertEqual(load_run(run).intruders().column("drag_N"), [0.1])
        sparse(run / "network.csv", 3 << 30, self)
        self.assertEqual(load_run(run).reason,
                         "corrupt: network.csv is 3 GiB where a CSV file is at most 2 GiB")
        with self.assertRaises(BoundedReadError):
            load_run(run).network()
        # A file without newlines is not read whole as one line.
        (run / "network.csv").unlink()
        with (run / "network.csv").open("w") as f:
            f.write("t_s," * (CSV_LINE_LIMIT // 4 + 1))
        with self.assertRaises(BoundedReadError) as e:
            read_csv(run / "network.csv")
        self.assertIn("has a line longer than 16 MiB", str(e.exception))

    # A case against its sweep.

    def test_a_summary_from_another_engine_is_corrupt(self):
        sw = write_sweep(self.tmp / "sw", {"box2d_summary": {}, "good": {}})
        write_run(sw / "box2d_summary", engine="dem", summary_engine="box2d")
        sweep = load_sweep(sw)
        bad, good = sweep.cases
        self.assertEqual(bad.status, "corrupt")
        self.assertEqual(bad.run.reason,
                         "corrupt: summary.json was written by a box2d run; the sweep runs this "
                         "case on dem; summary.json was written by a box2d run; its scene.toml "
                         "runs on dem (run.engine)")
        self.assertEqual((good.status, good.run.reason), ("completed", ""))
        # The case directory of the sweep, on its own: the same.
        [alone] = load_sweep(sw / "box2d_summary").cases
        self.assertEqual(alone.run.reason, bad.run.reason)

    def test_a_summary_against_its_scene_toml(self):
        # sweep.json and summary.json agree (dem), scene.toml says box2d.
        sw = write_sweep(self.tmp / "sw", {"only": {}})
        write_run(sw / "only", engine="box2d", summary_engine="dem")
        self.assertEqual(load_sweep(sw).cases[0].run.reason,
                         "corrupt: summary.json was written by a dem run; its scene.toml runs "
                         "on box2d (run.engine)")
        # A run on its own is checked against its scene.toml too.
        self.assertEqual(load_run(sw / "only").status, "corrupt")
        # A summary without engine (a failed run's may lack it) is not compared.
        run = write_run(self.tmp / "run", engine="box2d")
        s = json.loads((run / "summary.json").read_text())
        del s["engine"]
        s["status"] = "failed"
        (run / "summary.json").write_text(json.dumps(s))
        (run / "DONE").unlink()
        self.assertEqual(load_run(run).status, "failed")

    def test_a_summary_from_another_scene_is_corrupt(self):
        sw = write_sweep(self.tmp / "sw", {
            "other_scene": {"scene_identity": "0123456789abcdef"},
            "same_scene": {"scene_identity": "0123456789abcdef"},
            "only_sweep_has_it": {"scene_identity": "0123456789abcdef"},
            "only_summary_has_it": {},
            "neither": {}})
        write_run(sw / "other_scene", scene_identity="fedcba9876543210")
        write_run(sw / "same_scene", scene_identity="0123456789abcdef")
        write_run(sw / "only_summary_has_it", scene_identity="fedcba9876543210")
        cases = {c.name: c for c in load_sweep(sw).cases}
        self.assertEqual(cases["other_scene"].status, "corrupt")
        self.assertEqual(cases["other_scene"].run.reason,
                         "corrupt: summary.json is from another scene (scene identity "
                         "fedcba9876543210; the sweep's case is 0123456789abcdef)")
        for name in ("same_scene", "only_sweep_has_it", "only_summary_has_it", "neither"):
            self.assertEqual((cases[name].status, cases[name].run.reason), ("completed", ""),
                             name)
        # The report: the corrupt case with its reason, the others with their values.
        out = self.tmp / "report"
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr):
            self.assertEqual(report_main([str(sw), "-o", str(out)]), 0, stderr.getvalue())
        self.assertIn("- `other_scene`: corrupt after 1 attempt(s): summary.json is from "
                      "another scene (scene identity fedcba9876543210; the sweep's case is "
                      "0123456789abcdef)", (out / "report.md").read_text())
        rows = {r["case"]: r for r in read_rows(out / "cases.csv")}
        self.assertEqual(rows["other_scene"]["drag_mean_N"], "")
        self.assertEqual(float(rows["neither"]["drag_mean_N"]), 0.1)


if __name__ == "__main__":
    unittest.main()
