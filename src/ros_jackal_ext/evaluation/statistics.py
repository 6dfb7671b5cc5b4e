"""Statistics of result sets: how sure a success rate is, and whether two result sets differ.

Ten or fifty test paths give wide uncertainty (5 of 10 successes has a 95 % interval of about
24-76 %), so every table that reports a success rate reports its Wilson interval, and ``compare``
tests paired differences instead of eyeballing means. One module, reused by the BARN, dynamic and
robustness evaluations:

* :func:`wilson_interval`: 95 % Wilson score interval of k successes in n trials (Wilson 1927;
  it stays inside [0, 1] and keeps sensible coverage at small n and at 0 or n successes, where
  the normal "Wald" interval collapses to a point).
* :func:`mean_sd`: mean and sample SD (ddof = 1) over seeds, as the thesis's Table 4.8.
* :func:`mcnemar_exact`: exact McNemar test on paired per-task success: under H0 the discordant
  pairs split 50:50, so the two-sided p-value is a binomial test on them (no chi-square
  approximation, which is poor for the handful of discordant pairs ten paths give).
* :func:`wilcoxon_signed_rank`: Wilcoxon signed-rank test on paired scores
  (``scipy.stats.wilcoxon``, zero differences dropped); all-zero differences give p = 1 with a
  note rather than scipy's error or NaN.

Pairs are matched by task name: :func:`pair_by_name` averages repeated runs of a task first, so a
task counts once whatever ``--runs`` was.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

from ros_jackal_ext.errors import ConfigError

__all__ = ["McNemarResult", "WilcoxonResult", "format_p", "mcnemar_exact", "mean_sd",
           "pair_by_name", "paired_tests", "paired_tests_markdown", "success_with_ci",
           "wilcoxon_signed_rank", "wilson_interval"]

Row = Mapping[str, str]
"""A results.csv row (evaluation.report): uses ``path``, ``success`` (yes/no) and ``score``."""

Z_95 = 1.959963984540054
"""Two-sided 95 % standard normal quantile (scipy.stats.norm.ppf(0.975))."""


def wilson_interval(successes: int, trials: int, z: float = Z_95) -> tuple[float, float]:
    """Wilson score interval of a success rate (default 95 %); ``(nan, nan)`` for 0 trials.

    Raises:
        ConfigError: negative counts or more successes than trials.
    """
    if trials < 0 or not 0 <= successes <= max(trials, 0):
        msg = f"expected 0 <= successes <= trials, got {successes} of {trials}"
        raise ConfigError(msg, where="wilson_interval", field="successes")
    if trials == 0:
        return math.nan, math.nan
    p = successes / trials
    z2 = z * z
    centre = (p + z2 / (2 * trials)) / (1 + z2 / trials)
    half = z / (1 + z2 / trials) * math.sqrt(p * (1 - p) / trials + z2 / (4 * trials ** 2))
    # clamp rounding noise: at k = 0 the lower end is exactly 0, at k = n the upper end exactly 1
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == trials else min(1.0, centre + half)
    return low, high


def mean_sd(values: Sequence[float]) -> tuple[float, float]:
    """Mean and sample SD (ddof = 1) of ``values``, e.g. one number per training seed.

    The SD is NaN for a single value (undefined, not 0); both are NaN for no values.
    """
    data = np.asarray(values, dtype=np.float64)
    if data.size == 0:
        return math.nan, math.nan
    sd = float(data.std(ddof=1)) if data.size > 1 else math.nan
    return float(data.mean()), sd


@dataclass(frozen=True)
class McNemarResult:
    """Exact McNemar test of paired binary outcomes (A and B on the same tasks)."""

    n_pairs: int
    """Tasks both sets ran."""
    only_a: int
    """Discordant pairs: A succeeded, B failed."""
    only_b: int
    """Discordant pairs: B succeeded, A failed."""
    p_value: float
    """Two-sided exact p-value (1.0 without discordant pairs)."""

    @property
    def discordant(self) -> int:
        """Pairs where the two sets disagree; only these carry information."""
        return self.only_a + self.only_b


def mcnemar_exact(a: Sequence[bool], b: Sequence[bool]) -> McNemarResult:
    """Exact McNemar test: p = two-sided binomial test of ``only_a`` of the discordant, p = 1/2.

    Raises:
        ConfigError: ``a`` and ``b`` differ in length.
    """
    if len(a) != len(b):
        msg = f"expected paired outcomes of equal length, got {len(a)} and {len(b)}"
        raise ConfigError(msg, where="mcnemar_exact", field="b")
    only_a = sum(1 for x, y in zip(a, b, strict=True) if x and not y)
    only_b = sum(1 for x, y in zip(a, b, strict=True) if y and not x)
    n = only_a + only_b
    # binomtest's two-sided p for p = 1/2 is min(1, 2 * P(X <= min(only_a, only_b)))
    p = 1.0 if n == 0 else float(stats.binomtest(only_a, n, 0.5).pvalue)
    return McNemarResult(len(a), only_a, only_b, p)


@dataclass(frozen=True)
class WilcoxonResult:
    """Wilcoxon signed-rank test of paired scores (A - B on the same tasks)."""

    n_pairs: int
    """Tasks both sets ran."""
    n_nonzero: int
    """Pairs with a non-zero difference (the ones the test ranks)."""
    statistic: float
    """scipy's statistic (the smaller rank sum, two-sided); NaN without non-zero differences."""
    p_value: float
    """Two-sided p-value; 1.0 when every difference is zero."""
    median_difference: float
    """Median of A - B over all pairs (the direction of any difference)."""
    note: str = ""
    """Why the test could not run normally (e.g. all differences zero)."""


