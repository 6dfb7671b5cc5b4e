"""The dependency rule of docs/architecture.md, checked on the code, and the doc's module list.

Imports are read statically (``ast``), every ``import`` statement anywhere in a module, lazy ones
inside functions included: a lazy import is still an arrow. What is resolved from a string at run
time (the backend registry, ``importlib``) is not an import, by design.

The CLI's rule (issue 31): every parser and handler sits in its area's ``commands.py``, which
cli.py names; a handler imports the domain module it drives, and nowhere else does a function
import anything without saying why (``# deferred: <reason>``).
"""

from __future__ import annotations

import ast
import importlib.machinery
import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "ros_jackal_ext"
DOC = ROOT / "docs" / "architecture.md"


def _load_layers():
    """scripts/draw_layers, whose reading of the imports the picture and these rules share."""
    loader = importlib.machinery.SourceFileLoader("draw_layers", str(ROOT / "scripts/draw_layers"))
    spec = importlib.util.spec_from_loader("draw_layers", loader)
    assert spec is not None
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


LAYERS = _load_layers()
_modules = LAYERS.module_files
_imported = LAYERS.imported
_imports = LAYERS.package_imports
BASE = set(LAYERS.BASE)
"""Top-level modules every layer may use: they import nothing but each other."""


def _third_party(file: Path) -> set[str]:
    return {n.split(".")[0] for n in _imported(file)}


def _area(module: str) -> str:
    """'sim.lidar' -> 'sim'; a top-level module is its own area."""
    return module.split(".")[0]


MODULES = _modules()
GRAPH = {name: _imports(file) for name, file in MODULES.items()}


def _violations(areas: set[str], allowed: set[str]) -> list[str]:
    return sorted(f"{module} imports {dep}" for module, deps in GRAPH.items()
                  if _area(module) in areas for dep in deps
                  if _area(dep) not in allowed | areas)


def test_every_area_uses_only_the_rows_below_it_in_the_picture():
    """docs/images/architecture.png's rows (scripts/draw_layers): no arrow points up or sideways."""
    edges = LAYERS.area_edges(MODULES)
    rows = LAYERS.depths({LAYERS.area(m) for m in MODULES}, edges)
    assert sorted(f"{a} -> {b}" for a, b in edges if rows[a] <= rows[b]) == []


def test_sim_imports_only_itself_and_the_base_modules():
    assert _violations({"sim"}, BASE) == []


def test_envs_sits_on_sim_and_has_no_static_import_of_ros():
    assert _violations({"envs"}, BASE | {"sim"}) == []


def test_bags_import_only_sim():
    assert _violations({"bags"}, BASE | {"sim"}) == []


def test_navigation_sits_on_sim_envs_and_the_policy_files():
    """The stack the evaluation measures and the ROS node runs: no rospy, no evaluation."""
    assert _violations({"navigation"}, BASE | {"sim", "envs", "rl_algos"}) == []


def test_nothing_below_evaluation_imports_it():
    below = {"sim", "envs", "rl_algos", "bags", "navigation"} | BASE
    assert sorted(f"{m} imports {d}" for m, deps in GRAPH.items() if _area(m) in below
                  for d in deps if _area(d) == "evaluation") == []


def test_training_imports_nothing_from_evaluation():
    """One direction between the two: evaluation may read a run (model cards), not the reverse."""
    assert sorted(f"{m} imports {d}" for m, deps in GRAPH.items() if _area(m) == "training"
                  for d in deps if _area(d) == "evaluation") == []


def test_the_base_modules_import_only_each_other():
    assert _violations(BASE, set()) == []


@pytest.mark.parametrize("area", ["sim", "envs", "rl_algos", "bags", "navigation", "evaluation",
                                  "training"])
def test_only_ros_imports_rospy(area):
    ros_modules = {"rospy", "rosgraph", "roslaunch", "rospkg", "tf2_ros", "genpy"}
    bad = sorted(m for m, file in MODULES.items() if _area(m) == area
                 and _third_party(file) & ros_modules)
    assert bad == []


def _documented() -> set[str]:
    """Module paths named in the doc's package tree (the first ```text block)."""
    text = DOC.read_text(encoding="utf-8")
    block = re.search(r"```text\n(.*?)```", text, re.S)
    assert block, f"{DOC}: expected a ```text block with the package tree"
    names: set[str] = set()
    stack: list[tuple[int, str]] = []  # (indent, folder) of the folders the line is inside
    for line in block.group(1).splitlines()[1:]:  # line 0: src/ros_jackal_ext/
        if not line.strip():
            continue
        indent = len(line) - len(line.lstrip())
        head = line.split()[0]
        while stack and stack[-1][0] >= indent:
            stack.pop()
        if head.endswith("/"):
            stack.append((indent, head.rstrip("/")))
            continue
        if head.endswith(".py") and head not in ("__init__.py", "__main__.py"):
            folder = [f for _, f in stack]
            names.add(".".join([*folder, head.removesuffix(".py")]))
    return names


