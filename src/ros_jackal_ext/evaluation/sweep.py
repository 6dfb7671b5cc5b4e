"""The runs of a sweep, in this process or spread over worker processes (``--jobs N``).

A sweep is a list of jobs (one run each) and a picklable ``make`` that builds what drives them
(backend, env, navigation stack): a :class:`Driver`. With one job slot the driver is built here
and runs the jobs in order; with N > 1 each of N worker processes builds its own driver once,
with one torch thread, and runs the jobs it is handed. The workers are ``forkserver`` children:
a fresh server process imports the driver's module once (torch, numba, the simulator) and each
worker forks from it, single-threaded, never from this process (which may hold torch or numba
threads); the caller's ``__main__`` is not run again in them.

Results come back as ``(job, result)`` in completion order: whoever writes them orders them
itself (barn writes its rows by world and run, not by arrival), so ``--jobs`` changes nothing
that is written but the journal's order. A run's result depends only on its job (each run
resets the env and the stack with its own seed), which is why the split cannot change it.

Leaving the iteration early (an error, a kill the caller raises) cancels the jobs not started
and waits for the running ones, whose results are dropped.
"""

from __future__ import annotations

import atexit
import multiprocessing
from collections.abc import Callable, Generator, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Generic, Protocol, TypeVar

from ros_jackal_ext.errors import ConfigError, SimulatorError

__all__ = ["Driver", "check_jobs", "run_jobs"]

J = TypeVar("J")
R = TypeVar("R")
J_contra = TypeVar("J_contra", contravariant=True)
R_co = TypeVar("R_co", covariant=True)


class Driver(Protocol[J_contra, R_co]):
    """What runs a sweep's jobs: built once per process, closed at its end."""

    def run(self, job: J_contra) -> R_co:
        """One run."""
        ...

    def close(self) -> None:
        """Release the backend and env."""
        ...


def check_jobs(jobs: int, backend: str, where: str) -> None:
    """``--jobs``: an integer >= 1, and 1 with ``--backend ros`` (one sim node per sweep).

    Raises:
        ConfigError: naming ``--jobs``.
    """
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        msg = f"expected an integer >= 1, got {jobs!r}"
        raise ConfigError(msg, where=where, field="--jobs")
    if backend == "ros" and jobs > 1:
        msg = (f"expected 1 with --backend ros (it launches one sim node; run separate sweeps "
               f"instead), got {jobs}")
        raise ConfigError(msg, where=where, field="--jobs")


_WORKER: list[Any] = []
"""The driver of this worker process (one element once its initializer ran)."""


def _start_worker(make: Callable[[], Any]) -> None:
    """A worker's initializer: one torch thread, then its driver, closed when it exits."""
    import torch  # deferred: only worker processes set their thread count

    torch.set_num_threads(1)
    driver = make()
    _WORKER.append(driver)
    atexit.register(driver.close)


def _work(job: Any) -> Any:
    return _WORKER[0].run(job)


class _Pool(Generic[J, R]):
    """N spawned workers over the jobs, submitted all at once, yielded as they finish."""

    def __init__(self, make: Callable[[], Driver[J, R]], workers: int) -> None:
        context = multiprocessing.get_context("forkserver")
        # the server imports the driver's module once; each worker forks from it, sharing that
        context.set_forkserver_preload([getattr(make, "func", make).__module__])
        self.executor = ProcessPoolExecutor(max_workers=workers, mp_context=context,
                                            initializer=_start_worker, initargs=(make,))

    def results(self, jobs: Sequence[J]) -> Iterator[tuple[J, R]]:
        pending: dict[Future[R], J] = {self.executor.submit(_work, job): job for job in jobs}
        try:
            while pending:
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in [f for f in pending if f in finished]:  # in submission order
                    job = pending.pop(future)
                    try:
                        result = future.result()
                    except BrokenProcessPool as err:  # killed, out of memory, a crash in C
                        msg = (f"expected the --jobs workers to run, got one that died ({err}); "
                               f"the runs finished so far are kept")
                        raise SimulatorError(msg, where="--jobs") from err
                    yield job, result
        finally:
            self.executor.shutdown(wait=True, cancel_futures=True)


def run_jobs(jobs: Sequence[J], make: Callable[[], Driver[J, R]], workers: int = 1
             ) -> Generator[tuple[J, R], None, None]:
    """Each job's result, as ``(job, result)``: in order with one worker, else as they finish.

    ``job`` is the very object of ``jobs`` (not a copy back from a worker), so a caller may key
    on its identity.

    ``make`` builds the driver; with ``workers`` > 1 it must pickle (a module-level class or
    function, or a ``functools.partial`` of one, over picklable settings). No more workers are
    started than there are jobs; none for no jobs. Close the generator (``contextlib.closing``)
    to stop early: that cancels what has not started and closes the driver.
    """
    if not jobs:
        return
    if workers <= 1:
        driver = make()
        try:
            for job in jobs:
                yield job, driver.run(job)
        finally:
            driver.close()
        return
    yield from _Pool(make, min(workers, len(jobs))).results(jobs)
