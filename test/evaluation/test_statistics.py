import math

import pytest

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.statistics import (
    format_p,
    mcnemar_exact,
    mean_sd,
    pair_by_name,
    paired_tests,
    paired_tests_markdown,
    success_with_ci,
    wilcoxon_signed_rank,
    wilson_interval,
)


@pytest.mark.parametrize(("k", "n", "low", "high"), [
    (5, 10, 0.2366, 0.7634),  # by hand: centre 0.5, half-width 0.2634
    # Newcombe (1998), Stat. Med. 17:857, Table I, method 3 (Wilson score, no correction)
    (81, 263, 0.2553, 0.3662),
    (15, 148, 0.0624, 0.1605),
    (0, 20, 0.0, 0.1611),
    (1, 29, 0.0061, 0.1718),
])
def test_wilson_interval_matches_published_values(k, n, low, high):
    lo, hi = wilson_interval(k, n)
    assert lo == pytest.approx(low, abs=1e-4)
    assert hi == pytest.approx(high, abs=1e-4)


def test_wilson_interval_is_exact_at_the_ends_and_symmetric():
    assert wilson_interval(0, 10)[0] == 0.0
    assert wilson_interval(10, 10)[1] == 1.0
    lo, hi = wilson_interval(3, 10)
    lo2, hi2 = wilson_interval(7, 10)
    assert (lo, hi) == pytest.approx((1 - hi2, 1 - lo2))
    assert all(math.isnan(v) for v in wilson_interval(0, 0))


def test_wilson_interval_rejects_impossible_counts():
    with pytest.raises(ConfigError, match=r"successes: expected 0 <= successes <= trials, got 11"):
        wilson_interval(11, 10)


def test_mean_sd_is_the_sample_sd():
    mean, sd = mean_sd([0.9, 0.93, 0.96])
    assert mean == pytest.approx(0.93)
    assert sd == pytest.approx(0.03)  # sqrt((0.03^2 + 0 + 0.03^2) / 2)
    assert math.isnan(mean_sd([0.5])[1])
    assert all(math.isnan(v) for v in mean_sd([]))


@pytest.mark.parametrize(("only_a", "only_b", "p"), [
    (1, 6, 16 / 128),  # 2 * (C(7,0) + C(7,1)) / 2^7
    (0, 5, 2 / 32),
    (8, 2, 112 / 1024),  # 2 * (1 + 10 + 45) / 2^10
    (3, 3, 1.0),
    (0, 0, 1.0),
])
def test_mcnemar_exact_p_from_discordant_counts(only_a, only_b, p):
    both, neither = 4, 3  # concordant pairs do not change the test
    a = [True] * only_a + [False] * only_b + [True] * both + [False] * neither
    b = [False] * only_a + [True] * only_b + [True] * both + [False] * neither
    result = mcnemar_exact(a, b)
    assert result.p_value == pytest.approx(p)
    assert (result.only_a, result.only_b, result.discordant) == (only_a, only_b, only_a + only_b)
    assert result.n_pairs == only_a + only_b + both + neither


def test_mcnemar_rejects_unpaired_inputs():
    with pytest.raises(ConfigError, match="expected paired outcomes of equal length, got 2 and 1"):
        mcnemar_exact([True, False], [True])


def test_wilcoxon_matches_the_published_darwin_example():
    # Darwin's Zea mays height differences (Fisher 1935), scipy.stats.wilcoxon docs: T = 24,
    # exact two-sided p = 0.041259765625
    d = [6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75]
    result = wilcoxon_signed_rank(d, [0] * len(d))
    assert result.statistic == 24.0
    assert result.p_value == pytest.approx(0.041259765625)
    assert result.n_nonzero == 15


