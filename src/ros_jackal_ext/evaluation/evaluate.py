"""``ros_jackal_ext evaluate``: every test path, N runs each, into one result directory."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ros_jackal_ext.config import from_dict
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.planner import PlannerConfig
from ros_jackal_ext.evaluation.runner import (
    CLOCK_START_S,
    RunRecord,
    bag_name,
    make_eval_env,
    run_path,
)

__all__ = ["EvalSettings", "evaluate"]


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


def evaluate(settings: EvalSettings) -> list[RunRecord]:
    """Run every path ``settings.runs`` times and write the result directory.

    Raises:
        ConfigError: bad model, path file, preset or planner name (named).
    """
    from ros_jackal_ext.envs.env_config import EnvConfig
    from ros_jackal_ext.envs.motion_control import make_backend
    from ros_jackal_ext.evaluation.outputs import write_results
    from ros_jackal_ext.evaluation.paths import load_paths
    from ros_jackal_ext.evaluation.plots import RunTrace
    from ros_jackal_ext.evaluation.report import result_row
    from ros_jackal_ext.evaluation.score import preset
    from ros_jackal_ext.rl_algos.serialize import load_policy

    if settings.planner not in ("none", "global"):
        msg = f"expected 'none' or 'global', got {settings.planner!r}"
        raise ConfigError(msg, where="evaluate", field="--planner")
    planner = _planner_config(settings)
    score = preset(settings.preset)
    path_set = load_paths(settings.paths)
    if settings.record_bags is not None:  # fail before driving, not after the first paths
        for path in path_set.paths:
            for run in range(settings.runs):
                bag = bag_name(settings.record_bags, path, run)
                if bag.exists() or bag.with_name(bag.name + ".active").exists():
                    msg = "refusing to overwrite an existing bag; choose another directory"
                    raise ConfigError(msg, where=bag, field="--record-bags")
    policy = load_policy(settings.model)
    backend = make_backend(settings.backend)
    env, tap = make_eval_env(backend, score, planner,
                             policy.sizes.stack_frame)
    success_radius = EnvConfig().success_radius
    records: list[RunRecord] = []
    clock = CLOCK_START_S
    try:
        for path in path_set.paths:
            for run in range(settings.runs):
                recorder = None
                if settings.record_bags is not None:
                    from ros_jackal_ext.bags.recorder import BagRecorder

                    recorder = BagRecorder(bag_name(settings.record_bags, path, run))
                    recorder.open()
                try:
                    record = run_path(env, tap, policy, path, run, score,
                                      seed=settings.seed + run, success_radius=success_radius,
                                      recorder=recorder, clock_s=clock)
                finally:
                    if recorder is not None:
                        recorder.close()
                clock += float(record.episode.times[-1]) + 1.0
                records.append(record)
    finally:
        env.close()
        backend.close()  # the env does not own a backend it was handed (the ROS one's roslaunch)
    rows = [result_row(r.path, r.run, r.metrics, score, r.episode_return) for r in records]
    traces: dict[str, list[RunTrace]] = {}
    for r, row in zip(records, rows, strict=True):
        traces.setdefault(r.path.name, []).append(RunTrace(
            r.metrics.trajectory, r.metrics.collision_points, r.plan, float(row["score"])))
    label = settings.label or ("with planner" if settings.planner == "global" else "policy")
    meta = {"paths": str(Path(settings.paths).resolve()) if Path(settings.paths).is_file()
            else str(settings.paths), "model": str(settings.model), "preset": settings.preset,
            "planner": settings.planner, "runs": settings.runs, "seed": settings.seed,
            "lookahead": None if planner is None else planner.lookahead,
            "backend": settings.backend, "label": label, "source": "live"}
    write_results(settings.out, rows, traces, path_set, meta,
                  f"Evaluation: {Path(settings.model).name} on {Path(settings.paths).name}")
    return records


def _planner_config(settings: EvalSettings) -> PlannerConfig | None:
    """The planner of --planner global with --lookahead applied; None without a planner."""
    if settings.planner != "global":
        if settings.lookahead is not None:
            msg = f"expected --planner global with a lookahead, got --planner {settings.planner}"
            raise ConfigError(msg, where="evaluate", field="--lookahead")
        return None
    if settings.lookahead is None:
        return PlannerConfig()
    return from_dict(PlannerConfig, {"lookahead": settings.lookahead}, where="evaluate")
