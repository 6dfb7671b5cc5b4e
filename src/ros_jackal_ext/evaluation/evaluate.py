"""Evaluate a policy on test paths, live (``evaluate``) or from the bags of runs (``analyze``).

Both build one :class:`~.metrics.RunRecord` per run, measured by the same
:func:`~.metrics.measure`, and hand them to the one writer,
:func:`~.results.write_result_dir`: a bag's directory equals its live run's but for the
``return`` column (a bag holds no rewards). Rows follow the path file's order, then the run.
"""

from __future__ import annotations

import contextlib
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from tqdm import tqdm

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.bags.reader import BagRun, read_bag
from ros_jackal_ext.bags.recorder import BagRecorder
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import PathSet, TestPath, format_paths, load_paths
from ros_jackal_ext.evaluation.results import Row, write_result_dir
from ros_jackal_ext.evaluation.runner import (
    CLOCK_START_S,
    bag_name,
    driver_backend,
    make_eval_env,
    run_path,
)
from ros_jackal_ext.evaluation.score import RunRecord, RunSamples, measure, preset
from ros_jackal_ext.evaluation.sweep import check_jobs, run_jobs
from ros_jackal_ext.navigation.dwa import Driver, load_driver
from ros_jackal_ext.navigation.stack import NavigationStack, planner_mode
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.optimal import VisibilityGraph
from ros_jackal_ext.sim.randomization import parse_perturbation
from ros_jackal_ext.sim.sdf import load_world

__all__ = ["EvalSettings", "analyze_bags", "evaluate"]


@dataclass(frozen=True)
class EvalSettings:
    """What ``ros_jackal_ext evaluate`` was asked for."""

    model: Path
    paths: Path
    out: Path
    planner: str = "none"
    preset: str = "thesis"
    runs: int = 1
    seed: int = 0
    record_bags: Path | None = None
    backend: str = "sim"
    label: str = ""
    lookahead: float | None = None
    """Distance of the planner's local goal along its plan (m; None: PlannerConfig's 1 m).
    Only with planner="global"."""
    perturb: tuple[str, ...] = ()
    """``--perturb``: a domain-randomization preset and/or KEY=VALUE pairs
    (sim/randomization.py ``parse_perturbation``); empty: the perfect simulator."""
    jobs: int = 1
    """``--jobs``: worker processes the runs are spread over (results do not depend on it)."""


class _EvalDriver:
    """What drives an evaluation's runs in one process: backend, env and stack, built once.

    Its bags share one sim clock: each run's stamps start 1 s after the previous run's end.
    """

    def __init__(self, settings: EvalSettings, policy: Driver | None = None) -> None:
        self.settings = settings
        planner, recovery = planner_mode(settings.planner, settings.lookahead, "evaluate")
        self.score = preset(settings.preset)
        perturbation = parse_perturbation(settings.perturb, where="evaluate --perturb")
        policy = load_driver(settings.model) if policy is None else policy
        self.backend = driver_backend(settings.backend, policy.time_step)
        self.env, self.tap = make_eval_env(self.backend, self.score, policy.time_step,
                                           domain_randomization=perturbation.as_dict() or None)
        self.stack = NavigationStack(policy, self.env.config, planner, recovery)
        self.success_radius = EnvConfig().success_radius
        self.clock = CLOCK_START_S

    def run(self, job: tuple[TestPath, int]) -> RunRecord:
        """Run ``run`` of ``path`` (seed + run), bag and all."""
        path, run = job
        settings = self.settings
        recorder = None
        if settings.record_bags is not None:
            recorder = BagRecorder(bag_name(settings.record_bags, path, run),
                                   meta={"preset": settings.preset, "model": str(settings.model),
                                         "planner": settings.planner})
            recorder.open()
        try:
            record = run_path(self.env, self.tap, self.stack, path, run, self.score,
                              seed=settings.seed + run, success_radius=self.success_radius,
                              recorder=recorder, clock_s=self.clock)
        finally:
            if recorder is not None:
                recorder.close()
        self.clock += float(record.samples.times[-1]) + 1.0
        return record

    def close(self) -> None:
        """Close the env and the backend (the env does not own a backend it was handed)."""
        self.env.close()
        self.backend.close()


