"""CLI subcommands of the training area.

``train`` (learner + actors, supervised), ``learner``, ``actor``, ``plot-curves`` and
``difficulty``. Registered from cli.py's COMMAND_MODULES.

Only light modules are imported at the top; each handler imports the domain module it drives
inside itself, so that ``--help`` starts without loading torch, numba or matplotlib and each
command loads only what it drives.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import signal
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.paths import resolve_world

if TYPE_CHECKING:
    from ros_jackal_ext.training.config import RunConfig

__all__ = ["add_parser"]


def add_parser(subparsers: Any) -> None:
    """Register the training subcommands."""
    train = subparsers.add_parser(
        "train", help="train TD3 with a local learner and N actor processes",
        description="Start the learner and N actors on this machine and supervise them.")
    train.add_argument("--config", required=True, type=Path, help="run config YAML")
    train.add_argument("--buffer", type=Path, default=None,
                       help="buffer directory (default runs/<config name>/seed_<N>/buffer)")
    _add_learner_options(train)
    train.set_defaults(func=_train)

    learner = subparsers.add_parser("learner", help="run the learner role only",
                                    description="Consume the buffer directory and train TD3.")
    learner.add_argument("--config", required=True, type=Path, help="run config YAML")
    learner.add_argument("--buffer", required=True, type=Path, help="buffer directory")
    _add_learner_options(learner)
    learner.add_argument("--owner-lock-fd", type=int, default=None,
                         help=argparse.SUPPRESS)  # train's owner lock, inherited (locks.py)
    learner.set_defaults(func=_learner)

    actor = subparsers.add_parser("actor", help="run one rollout actor",
                                  description="Collect episodes into BUFFER/actor_<ID>/.")
    actor.add_argument("--buffer", required=True, type=Path, help="buffer directory")
    actor.add_argument("--id", required=True, type=int, dest="actor_id", help="actor id (>= 0)")
    actor.add_argument("--max-episodes", type=int, default=None,
                       help="stop after this many episodes")
    actor.set_defaults(func=_actor)

    curves = subparsers.add_parser("plot-curves", help="success/collision curves from TB logs",
                                   description="Plot train/Success and train/Collision of runs.")
    curves.add_argument("logdirs", nargs="+", type=Path, metavar="LOGDIR",
                        help="run logdirs, or runs/<config> folders (all their seed_* runs); "
                             "runs of one config are drawn as one mean +- SD band")
    curves.add_argument("-o", "--output", type=Path, default=Path("curves.png"))
    curves.add_argument("--labels", nargs="+", default=None,
                        help="one legend entry per config group (default: config names)")
    curves.add_argument("--x", choices=("steps", "wall", "both"), default="steps",
                        help="x axis: env steps, wall time (train/Wall_time), or both rows")
    curves.add_argument("--threshold", type=float, default=0.9,
                        help="success level to mark and report (default 0.9)")
    curves.set_defaults(func=_plot_curves)
    _add_difficulty_parser(subparsers)


def _add_learner_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--actors", type=int, default=None,
                        help="actors: the processes train starts, and the ones a lockstep "
                             "learner waits for (default: the config's actors.num_actors)")
    parser.add_argument("--logdir", type=Path, default=None,
                        help="TensorBoard + checkpoint directory "
                             "(default runs/<config name>/seed_<N>/logs)")
    parser.add_argument("--seed", type=int, default=None,
                        help="set env.seed and td3.seed (default: the config's td3.seed); "
                             "each seed gets its own default run folder")
    parser.add_argument("--max-steps", type=int, default=None,
                        help="override training.max_steps")
    parser.add_argument("--learner-threads", type=int, default=None, metavar="N",
                        help="override training.torch_threads: use 1 when other jobs share "
                             "the cores (2 threads on 2 busy cores wait at every GEMM)")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--resume", action="store_true",
                       help="continue the run in --buffer/--logdir from its latest checkpoint")
    group.add_argument("--init-from", type=Path, default=None, metavar="CKPT",
                       help="fine-tune from a checkpoint directory or an actor file")


def _default_dir(config: Path, given: Path | None, leaf: str, seed: int) -> Path:
    """``runs/<config name>/seed_<N>/<leaf>`` unless given: seeds never overwrite each other."""
    return given if given is not None else Path("runs") / config.stem / f"seed_{seed}" / leaf


class _StopFlag:
    """SIGINT/SIGTERM set a flag that the learner and actor loops poll (clean stop)."""

    def __init__(self) -> None:
        self.stop = False
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self._set)

    def _set(self, signum: int, frame: Any) -> None:
        self.stop = True

    def __call__(self) -> bool:
        return self.stop


def _setup_logging() -> None:
    logging.basicConfig(level=logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(name)s %(levelname)s: %(message)s")


def _learner(args: argparse.Namespace) -> int:
    from ros_jackal_ext.training.buffer_dir import storage_errors
    from ros_jackal_ext.training.config import check_run, load_run_config
    from ros_jackal_ext.training.learner import Learner
    from ros_jackal_ext.training.locks import adopt_owner, take_owner

    _setup_logging()
    config = load_run_config(args.config).with_overrides(max_steps=args.max_steps,
                                                         num_actors=args.actors, seed=args.seed,
                                                         learner_threads=args.learner_threads)
    check_run(config, where=args.config)
    logdir = _default_dir(args.config, args.logdir, "logs", config.seed)
    flag = _StopFlag()
    with storage_errors(args.buffer):  # ENOSPC/EROFS: one line that says what to do
        lock = (take_owner(args.buffer, "learner") if args.owner_lock_fd is None
                else adopt_owner(args.buffer, args.owner_lock_fd))
        with lock:  # before anything in the buffer is read or written
            learner = Learner(config, args.buffer, logdir, resume=args.resume,
                              init_from=args.init_from, should_stop=flag)
            finished = learner.run()
    print(f"learner: {'finished' if finished else 'stopped'} at {learner.env_steps} env steps, "
          f"{learner.td3.num_updates} updates; logdir {logdir}")
    return 0


def _actor(args: argparse.Namespace) -> int:
    from ros_jackal_ext.training.actor import exit_when_orphaned, run_actor
    from ros_jackal_ext.training.buffer_dir import storage_errors

    _setup_logging()
    flag = _StopFlag()
    exit_when_orphaned(args.buffer, args.actor_id)
    try:
        with storage_errors(args.buffer):
            report = run_actor(args.buffer, args.actor_id, max_episodes=args.max_episodes,
                               should_stop=flag)
    except KeyboardInterrupt:  # stopped while waiting for the learner's config
        return 130
    print(f"actor {args.actor_id}: {report.episodes} episodes, {report.steps} steps "
          f"(episodes {report.first_seq}..{report.next_seq - 1})")
    return 130 if flag.stop else 0


def _train(args: argparse.Namespace) -> int:
    from ros_jackal_ext.training.buffer_dir import storage_errors
    from ros_jackal_ext.training.config import check_run, load_run_config
    from ros_jackal_ext.training.locks import take_owner

    config = load_run_config(args.config).with_overrides(max_steps=args.max_steps,
                                                         num_actors=args.actors, seed=args.seed,
                                                         learner_threads=args.learner_threads)
    check_run(config, where=args.config)  # a bad world would crash-loop every actor
    buffer = _default_dir(args.config, args.buffer, "buffer", config.seed)
    logdir = _default_dir(args.config, args.logdir, "logs", config.seed)
    with storage_errors(buffer):
        owner = take_owner(buffer, "train")  # a second train on this buffer stops here
    with owner:
        return _supervise(args, config, buffer, logdir, owner.fd)


def _supervise(args: argparse.Namespace, config: RunConfig, buffer: Path, logdir: Path,
               owner_fd: int) -> int:
    """``train`` once it owns ``buffer``: start and watch the learner (sharing the lock)."""
    from tqdm import tqdm

    from ros_jackal_ext.training.buffer_dir import BufferDir
    from ros_jackal_ext.training.supervisor import Supervisor

    if args.resume:  # the last finish's stop.json would make the new actors exit at once
        BufferDir(buffer).clear_stop()
    existing = None if args.resume else BufferDir(buffer).run_id()
    if existing is not None and not args.resume:  # fail before any process starts
        msg = (f"expected an empty buffer directory, got run {existing}; pass --resume to "
               "continue it, or --buffer/--logdir for a new run")
        raise ConfigError(msg, where=buffer, field="--buffer")
    learner_args = ["--config", str(args.config), "--buffer", str(buffer), "--logdir", str(logdir),
                    "--owner-lock-fd", str(owner_fd)]
    if args.max_steps is not None:
        learner_args += ["--max-steps", str(args.max_steps)]
    if args.actors is not None:
        learner_args += ["--actors", str(args.actors)]
    if args.seed is not None:
        learner_args += ["--seed", str(args.seed)]
    if args.learner_threads is not None:
        learner_args += ["--learner-threads", str(args.learner_threads)]
    if args.resume:
        learner_args.append("--resume")
    if args.init_from is not None:
        learner_args += ["--init-from", str(args.init_from)]
    num_actors = config.actors.num_actors
    total = config.training.max_steps
    print(f"train: {num_actors} actors, buffer {buffer}, logdir {logdir} "
          f"(tensorboard --logdir {logdir})", file=sys.stderr)
    started = time.time()
    with tqdm(total=total, unit="step", unit_scale=True, dynamic_ncols=True,
              desc="train") as bar:
        seen: list[int] = []

        def show(progress: dict[str, Any] | None) -> None:
            # an earlier learner's progress.json (a resumed run's) is not this run's progress
            if progress is None or float(progress.get("started", 0.0)) < started - 1.0:
                return
            steps = min(int(progress["env_steps"]), total)
            if not seen:  # a resumed run starts at its checkpoint: rate and ETA from here on
                seen.append(steps)
                bar.reset(total=total)
                bar.initial = bar.n = bar.last_print_n = steps
                _announce(progress, bar.write)
            bar.update(steps - bar.n)
            bar.set_postfix_str(f"success {progress['success']:.2f} collision "
                                f"{progress['collision']:.2f} episodes {progress['episodes']} "
                                f"updates {progress['updates']} [{progress['phase']}]",
                                refresh=False)

        status = Supervisor(learner_args, buffer, logdir, num_actors,
                            learner_fds=(owner_fd,)).run(progress=show)
    _print_thresholds(logdir)
    return status


def _announce(progress: dict[str, Any], write: Callable[[str], None]) -> None:
    """The learner's first words, on the screen rather than only in its log."""
    from ros_jackal_ext.rl_algos.precision import Precision

    with contextlib.suppress(KeyError, TypeError, ValueError):  # an older learner's file
        write(f"train: {Precision.from_dict(progress['precision']).line()}")
    resumed = progress.get("resumed_from")
    if isinstance(resumed, dict):
        write(f"train: resumed from {resumed.get('checkpoint')} at {resumed.get('env_steps')} "
              "env steps")


