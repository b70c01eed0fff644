"""Shared fixtures: where the shared data lives, and small helpers."""

from __future__ import annotations

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parent.parent


def shared_dir() -> pathlib.Path:
    """../shared of the working copy, or PROASSIST_SHARED, or the workplace's /work/shared."""
    for cand in (os.environ.get("PROASSIST_SHARED"), REPO.parent / "shared", "/work/shared"):
        if cand and (pathlib.Path(cand) / "bench" / "conformant").is_dir():
            return pathlib.Path(cand)
    raise RuntimeError("shared data not found: set PROASSIST_SHARED to the shared/ folder")


SHARED = shared_dir()
BENCH = SHARED / "bench" / "conformant"
DRIVERLOG = SHARED / "data" / "driverlog-ipc2002"


@pytest.fixture
def write(tmp_path):
    """write(name, text) -> path of a file in a fresh temporary folder."""

    def _write(name: str, text: str) -> str:
        p = tmp_path / name
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
        return str(p)

    return _write


@pytest.fixture(autouse=True)
def _no_installed_cff(tmp_path_factory, monkeypatch):
    """Tests never see a Conformant-FF the user built (proassist cff build installs it
    under $XDG_DATA_HOME): the cff backend finds one only where a test puts it."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path_factory.mktemp("xdg-data")))
