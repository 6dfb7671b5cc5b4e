"""``evaluation/sweep.py``: the run loop of barn, evaluate and robustness (``--jobs``).

The sweeps' own tests compare ``--jobs 2`` with ``--jobs 1`` file by file; these cover the
loop's edges.
"""

import os
from functools import partial
from typing import ClassVar

import pytest

from ros_jackal_ext.errors import ConfigError, SimulatorError
from ros_jackal_ext.evaluation.sweep import check_jobs, run_jobs


class _Squares:
    built: ClassVar[list["_Squares"]] = []

    def __init__(self) -> None:
        self.closed = False
        _Squares.built.append(self)

    def run(self, job: int) -> int:
        return job * job

    def close(self) -> None:
        self.closed = True


def test_one_worker_runs_the_jobs_here_in_order_and_closes_its_driver():
    _Squares.built.clear()
    assert list(run_jobs([3, 1, 2], _Squares)) == [(3, 9), (1, 1), (2, 4)]
    (driver,) = _Squares.built
    assert driver.closed
    assert list(run_jobs([], _Squares, workers=4)) == []  # no jobs: no driver, no workers
    assert len(_Squares.built) == 1


def test_leaving_early_closes_the_driver():
    _Squares.built.clear()
    results = run_jobs([1, 2, 3], _Squares)
    assert next(results) == (1, 1)
    results.close()
    assert _Squares.built[0].closed


def test_a_worker_that_dies_is_one_error():
    with pytest.raises(SimulatorError, match=r"^--jobs: expected the --jobs workers to run"):
        list(run_jobs([1, 2], partial(os._exit, 3), workers=2))


@pytest.mark.parametrize(("jobs", "backend", "expected"), [
    (0, "sim", "expected an integer >= 1, got 0"),
    (True, "sim", "expected an integer >= 1, got True"),
    (2, "ros", "expected 1 with --backend ros"),
])
def test_bad_jobs_name_the_option(jobs, backend, expected):
    with pytest.raises(ConfigError, match=rf"^barn: --jobs: {expected}"):
        check_jobs(jobs, backend, "barn")
    check_jobs(1, backend, "barn")
