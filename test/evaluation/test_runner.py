import numpy as np
import pytest

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.evaluation.evaluate import EvalSettings, evaluate
from ros_jackal_ext.evaluation.path_sets import load_paths
from ros_jackal_ext.evaluation.results import COLUMNS, compare, read_result_dir
from ros_jackal_ext.evaluation.runner import make_eval_env, run_path
from ros_jackal_ext.evaluation.score import ScoreConfig
from ros_jackal_ext.navigation.planner import PlannerConfig
from ros_jackal_ext.navigation.stack import NavigationStack
from ros_jackal_ext.rl_algos.serialize import load_policy

PATHS = """world: race  # default world
paths:
  - {name: a, start: [-5.0, -1.25, 0.229], goal: [-0.5, -0.2], optimal_distance: 4.621}
  - {name: b, start: [2.0, -8.5, 0.0], goal: [8.5, -8.5], optimal_distance: 6.5}
"""


@pytest.fixture(scope="module")
def two_evaluations(tmp_path_factory, tiny_policy):
    root = tmp_path_factory.mktemp("eval")
    paths = root / "paths.yaml"
    paths.write_text(PATHS)
    outs = []
    for k in range(2):
        out = root / f"out{k}"
        evaluate(EvalSettings(tiny_policy, paths, out, runs=2, seed=3, label=f"set{k}"))
        outs.append(out)
    return outs


def test_same_seed_gives_the_same_results_csv(two_evaluations):
    a, b = (d / "results.csv" for d in two_evaluations)
    assert a.read_bytes() == b.read_bytes()
    lines = a.read_text().splitlines()
    assert lines[0].split(",") == list(COLUMNS)
    assert len(lines) == 1 + 2 * 2


def test_result_directory_has_tables_and_one_figure_per_path(two_evaluations):
    out = two_evaluations[0]
    md = (out / "results.md").read_text()
    assert "| Path | Run | Time (s) | Distance (m) | Collisions | Goal Reached |" in md
    assert "Average Navigation Metric (%)" in md
    assert "## Per path (mean ± SD over runs)" in md
    for name in ("a", "b"):
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "paths.png").is_file()  # the Fig. 4.1-like overview
    loaded = read_result_dir(out)
    assert [len(loaded.traces[n]) for n in ("a", "b")] == [2, 2]


def test_compare_writes_side_by_side_table_and_figure(two_evaluations, tmp_path):
    out = compare(two_evaluations, ["extended", "non-extended"], tmp_path / "cmp")
    md = (out / "compare.md").read_text()
    assert "| Path | extended: time / dist / coll / metric | non-extended:" in md
    assert "| Average Time (s) |" in md
    assert (out / "compare.png").stat().st_size > 10_000


def test_runs_continue_after_collisions_until_a_stop_rule(tiny_policy):
    # a tight time limit: the run ends at 6 s unless another rule ends it first
    score = ScoreConfig(reference_time_s=3.0, max_time_s=6.0)
    path = load_paths("race").paths[3]
    env, tap = make_eval_env(SimBackend(), score)
    stack = NavigationStack(load_policy(tiny_policy), env.config, PlannerConfig())
    record = run_path(env, tap, stack, path, 0, score, seed=0, success_radius=0.5)
    m = record.metrics
    assert m.time_s == pytest.approx(6.0) or m.collisions > score.max_collisions or m.reached
    assert m.steps == len(record.samples.times) - 1
    assert record.plan.shape[1] == 2
    assert len(record.plan) > 2  # the planner was used
    np.testing.assert_allclose(record.samples.poses[0], path.start)


class _Seen:
    """A driver that stands still and keeps the observations it was shown."""

    def __init__(self, policy):
        self.sizes, self.time_step = policy.sizes, policy.time_step
        self.seen: list[np.ndarray] = []

    def __call__(self, obs):
        self.seen.append(obs)
        return np.zeros(2, dtype=np.float32)


