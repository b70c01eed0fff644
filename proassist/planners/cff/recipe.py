#!/usr/bin/env python3
"""Build Conformant-FF from the user's copy of its source release, for ``--planner cff``.

    proassist cff build PATH/conformant-ff.tgz        (or an unpacked conformant-ff/ folder)
    python3 third_party/cff/build_cff.py PATH/conformant-ff.tgz     (the same, without proassist)

The release (Hoffmann & Brafman, 2008; ``conformant-ff.tgz`` from the author's page) has
no licence grant, so proassist ships this recipe and never the source or a binary. The
recipe works on a copy in a temporary folder (the user's files are not touched):

1. checks the tools (a C compiler, make, flex, bison) and the release's layout;
2. puts ``%option noyywrap`` at the top of both scanners (their own ``yywrap`` macro
   clashes with today's flex) and adds ``-fcommon`` to CFLAGS (the headers define
   globals, which gcc >= 10 rejects at link time);
3. raises the fixed limits in ``ff.h`` and bison's parse stack to ``LIMITS``
   (third_party/cff/README.md gives the reasoning and the memory they cost);
4. runs ``make ff``, checks that the binary plans a two-step problem, and installs it
   as ``ff`` in ``install_dir()`` — where ``--planner cff`` looks when neither ``--cff``
   nor ``$PROASSIST_CFF`` names a binary — with ``ff.limits.json`` beside it.

Exit codes: 0 installed, 1 the build (or the built binary's check) failed, 2 a tool is
missing or the source is not the expected release.

This file is standard-library Python only, so that it runs on its own
(third_party/cff/build_cff.py is a link to it).
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile

TOP = "conformant-ff"  # the folder the release unpacks to
SCANNERS = ("lex-fct_pddl.l", "lex-ops_pddl.l")
GRAMMARS = ("scan-fct_pddl.y", "scan-ops_pddl.y")
HEADER = "ff.h"
REQUIRED = ("makefile", HEADER) + SCANNERS + GRAMMARS
GENERATED = tuple(f"lex.{s[4:-2]}.c" for s in SCANNERS) + tuple(f"{g[:-2]}.tab.{x}" for g in GRAMMARS for x in "ch")
HEADER_LIMITS = ("MAX_PREDICATES", "MAX_PLAN_LENGTH", "MAX_UEDGES")
RELEASE_LIMITS = {"MAX_PREDICATES": 2000, "MAX_PLAN_LENGTH": 500, "MAX_UEDGES": 110, "YYMAXDEPTH": 10000}
LIMITS = {"MAX_PREDICATES": 10000, "MAX_PLAN_LENGTH": 1000, "MAX_UEDGES": 160, "YYMAXDEPTH": 1000000}
CFLAGS = "-O3 -ansi -fcommon -w"
BINARY = "ff"
LIMITS_SUFFIX = ".limits.json"  # the limits a binary was built with: BINARY + LIMITS_SUFFIX
INSTALL_HINT = "on Debian/Ubuntu: sudo apt-get install -y gcc make flex bison"
CHECK_S = 60.0


class RecipeError(Exception):
    """A tool is missing or the source is not the release (exit 2)."""


class BuildFailed(Exception):
    """make failed, or the binary it built does not plan (exit 1)."""


def install_dir() -> str:
    """``$XDG_DATA_HOME/proassist/bin``, by default ``~/.local/share/proassist/bin``."""
    data = os.environ.get("XDG_DATA_HOME") or os.path.join(os.path.expanduser("~"), ".local", "share")
    return os.path.join(data, "proassist", "bin")


def installed_binary() -> str:
    return os.path.join(install_dir(), BINARY)


def read_limits(binary: str) -> dict | None:
    """The limits recorded beside ``binary`` by this recipe, or None."""
    try:
        with open(binary + LIMITS_SUFFIX) as fh:
            limits = json.load(fh)["limits"]
        return {k: int(limits[k]) for k in RELEASE_LIMITS}
    except (OSError, ValueError, KeyError, TypeError):
        return None


# ------------------------------------------------------------------ checks
def missing_tools() -> list:
    cc = os.environ.get("CC", "gcc")
    return [t for t in (cc, "make", "flex", "bison") if shutil.which(t.split()[0]) is None]


def _safe_members(tar: tarfile.TarFile, source: str) -> list:
    members = tar.getmembers()
    names = [m.name[2:] if m.name.startswith("./") else m.name for m in members]
    tops = {n.split("/", 1)[0] for n in names if n not in ("", ".")}
    if tops != {TOP}:
        found = ", ".join(sorted(tops)[:5]) or "nothing"
        raise RecipeError(f"{source}: not the Conformant-FF release: it unpacks to {found}, not {TOP}/")
    for m in members:
        parts = m.name.split("/")
        if m.name.startswith("/") or ".." in parts or not (m.isfile() or m.isdir()):
            raise RecipeError(f"{source}: refusing to unpack {m.name!r} (a link, device or path outside {TOP}/)")
    return members


def unpack(source: str, work: str) -> str:
    """A private copy of the release's folder inside ``work``."""
    dest = os.path.join(work, TOP)
    if os.path.isdir(source):  # the conformant-ff/ folder itself, or a folder holding it
        inner = os.path.join(source, TOP)
        shutil.copytree(inner if os.path.isdir(inner) else source, dest, symlinks=False)
        return dest
    if not os.path.isfile(source):
        raise RecipeError(f"{source}: no such file or folder")
    safe = {"filter": "data"} if hasattr(tarfile, "data_filter") else {}  # on top of our own checks
    try:
        with tarfile.open(source, "r:*") as tar:
            for m in _safe_members(tar, source):
                tar.extract(m, work, set_attrs=False, **safe)
    except (tarfile.TarError, EOFError, OSError) as exc:
        raise RecipeError(f"{source}: not a readable tar archive ({exc})") from None
    return dest


