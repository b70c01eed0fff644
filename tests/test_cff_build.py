"""The build recipe (planners/cff/recipe.py = third_party/cff/build_cff.py, ``proassist
cff build``) on a stand-in release written by the tests (cff_release.py: none of
Conformant-FF's code), with the real flex and bison when installed and with shims
otherwise; its failure paths; and — only when PROASSIST_CFF_TARBALL names the real
release — the real build and the cff backend on it, against the native planner."""

from __future__ import annotations

import json
import os
import pathlib
import shutil
import subprocess

import pytest
from cff_release import release_files, shim_tools, tarball, tarball_with, write_release
from click.testing import CliRunner
from conftest import BENCH, REPO

from proassist.cli import exits, main
from proassist.planners.cff import recipe
from proassist.planners.cff.output import ground_name, parse_answer
from proassist.planners.cff.planner import CffNotFound, cff_binary

REAL = os.environ.get("PROASSIST_CFF_TARBALL")
TOOLSETS = ["shims"] + (["flex+bison"] if shutil.which("flex") and shutil.which("bison") else [])
pytestmark = pytest.mark.skipif(not (shutil.which("gcc") and shutil.which("make")),
                                reason="gcc and make are needed to build anything")


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture(autouse=True)
def home(tmp_path, monkeypatch):
    """A private $XDG_DATA_HOME, and no binary named by the environment."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    monkeypatch.delenv("PROASSIST_CFF", raising=False)
    return tmp_path / "data" / "proassist" / "bin"


@pytest.fixture(params=TOOLSETS)
def tools(request, tmp_path, monkeypatch):
    """flex and bison: shims (always) or the real ones (when installed)."""
    if request.param == "shims":
        monkeypatch.setenv("PATH", str(shim_tools(tmp_path / "shims")), prepend=os.pathsep)
    return request.param


def make_ff(folder, *args):
    return subprocess.run(["make", *args, "ff"], cwd=folder, capture_output=True, text=True, timeout=300)


# ------------------------------------------------------------ the stand-in and the fixes
def test_the_stand_in_has_the_releases_two_toolchain_problems(tmp_path, tools):
    raw = write_release(tmp_path / "raw")
    res = make_ff(raw)
    assert res.returncode != 0 and 'macro "fct_pddlwrap" passed 1 arguments, but takes just 0' in res.stderr
    for name in recipe.SCANNERS:
        (raw / name).write_text("%option noyywrap\n" + (raw / name).read_text())
    res = make_ff(raw)
    assert res.returncode != 0 and "multiple definition of `gentries'" in res.stderr
    for obj in raw.glob("*.o"):  # compiled without -fcommon
        obj.unlink()
    assert make_ff(raw, "CFLAGS=-O2 -ansi -fcommon -w").returncode == 0  # both fixes: it builds


BOMB_DOMAIN = """(define (domain bomb) (:requirements :strips :typing :conditional-effects)
  (:types package) (:predicates (armed ?p - package) (clogged))
  (:action dunk :parameters (?p - package) :precondition (not (clogged))
    :effect (and (clogged) (when (armed ?p) (not (armed ?p)))))
  (:action flush :parameters () :effect (not (clogged))))"""
BOMB_PROBLEM = """(define (problem bomb-2) (:domain bomb) (:objects p1 p2 - package)
  (:init (oneof (armed p1) (armed p2))) (:goal (and (not (armed p1)) (not (armed p2)))))"""


def test_build_fixes_raises_installs_and_the_backend_finds_it(tmp_path, tools, home):
    source = tarball(tmp_path)
    r = run("cff", "build", source)
    assert r.exit_code == 0, r.output
    installed = home / "ff"
    assert f"installed {installed}" in r.output and recipe.installed_binary() == str(installed)
    said = subprocess.run([installed], capture_output=True, text=True, timeout=30).stdout.split()
    assert said == [f"{k}={v}" for k, v in recipe.LIMITS.items()]  # what the compiled binary holds
    record = json.loads((home / ("ff" + recipe.LIMITS_SUFFIX)).read_text())
    assert record["limits"] == recipe.LIMITS and record["source_sha256"] and "-fcommon" in record["cflags"]
    assert recipe.read_limits(str(installed)) == recipe.LIMITS
    assert cff_binary(None) == str(installed)  # no --cff, no $PROASSIST_CFF
    (tmp_path / "d.pddl").write_text(BOMB_DOMAIN)  # the bundled data only: this runs on any clone
    (tmp_path / "p.pddl").write_text(BOMB_PROBLEM)
    r = run("conformant", tmp_path / "d.pddl", tmp_path / "p.pddl", "--planner", "cff", "--json")
    assert "cff" == json.loads(r.stdout)["planner"]  # ran it (the stand-in's plan is not bomb's: failed)
    assert "START" in json.loads(r.stdout)["message"]


def test_the_environment_and_cff_still_override_the_built_binary(tmp_path, tools, home, monkeypatch):
    assert run("cff", "build", tarball(tmp_path)).exit_code == 0
    other = tmp_path / "other-ff"
    other.write_text("#!/bin/sh\nexit 0\n")
    other.chmod(0o755)
    monkeypatch.setenv("PROASSIST_CFF", str(other))
    assert cff_binary(None) == str(other)
    assert cff_binary(str(home / "ff")) == str(home / "ff")
    monkeypatch.delenv("PROASSIST_CFF")
    (home / "ff").unlink()
    with pytest.raises(CffNotFound, match="proassist cff build"):
        cff_binary(None)


def test_a_folder_works_and_is_left_as_it_was(tmp_path, tools, home):
    folder = write_release(tmp_path / "user")
    before = {p.name: p.read_text() for p in folder.iterdir()}
    r = run("cff", "build", folder.parent, "--install-dir", tmp_path / "bin", "--limit", "MAX_UEDGES=500")
    assert r.exit_code == 0, r.output
    assert {p.name: p.read_text() for p in folder.iterdir()} == before  # patched and built in a copy
    assert recipe.read_limits(str(tmp_path / "bin" / "ff"))["MAX_UEDGES"] == 500
    assert not (home / "ff").exists() and "--cff" in r.output


def test_what_an_earlier_build_left_is_not_reused(tmp_path, tools, home):
    """Generated scanners, objects or a binary in the source would not see the fixes."""
    files = {f"./conformant-ff/{k}": v for k, v in release_files().items()}  # a tarball made with "tar -C . ."
    files.update({"./conformant-ff/lex.fct_pddl.c": "#error generated without the fix\n",
                  "./conformant-ff/main.o": "not an object", "./conformant-ff/ff": "#!/bin/sh\nexit 1\n"})
    r = run("cff", "build", tarball_with(tmp_path, files))
    assert r.exit_code == 0, r.output
    assert "removed what an earlier build left: ff, lex.fct_pddl.c, main.o" in r.output


def test_the_parse_stack_is_raised(tmp_path, home):
    """A problem of 15,000 :init entries: past bison's default stack, within the recipe's."""
    if "flex+bison" not in TOOLSETS:
        pytest.skip("flex and bison are not installed: the parse stack needs the real bison")
    big = tmp_path / "big.pddl"
    big.write_text("(define (problem p) (:init " + " ".join(f"(a{i})" for i in range(15000)) + "))\n")
    small = tmp_path / "small.pddl"
    small.write_text("(define (domain d))\n")
    for depth, ok in ((recipe.RELEASE_LIMITS["YYMAXDEPTH"], False), (recipe.LIMITS["YYMAXDEPTH"], True)):
        dest = tmp_path / f"bin-{depth}"
        assert run("cff", "build", tarball(tmp_path / str(depth)), "--install-dir", dest,
                   "--limit", f"YYMAXDEPTH={depth}").exit_code == 0
        res = subprocess.run([dest / "ff", "-o", small, "-f", big], capture_output=True, text=True, timeout=60)
        assert (res.returncode == 0) == ok and (ok or "memory exhausted" in res.stderr)


# ------------------------------------------------------------ what goes wrong, and what it says
def test_missing_tools_are_named_with_what_to_install(tmp_path, monkeypatch):
    bare = tmp_path / "bare"
    bare.mkdir()
    for tool in ("gcc", "make"):
        os.symlink(shutil.which(tool), bare / tool)
    monkeypatch.setenv("PATH", str(bare))
    r = run("cff", "build", tarball(tmp_path))
    assert r.exit_code == exits.BAD_INPUT
    assert "missing flex, bison" in r.stderr and "apt-get install -y gcc make flex bison" in r.stderr


@pytest.mark.parametrize("case,words", [
    ("wrong top folder", "it unpacks to ff-2.3, not conformant-ff/"),
    ("no ff.h", "conformant-ff/ has no ff.h"),
    ("no target ff", "its makefile has no target 'ff'"),
    ("no MAX_UEDGES", "ff.h does not define MAX_UEDGES"),
    ("a link", "refusing to unpack"),
    ("not a tarball", "not a readable tar archive"),
    ("no such file", "no such file or folder"),
])
def test_a_source_that_is_not_the_release(tmp_path, tools, case, words):
    files = release_files()
    if case == "wrong top folder":
        source = tarball(tmp_path, top="ff-2.3")
    elif case == "no ff.h":
        source = tarball(tmp_path, drop=("ff.h",))
    elif case in ("no target ff", "no MAX_UEDGES"):
        name, old, new = (("makefile", "ff: $(OBJECTS)", "planner: $(OBJECTS)") if case == "no target ff"
                          else ("ff.h", "#define MAX_UEDGES 110", ""))
        files[name] = files[name].replace(old, new)
        source = tarball_with(tmp_path, {f"conformant-ff/{k}": v for k, v in files.items()})
    elif case == "a link":
        source = tarball_with(tmp_path, {"conformant-ff/makefile": files["makefile"], "conformant-ff/ff.h": None})
    elif case == "not a tarball":
        source = tmp_path / "conformant-ff.tgz"
        source.write_text("not gzip at all")
    else:
        source = tmp_path / "missing.tgz"
    r = run("cff", "build", source)
    assert r.exit_code == exits.BAD_INPUT and words in r.stderr, r.output


def test_a_failed_build_says_why_and_keeps_its_log(tmp_path, tools):
    folder = write_release(tmp_path / "user")
    (folder / "main.c").write_text((folder / "main.c").read_text() + "\nthis is not C\n")
    r = run("cff", "build", folder)
    assert r.exit_code == 1 and "make ff failed" in r.stderr
    log = r.stderr.rsplit("full log: ", 1)[1].strip()
    text = open(log).read()
    assert "main.c" in text and "error" in text and "main.c" in r.stderr  # the compiler's words, in the message too
    shutil.rmtree(os.path.dirname(log))


def test_a_bad_limit_is_bad_input(tmp_path):
    r = run("cff", "build", tarball(tmp_path), "--limit", "MAX_FOO=3")
    assert r.exit_code == exits.BAD_INPUT and "MAX_FOO" in r.stderr


def test_the_standalone_script_is_the_same_recipe(tmp_path, tools, home):
    script = REPO / "third_party" / "cff" / "build_cff.py"
    # the same file (a link into the package), which an installed copy matches byte for byte
    assert script.resolve() == (REPO / "proassist" / "planners" / "cff" / "recipe.py").resolve()
    assert script.resolve().read_bytes() == pathlib.Path(recipe.__file__).read_bytes()
    env = dict(os.environ, PYTHONPATH="")  # runs without proassist importable
    res = subprocess.run([shutil.which("python3") or "python3", script, tarball(tmp_path)], capture_output=True,
                         text=True, timeout=300, env=env)
    assert res.returncode == 0, res.stderr
    assert (home / "ff").exists()


# ------------------------------------------------------------ the real release
@pytest.mark.skipif(not REAL, reason="PROASSIST_CFF_TARBALL does not name Conformant-FF's source tarball: "
                                     "the build of the real release is not tested")
def test_the_real_release(tmp_path, home):
    """One command builds a working binary; the cff backend on it agrees with the
    native planner on a bench instance and a USAR problem (disjunctive goal)."""
    r = run("cff", "build", REAL)
    assert r.exit_code == 0, r.output
    for name, mode in (("bt/bomb_b5-t1", "optimal"), ("uts/uts_l-05", "satisficing")):  # (uts_l-05: no optimum in 60 s)
        d = BENCH / name
        cff = json.loads(run("conformant", d / "domain.pddl", d / "problem.pddl", "--planner", "cff", "--json").stdout)
        native = json.loads(run("conformant", d / "domain.pddl", d / "problem.pddl", "--mode", mode, "--json").stdout)
        assert cff["status"] == native["status"] == "solved" and cff["valid"] is True
        assert mode == "satisficing" or cff["cost"] >= native["cost"]
        direct = subprocess.run([home / "ff", "-o", d / "domain.pddl", "-f", d / "problem.pddl"],
                                capture_output=True, text=True, timeout=120)
        answer = parse_answer(direct.stdout, direct.stderr, direct.returncode)
        assert [ground_name(s) for s in answer.steps] == cff["plan"]  # the user's file, as the binary reads it
    p05 = REPO / "pddl" / "usar" / "p05.pddl"
    recs = {}
    for planner in ("cff", "native"):
        r = run("solve", p05, "--planner", planner, "--iterations", "1000", "--json")
        assert r.exit_code in (exits.OK, exits.NO_ASSISTANCE), r.output
        recs[planner] = json.loads(r.stdout)
    assert recs["cff"]["unassisted_cost"] >= recs["native"]["unassisted_cost"]
    assert recs["cff"]["stats"]["planner_invalid_plans"] == 0
    if recs["cff"]["status"] == "found":
        path = tmp_path / "joint.json"
        path.write_text(json.dumps(recs["cff"]))
        assert run("validate", p05, path).exit_code == exits.OK