def test_wilcoxon_by_hand_and_zero_differences_dropped():
    # five positive differences, two zero: exact p = 2 / 2^5 over the five non-zero pairs
    a = [100.0, 90.0, 80.0, 70.0, 60.0, 50.0, 50.0]
    b = [99.0, 88.0, 77.0, 66.0, 55.0, 50.0, 50.0]
    result = wilcoxon_signed_rank(a, b)
    assert result.p_value == pytest.approx(2 / 32)
    assert (result.n_pairs, result.n_nonzero) == (7, 5)
    assert result.median_difference == pytest.approx(2.0)


def test_wilcoxon_all_zero_differences_say_so():
    result = wilcoxon_signed_rank([100.0, 0.0, 57.6], [100.0, 0.0, 57.6])
    assert result.p_value == 1.0
    assert result.n_nonzero == 0
    assert math.isnan(result.statistic)
    assert "all differences are zero" in result.note


def test_pair_by_name_averages_runs_and_keeps_common_tasks():
    names, a, b = pair_by_name({"p1": [1.0, 0.0], "p2": [1.0], "p3": [0.0]},
                               {"p2": [0.0], "p1": [1.0, 1.0]})
    assert names == ["p1", "p2"]
    assert a.tolist() == [0.5, 1.0]
    assert b.tolist() == [1.0, 0.0]


def test_format_p():
    assert format_p(0.041259765625) == "0.0413"
    assert format_p(1e-5) == "< 0.001"
    assert format_p(math.nan) == "n/a"


def _rows(successes, scores, prefix="path_"):
    return [{"path": f"{prefix}{i + 1}", "run": "0", "success": "yes" if ok else "no",
             "score": f"{score:.2f}"} for i, (ok, score) in enumerate(zip(successes, scores,
                                                                             strict=True))]


def test_success_with_ci_states_counts_and_interval():
    rows = _rows([True] * 5 + [False] * 5, [100.0] * 5 + [0.0] * 5)
    assert success_with_ci(rows) == "0.50 (95 % CI 0.24-0.76, 5/10)"


def test_results_table_reports_the_wilson_ci_beside_the_success_rate():
    from ros_jackal_ext.evaluation.results import results_markdown

    base = {"time_s": "10.0", "distance_m": "12.0", "collisions": "0", "reached": "yes",
            "failure": "", "distance_penalty": "0.00", "time_penalty": "0.00",
            "collision_penalty": "0.00", "spl": "0.9", "barn_metric_2x": "0.5"}
    rows = [base | r for r in _rows([True, True, False], [100.0, 100.0, 0.0])]
    md = results_markdown(rows, "t", "s")
    assert "| Success rate | 0.67 (95 % CI 0.21-0.94, 2/3) |" in md


def test_paired_tests_markdown_pairs_paths_by_name():
    # first set wins 6 paths the second fails, loses 1: McNemar p = 0.125; scores by path name
    first = _rows([True] * 7 + [False] * 3, [100.0] * 7 + [0.0] * 3)
    second = _rows([True] + [False] * 6 + [True] + [False] * 2, [90.0] + [0.0] * 6 + [80.0, 0, 0])
    second = list(reversed(second))  # order must not matter
    mc, wx = paired_tests(first, second)
    assert (mc.n_pairs, mc.only_a, mc.only_b, mc.p_value) == (10, 6, 1, pytest.approx(0.125))
    assert wx.n_nonzero == 8
    md = paired_tests_markdown([first, second], ["extended", "non-extended"])
    assert "| non-extended | 10 | 6 / 1 | 0.125 |" in md
    assert md.count("\n| ") == 2  # header and one row (the separator starts with |---)


def test_paired_tests_say_identical_sets_do_not_differ():
    rows = _rows([True, False, True], [100.0, 0.0, 57.6])
    md = paired_tests_markdown([rows, rows, _rows([False] * 3, [0.0] * 3)], ["a", "b", "c"])
    b_line, c_line = (line for line in md.splitlines() if line.startswith(("| b", "| c")))
    assert "all differences are zero" in b_line
    assert b_line.endswith("| no |")
    assert "2 / 0" in c_line