@pytest.mark.parametrize("lookahead", [1.0, 3.0])
def test_the_local_goal_sits_lookahead_metres_along_the_plan(lookahead, tiny_policy):
    from ros_jackal_ext.envs.observation import GOAL_SCALE, NUM_BEAMS

    path = load_paths("race").paths[0]
    one_step = ScoreConfig(reference_time_s=0.1, max_time_s=0.2)
    env, tap = make_eval_env(SimBackend(), one_step)
    driver = _Seen(load_policy(tiny_policy))
    try:  # the driver is shown the first observation
        run_path(env, tap, NavigationStack(driver, env.config, PlannerConfig(lookahead=lookahead)),
                 path, 0, one_step, seed=0, success_radius=0.5)
    finally:
        env.close()
    obs = driver.seen[0]
    final = float(np.hypot(path.goal[0] - path.start[0], path.goal[1] - path.start[1]))
    local = float(np.hypot(*(obs[NUM_BEAMS:NUM_BEAMS + 2] + 1.0) * GOAL_SCALE))
    assert final > lookahead + 1.0  # so the local goal is not simply the final goal
    assert lookahead <= local < lookahead + 0.15  # the first plan point past the lookahead


def test_lookahead_needs_the_planner_and_a_valid_distance(tiny_policy, tmp_path):
    from ros_jackal_ext.errors import ConfigError

    paths = tmp_path / "paths.yaml"
    paths.write_text(PATHS)
    with pytest.raises(ConfigError, match="--lookahead: expected --planner global"):
        evaluate(EvalSettings(tiny_policy, paths, tmp_path / "a", lookahead=2.0))
    with pytest.raises(ConfigError, match="lookahead"):
        evaluate(EvalSettings(tiny_policy, paths, tmp_path / "b", planner="global",
                              lookahead=-1.0))
    assert not (tmp_path / "a").exists()
    assert not (tmp_path / "b").exists()


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_evaluate_hands_a_standing_policy_to_the_recovery(tmp_path, still_policy):
    import json

    still = still_policy
    paths = tmp_path / "paths.yaml"
    paths.write_text(PATHS)
    alone = evaluate(EvalSettings(still, paths, tmp_path / "none"))
    rescued = evaluate(EvalSettings(still, paths, tmp_path / "rec", planner="recovery"))
    assert all(r.metrics.distance < 1e-6 for r in alone)
    assert all(r.metrics.distance > 1.0 for r in rescued)
    assert any(r.metrics.reached for r in rescued)
    meta = json.loads((tmp_path / "rec" / "meta.json").read_text())
    assert (meta["planner"], meta["label"], meta["lookahead"]) == ("recovery", "with recovery",
                                                                  1.0)


@pytest.mark.parametrize("perturb", [(), ("realistic",)])
def test_jobs_2_writes_what_jobs_1_writes(tmp_path, tiny_policy, perturb):
    """evaluate --jobs 2: the same records and result files, the perturbed runs included."""
    paths = tmp_path / "paths.yaml"
    paths.write_text(PATHS)
    records = {}
    for jobs in (1, 2):
        records[jobs] = evaluate(EvalSettings(tiny_policy, paths, tmp_path / f"j{jobs}", runs=2,
                                              seed=3, perturb=perturb, jobs=jobs))
    assert [(r.path.name, r.run) for r in records[2]] == [("a", 0), ("a", 1), ("b", 0), ("b", 1)]
    for name in ("results.csv", "results.md", "meta.json"):
        assert (tmp_path / "j2" / name).read_bytes() == (tmp_path / "j1" / name).read_bytes()


def test_jobs_must_be_one_with_bags_and_at_least_one(tmp_path, tiny_policy):
    from ros_jackal_ext.errors import ConfigError

    paths = tmp_path / "paths.yaml"
    paths.write_text(PATHS)
    with pytest.raises(ConfigError, match=r"^evaluate: --jobs: expected 1 with --record-bags"):
        evaluate(EvalSettings(tiny_policy, paths, tmp_path / "a", record_bags=tmp_path / "bags",
                              jobs=2))
    with pytest.raises(ConfigError, match=r"^evaluate: --jobs: expected an integer >= 1, got 0"):
        evaluate(EvalSettings(tiny_policy, paths, tmp_path / "a", jobs=0))
    assert not (tmp_path / "a").exists()