def evaluate(settings: EvalSettings) -> list[RunRecord]:
    """Run every path ``settings.runs`` times and write the result directory.

    Raises:
        ConfigError: bad model, path file, preset or planner name (named).
    """
    check_jobs(settings.jobs, settings.backend, "evaluate")
    if settings.record_bags is not None and settings.jobs > 1:
        msg = (f"expected 1 with --record-bags (a sweep's bags share one sim clock), "
               f"got {settings.jobs}")
        raise ConfigError(msg, where="evaluate", field="--jobs")
    planner, _ = planner_mode(settings.planner, settings.lookahead, "evaluate")
    score = preset(settings.preset)
    perturbation = parse_perturbation(settings.perturb, where="evaluate --perturb")
    path_set = load_paths(settings.paths)
    if settings.record_bags is not None:  # fail before driving, not after the first paths
        for path in path_set.paths:
            for run in range(settings.runs):
                bag = bag_name(settings.record_bags, path, run)
                if bag.exists() or bag.with_name(bag.name + ".active").exists():
                    msg = "refusing to overwrite an existing bag; choose another directory"
                    raise ConfigError(msg, where=bag, field="--record-bags")
    policy = load_driver(settings.model)
    jobs = [(path, run) for path in path_set.paths for run in range(settings.runs)]
    make: Callable[[], _EvalDriver] = (partial(_EvalDriver, settings) if settings.jobs > 1
                                       else partial(_EvalDriver, settings, policy))
    position = {id(job): k for k, job in enumerate(jobs)}  # run_jobs hands back these tuples
    done: dict[int, RunRecord] = {}
    # train's bar: one tick per run, on stderr, only where a person watches (a TTY)
    bar = tqdm(total=len(jobs), unit="run", desc="evaluate", dynamic_ncols=True, disable=None)
    try:
        with contextlib.closing(run_jobs(jobs, make, settings.jobs)) as results:
            for job, record in results:
                done[position[id(job)]] = record
                bar.update()
                bar.set_postfix_str(f"{sum(r.metrics.reached for r in done.values())} reached")
    finally:
        bar.close()
    records = [done[key] for key in sorted(done)]  # the path file's order, then the run
    label = settings.label or {"global": "with planner",
                               "recovery": "with recovery"}.get(settings.planner, "policy")
    meta = {"paths": str(Path(settings.paths).resolve()) if Path(settings.paths).is_file()
            else str(settings.paths), "model": str(settings.model), "preset": settings.preset,
            "planner": settings.planner, "runs": settings.runs, "seed": settings.seed,
            "lookahead": None if planner is None else planner.lookahead,
            "backend": settings.backend, "label": label, "source": "live"}
    if perturbation.enabled:
        meta["perturb"] = " ".join(settings.perturb)
    title = f"Evaluation: {Path(settings.model).name} on {Path(settings.paths).name}"
    write_result_dir(records, settings.out, paths=path_set, score=score, meta=meta, title=title)
    return records