def _print_thresholds(logdir: Path) -> None:
    """The last lines of ``train``: when the success window first crossed each level."""
    from ros_jackal_ext.training.learner import progress_path

    try:
        thresholds = json.loads(progress_path(logdir).read_text())["thresholds"]
    except (OSError, ValueError, KeyError, TypeError):
        return  # no progress file (the learner never started): the supervisor said why
    for level, reached in thresholds.items():
        text = (f"{reached['env_steps']} env steps, {reached['wall_s'] / 60:.1f} min"
                if reached else "not reached")
        print(f"train: success >= {float(level):.0%}: {text}", file=sys.stderr)


def _plot_curves(args: argparse.Namespace) -> int:
    from ros_jackal_ext.training.curves import group_runs, plot_curves, threshold_rows

    axes = ("steps", "wall") if args.x == "both" else (args.x,)
    out = plot_curves(args.logdirs, args.output, args.labels, threshold=args.threshold,
                      axes=axes)
    rows = threshold_rows(group_runs(args.logdirs, args.labels))
    if rows:
        print("| config | success | env steps | wall time (min) |\n|---|---|---|---|")
        for row in rows:
            print(f"| {row['config']} | {row['success']} | {row['steps']} | {row['min']} |")
    print(f"wrote {out}")
    return 0


