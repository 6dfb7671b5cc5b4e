"""``ros_jackal_ext model card``: copy a run's actor into models/, check, evaluate, write a card.

Smaller weights (fp16 / bf16) are accepted only if they change nothing a reader sees: the stored
actor's actions on seeded random observations must stay within :data:`ACTION_TOLERANCE` of the
fp32 actor's, and evaluating both on the card's test set must give the same success, score and
collisions on every task. Otherwise the command removes the file and says so.
"""

from __future__ import annotations

import csv
import json
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ros_jackal_ext.atomic import atomic_write_bytes, atomic_write_text
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.model_card import (
    EvaluationSummary,
    ModelCard,
    card_path,
    file_sha256,
    format_card,
    summarize,
    training_facts,
)
from ros_jackal_ext.paths import MODEL_SUFFIX, is_model_name, models_dir

__all__ = ["ACTION_TOLERANCE", "ShipSettings", "cast_policy_file", "evaluate_model",
           "max_action_error", "result_differences", "ship_model"]

ACTION_TOLERANCE = {"fp32": 0.0, "fp16": 5e-3, "bf16": 3e-2}
"""Largest |pi_stored(s) - pi_fp32(s)| allowed (normalised action units, [-1, 1]): fp16 keeps
11 significant bits, bf16 8; the eval-equality check decides in the end."""
COMPARED = ("success", "score", "collisions")
"""Result columns that must not change when the weights are cast (what cards and tables show)."""
CHECK_OBSERVATIONS = 1024


@dataclass(frozen=True)
class ShipSettings:
    """What ``model card`` was asked for."""

    logdir: Path
    config: Path
    name: str
    paths: Path
    dtype: str = "fp16"
    preset: str = "thesis"
    planner: str = "none"
    seed: int | None = None
    commit: str | None = None
    description: str = ""
    out_dir: Path | None = None
    """Where models go (default: the package's models/)."""
    force: bool = False
    """Overwrite an existing model of that name."""


def cast_policy_file(source: Path, target: Path, dtype: str) -> None:
    """Copy an actor file with its floating-point tensors stored as ``dtype`` (metadata kept)."""
    import safetensors
    import safetensors.torch
    import torch

    torch_dtype = {"fp32": torch.float32, "fp16": torch.float16, "bf16": torch.bfloat16}[dtype]
    with safetensors.safe_open(str(source), framework="pt") as handle:
        metadata = handle.metadata()
        tensors = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    cast = {k: v.to(torch_dtype).contiguous() if v.is_floating_point() else v
            for k, v in tensors.items()}
    atomic_write_bytes(target, safetensors.torch.save(cast, metadata=metadata))


def max_action_error(reference: Path, stored: Path, seed: int = 0) -> float:
    """Largest normalised-action difference of two actor files on seeded random observations."""
    from ros_jackal_ext.rl_algos.serialize import load_policy

    a, b = load_policy(reference), load_policy(stored)
    rng = np.random.default_rng(seed)
    obs = rng.uniform(-1.0, 1.0, size=(CHECK_OBSERVATIONS, a.sizes.stack_frame,
                                       a.sizes.obs_dim)).astype(np.float32)
    return float(np.abs(a.normalized(obs) - b.normalized(obs)).max())


def evaluate_model(model: Path, paths: Path, preset: str, planner: str,
                   out: Path | None = None) -> list[dict[str, str]]:
    """``evaluate`` one run per task; returns results.csv's rows (``out``: keep the directory)."""
    from ros_jackal_ext.evaluation.evaluate import EvalSettings, evaluate

    with tempfile.TemporaryDirectory(prefix="model_card_") as tmp:
        target = out or Path(tmp)
        evaluate(EvalSettings(model, paths, target, planner=planner, preset=preset,
                              label=model.stem))
        with (target / "results.csv").open(newline="", encoding="utf-8") as handle:
            return list(csv.DictReader(handle))


def result_differences(reference: Sequence[dict[str, str]],
                       stored: Sequence[dict[str, str]]) -> list[str]:
    """Tasks whose success, score or collisions differ between two result sets."""
    if [r["path"] for r in reference] != [r["path"] for r in stored]:
        return ["the two evaluations ran different tasks"]
    return [f"{a['path']}: {key} {a[key]} (fp32) vs {b[key]}"
            for a, b in zip(reference, stored, strict=True) for key in COMPARED
            if a[key] != b[key]]


def ship_model(settings: ShipSettings) -> tuple[ModelCard, Path]:
    """Write ``models/<name>.safetensors`` and ``models/<name>.yaml``; returns the card and path.

    Raises:
        ConfigError: a bad name or dtype, a missing actor or progress file, an existing model
            without ``force``, or a cast that changes actions or evaluation results.
    """
    name, dtype = settings.name, settings.dtype
    if not is_model_name(name):
        msg = f"expected a bare name (no '/', no suffix), got {name!r}"
        raise ConfigError(msg, where="model card", field="--name")
    if dtype not in ACTION_TOLERANCE:
        msg = f"expected one of {sorted(ACTION_TOLERANCE)}, got {dtype!r}"
        raise ConfigError(msg, where="model card", field="--dtype")
    source = settings.logdir / "policy.safetensors"
    if not source.is_file():
        msg = "expected the run's deployable actor (the learner writes it), got no file"
        raise ConfigError(msg, where=source, field="--run-logdir")
    facts = training_facts(settings.logdir, settings.config, seed=settings.seed,
                           commit=settings.commit)
    folder = settings.out_dir or models_dir()
    folder.mkdir(parents=True, exist_ok=True)
    weights, card_file = folder / f"{name}{MODEL_SUFFIX}", card_path(name, folder)
    if not settings.force and (weights.exists() or card_file.exists()):
        msg = "refusing to overwrite a shipped model; pass --force to replace it"
        raise ConfigError(msg, where=weights, field="--name")
    cast_policy_file(source, weights, dtype)
    try:
        error = max_action_error(source, weights)
        if error > ACTION_TOLERANCE[dtype]:
            msg = (f"expected actions within {ACTION_TOLERANCE[dtype]:g} of fp32, got {error:.3g};"
                   " use --dtype fp32")
            raise ConfigError(msg, where=weights, field="--dtype")
        rows = evaluate_model(weights, settings.paths, settings.preset, settings.planner)
        if dtype != "fp32":
            changed = result_differences(evaluate_model(source, settings.paths, settings.preset,
                                                        settings.planner), rows)
            if changed:
                msg = (f"expected the {dtype} weights to give the fp32 results, got "
                       f"{len(changed)} differences ({'; '.join(changed[:3])}); use --dtype fp32")
                raise ConfigError(msg, where=weights, field="--dtype")
    except BaseException:
        weights.unlink(missing_ok=True)  # never leave weights without a card
        raise
    summary: EvaluationSummary = summarize(rows, settings.paths, settings.preset,
                                           settings.planner)
    card = ModelCard(name=name, weights=weights.name, dtype=dtype, sha256=file_sha256(weights),
                     training=facts, evaluation=summary, description=settings.description,
                     cast_max_action_error=float(f"{error:.3g}"))
    header = (f"Model card of {weights.name}, written by `ros_jackal_ext model card` from "
              f"{json.dumps(str(settings.logdir))}.\nThe card test "
              "(test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.")
    atomic_write_text(card_file, format_card(card, header))
    return card, card_file
