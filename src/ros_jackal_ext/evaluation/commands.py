"""CLI subcommands of the evaluation area: score, evaluate, compare and analyze.

Heavy imports (torch, matplotlib, rosbags) happen inside each command so ``--help`` stays fast.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ros_jackal_ext.errors import ConfigError

__all__ = ["add_parser"]


def add_parser(subparsers: Any) -> None:
    """Register the evaluation subcommands."""
    p = subparsers.add_parser("score", help="navigation score of one run (thesis eqs. 4.3-4.7)")
    p.add_argument("--preset", default="thesis", help="thesis | movebase (default: thesis)")
    p.add_argument("--distance", type=float, required=True, help="distance travelled (m)")
    p.add_argument("--time", type=float, required=True, help="navigation time (s)")
    p.add_argument("--collisions", type=int, required=True, help="collision count")
    p.add_argument("--optimal", type=float, required=True, help="optimal distance (m)")
    p.add_argument("--reached", default="yes", help="goal reached: yes | no (default: yes)")
    p.set_defaults(func=_score)

    p = subparsers.add_parser("evaluate", help="run a policy on test paths, write tables + figures")
    p.add_argument("--model", required=True, help="policy file (safetensors, save_policy)")
    p.add_argument("--paths", required=True, help="path file, e.g. configs/paths/race.yaml")
    p.add_argument("--planner", default="none", choices=("none", "global"),
                   help="global: mapless grid planner feeds a 1 m local goal (Experiment 2)")
    p.add_argument("--lookahead", type=float, default=None, metavar="M",
                   help="with --planner global: local goal distance along the plan (default 1 m)")
    p.add_argument("--preset", default="thesis", help="score preset: thesis | movebase")
    p.add_argument("--runs", type=int, default=1, help="runs per path (default 1)")
    p.add_argument("--seed", type=int, default=0, help="seed of run 0 (run k: seed + k)")
    p.add_argument("--record-bags", type=Path, default=None, help="write one ROS 1 bag per run")
    p.add_argument("--backend", default="sim", choices=("sim", "ros"),
                   help="sim: in-process (default); ros: through a running sim node/Gazebo")
    p.add_argument("--label", default="", help="name of this result set in compare")
    p.add_argument("--perturb", nargs="+", default=[], metavar="PRESET|KEY=VALUE",
                   help="sim-to-real imperfections: a preset (none, mild, realistic, harsh) "
                   "and/or KEY=VALUE over its dotted keys, e.g. lidar.dropout=0.05 "
                   "actuation.latency=0,2 (a range)")
    p.add_argument("--out", type=Path, required=True, help="result directory")
    p.set_defaults(func=_evaluate)

    p = subparsers.add_parser("compare", help="side-by-side tables and figure of result dirs")
    p.add_argument("dirs", nargs="+", type=Path, help="result directories (evaluate/analyze)")
    p.add_argument("--labels", nargs="+", default=None, help="one label per directory")
    p.add_argument("--out", type=Path, default=None, help="where to write (default: first dir)")
    p.set_defaults(func=_compare)

    p = subparsers.add_parser("analyze", help="recompute metrics from ROS 1 bags")
    p.add_argument("bags", nargs="+", type=Path, help="bag files")
    p.add_argument("--out", type=Path, required=True, help="result directory")
    p.add_argument("--paths", type=Path, default=None,
                   help="path file the bags ran (bags named <path>-run<k>.bag)")
    p.add_argument("--world", default=None, help="world of bags not in --paths")
    p.add_argument("--goal", type=float, nargs=2, default=None, metavar=("X", "Y"),
                   help="goal (odom frame, m) for bags without a goal topic")
    p.add_argument("--preset", default="thesis", help="score preset: thesis | movebase")
    p.add_argument("--success-radius", type=float, default=0.5, help="arrival distance (m)")
    p.set_defaults(func=_analyze)


def _yes_no(value: str, field: str) -> bool:
    answers = {"yes": True, "y": True, "true": True, "1": True,
               "no": False, "n": False, "false": False, "0": False}
    try:
        return answers[value.strip().lower()]
    except KeyError as err:
        msg = f"expected yes or no, got {value!r}"
        raise ConfigError(msg, where="score", field=field) from err


def _score(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.score import navigation_score, preset

    cfg = preset(args.preset)
    b = navigation_score(distance=args.distance, time_s=args.time, collisions=args.collisions,
                         optimal_distance=args.optimal, reached=_yes_no(args.reached, "--reached"),
                         config=cfg)
    print(f"score: {b.score:.2f}")
    print(f"  preset {args.preset}: distance penalty past {cfg.distance_threshold:g}x optimal, "
          f"max {cfg.max_distance:g}x; time {cfg.reference_time_s:g} s ref, "
          f"{cfg.max_time_s:g} s max")
    print(f"  distance penalty P_d: {b.distance_penalty:.2f}")
    print(f"  time penalty P_t:     {b.time_penalty:.2f}")
    print(f"  collision penalty P_c: {b.collision_penalty:.2f}")
    print(f"  failure: {b.failure or 'none'}")
    return 0


def _evaluate(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.evaluate import EvalSettings, evaluate

    if args.runs < 1:
        msg = f"expected an integer >= 1, got {args.runs}"
        raise ConfigError(msg, where="evaluate", field="--runs")
    records = evaluate(EvalSettings(args.model, args.paths, args.out, args.planner, args.preset,
                                    args.runs, args.seed, args.record_bags, args.backend,
                                    args.label, args.lookahead, tuple(args.perturb)))
    print(f"{len(records)} runs -> {args.out}/results.csv, results.md, <path>.png")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.compare import compare

    out = compare(args.dirs, args.labels, args.out)
    print(f"-> {out}/compare.md, {out}/compare.png")
    return 0


def _analyze(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.evaluate import analyze_bags

    rows = analyze_bags(args.bags, args.out, paths_file=args.paths, preset_name=args.preset,
                        world=args.world, goal=tuple(args.goal) if args.goal else None,
                        success_radius=args.success_radius)
    print(f"{len(rows)} bags -> {args.out}/results.csv, results.md, <path>.png")
    return 0
