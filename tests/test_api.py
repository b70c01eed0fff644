"""The Python API (proassist/api.py, docs/api.md): the same answers as the command line,
from files or from text, the same defaults everywhere, and the documented examples run
as shown."""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
import sys

import pytest
from click.testing import CliRunner
from conftest import REPO

import proassist
from proassist.cli import main
from proassist.cli.batch_cmd import batch
from proassist.cli.conformant_cmd import conformant
from proassist.cli.joint_cmds import evaluate
from proassist.cli.options import config_from
from proassist.cli.solve_cmd import solve
from proassist.experiments.batch import config_of, settings_of

RUNNING = REPO / "pddl" / "usar" / "running-example.pddl"
USAR = REPO / "pddl" / "usar"


def _defaults(command, args: list) -> dict:
    """What click resolves for ``command`` given only its arguments."""
    return command.make_context(command.name, args).params


def test_the_cli_the_api_and_batch_resolve_the_same_defaults():
    assert config_from(proassist.SolveConfig, _defaults(solve, [str(RUNNING)])) == proassist.SolveConfig()
    assert config_from(proassist.EvaluateConfig,
                       _defaults(evaluate, [str(RUNNING), "--robot-plan", "x"])) == proassist.EvaluateConfig()
    assert config_from(proassist.ConformantConfig, _defaults(conformant, [])) == proassist.ConformantConfig()
    # batch: α and seed per run; every other default as solve's, and its settings read back the same
    defaults = proassist.SolveConfig()
    resolved = config_from(proassist.SolveConfig, _defaults(batch, [str(RUNNING)]),
                           alpha=defaults.search.alpha, seed=defaults.search.seed)
    assert resolved == defaults
    assert config_of(settings_of(resolved), defaults.search.alpha, defaults.search.seed) == defaults


def test_the_api_answers_as_the_cli_does():
    search = proassist.SearchParams(iterations=1500, seed=2)
    api = proassist.solve(proassist.load_instance(RUNNING), search=search)
    out = CliRunner().invoke(main, ["solve", str(RUNNING), "-m", "1500", "--seed", "2", "--json"])
    cli = json.loads(out.output)
    for key in ("status", "robot_plan", "human_plan", "k", "objective", "unassisted_cost", "valid", "steps"):
        assert getattr(api, key) == cli[key], key
    assert json.loads(api.to_json())["robot_plan"] == cli["robot_plan"]


def test_files_and_strings_give_the_same_answer():
    texts = [(USAR / name).read_text() for name in ("p01.pddl", "robot-domain.pddl", "human-domain.pddl")]
    search = proassist.SearchParams(iterations=800)
    from_files = proassist.solve(proassist.load_instance(USAR / "p01.pddl"), search=search)
    from_text = proassist.solve(proassist.instance_from_strings(*texts), search=search)
    assert from_files.robot_plan == from_text.robot_plan and from_files.objective == from_text.objective
    assert from_text.record["problem"] == "<problem>"


def test_validate_and_evaluate_the_solved_plan():
    inst = proassist.load_instance(RUNNING)
    found = proassist.solve(inst, search=proassist.SearchParams(iterations=1500))
    assert found.found and proassist.validate_joint_plan(inst, found).valid
    replay = proassist.evaluate(inst, found.robot_plan)
    assert replay.valid and replay.human_cost == found.human_cost
    shorter = {"robot_plan": found.robot_plan[:-1], "human_plan": found.human_plan}
    assert not proassist.validate_joint_plan(inst, shorter).valid


def test_errors_are_input_errors_with_a_location():
    texts = [(USAR / name).read_text() for name in ("p01.pddl", "robot-domain.pddl", "human-domain.pddl")]
    broken = texts[0].replace("(:goal", "(:goal (no-such-predicate)", 1)
    with pytest.raises(proassist.PDDLError) as err:
        proassist.instance_from_strings(broken, *texts[1:])
    assert err.value.file == "<problem>" and err.value.line > 0
    with pytest.raises(proassist.OptionError):
        proassist.SearchParams(epsilon=0)
    with pytest.raises(proassist.InputError):
        proassist.load_instance(REPO / "no-such-problem.pddl")


def test_import_proassist_stays_cheap():
    code = "import sys, proassist; assert 'proassist.runs.solve' not in sys.modules; print(proassist.__version__)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert out.returncode == 0, out.stderr


def test_the_documented_examples_print_what_the_page_shows():
    page = (REPO / "docs" / "api.md").read_text()
    pairs = re.findall(r"```python\n(.*?)```\n\nprints\n\n```\n(.*?)```", page, re.S)
    assert len(pairs) == 3  # an MA-COPP instance, a conformant problem, the same from unified-planning
    for code, shown in pairs:
        if "unified_planning" in code and importlib.util.find_spec("unified_planning") is None:
            continue  # without the upf extra (the test extra installs it, so CI runs it)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, timeout=600)
        assert out.returncode == 0, out.stderr
        assert out.stdout == shown