def test_every_module_is_named_in_the_architecture_doc():
    documented = _documented()
    actual = {m for m in MODULES if not m.endswith("__init__") and not m.endswith("__main__")}
    assert sorted(actual - documented) == [], f"modules missing from {DOC.name}"
    assert sorted(documented - actual) == [], f"{DOC.name} names modules that do not exist"


def test_evaluation_commands_import_no_training():
    """``difficulty`` lives in training/ beside the logs it reads; evaluate & co. need none."""
    assert sorted(d for d in GRAPH["evaluation.commands"] if _area(d) == "training") == []


# --- the CLI: parsers in the commands modules, deferred imports only where needed (issue 31) ----

COMMANDS = {m for m in MODULES if m.rpartition(".")[2] == "commands"}
"""``sim.commands``, ``evaluation.commands``, ``training.commands``: each area's CLI."""

HEAVY = ("torch", "matplotlib", "numba", "scipy", "shapely", "capstone", "tensorboard")
"""What a commands module must not load at its top: ``--help`` would pay for it."""

def _functions_defining(file: Path, name: str) -> list[int]:
    """Lines of every ``def name`` in ``file``, at any depth."""
    tree = ast.parse(file.read_text(encoding="utf-8"), filename=str(file))
    return [node.lineno for node in ast.walk(tree)
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name == name]


def _unmarked_imports(source: str) -> list[int]:
    """Lines of the imports inside a function whose first line has no ``# deferred:`` comment."""
    lines = source.splitlines()
    found = set()
    for func in ast.walk(ast.parse(source)):
        if isinstance(func, ast.FunctionDef | ast.AsyncFunctionDef):
            found.update(node.lineno for node in ast.walk(func)
                         if isinstance(node, ast.Import | ast.ImportFrom)
                         and "# deferred:" not in lines[node.lineno - 1])
    return sorted(found)


def _command_modules_of_cli() -> set[str]:
    """cli.COMMAND_MODULES, read from the source: the modules it imports by name."""
    tree = ast.parse((PACKAGE / "cli.py").read_text(encoding="utf-8"))
    for node in tree.body:
        target = node.target if isinstance(node, ast.AnnAssign) else (
            node.targets[0] if isinstance(node, ast.Assign) else None)
        if isinstance(target, ast.Name) and target.id == "COMMAND_MODULES" and node.value:
            return {name.removeprefix("ros_jackal_ext.") for name in ast.literal_eval(node.value)}
    pytest.fail("cli.py: expected a COMMAND_MODULES tuple")


def test_three_commands_modules():
    assert sorted(COMMANDS) == ["evaluation.commands", "sim.commands", "training.commands"]


def test_only_the_commands_modules_define_add_parser():
    """Every parser sits in its area's commands module, never beside the code it drives."""
    defining = sorted(m for m, file in MODULES.items() if _functions_defining(file, "add_parser"))
    assert defining == sorted(COMMANDS)


def test_cli_imports_only_the_commands_modules():
    """cli.py names exactly the commands modules; statically it imports the base alone."""
    assert sorted(_command_modules_of_cli()) == sorted(COMMANDS)
    assert sorted({_area(d) for d in GRAPH["cli"]} - BASE) == []


def test_building_the_parser_loads_nothing_heavy():
    """What ``--help`` costs: the commands modules import their domain modules in the handlers."""
    script = ("import sys\nfrom ros_jackal_ext.cli import build_parser\nbuild_parser()\n"
              f"print(' '.join(sorted(m for m in {HEAVY!r} if m in sys.modules)))")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True, timeout=120).stdout
    assert out.split() == []


def test_function_level_imports_outside_the_commands_modules_say_why():
    """A function-level import is kept only for an optional dependency (rospy, ROS messages) or a
    genuine import cycle, with ``# deferred: <reason>`` on its (first) line; elsewhere imports
    sit at the module's top. The commands modules' handlers defer by design (their docstrings)."""
    bad = [f"{m}:{line}" for m, file in MODULES.items()
           if m not in COMMANDS
           for line in _unmarked_imports(file.read_text(encoding="utf-8"))]
    assert bad == []


@pytest.mark.parametrize(("source", "lines"), [
    ("import os\n\ndef f():\n    return os\n", []),
    ("def f():\n    import os\n    return os\n", [2]),
    ("def f():\n    import rospy  # deferred: ROS only\n", []),
    ("class A:\n    def f(self):\n        if x:\n            from a import (  # deferred: cycle\n"
     "                b,\n            )\n            from c import d\n", [7]),
    ("async def f():\n    def g():\n        import os\n", [3]),
])
def test_unmarked_imports_finds_what_it_should(source, lines):
    """The rule's detector itself: a function-level import without the comment is reported."""
    assert _unmarked_imports(source) == lines