def check_layout(folder: str) -> None:
    missing = [f for f in REQUIRED if not os.path.isfile(os.path.join(folder, f))]
    if missing:
        raise RecipeError(f"not the Conformant-FF release: {TOP}/ has no {', '.join(missing)} "
                          f"(expected {', '.join(REQUIRED)})")
    with open(os.path.join(folder, "makefile"), errors="replace") as fh:
        if not re.search(r"^ff\s*:", fh.read(), re.M):
            raise RecipeError("not the Conformant-FF release: its makefile has no target 'ff'")
    header = _read(folder, HEADER)
    absent = [n for n in HEADER_LIMITS if not _define(n).search(header)]
    if absent:
        raise RecipeError(f"not the Conformant-FF release: {HEADER} does not define {', '.join(absent)}")


def _read(folder: str, name: str) -> str:
    with open(os.path.join(folder, name), errors="surrogateescape") as fh:
        return fh.read()


def _write(folder: str, name: str, text: str) -> None:
    with open(os.path.join(folder, name), "w", errors="surrogateescape") as fh:
        fh.write(text)


def _define(name: str):
    return re.compile(r"^(\s*#\s*define\s+" + name + r"\s+)(\d+)", re.M)


# ------------------------------------------------------------------ the fixes
def apply_fixes(folder: str, limits: dict) -> list:
    """Patch the copy in ``folder``; returns what was changed, one line each."""
    done = []
    stale = [n for n in os.listdir(folder) if n == BINARY or n.endswith(".o") or n in GENERATED]
    for name in stale:  # shipped build products would not see the fixes
        os.remove(os.path.join(folder, name))
    if stale:
        done.append("removed what an earlier build left: " + ", ".join(sorted(stale)))
    for name in SCANNERS:
        text = _read(folder, name)
        if not re.search(r"^%option\b.*\bnoyywrap\b", text, re.M):
            _write(folder, name, "%option noyywrap\n" + text)
            done.append(f"{name}: %option noyywrap")
    header = _read(folder, HEADER)
    for name in HEADER_LIMITS:
        header, note = _raise(header, name, limits[name])
        done.append(f"{HEADER}: {note}")
    _write(folder, HEADER, header)
    for name in GRAMMARS:  # bison's default stack size applies unless the grammar sets its own
        text = _read(folder, name)
        if _define("YYMAXDEPTH").search(text):
            text, note = _raise(text, "YYMAXDEPTH", limits["YYMAXDEPTH"])
            _write(folder, name, text)
            done.append(f"{name}: {note}")
    return done


def _raise(text: str, name: str, value: int) -> tuple:
    pattern = _define(name)
    old = int(pattern.search(text).group(2))
    if old >= value:
        return text, f"{name} {old} (kept: not below {value})"
    return pattern.sub(lambda m: m.group(1) + str(value), text), f"{name} {old} -> {value}"


def cflags(limits: dict) -> str:
    return f"{CFLAGS} -DYYMAXDEPTH={limits['YYMAXDEPTH']}"


