"""The statistics of the report, in one place: the mean and sample standard deviation, the
median and the standard error of a mean, the regularized incomplete beta function and the
survival function of Fisher's F distribution, and the analyses of variance of
``table.series_variation``. Imports nothing of the package, so that every module of it can
build on it.

The incomplete beta function (and with it every p value) comes from Debian's scipy
(python3-scipy, ``scipy.special.betainc``: the same function as ``scipy.stats.f.sf`` uses)
where it is importable; without it, from the continued fraction below (standard library
only), so that a user without numpy and scipy still reads runs and makes reports. The two
agree to about 1e-12 relative for the degrees of freedom a series has (tests/python/
test_stats.py); ``backend()`` says which is in use. scipy is imported on the first p value,
not with the package.

The moments (mean, standard deviation, median, standard error) are the standard library's on
every machine: numpy computes the same sums, so it would add nothing but a last digit that
differs in the CSV files between machines with and without it."""

from __future__ import annotations

import math
import statistics

# A spread within the groups of at most this share of the values' size is rounding, not
# spread (a quantity the scene fixes): no analysis of variance is made of it.
ROUNDING_SHARE = 1e-9

_UNSET = object()
_special = _UNSET  # scipy.special once looked for; None where it is not importable


def _scipy_special():
    """scipy.special, imported on first use; None where scipy is not importable."""
    global _special
    if _special is _UNSET:
        try:
            import scipy.special as special  # noqa: PLC0415 (optional, imported on first use)
        except ImportError:
            special = None
        _special = special
    return _special


def backend() -> str:
    """"scipy" where scipy.special gives the incomplete beta function, else "python" (the
    standard-library continued fraction)."""
    return "scipy" if _scipy_special() is not None else "python"


def mean_sd(values: list[float]) -> tuple[float, float]:
    """The mean and the sample standard deviation (NaN for fewer than two values; both NaN for
    none)."""
    if not values:
        return math.nan, math.nan
    mean = sum(values) / len(values)
    sd = (math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
          if len(values) > 1 else math.nan)
    return mean, sd


def median(values: list[float]) -> float:
    """The median (the mean of the two middle values for an even count); at least one value."""
    return statistics.median(values)


def standard_error(values: list[float]) -> float:
    """The standard error of the mean of values: their sample standard deviation over the
    square root of their number; at least two values."""
    return statistics.stdev(values) / math.sqrt(len(values))


def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        m2 = 2 * m
        for aa in (m * (b - m) * x / ((qam + m2) * (a + m2)),
                   -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))):
            d = 1.0 + aa * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + aa / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def betainc_python(a: float, b: float, x: float) -> float:
    """I_x(a, b), 0 < x < 1, from the continued fraction (standard library only): the
    fallback of ``betainc``."""
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
                     + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1.0 - x) / b


def betainc_scipy(a: float, b: float, x: float) -> float:
    """I_x(a, b), 0 < x < 1, from scipy.special.betainc (ImportError without scipy)."""
    special = _scipy_special()
    if special is None:
        raise ImportError("scipy.special is not importable")
    return float(special.betainc(a, b, x))


def betainc(a: float, b: float, x: float) -> float:
    """The regularized incomplete beta function I_x(a, b), 0 <= x <= 1 (scipy where
    importable, else the continued fraction)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    if _scipy_special() is not None:
        return betainc_scipy(a, b, x)
    return betainc_python(a, b, x)


def f_survival(f: float, df1: float, df2: float) -> float:
    """P(F > f) for Fisher's F distribution with (df1, df2) degrees of freedom."""
    if not math.isfinite(f):
        return 0.0 if f > 0 else math.nan
    if f <= 0.0:
        return 1.0
    return betainc(df2 / 2.0, df1 / 2.0, df2 / (df2 + df1 * f))


def one_way_anova(samples: list[list[float]]) -> dict | None:
    """A one-way analysis of variance of k groups of values (two or more values each): the
    grand mean; between_sd, the sample standard deviation of the groups' means; within_sd, the
    pooled standard deviation about them; F = (between mean square) / (within mean square)
    with (df1, df2) = (k - 1, n - k) degrees of freedom and p = P(F' > F). None for fewer
    than two groups, or a spread within the groups of at most ROUNDING_SHARE of the values
    (of the largest of |grand mean| and the groups' |means|)."""
    k = len(samples)
    n = sum(len(v) for v in samples)
    if k < 2:
        return None
    means = [sum(v) / len(v) for v in samples]
    grand = sum(sum(v) for v in samples) / n
    ss_between = sum(len(v) * (m - grand) ** 2 for v, m in zip(samples, means))
    ss_within = sum(sum((x - m) ** 2 for x in v) for v, m in zip(samples, means))
    df1, df2 = k - 1, n - k
    scale = max(abs(grand), max(abs(m) for m in means))
    if ss_within <= (ROUNDING_SHARE * scale) ** 2 * df2:
        return None  # no spread within the groups (a quantity the scene fixes, up to rounding)
    f = (ss_between / df1) / (ss_within / df2)
    mean_of_means = sum(means) / k
    return {"mean": grand,
            "between_sd": math.sqrt(sum((m - mean_of_means) ** 2 for m in means) / df1),
            "within_sd": math.sqrt(ss_within / df2),
            "F": f, "df1": df1, "df2": df2, "p": f_survival(f, df1, df2)}


def blocked_anova(cells: list[dict], blocks: list) -> dict | None:
    """A two-way analysis of variance without interaction of k groups observed once in each
    of the same b >= 2 blocks (cells: one dict per group, block -> value, each with every
    block of `blocks`; the sums run in the order of each dict, then of `blocks`): F_groups
    with (k - 1, (k - 1)(b - 1)) degrees of freedom and F_blocks with (b - 1, (k - 1)(b - 1)),
    their p values, and df_error = (k - 1)(b - 1). None where the residual spread is at most
    ROUNDING_SHARE of the values (as ``one_way_anova``)."""
    k, b = len(cells), len(blocks)
    grand = sum(sum(c.values()) for c in cells) / (k * b)
    group_means = [sum(c.values()) / b for c in cells]
    block_means = {s: sum(c[s] for c in cells) / k for s in blocks}
    ss_groups = b * sum((m - grand) ** 2 for m in group_means)
    ss_blocks = k * sum((m - grand) ** 2 for m in block_means.values())
    ss_error = sum((c[s] - m - block_means[s] + grand) ** 2
                   for c, m in zip(cells, group_means) for s in blocks)
    df_error = (k - 1) * (b - 1)
    scale = max(abs(grand), max(abs(m) for m in group_means))
    if ss_error <= (ROUNDING_SHARE * scale) ** 2 * df_error:
        return None
    ms_error = ss_error / df_error
    f_groups, f_blocks = ss_groups / (k - 1) / ms_error, ss_blocks / (b - 1) / ms_error
    return {"df_error": df_error, "F_groups": f_groups,
            "p_groups": f_survival(f_groups, k - 1, df_error),
            "F_blocks": f_blocks, "p_blocks": f_survival(f_blocks, b - 1, df_error)}
