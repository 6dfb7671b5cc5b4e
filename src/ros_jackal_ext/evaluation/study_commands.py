"""CLI of the study tooling: ``model {card,check,list}`` (shipped models) and ``paths sample``.

Registered from cli.py's COMMAND_MODULES; heavy imports happen inside each command.
"""

from __future__ import annotations

import argparse
import shlex
import textwrap
from pathlib import Path
from typing import Any

from ros_jackal_ext.errors import ConfigError

__all__ = ["add_parser"]


def add_parser(subparsers: Any) -> None:
    """Register ``model`` and ``paths`` with their actions."""
    model = subparsers.add_parser("model", help="shipped models in models/ and their cards")
    sub = model.add_subparsers(dest="model_command", required=True, metavar="ACTION")
    card = sub.add_parser("card", help="copy a run's actor to models/NAME.safetensors, "
                                       "evaluate it and write models/NAME.yaml")
    card.add_argument("--run-logdir", type=Path, required=True, metavar="LOGDIR",
                      help="the run's logdir (policy.safetensors, progress.json, checkpoints/)")
    card.add_argument("--config", type=Path, required=True, help="the run's config YAML")
    card.add_argument("--name", required=True, help="model name (no '/', no suffix)")
    card.add_argument("--paths", type=Path, required=True,
                      help="test set the card's evaluation summary uses (path file)")
    card.add_argument("--dtype", default="fp16", choices=("fp32", "fp16", "bf16"),
                      help="storage dtype; kept only if the evaluation is unchanged "
                           "(default fp16)")
    card.add_argument("--preset", default="thesis", help="score preset (default thesis)")
    card.add_argument("--planner", default="none", choices=("none", "global"))
    card.add_argument("--seed", type=int, default=None, help="training seed (default: td3.seed)")
    card.add_argument("--commit", default=None,
                      help="commit of the code that trained it (default: git HEAD)")
    card.add_argument("--description", default="", help="one line for the card")
    card.add_argument("--force", action="store_true", help="replace an existing model")
    card.set_defaults(func=_card)
    check = sub.add_parser("check", help="re-evaluate shipped models against their cards")
    check.add_argument("names", nargs="*", help="model names (default: every card in models/)")
    check.set_defaults(func=_check)
    listing = sub.add_parser("list", help="list shipped models with their card summary")
    listing.set_defaults(func=_list)

    paths = subparsers.add_parser("paths", help="test-path files (configs/paths/*.yaml)")
    sub = paths.add_subparsers(dest="paths_command", required=True, metavar="ACTION")
    sample = sub.add_parser("sample", help="random start-goal tasks drawn like the training "
                                           "tasks, with optimal distances")
    sample.add_argument("--world", nargs="+", required=True, metavar="W",
                        help="world name(s) or file(s); --count tasks in each")
    sample.add_argument("--count", type=int, required=True, help="tasks per world")
    sample.add_argument("--min", type=float, default=8.0, help="least |start - goal| (m)")
    sample.add_argument("--max", type=float, default=11.0, help="greatest |start - goal| (m)")
    sample.add_argument("--clearance", type=float, default=1.7,
                        help="start and goal distance to every obstacle surface (m; the env's "
                             "task_clearance)")
    sample.add_argument("--seed", type=int, default=0, help="sampling seed")
    sample.add_argument("--inside-hull", action="store_true",
                        help="keep start and goal inside the obstacles' convex hull (for worlds "
                             "that are not enclosed, e.g. race)")
    sample.add_argument("--prefix", default="", help="prefix of every task name")
    sample.add_argument("--description", default="", help="the file's description")
    sample.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.yaml")
    sample.set_defaults(func=_sample)


def _card(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.model_card import ShipSettings, ship_model

    card, path = ship_model(ShipSettings(
        args.run_logdir, args.config, args.name, args.paths, args.dtype, args.preset,
        args.planner, args.seed, args.commit, args.description, force=args.force))
    ev = card.evaluation
    print(f"{path}: {card.dtype}, {ev.successes}/{ev.n_tasks} success "
          f"(95 % CI {ev.success_ci95[0]:.2f}-{ev.success_ci95[1]:.2f}), mean score "
          f"{ev.mean_score:.2f} on {ev.paths}")
    return 0


def _check(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.model_card import (
        card_path,
        check_card,
        evaluate_model,
        load_card,
        summarize,
    )
    from ros_jackal_ext.evaluation.model_card import shipped_cards as cards
    from ros_jackal_ext.paths import package_root

    files = [card_path(n) for n in args.names] if args.names else cards()
    if not files:
        print("no shipped models in models/")
        return 0
    stale = 0
    for file in files:
        card = load_card(file)
        ev = card.evaluation
        rows = evaluate_model(file.with_name(card.weights), package_root() / ev.paths,
                              ev.preset, ev.planner)
        problems = check_card(card, summarize(rows, package_root() / ev.paths, ev.preset,
                                              ev.planner))
        stale += bool(problems)
        print(f"{file.name}: " + ("; ".join(problems) if problems else "current"))
    return 1 if stale else 0


def _list(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.model_card import load_card, shipped_cards

    for file in shipped_cards():
        card = load_card(file)
        ev, tr = card.evaluation, card.training
        print(f"{card.name:16s} {card.dtype}  {tr.config} seed {tr.seed}, {tr.env_steps} steps; "
              f"{ev.paths}: {ev.successes}/{ev.n_tasks}, score {ev.mean_score:.2f}")
    return 0


def _sample(args: argparse.Namespace) -> int:
    from ros_jackal_ext.atomic import atomic_write_text
    from ros_jackal_ext.evaluation.paths import PathSet, format_paths
    from ros_jackal_ext.evaluation.sampling import SampleSpec, sample_paths

    if args.output.suffix not in (".yaml", ".yml"):
        msg = f"expected a .yaml file, got {args.output.name!r}"
        raise ConfigError(msg, where="paths sample", field="--output")
    spec = SampleSpec(args.count, args.min, args.max, args.clearance, args.seed,
                      inside_hull=args.inside_hull)
    paths = sample_paths(args.world, spec, name_prefix=args.prefix)
    paths = PathSet(paths.paths, paths.world, paths.clearance, args.description)
    command = shlex.join(["ros_jackal_ext", "paths", "sample", "--world", *args.world,
                          "--count", str(args.count), "--min", f"{args.min:g}", "--max",
                          f"{args.max:g}", "--clearance", f"{args.clearance:g}", "--seed",
                          str(args.seed), *(["--inside-hull"] if args.inside_hull else []),
                          *(["--prefix", args.prefix] if args.prefix else []),
                          "-o", str(args.output)])
    text = (f"{len(paths.paths)} random tasks ({args.count} per world): {args.min:g}-{args.max:g} "
            f"m apart, start and goal >= {args.clearance:g} m from every obstacle surface "
            "(envs.tasks.RandomTask, the training sampler), kept only if the 0.333 m robot disk "
            "can drive them. optimal_distance: evaluation.optimal, recomputed by the tests.")
    header = "\n".join(["Written by:", *textwrap.wrap(command, 96, subsequent_indent="  "),
                        *textwrap.wrap(text, 96)])
    atomic_write_text(args.output, format_paths(paths, header))
    print(f"{len(paths.paths)} tasks -> {args.output}")
    return 0