def build(folder: str, limits: dict, log_path: str) -> str:
    argv = ["make", f"CFLAGS={cflags(limits)}"]
    if os.environ.get("CC"):
        argv.append(f"CC={os.environ['CC']}")
    argv.append(BINARY)
    with open(log_path, "w") as log:
        log.write("$ " + " ".join(argv) + "\n")
        log.flush()
        rc = subprocess.call(argv, cwd=folder, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    binary = os.path.join(folder, BINARY)
    if rc != 0 or not os.access(binary, os.X_OK):
        with open(log_path, errors="replace") as fh:
            tail = fh.read().strip().splitlines()[-15:]
        raise BuildFailed(f"make ff failed (exit status {rc}); the log's last lines:\n  " + "\n  ".join(tail)
                          + f"\nfull log: {log_path}")
    return binary


CHECK_DOMAIN = """(define (domain pa-check)
  (:requirements :strips :conditional-effects)
  (:predicates (idle) (left) (right) (lit) (ready))
  (:action prepare :parameters () :precondition (ready)
    :effect (and (when (left) (lit)) (when (right) (lit))))
  (:action start :parameters () :precondition (idle) :effect (ready)))
"""
CHECK_PROBLEM = """(define (problem pa-check-1)
  (:domain pa-check)
  (:init (idle) (unknown (left)) (unknown (right)) (oneof (left) (right)))
  (:goal (lit)))
"""


def check_binary(binary: str, work: str) -> None:
    """The built binary must find the two-step conformant plan START, PREPARE."""
    d, p = os.path.join(work, "check-domain.pddl"), os.path.join(work, "check-problem.pddl")
    with open(d, "w") as fh:
        fh.write(CHECK_DOMAIN)
    with open(p, "w") as fh:
        fh.write(CHECK_PROBLEM)
    try:
        run = subprocess.run([binary, "-o", d, "-f", p], capture_output=True, text=True, timeout=CHECK_S,
                             stdin=subprocess.DEVNULL, cwd=work)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise BuildFailed(f"the built binary does not run on a two-step problem: {exc}") from None
    steps = re.findall(r"^(?:step)?\s+\d+:\s+(\S+)", run.stdout, re.M)
    if "found legal plan" not in run.stdout or steps != ["START", "PREPARE"]:
        said = (run.stdout.strip() or run.stderr.strip())[-400:]
        raise BuildFailed(f"the built binary did not find the plan START, PREPARE of a two-step problem "
                          f"(exit status {run.returncode}): {said}")


def install(binary: str, dest_dir: str, limits: dict, source: str) -> str:
    os.makedirs(dest_dir, exist_ok=True)
    target = os.path.join(dest_dir, BINARY)
    tmp = target + ".new"
    shutil.copyfile(binary, tmp)
    os.chmod(tmp, 0o755)
    os.replace(tmp, target)
    record = {"limits": limits, "cflags": cflags(limits), "source": os.path.abspath(source),
              "source_sha256": _digest(source),
              "built": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
    with open(target + LIMITS_SUFFIX, "w") as fh:
        json.dump(record, fh, indent=2)
        fh.write("\n")
    return target


def _digest(source: str) -> str | None:
    if not os.path.isfile(source):
        return None
    h = hashlib.sha256()
    with open(source, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def run(source: str, dest_dir: str | None = None, limits: dict | None = None, echo=print) -> str:
    """The whole recipe; returns the installed binary's path."""
    limits = dict(LIMITS, **(limits or {}))
    missing = missing_tools()
    if missing:
        raise RecipeError(f"missing {', '.join(missing)}, needed to build Conformant-FF ({INSTALL_HINT})")
    work = tempfile.mkdtemp(prefix="proassist-cff-build-")
    try:
        folder = unpack(source, work)
        check_layout(folder)
        for line in apply_fixes(folder, limits):
            echo(f"  {line}")
        echo(f"building: make CFLAGS='{cflags(limits)}' {BINARY}")
        binary = build(folder, limits, os.path.join(work, "build.log"))
        check_binary(binary, work)
        target = install(binary, dest_dir or install_dir(), limits, source)
    except BuildFailed:
        raise  # the folder and its log stay for the user to read
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    shutil.rmtree(work, ignore_errors=True)
    return target


def parse_limit(text: str) -> tuple:
    """``NAME=VALUE`` for ``--limit``."""
    name, _, value = text.partition("=")
    name = name.strip().upper()
    if name not in LIMITS or not value.strip().isdigit() or int(value) < 1:
        raise ValueError(f"--limit {text!r}: give NAME=N with NAME one of {', '.join(LIMITS)} and N >= 1")
    return name, int(value)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Build Conformant-FF from its source release (third_party/cff).")
    ap.add_argument("source", help="conformant-ff.tgz, or the unpacked conformant-ff/ folder")
    ap.add_argument("--install-dir", default=None, help=f"where to install ff (default: {install_dir()})")
    ap.add_argument("--limit", action="append", default=[], metavar="NAME=N",
                    help=f"override a limit (defaults: {', '.join(f'{k}={v}' for k, v in LIMITS.items())})")
    args = ap.parse_args(argv)
    try:
        limits = dict(parse_limit(x) for x in args.limit)
        target = run(args.source, args.install_dir, limits)
    except (RecipeError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except BuildFailed as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(f"installed {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