def analyze_bags(bags: Sequence[str | Path], out: str | Path, *, paths_file: str | Path | None,
                 preset_name: str | None = None, world: str | None = None,
                 goal: tuple[float, float] | None = None, success_radius: float = 0.5,
                 warn: Callable[[str], None] = print) -> list[Row]:
    """Measure bags and write the same result directory as ``evaluate``.

    A bag named ``<path>-run<k>.bag`` (as ``evaluate --record-bags`` names them) takes its world
    and optimal distance from ``paths_file``. Other bags need ``world``: the path is then the
    bag's name, its start the first odometry pose, and its optimal distance is computed
    (sim.optimal) and written to ``DIR/paths.yaml`` beside the results. Rows are ordered
    as ``paths_file`` lists the paths, then by run; bags of other paths follow, by name
    (``path_2`` before ``path_10``).

    ``preset_name`` None scores the bags with the preset they were recorded under (their
    /ros_jackal_ext/run_meta), else ``thesis``; a preset given that differs from a bag's
    recorded one is taken, with a ``warn`` line naming the bag (a movebase run rescored under
    thesis loses points the live run never lost).

    Raises:
        ConfigError: a bag not in ``paths_file``, neither ``paths_file`` nor ``world``, a bag
            that cannot be read, or bags recorded under different presets without --preset.
    """
    if paths_file is None and world is None:
        msg = "expected --paths FILE or --world NAME, got neither"
        raise ConfigError(msg, where="analyze", field="--paths")
    known = {p.name: p for p in load_paths(paths_file).paths} if paths_file else {}
    graph = VisibilityGraph(load_world(resolve_world(world))) if world else None
    runs = [(bag, read_bag(bag, goal)) for bag in bags]
    preset_name = _bag_preset(runs, preset_name, warn)
    score = preset(preset_name)
    records: list[RunRecord] = []
    for bag, data in runs:
        name, run = _bag_run(bag)
        samples = RunSamples(data.times, data.poses, data.collided, data.goal, data.dynamic)
        if name in known:
            path = known[name]
        elif graph is not None:
            x, y, yaw = (float(v) for v in samples.poses[0])
            best = graph.shortest_path((x, y), samples.goal)
            path = TestPath(name, (x, y, yaw), samples.goal, best.length, str(world))
        else:
            msg = f"expected a path named {name!r} in {paths_file}, got none"
            raise ConfigError(msg, where=bag, field="name")
        records.append(RunRecord(path, run, samples, measure(samples, success_radius), None,
                                 data.plan, data.tracks or {}))
    order = {name: k for k, name in enumerate(known)}
    records.sort(key=lambda r: (order.get(r.path.name, len(order)), _natural(r.path.name), r.run))
    path_set = PathSet(tuple({r.path.name: r.path for r in records}.values()), "")
    listing = Path(paths_file).resolve() if paths_file else Path(out).resolve() / "paths.yaml"
    if not paths_file:
        Path(out).mkdir(parents=True, exist_ok=True)
        atomic_write_text(listing, format_paths(path_set, "Paths measured from bags by analyze."))
    meta = {"paths": str(listing), "preset": preset_name, "source": "bags",
            "bags": len(records), "label": "bags"}
    return write_result_dir(records, out, paths=path_set, score=score, meta=meta,
                            title=f"Analysis of {len(records)} bag(s)")


def _bag_preset(runs: Sequence[tuple[str | Path, BagRun]], asked: str | None,
                warn: Callable[[str], None]) -> str:
    """The preset to score ``runs`` with: ``asked``, else the one they were recorded under."""
    recorded = {str(bag): str(data.meta["preset"]) for bag, data in runs
                if data.meta is not None and "preset" in data.meta}
    if asked is not None:
        for bag, name in recorded.items():
            if name != asked:
                warn(f"{bag}: recorded under preset {name!r}, scored under --preset {asked!r}")
        return asked
    kinds = sorted(set(recorded.values()))
    if len(kinds) > 1:
        first = {name: bag for bag, name in recorded.items()}
        msg = (f"expected bags recorded under one preset, got {kinds} "
               f"({', '.join(f'{n}: {b}' for n, b in first.items())}); pass --preset")
        raise ConfigError(msg, where="analyze", field="--preset")
    return kinds[0] if kinds else "thesis"


def _bag_run(bag: str | Path) -> tuple[str, int]:
    """``<path>-run<k>.bag`` -> (path, k); any other bag is run 0 of the path named as its stem."""
    match = re.fullmatch(r"(.+)-run(\d+)", Path(bag).name.removesuffix(".bag"))
    return (match.group(1), int(match.group(2))) if match else (Path(bag).stem, 0)


def _natural(name: str) -> list[tuple[int, int | str]]:
    """Sort key reading digit runs as numbers: path_2 before path_10."""
    return [(0, int(part)) if part.isdigit() else (1, part)
            for part in re.split(r"(\d+)", name) if part]
