"""CLI subcommands of the evaluation area.

``score``, ``evaluate``, ``compare``, ``analyze``; ``model {card,check,list}`` handles the shipped
models, ``paths {sample,list}`` the test-path files; ``barn`` runs the BARN Challenge protocol
(barn.py), ``dynamic-sets`` writes the dynamic test sets (path_sets.py) and ``robustness`` sweeps
the sim-to-real imperfections (robustness.py). Registered from cli.py's COMMAND_MODULES.

Only light modules are imported at the top; each handler imports the domain module it drives
inside itself, so that ``--help`` and light commands such as ``score`` start without loading
torch, numba, scipy or matplotlib.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import textwrap
from pathlib import Path
from typing import Any

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.cli_help import BACKEND_HELP, FORCE_HELP, MODEL_HELP, SUITES
from ros_jackal_ext.evaluation.result_dir import claim_result_dir
from ros_jackal_ext.paths import package_root, path_set_names, resolve_path_set

__all__ = ["add_parser"]

MAX_SAMPLED_PATHS = 10_000
"""``paths sample --count`` per world: a test set of 1e9 tasks would draw for days first."""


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
    p.add_argument("--model", required=True, help=MODEL_HELP)
    p.add_argument("--paths", required=True, help="path file, e.g. configs/paths/race.yaml")
    p.add_argument("--planner", default="none",
                   help="none (default) | global: mapless grid planner feeds a 1 m local goal "
                        "(Experiment 2) | recovery: DWA on that goal takes over a stuck robot")
    p.add_argument("--lookahead", type=float, default=None, metavar="M",
                   help="with a planner: local goal distance along the plan (default 1 m)")
    p.add_argument("--preset", default="thesis", help="score preset: thesis | movebase")
    p.add_argument("--runs", type=int, default=1, help="runs per path (default 1)")
    p.add_argument("--seed", type=int, default=0, help="seed of run 0 (run k: seed + k)")
    p.add_argument("--record-bags", type=Path, default=None, help="write one ROS 1 bag per run")
    p.add_argument("--backend", default="sim", choices=("sim", "ros"), help=BACKEND_HELP)
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="worker processes the runs are spread over (default 1; the same "
                        "results; sim backend only, no --record-bags)")
    p.add_argument("--label", default="", help="name of this result set in compare")
    p.add_argument("--perturb", nargs="+", default=[], metavar="PRESET|KEY=VALUE",
                   help="sim-to-real imperfections: a preset (none, mild, realistic, harsh) "
                   "and/or KEY=VALUE over its dotted keys, e.g. lidar.dropout=0.05 "
                   "actuation.latency=0,2 (a range)")
    p.add_argument("--out", type=Path, required=True, help="result directory (new or empty)")
    p.add_argument("--force", action="store_true", help=FORCE_HELP)
    p.set_defaults(func=_evaluate)

    p = subparsers.add_parser("compare", help="side-by-side tables and figure of result dirs")
    p.add_argument("dirs", nargs="+", type=Path, help="result directories (evaluate/analyze)")
    p.add_argument("--labels", nargs="+", default=None, help="one label per directory")
    p.add_argument("--out", type=Path, default=None, help="where to write (default: first dir)")
    p.set_defaults(func=_compare)

    p = subparsers.add_parser("analyze", help="recompute metrics from ROS 1 bags")
    p.add_argument("bags", nargs="+", type=Path, help="bag files")
    p.add_argument("--out", type=Path, required=True, help="result directory (new or empty)")
    p.add_argument("--force", action="store_true", help=FORCE_HELP)
    p.add_argument("--paths", type=Path, default=None,
                   help="path file the bags ran (bags named <path>-run<k>.bag)")
    p.add_argument("--world", default=None, help="world of bags not in --paths")
    p.add_argument("--goal", type=float, nargs=2, default=None, metavar=("X", "Y"),
                   help="goal (odom frame, m) for bags without a goal topic")
    p.add_argument("--preset", default=None,
                   help="score preset: thesis | movebase (default: the one the bags were "
                   "recorded under, else thesis)")
    p.add_argument("--success-radius", type=float, default=0.5, help="arrival distance (m)")
    p.set_defaults(func=_analyze)
    _add_model_and_paths_parsers(subparsers)
    _add_barn_parser(subparsers)
    _add_dynamic_sets_parser(subparsers)
    _add_robustness_parser(subparsers)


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


def _missing_input(path: str | Path | None, option: str) -> None:
    """Refuse an input that does not exist before the heavy imports (seconds of torch, numba).

    Only absence is decided here; what the file holds (and a FIFO or a folder in its place) is
    the loader's to check, after the imports.

    Raises:
        ConfigError: a missing file or folder, or an unknown shipped path set name.
    """
    if path is None:
        return
    file = resolve_path_set(path) if option == "--paths" else Path(path)
    if not file.exists():
        msg = "file not found" if option == "--paths" else "no such file or folder"
        raise ConfigError(msg, where=file, field=None if option == "--paths" else option)


def _evaluate(args: argparse.Namespace) -> int:
    if args.runs < 1:
        msg = f"expected an integer >= 1, got {args.runs}"
        raise ConfigError(msg, where="evaluate", field="--runs")
    _missing_input(args.paths, "--paths")
    from ros_jackal_ext.evaluation.evaluate import EvalSettings, evaluate

    claim_result_dir(args.out, force=args.force, command="evaluate")
    records = evaluate(EvalSettings(args.model, args.paths, args.out, args.planner, args.preset,
                                    args.runs, args.seed, args.record_bags, args.backend,
                                    args.label, args.lookahead, tuple(args.perturb),
                                    args.jobs))
    print(f"{len(records)} runs -> {args.out}/results.csv, results.md, <path>.png")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.results import compare

    out = compare(args.dirs, args.labels, args.out)
    print(f"-> {out}/compare.md, {out}/compare.png")
    return 0


def _analyze(args: argparse.Namespace) -> int:
    _missing_input(args.paths, "--paths")
    from ros_jackal_ext.evaluation.evaluate import analyze_bags

    claim_result_dir(args.out, force=args.force, command="analyze")
    rows = analyze_bags(args.bags, args.out, paths_file=args.paths, preset_name=args.preset,
                        world=args.world, goal=tuple(args.goal) if args.goal else None,
                        success_radius=args.success_radius)
    print(f"{len(rows)} bags -> {args.out}/results.csv, results.md, <path>.png")
    return 0


# --- study commands ----------------------------------------------------------------------------

def _add_model_and_paths_parsers(subparsers: Any) -> None:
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
    listing = sub.add_parser("list", help="list the shipped path sets (a bare --paths NAME)")
    listing.set_defaults(func=_list_paths)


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

    cards = [load_card(file) for file in shipped_cards()]
    width = max([len(c.name) for c in cards] + [len("NAME+dwa")])
    for card in cards:
        ev, tr = card.evaluation, card.training
        print(f"{card.name:<{width}}  {card.dtype}  {tr.config} seed {tr.seed}, "
              f"{tr.env_steps} steps; {ev.paths}: {ev.successes}/{ev.n_tasks}, "
              f"score {ev.mean_score:.2f}")
    print(f"{'dwa':<{width}}  the classical DWA local planner (no weights)")
    print(f"{'NAME+dwa':<{width}}  any model above behind the DWA safety shield, e.g. barn+dwa")
    return 0


def _list_paths(args: argparse.Namespace) -> int:
    """``paths list``: one line per shipped set: name, number of paths, description."""
    from ros_jackal_ext.evaluation.path_sets import load_paths

    names = path_set_names()
    width = max(map(len, names), default=0)
    for name in names:
        loaded = load_paths(name)
        print(f"{name:<{width}}  {len(loaded.paths):4d} paths  {loaded.description}")
    return 0


def _sample(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.path_sets import PathSet, SampleSpec, format_paths, sample_paths

    if args.output.suffix not in (".yaml", ".yml"):
        msg = f"expected a .yaml file, got {args.output.name!r}"
        raise ConfigError(msg, where="paths sample", field="--output")
    for option, value, low, high in (("--count", args.count, 1, MAX_SAMPLED_PATHS),
                                     ("--seed", args.seed, 0, None),
                                     ("--clearance", args.clearance, 0.0, None),
                                     ("--min", args.min, 0.0, None),
                                     ("--max", args.max, args.min, None)):
        if value < low or (high is not None and value > high):
            span = f"in [{low:g}, {high:g}]" if high is not None else f">= {low:g}"
            msg = f"expected a value {span}, got {value:g}"
            raise ConfigError(msg, where="paths sample", field=option)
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
            "can drive them. optimal_distance: sim.optimal, recomputed by the tests.")
    header = "\n".join(["Written by:", *textwrap.wrap(command, 96, subsequent_indent="  "),
                        *textwrap.wrap(text, 96)])
    atomic_write_text(args.output, format_paths(paths, header))
    print(f"{len(paths.paths)} tasks -> {args.output}")
    return 0


# --- barn, dynamic-sets, robustness ------------------------------------------------------------

def _add_barn_parser(subparsers: Any) -> None:
    """Register ``barn``."""
    p = subparsers.add_parser(
        "barn", help="the BARN Challenge protocol on its worlds (run.py / report_test.py)")
    p.add_argument("--model", required=True, help=MODEL_HELP)
    p.add_argument("--worlds", type=Path, required=True,
                   help="folder with world_<i>.world and path_files/path_<i>.npy (dynabarn: "
                        "world_<i>.world)")
    p.add_argument("--suite", default="static", choices=SUITES,
                   help="static (default): BARN's worlds 0-299 | dynabarn: DynaBARN's moving "
                        "cylinders (run.py's worlds 300-359 as 0-59; needs --plugins)")
    p.add_argument("--plugins", type=Path, default=None, metavar="DIR",
                   help="dynabarn: folder of the easylibobs_<k>.so plugins the worlds name")
    p.add_argument("--ids", default=None,
                   help="e.g. 0-49,60,70-79 (inclusive ranges; default: every world there)")
    p.add_argument("--runs", type=int, default=1,
                   help="runs per world (default 1; > 1 jitters the start by 0.05 m/rad)")
    p.add_argument("--seed", type=int, default=0, help="seed of the jitter and the env")
    p.add_argument("--planner", default="none",
                   help="none (default) | global: the mapless planner feeds a local goal (as "
                        "evaluate) | recovery: DWA on that goal takes over a stuck robot")
    p.add_argument("--lookahead", type=float, default=None, metavar="M",
                   help="with a planner: local goal distance along the plan (default 1 m)")
    p.add_argument("--record-bags", type=Path, default=None, help="write one ROS 1 bag per run")
    p.add_argument("--resume", action="store_true",
                   help="continue an interrupted sweep in --out (same settings)")
    p.add_argument("--backend", default="sim", choices=("sim", "ros"), help=BACKEND_HELP)
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="worker processes the runs are spread over (default 1; the same "
                        "results; sim backend only)")
    p.add_argument("--label", default="", help="name of this result set in compare")
    p.add_argument("--out", type=Path, required=True, help="result directory")
    p.set_defaults(func=_barn)


def _barn(args: argparse.Namespace) -> int:
    _missing_input(args.worlds, "--worlds")
    _missing_input(args.plugins, "--plugins")
    from ros_jackal_ext.evaluation.barn import BarnSettings, report_line, run_barn

    summary = run_barn(BarnSettings(args.model, args.worlds, args.out, args.ids, args.runs,
                                    args.seed, args.planner, args.record_bags, args.resume,
                                    args.backend, args.label, args.lookahead, args.suite,
                                    args.plugins, args.jobs))
    print(report_line(summary))
    low, high = summary["success_ci95"]
    print(f"success 95 % CI {low:.3f}-{high:.3f} over {summary['runs']} runs -> {args.out}/"
          "summary.json, results.csv, results.md, world_<i>.png")
    return 0


def _add_dynamic_sets_parser(subparsers: Any) -> None:
    """Register ``dynamic-sets``."""
    p = subparsers.add_parser("dynamic-sets", help="write (or --check) the dynamic test sets: "
                              "worlds/dynamic/corridor.world and configs/paths/dynamic_*.yaml")
    p.add_argument("--root", type=Path, default=None,
                   help="repository root to write under (default: this package's)")
    p.add_argument("--check", action="store_true",
                   help="compare the files with the generator instead of writing them")
    p.add_argument("--figure", type=Path, default=None, metavar="PNG",
                   help="also draw the first task of each set with its obstacles' tracks "
                        "(docs/images/dynamic_tracks.png)")
    p.set_defaults(func=_dynamic_sets)


def _dynamic_sets(args: argparse.Namespace) -> int:
    from ros_jackal_ext.evaluation.path_sets import dynamic_set_files
    from ros_jackal_ext.evaluation.plots import plot_tracks

    root = args.root if args.root is not None else package_root()
    stale = []
    for rel, text in dynamic_set_files().items():
        path = root / rel
        if args.check:
            if not path.is_file() or path.read_text(encoding="utf-8") != text:
                stale.append(str(rel))
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(path, text)
        print(f"wrote {path}")
    if stale:
        msg = f"expected the generator's files, got stale ones: {', '.join(stale)}"
        raise ConfigError(msg, where="dynamic-sets --check", field="files")
    if args.figure is not None:
        plot_tracks(args.figure)
        print(f"wrote {args.figure}")
    return 0


def _add_robustness_parser(subparsers: Any) -> None:
    """Register ``robustness``."""
    p = subparsers.add_parser(
        "robustness", help="sweep each sim-to-real imperfection: success and score vs level")
    p.add_argument("--model", action="append", required=True,
                   help=MODEL_HELP + "; repeat for several models")
    p.add_argument("--paths", type=Path, required=True,
                   help="path file, e.g. configs/paths/heldout_worlds.yaml")
    p.add_argument("--levels", nargs="+", default=[], metavar="KEY[=V1,V2,...]",
                   help="parameters to sweep, optionally with their levels (default: every "
                   "parameter at its default levels)")
    p.add_argument("--quick", action="store_true",
                   help="each parameter at its perfect and largest level only")
    p.add_argument("--presets", nargs="*", default=["mild", "realistic", "harsh"],
                   help="presets to run besides the sweep (default: mild realistic harsh; "
                   "none given: no presets)")
    p.add_argument("--runs", type=int, default=1, help="runs per path and cell (default 1)")
    p.add_argument("--seed", type=int, default=0, help="seed of run 0 (run k: seed + k)")
    p.add_argument("--preset", default="thesis", help="score preset: thesis | movebase")
    p.add_argument("--backend", default="sim", choices=("sim", "ros"), help=BACKEND_HELP)
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="worker processes the runs are spread over (default 1; the same "
                        "results; sim backend only)")
    p.add_argument("--out", type=Path, required=True, help="output directory (new or empty)")
    p.add_argument("--force", action="store_true", help=FORCE_HELP)
    p.set_defaults(func=_robustness)


def _robustness(args: argparse.Namespace) -> int:
    _missing_input(args.paths, "--paths")
    from ros_jackal_ext.evaluation.robustness import (
        RobustnessSettings,
        parse_levels,
        robustness,
    )

    claim_result_dir(args.out, force=args.force, command="robustness")
    settings = RobustnessSettings(
        tuple(args.model), args.paths, args.out, parse_levels(args.levels, args.quick),
        tuple(args.presets), args.runs, args.seed, args.preset, args.backend,
        progress=lambda line: print(line, file=sys.stderr, flush=True), jobs=args.jobs)
    table = robustness(settings)
    print(f"{len(table)} cells -> {args.out}/robustness.csv, robustness.md, robustness.png")
    return 0