def wilcoxon_signed_rank(a: Sequence[float], b: Sequence[float]) -> WilcoxonResult:
    """Two-sided Wilcoxon signed-rank test of ``a - b``; zero differences are dropped (Wilcoxon).

    scipy picks the exact null distribution for small samples without ties and the normal
    approximation otherwise. Identical sets are reported as p = 1 with a note: there is no
    evidence of a difference, and scipy would raise or return NaN.

    Raises:
        ConfigError: ``a`` and ``b`` differ in length.
    """
    if len(a) != len(b):
        msg = f"expected paired scores of equal length, got {len(a)} and {len(b)}"
        raise ConfigError(msg, where="wilcoxon_signed_rank", field="b")
    diff = np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64)
    median = float(np.median(diff)) if diff.size else math.nan
    nonzero = int(np.count_nonzero(diff))
    if nonzero == 0:
        return WilcoxonResult(len(diff), 0, math.nan, 1.0, median,
                              "all differences are zero: no evidence of a difference")
    result = stats.wilcoxon(diff, zero_method="wilcox", alternative="two-sided")
    return WilcoxonResult(len(diff), nonzero, float(result.statistic), float(result.pvalue),
                          median)


def pair_by_name(a: Mapping[str, Sequence[float]], b: Mapping[str, Sequence[float]]
                 ) -> tuple[list[str], np.ndarray, np.ndarray]:
    """Tasks present in both (in ``a``'s order) and the mean of each task's runs in ``a``, ``b``.

    Success (0/1) averaged over runs is a per-task success rate; for McNemar round it at 0.5.
    """
    names = [name for name in a if name in b and len(a[name]) and len(b[name])]
    return (names, np.array([float(np.mean(a[n])) for n in names]),
            np.array([float(np.mean(b[n])) for n in names]))


def format_p(p: float) -> str:
    """p-values as tables show them: 3 significant digits, ``< 0.001`` below that."""
    if math.isnan(p):
        return "n/a"
    return "< 0.001" if p < 1e-3 else f"{p:.3g}"


def success_with_ci(rows: Sequence[Row]) -> str:
    """``0.50 (95 % CI 0.24-0.76, 5/10)``: the success rate of result rows and its Wilson CI.

    Every row (run) counts as one trial; repeated runs of a deterministic policy on one path are
    identical, so for the CI of a path set run it once per path.
    """
    k, n = sum(r["success"] == "yes" for r in rows), len(rows)
    if n == 0:
        return "n/a (0 runs)"
    low, high = wilson_interval(k, n)
    return f"{k / n:.2f} (95 % CI {low:.2f}-{high:.2f}, {k}/{n})"


def paired_tests(a: Sequence[Row], b: Sequence[Row]) -> tuple[McNemarResult, WilcoxonResult]:
    """McNemar on per-path success and Wilcoxon on per-path score of two result sets.

    Paths are paired by name (paths only one set ran are left out); repeated runs of a path are
    averaged first, and a path's success is its majority over runs (ties count as failure).
    """
    def by_path(rows: Sequence[Row], key: str) -> dict[str, list[float]]:
        out: dict[str, list[float]] = {}
        for r in rows:
            value = float(r[key] == "yes") if key == "success" else float(r[key])
            out.setdefault(r["path"], []).append(value)
        return out

    _, success_a, success_b = pair_by_name(by_path(a, "success"), by_path(b, "success"))
    _, score_a, score_b = pair_by_name(by_path(a, "score"), by_path(b, "score"))
    return (mcnemar_exact(list(success_a > 0.5), list(success_b > 0.5)),
            wilcoxon_signed_rank(list(score_a), list(score_b)))


def paired_tests_markdown(results: Sequence[Sequence[Row]], labels: Sequence[str]) -> str:
    """A compare.md section: every set against the first, McNemar and Wilcoxon, both two-sided.

    "differ" is stated at the 5 % level of each test on its own (no correction for the two
    tests or for several sets; with many comparisons read the p-values, not the verdict).
    """
    lines = ["## Paired tests against " + labels[0] + " (two-sided, per path)", "",
             "| Set | Paths paired | Success: only first / only this | McNemar exact p | "
             "Score: non-zero diffs, median diff | Wilcoxon p | Differ at 5 %? |",
             "|---|---|---|---|---|---|---|"]
    for rows, label in zip(results[1:], labels[1:], strict=True):
        mc, wx = paired_tests(results[0], rows)
        verdict = [name for name, p in (("success", mc.p_value), ("score", wx.p_value))
                   if p < 0.05]
        lines.append(
            f"| {label} | {mc.n_pairs} | {mc.only_a} / {mc.only_b} | {format_p(mc.p_value)} | "
            f"{wx.n_nonzero}, {wx.median_difference:+.2f} | {format_p(wx.p_value)}"
            f"{' (' + wx.note + ')' if wx.note else ''} | "
            f"{'yes: ' + ', '.join(verdict) if verdict else 'no'} |")
    lines += ["", "McNemar: exact binomial test on the paths where exactly one set succeeded. "
              "Wilcoxon: signed-rank test on the per-path score differences (first - this), "
              "zero differences dropped. Few paths give little power: 'no' means no evidence "
              "of a difference, not evidence of none."]
    return "\n".join(lines) + "\n"
