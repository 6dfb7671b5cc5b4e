"""scripts/make_results: its blocks in the docs are what it regenerates from the shipped models."""

import importlib.machinery
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

from ros_jackal_ext.paths import package_root

SCRIPT = package_root() / "scripts" / "make_results"


def _module():
    loader = importlib.machinery.SourceFileLoader("make_results", str(SCRIPT))
    spec = importlib.util.spec_from_loader("make_results", loader)
    module = importlib.util.module_from_spec(spec)
    sys.modules["make_results"] = module  # dataclasses look their module up there
    loader.exec_module(module)
    return module


def _check(*sections: str, tmp_path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(SCRIPT), "--check", "--only", *sections,
                           "--eval-dir", str(tmp_path)], capture_output=True, text=True,
                          timeout=2300, check=False)


def test_models_block_matches_the_cards(tmp_path):
    done = _check("models", tmp_path=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr


def test_a_seed_study_cell_matches_a_fresh_evaluation_on_any_cpu(tmp_path):
    """The shipped extended_fast (seed 3) on race_thesis, as the block's cell says.

    What can be checked everywhere: on the CPU the block names the count must be exact; on
    another CPU one borderline run of the ten may end the other way (evaluation/machine.py).
    """
    import csv
    import re

    from ros_jackal_ext.cli import main

    module = _module()
    text = (package_root() / "docs/evaluation.md").read_text()
    block = text.split("<!-- make_results:seeds -->", 1)[1].split("<!-- /make_results:seeds", 1)[0]
    group = block.split("**`configs/td3_extended_fast.yaml`**", 1)[1]
    cells = re.search(r"^\| race_thesis \| (\d+) % \| (\d+) % \| (\d+) % \|", group, re.M)
    assert cells is not None, "the block has no race_thesis row for td3_extended_fast.yaml"
    expected = int(cells.group(3)) // 10  # seed 3, the shipped extended_fast: ten paths
    out = tmp_path / "eval"
    assert main(["evaluate", "--model", "extended_fast", "--paths",
                 str(package_root() / "configs/paths/race_thesis.yaml"), "--out", str(out)]) == 0
    with (out / "results.csv").open() as handle:
        got = sum(row["success"] == "yes" for row in csv.DictReader(handle))
    same_cpu = module.block_cpu(text, "seeds") == module.cpu_name()
    assert abs(got - expected) <= (0 if same_cpu else 1), (got, expected)


@pytest.mark.long  # the whole block: every seed model on three test sets (15 min on 2 cores)
@pytest.mark.timeout(2400)  # six seed models; a non-extended one drives many tasks to the limit
def test_seed_study_block_matches_a_fresh_evaluation(tmp_path):
    module = _module()
    made_on = module.block_cpu((package_root() / "docs/evaluation.md").read_text(), "seeds")
    if made_on != module.cpu_name():
        pytest.skip(f"the block was generated on {made_on!r}, this is {module.cpu_name()!r}: "
                    "other CPUs may end borderline runs otherwise (evaluation/machine.py)")
    done = _check("seeds", tmp_path=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr


def test_replace_block_rewrites_only_between_its_markers(tmp_path):
    module = _module()
    text = ("prose\n<!-- make_results:a -->\nold\n<!-- /make_results:a -->\nmore\n"
            "<!-- make_results:b -->\nkeep\n<!-- /make_results:b -->\n")
    out = module.replace_block(text, "a", ["| x |", "new"], tmp_path / "doc.md")
    assert out == text.replace("old\n", "| x |\nnew\n")
    with pytest.raises(SystemExit, match=r"doc\.md: expected the markers '<!-- make_results:c"):
        module.replace_block(text, "c", ["x"], tmp_path / "doc.md")


def test_cells_count_successes_with_their_wilson_interval():
    module = _module()
    rows = [{"success": "yes", "score": "100.0", "collisions": "0"}] * 8 + \
        [{"success": "no", "score": "0.0", "collisions": "2"}] * 2
    assert module.success_cell(rows) == "8/10 (49-94 %)"
    assert module.score_cell(rows) == "80.0"
    assert module.collisions_cell(rows) == "0.40"
    assert module.pm([1.0, 2.0, 3.0]) == "2.0 ± 1.0"
    assert module.pm([]) == "-"


def test_seed_rows_give_each_seed_and_the_mean_with_its_sd():
    module = _module()
    cases = [("clean", "heldout_worlds", ()), ("noisy", "heldout_worlds", ("--perturb", "x"))]
    rows = module.seed_rows(cases, [[0.8, 0.7, 0.9], [0.5]])
    assert rows == [["clean", "80 %", "70 %", "90 %", "80.0 ± 10.0 %"],
                    ["noisy", "50 %", "50.0 %"]]


def test_paired_table_counts_discordant_tasks_and_states_the_verdict():
    module = _module()

    def rows(successes):
        return [{"path": f"p{i}", "success": "yes" if ok else "no",
                 "score": "100.0" if ok else "0.0", "collisions": "0" if ok else "1"}
                for i, ok in enumerate(successes)]

    first, second = rows([True] * 12), rows([False] * 10 + [True] * 2)
    lines = module.paired_table("T", ("a", "b"), [("set", first, second)])
    assert lines[0] == "T (two-sided, paired by task):"
    cells = [c.strip() for c in lines[-1].strip("|").split("|")]
    assert cells[:3] == ["set", "12", "10 / 0"]
    assert float(cells[3]) < 0.01  # exact McNemar: 2 * 0.5**10
    assert cells[6] == "0.00 / 0.83"
    assert cells[7] == "yes: success, score"
    same = module.paired_table("T", ("a", "b"), [("set", first, first)])
    assert same[-1].endswith("| no |")


def test_evaluated_blocks_name_their_cpu(tmp_path):
    module = _module()
    text = "x\n<!-- make_results:seeds -->\nold\n<!-- /make_results:seeds -->\n"
    assert module.block_cpu(text, "seeds") is None
    out = module.replace_block(text, "seeds", [module.cpu_line(), "| t |"], tmp_path / "d.md")
    assert module.block_cpu(out, "seeds") == module.cpu_name() != ""
    assert module.block_cpu(out, "exp1") is None
