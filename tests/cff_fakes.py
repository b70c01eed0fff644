"""Stand-ins for a Conformant-FF binary (small shell scripts, the compatible mode's
wrapper) and a way to see whether any process a test started is still running."""

from __future__ import annotations

import os
import pathlib
import sys
import uuid

TAG = "PROASSIST_TEST_TAG"


def fake_binary(folder: pathlib.Path, script: str, name: str = "cff") -> str:
    """An executable shell script ``name`` in ``folder``."""
    path = folder / name
    path.write_text("#!/bin/sh\n" + script)
    path.chmod(0o755)
    return str(path)


def compat_wrapper(folder: pathlib.Path) -> str:
    """``PATH -o D -f P`` as Conformant-FF's command line, answered by proassist's
    compatible mode in this interpreter (the wrapper docs/cff-backend.md shows)."""
    return fake_binary(folder, f'exec "{sys.executable}" -m proassist.cli conformant --cff-output "$@"\n')


def printing(folder: pathlib.Path, stdout: str = "", stderr: str = "", code: int = 0, name: str = "cff") -> str:
    """A binary that prints ``stdout`` and ``stderr`` and exits with ``code``."""
    (folder / f"{name}.out").write_text(stdout)
    (folder / f"{name}.err").write_text(stderr)
    return fake_binary(folder, f'cat "{folder}/{name}.out"\ncat "{folder}/{name}.err" >&2\nexit {code}\n', name)


def tag_children(monkeypatch) -> str:
    """Mark every process started from now on (they inherit the environment)."""
    tag = uuid.uuid4().hex
    monkeypatch.setenv(TAG, tag)
    return tag


def running_with_tag(tag: str) -> list:
    """Pids of live (not zombie) processes whose environment carries ``tag``."""
    needle = f"{TAG}={tag}".encode()
    out = []
    for d in pathlib.Path("/proc").iterdir():
        if not d.name.isdigit() or int(d.name) == os.getpid():
            continue
        try:
            if needle not in (d / "environ").read_bytes().split(b"\0"):
                continue
            state = (d / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:  # gone meanwhile, or not ours
            continue
        if state != "Z":
            out.append(int(d.name))
    return out


def plan_output(steps: list) -> str:
    """Conformant-FF's stdout for a found plan, as the issue describes it."""
    lines = ["", "ff: found legal plan as follows", ""]
    lines += [f"{'step' if i == 0 else '    '} {i:4d}: {s}" for i, s in enumerate(steps)]
    return "\n".join(lines + ["", "statistics:    0.00 seconds total time", ""])
