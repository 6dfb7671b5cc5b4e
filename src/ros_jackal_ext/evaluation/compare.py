"""``compare``: result directories side by side (extended vs not, with vs without the planner)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.paths import PathSet, optimal_paths
from ros_jackal_ext.evaluation.plots import plot_comparison
from ros_jackal_ext.evaluation.results import compare_markdown, read_result_dir, worlds_of
from ros_jackal_ext.evaluation.statistics import paired_tests_markdown

__all__ = ["compare"]


def compare(dirs: Sequence[Path], labels: Sequence[str] | None = None,
            out: Path | None = None) -> Path:
    """Write ``compare.md`` and ``compare.png`` for ``dirs``; returns the output directory.

    Paths are matched by name; the figure shows the paths of the first directory.

    Raises:
        ConfigError: fewer than two directories, or labels that do not match them.
    """
    if len(dirs) < 2:
        msg = f"expected at least two result directories, got {len(dirs)}"
        raise ConfigError(msg, where="compare", field="dirs")
    results = [read_result_dir(d) for d in dirs]
    names = list(labels) if labels else [str(r.meta.get("label") or d.name)
                                         for r, d in zip(results, dirs, strict=True)]
    if len(names) != len(dirs) or len(set(names)) != len(names):
        msg = f"expected {len(dirs)} distinct labels, got {names}"
        raise ConfigError(msg, where="compare", field="--labels")
    target = out or dirs[0]
    target.mkdir(parents=True, exist_ok=True)
    tables = [r.rows for r in results]
    atomic_write_text(target / "compare.md",  # statistics: McNemar + Wilcoxon vs the first set
                      compare_markdown(tables, names) + "\n" + paired_tests_markdown(tables, names))
    first = results[0].paths
    shown = PathSet(tuple(p for p in first.paths if p.name in results[0].traces), first.world,
                    first.clearance)
    optimal = {p.name: o.points for p, o in zip(shown.paths, optimal_paths(shown), strict=True)}
    plot_comparison(target / "compare.png", worlds_of(shown), shown.paths, optimal,
                    {name: r.traces for name, r in zip(names, results, strict=True)})
    return target
