"""Where the package's data lives: worlds/, configs/ and models/, under one root.

The root is ``ROS_JACKAL_EXT_ROOT`` if set, else the installed package's ``_data/`` (a wheel
carries the trees there, setup.py's ``build_py``; present only in a built install, so it always
matches the code beside it), else the directory holding ``package.xml`` above this file
(editable and catkin devel installs: the checkout), else rospkg's (an installed catkin package).
World names resolve against ``worlds/``; anything else is treated as a path. Bare names (no
``/``, no suffix) mean shipped files: ``extended`` is ``models/extended.safetensors`` (an actor,
with its model card ``models/extended.yaml``) and ``race_thesis`` as a path set is
``configs/paths/race_thesis.yaml``.
"""

from __future__ import annotations

import functools
import os
import re
from importlib import resources
from pathlib import Path

from ros_jackal_ext.errors import ConfigError, WorldError

__all__ = ["MODEL_SUFFIX", "PATH_SET_SUFFIX", "configs_dir", "is_model_name", "model_names",
           "models_dir", "package_root", "path_set_names", "path_sets_dir", "resolve_model",
           "resolve_path_set", "resolve_world", "world_names", "worlds_dir"]

MODEL_SUFFIX = ".safetensors"
PATH_SET_SUFFIX = ".yaml"


@functools.cache
def package_root() -> Path:
    """The data root: the directory with worlds/, configs/ and models/ (order: module docstring).

    In a checkout it is the catkin package root (package.xml, launch/ beside the trees).
    """
    env = os.environ.get("ROS_JACKAL_EXT_ROOT")
    if env:
        return Path(env).resolve()
    installed = resources.files("ros_jackal_ext") / "_data"
    if isinstance(installed, Path) and (installed / "worlds").is_dir():
        return installed
    for parent in Path(__file__).resolve().parents:
        if (parent / "package.xml").is_file() and (parent / "worlds").is_dir():
            return parent
    try:
        import rospkg  # deferred: ROS only (an installed, non-editable catkin package)

        return Path(rospkg.RosPack().get_path("ros_jackal_ext"))
    except Exception as err:  # rospkg missing or package not on ROS_PACKAGE_PATH
        msg = "cannot locate the package root; set ROS_JACKAL_EXT_ROOT"
        raise WorldError(msg, where="ros_jackal_ext") from err


def worlds_dir() -> Path:
    """The directory world names resolve against."""
    return package_root() / "worlds"


def configs_dir() -> Path:
    """The directory of the shipped YAML configs."""
    return package_root() / "configs"


def world_names() -> list[str]:
    """Names of the worlds shipped in worlds/ (without .world), sorted naturally."""
    names = [p.relative_to(worlds_dir()).with_suffix("").as_posix()
             for p in worlds_dir().rglob("*.world")]
    return sorted(names, key=_natural_key)


def resolve_world(world: str | Path) -> Path:
    """Turn ``world_3``, ``world_3.world``, ``barn/train_0`` or a path into an existing file.

    Raises:
        WorldError: nothing by that name or path exists (the message lists what does).
    """
    candidate = Path(world)
    if candidate.is_file():
        return candidate.resolve()
    name = str(world)
    for option in (worlds_dir() / name, worlds_dir() / f"{name}.world"):
        if option.is_file():
            return option
    known = ", ".join(world_names()[:8])
    msg = f"no such world file or name in {worlds_dir()} (known: {known}, ...)"
    raise WorldError(msg, where=str(world))


def models_dir() -> Path:
    """The directory of the shipped actors and their cards (``models/``)."""
    return package_root() / "models"


def model_names() -> list[str]:
    """Names of the actors shipped in models/ (``<name>.safetensors``), sorted naturally."""
    folder = models_dir()
    names = [p.stem for p in folder.glob(f"*{MODEL_SUFFIX}")] if folder.is_dir() else []
    return sorted(names, key=_natural_key)


def is_model_name(name_or_path: str | Path) -> bool:
    """True for a bare name: no directory part (``/``) and no suffix (``extended``).

    The one rule for every shipped file a name can stand for: models and path sets.
    """
    text = str(name_or_path)
    return bool(text) and "/" not in text and "\\" not in text and not Path(text).suffix


def resolve_model(name_or_path: str | Path) -> Path:
    """``extended`` -> ``<root>/models/extended.safetensors``; anything else is returned as a path.

    A name is resolved (and must exist) so that ``--model extended`` and ``model:=extended`` work
    from any directory; paths are left to the caller (``load_policy`` names a missing file).

    Raises:
        ConfigError: a name with no ``models/<name>.safetensors`` (the message lists the names).
    """
    if not is_model_name(name_or_path):
        return Path(name_or_path)
    path = models_dir() / f"{name_or_path}{MODEL_SUFFIX}"
    if path.is_file():
        return path
    known = ", ".join(model_names()) or "none yet"
    msg = (f"expected a shipped model name ({known}) or a path to a {MODEL_SUFFIX} file, got "
           f"{str(name_or_path)!r} (no {path})")
    raise ConfigError(msg, where="models", field="model")


def path_sets_dir() -> Path:
    """The directory of the shipped path sets (``configs/paths/``)."""
    return configs_dir() / "paths"


def path_set_names() -> list[str]:
    """Names of the path sets shipped in configs/paths/ (``<name>.yaml``), sorted naturally."""
    return sorted((p.stem for p in path_sets_dir().glob(f"*{PATH_SET_SUFFIX}")),
                  key=_natural_key)


def resolve_path_set(name_or_path: str | Path) -> Path:
    """``race_thesis`` -> ``<root>/configs/paths/race_thesis.yaml``; anything else is a path.

    The same rule as :func:`resolve_model`, so ``evaluate --paths race_thesis`` works from any
    directory and in an install without a checkout.

    Raises:
        ConfigError: a bare name with no ``configs/paths/<name>.yaml`` (the message lists them).
    """
    if not is_model_name(name_or_path):
        return Path(name_or_path)
    path = path_sets_dir() / f"{name_or_path}{PATH_SET_SUFFIX}"
    if path.is_file():
        return path
    msg = (f"expected a shipped path set name ({', '.join(path_set_names())}) or a path to a "
           f"{PATH_SET_SUFFIX} file, got {str(name_or_path)!r} (no {path})")
    raise ConfigError(msg, where="configs/paths", field="name")


def _natural_key(name: str) -> list[object]:
    return [int(tok) if tok.isdigit() else tok for tok in re.split(r"(\d+)", name)]
