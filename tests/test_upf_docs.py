"""docs/upf.md's short script runs as shown: it is taken from the page, run in a fresh
process, and must print the output the page shows under it."""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys

import pytest

pytest.importorskip("unified_planning", reason="unified-planning is not installed: pip install '.[upf]'")

from conftest import REPO  # noqa: E402

import proassist  # noqa: E402

PAGE = REPO / "docs" / "upf.md"


def section_blocks(title: str) -> list:
    """The fenced blocks (language, text) of one '## ' section of the page."""
    text = PAGE.read_text()
    start = text.index(f"## {title}\n")
    end = text.find("\n## ", start + 1)
    body = text[start:end if end >= 0 else None]
    return re.findall(r"```(\w+)\n(.*?)```", body, re.S)


def test_the_short_script_runs_and_prints_what_the_page_shows(tmp_path):
    blocks = section_blocks("The short script")
    assert [lang for lang, _ in blocks] == ["python", "text"]
    script, shown = blocks[0][1], blocks[1][1]
    (tmp_path / "example.py").write_text(script)
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(proassist.__file__).resolve().parent.parent))
    out = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout == shown
