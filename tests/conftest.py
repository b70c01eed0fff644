"""Shared fixtures: where the shared data lives, and small helpers."""

from __future__ import annotations

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parent.parent
HOW_TO_GET_SHARED = "put shared/ beside the checkout or set PROASSIST_SHARED=/path/to/shared"


def shared_place() -> pathlib.Path:
    """Where the benchmark data is looked for: $PROASSIST_SHARED if set, else ../shared
    beside the checkout (CI's .ci/run sets the variable when the data lives elsewhere)."""
    env = os.environ.get("PROASSIST_SHARED")
    return pathlib.Path(env) if env else REPO.parent / "shared"


SHARED_PLACE = shared_place()
# None on a clone without the benchmark data: the tests marked needs_shared skip, the rest run.
SHARED = SHARED_PLACE if (SHARED_PLACE / "bench" / "conformant").is_dir() else None
BENCH = SHARED / "bench" / "conformant" if SHARED else None
DRIVERLOG = SHARED / "data" / "driverlog-ipc2002" if SHARED else None
needs_shared = pytest.mark.skipif(
    SHARED is None, reason=f"needs the benchmark data (not in {SHARED_PLACE}): {HOW_TO_GET_SHARED}")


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