def _add_difficulty_parser(subparsers: Any) -> None:
    """Register ``difficulty``."""
    p = subparsers.add_parser("difficulty", help="detour of each world's randomized tasks, "
                                                 "optionally against training success")
    p.add_argument("worlds", nargs="*", help="worlds (default: the --config's env.worlds)")
    p.add_argument("--config", type=Path, default=None,
                   help="run config whose env.kwargs define the task (default: env defaults)")
    p.add_argument("--tasks", type=int, default=200, help="tasks sampled per world (default 200)")
    p.add_argument("--seed", type=int, default=0, help="sampling seed (default 0)")
    p.add_argument("--logdir", type=Path, default=None,
                   help="training log: add each world's success (mean of its last 5 logs)")
    p.add_argument("-o", "--output", type=Path, default=None,
                   help="PNG of success against detour (needs --logdir)")
    p.set_defaults(func=_difficulty)


def _difficulty(args: argparse.Namespace) -> int:
    from ros_jackal_ext.envs.env_config import env_config
    from ros_jackal_ext.sim.sdf import load_world
    from ros_jackal_ext.training.config import load_run_config
    from ros_jackal_ext.training.curves import load_scalars
    from ros_jackal_ext.training.difficulty import plot_difficulty, world_difficulty
    from ros_jackal_ext.training.tensorboard import world_tag

    if args.tasks < 1:
        msg = f"expected an integer >= 1, got {args.tasks}"
        raise ConfigError(msg, where="difficulty", field="--tasks")
    if args.output is not None and args.logdir is None:
        msg = "expected --logdir with --output (the figure plots training success)"
        raise ConfigError(msg, where="difficulty", field="--output")
    run = load_run_config(args.config) if args.config else None
    worlds = list(args.worlds) or (list(run.env.worlds) if run else [])
    if not worlds:
        msg = "expected WORLD arguments or a --config with env.worlds, got neither"
        raise ConfigError(msg, where="difficulty", field="worlds")
    kwargs = {k: v for k, v in (run.env.kwargs if run else {}).items() if k.startswith("task_")}
    config = env_config(kwargs, where=str(args.config or "difficulty"))
    tags = {name: f"{world_tag(name)}/Success" for name in worlds}
    logged = load_scalars(args.logdir, list(tags.values())) if args.logdir else {}
    rows, success = [], {}
    print(f"{'world':<16}{'detour mean':>12}{'detour p90':>12}{'blocked':>9}{'clutter':>9}"
          + (f"{'success':>9}" if args.logdir else ""))
    for name in worlds:
        world = load_world(resolve_world(name))
        row = world_difficulty(world, config, args.tasks, args.seed)
        rows.append(row)
        line = (f"{row.world:<16}{row.detour_mean:>12.3f}{row.detour_p90:>12.3f}"
                f"{row.blocked:>9.2f}{row.clutter:>9.3f}")
        if args.logdir:
            success[row.world] = float(logged[tags[name]][1][-5:].mean())
            line += f"{success[row.world]:>9.2f}"
        print(line)
    if args.output is not None:
        print(f"-> {plot_difficulty(rows, success, args.output)}")
    return 0
