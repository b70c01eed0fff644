"""A cap on the process's memory, so that a search that outgrows the machine ends
in a reported limit (exit 3) instead of the kernel's OOM killer taking the run and
its answer with it (the reference planner on ipc08-blocks-4 reached 24 GiB in
565 s on the 24 GiB test machine, 2026-12-15, and was killed)."""

from __future__ import annotations

import os

try:
    import resource
except ImportError:  # not on POSIX: no cap, as before
    resource = None


def default_gib() -> float | None:
    """Three quarters of the physical memory, or None where it is unknown."""
    try:
        return 0.75 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    except (ValueError, OSError, AttributeError):
        return None


def cap_memory(gib: float | None) -> bool:
    """Limit this process's address space (and its children's: the native workers
    inherit it) to ``gib`` GiB; allocations beyond it raise MemoryError, which the
    planners answer as a memory limit. A hard limit lower than asked is kept.
    Whether a cap is in force."""
    if resource is None or gib is None or gib <= 0:
        return False
    want = int(gib * 2**30)
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        want = min(want, hard)
    if soft == resource.RLIM_INFINITY or want < soft:
        resource.setrlimit(resource.RLIMIT_AS, (want, hard))
    return True


def cap_run(gib: float | None, share: int = 1) -> bool:
    """The cap a run's ``--memory-limit`` asks for: None, 3/4 of the physical memory
    divided among ``share`` runs at once; 0, none. Whether a cap is in force."""
    if gib is None:
        default = default_gib()
        gib = None if default is None else default / share
    return cap_memory(gib)
