"""The compiled per-state heuristics (planner/pyext: LM-cut, h_max), where pip
install built them.

The Python code in lmcut.py and hmax.py is their specification and stays the
fallback: a checkout run without installing, ``compiled=False``, or
PROASSIST_PURE_PYTHON=1 (tests/test_kernels.py checks that both agree).
"""

from __future__ import annotations

import os

try:
    from . import _kernels
except ImportError:
    _kernels = None


def built() -> bool:
    return _kernels is not None


def kernel_class(name: str, compiled: bool | None):
    """The compiled class ``name``, or None for the Python code: by default compiled
    where built and not PROASSIST_PURE_PYTHON=1; ``compiled=True`` insists."""
    if compiled is None:
        compiled = built() and os.environ.get("PROASSIST_PURE_PYTHON", "") in ("", "0")
    if not compiled:
        return None
    if _kernels is None:
        raise RuntimeError("the compiled heuristics were not built (pip install . builds them)")
    return getattr(_kernels, name)
