"""granbox_report.stats: the moments, the F distribution against closed forms and tables on
both paths (scipy where it is installed, the standard-library continued fraction), the two
paths against each other (to 1e-12 relative), the choice between them, and the analyses of
variance against results worked out by hand (no runs needed)."""

import contextlib
import math
import os
import subprocess
import sys
import unittest
from pathlib import Path

from granbox_report import stats
from granbox_report.stats import (blocked_anova, f_survival, mean_sd, median, one_way_anova,
                                  standard_error)

try:
    import scipy.special  # noqa: F401
    import scipy.stats
    HAVE_SCIPY = True
except ImportError:
    HAVE_SCIPY = False

PACKAGE_PARENT = str(Path(stats.__file__).resolve().parent.parent)

# The agreement of the two paths: the degrees of freedom of a series (up to 31 cases on up to
# a hundred runs) and beta parameters up to 100.
AGREEMENT = 1e-12


@contextlib.contextmanager
def python_path():
    """stats.py on its standard-library path, as without scipy."""
    saved = stats._special
    stats._special = None
    try:
        yield
    finally:
        stats._special = saved


def geometric(lo: float, hi: float, n: int) -> list[float]:
    return [lo * (hi / lo) ** (i / (n - 1)) for i in range(n)]


def relative(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


class StatsTest(unittest.TestCase):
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

    def test_the_standard_library_path_against_the_same_closed_forms(self):
        with python_path():
            self.assertEqual(stats.backend(), "python")
            self.test_f_survival_against_closed_forms_and_tables()

    def test_the_edges_on_both_paths(self):
        for path in (contextlib.nullcontext, python_path):
            with path():
                self.assertEqual(f_survival(math.inf, 2, 3), 0.0)
                self.assertTrue(math.isnan(f_survival(math.nan, 2, 3)))
                self.assertEqual(f_survival(-1.0, 2, 3), 1.0)
                self.assertEqual(stats.betainc(2.0, 3.0, 0.0), 0.0)
                self.assertEqual(stats.betainc(2.0, 3.0, 1.0), 1.0)
                self.assertAlmostEqual(stats.betainc(1.0, 1.0, 0.25), 0.25, places=14)

    def test_moments(self):
        mean, sd = mean_sd([1.0, 2.0, 3.0, 4.0])
        self.assertEqual(mean, 2.5)
        self.assertAlmostEqual(sd, math.sqrt(5 / 3), places=15)
        mean, sd = mean_sd([7.0])
        self.assertEqual(mean, 7.0)
        self.assertTrue(math.isnan(sd))
        self.assertTrue(all(math.isnan(v) for v in mean_sd([])))
        self.assertEqual(median([3.0, 1.0, 2.0]), 2.0)
        self.assertEqual(median([4.0, 1.0, 3.0, 2.0]), 2.5)
        self.assertAlmostEqual(standard_error([1.0, 2.0, 3.0, 4.0]), math.sqrt(5 / 3) / 2,
                               places=15)

    def test_analyses_of_variance(self):
        # Means 2 (1, 3) and 5 (4, 6, 5), grand mean 3.8: F = 10.8 / (4 / 3) = 8.1 on (1, 3).
        v = one_way_anova([[1.0, 3.0], [4.0, 6.0, 5.0]])
        self.assertEqual(list(v), ["mean", "between_sd", "within_sd", "F", "df1", "df2", "p"])
        self.assertAlmostEqual(v["mean"], 3.8, places=14)
        self.assertAlmostEqual(v["F"], 8.1, places=12)
        self.assertEqual((v["df1"], v["df2"]), (1, 3))
        self.assertEqual(v["p"], f_survival(v["F"], 1, 3))
        self.assertIsNone(one_way_anova([[1.0, 3.0]]))                  # one group
        self.assertIsNone(one_way_anova([[1.0, 1.0], [2.0, 2.0 + 1e-16]]))  # no spread
        # Three groups on two blocks (table.series_variation's test_seeds_as_blocks): F 27, 49.
        b = blocked_anova([{1: 1.0, 2: 3.0}, {1: 4.0, 2: 6.0}, {1: 2.0, 2: 5.0}], [1, 2])
        self.assertEqual(b["df_error"], 2)
        self.assertAlmostEqual(b["F_groups"], 27.0, places=10)
        self.assertAlmostEqual(b["F_blocks"], 49.0, places=10)
        self.assertAlmostEqual(b["p_groups"], 1 / 28, places=12)
        self.assertIsNone(blocked_anova([{1: 1.0, 2: 2.0}, {1: 3.0, 2: 4.0}], [1, 2]))


@unittest.skipUnless(HAVE_SCIPY, "scipy is not installed (Debian: python3-scipy)")
class ScipyAgreementTest(unittest.TestCase):
    """Where scipy is installed, the report takes its p values from it; the standard-library
    fallback must give the same to AGREEMENT."""

    def test_scipy_is_used_where_installed(self):
        self.assertEqual(stats.backend(), "scipy")
        self.assertEqual(stats.betainc(2.5, 4.0, 0.3), stats.betainc_scipy(2.5, 4.0, 0.3))

    def test_incomplete_beta_agrees(self):
        worst = 0.0
        for a in geometric(0.5, 100.0, 25):
            for b in geometric(0.5, 100.0, 25):
                for x in [k / 40 for k in range(1, 40)] + [1e-6, 1e-3, 0.999, 1 - 1e-6]:
                    ours, theirs = stats.betainc_python(a, b, x), stats.betainc_scipy(a, b, x)
                    if theirs > 1e-300:
                        worst = max(worst, relative(ours, theirs))
        self.assertLess(worst, AGREEMENT)

    def test_f_survival_agrees_with_scipy_stats(self):
        worst = 0.0
        for df1 in range(1, 31):
            for df2 in list(range(1, 41)) + [50, 60, 80, 100]:
                fs = geometric(1e-3, 1e3, 40)
                for f, theirs in zip(fs, scipy.stats.f.sf(fs, df1, df2).tolist()):
                    with python_path():
                        ours = f_survival(f, df1, df2)
                    if theirs > 1e-300:
                        worst = max(worst, relative(ours, theirs),
                                    relative(f_survival(f, df1, df2), theirs))
        self.assertLess(worst, AGREEMENT)


class WithoutScipyTest(unittest.TestCase):
    def run_python(self, code: str, block: str = "") -> str:
        """Runs code with the package on sys.path and the modules `block` (comma-separated)
        not importable, as on a machine without them; its standard output."""
        prelude = "import sys\n" + "".join(f"sys.modules[{m!r}] = None\n"
                                           for m in block.split(",") if m)
        env = dict(os.environ, PYTHONPATH=PACKAGE_PARENT)
        done = subprocess.run([sys.executable, "-c", prelude + code], capture_output=True,
                              text=True, env=env)
        self.assertEqual(done.returncode, 0, done.stderr)
        return done.stdout

    def test_the_fallback_without_numpy_and_scipy(self):
        out = self.run_python("from granbox_report import stats\n"
                              "print(stats.backend(), repr(stats.f_survival(2.854, 10, 11)))\n",
                              block="numpy,scipy")
        backend, p = out.split()
        self.assertEqual(backend, "python")
        with python_path():
            self.assertEqual(float(p), f_survival(2.854, 10, 11))

    def test_reading_runs_imports_neither_numpy_nor_scipy(self):
        out = self.run_python("import granbox_report, granbox_report.table, "
                              "granbox_report.report\n"
                              "print(sorted(m for m in ('numpy', 'scipy') if m in sys.modules))\n")
        self.assertEqual(out.strip(), "[]")


if __name__ == "__main__":
    unittest.main()
