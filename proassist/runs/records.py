"""The record of a solve run that ended without an answer: every key of
``solve --json`` (docs/format.md), empty, with the status and the reason.
``solve --json`` prints it on a limit; a batch writes it for a run that failed."""

from __future__ import annotations


def unfinished(status: str, reason: str) -> dict:
    return {
        "status": status, "reason": reason, "robot_plan": [], "human_plan": [], "unassisted_cost": None,
        "human_cost": None, "decrease_pct": None, "k": None, "joint_length": None, "objective": None,
        "iterations": None, "time_s": None, "steps": [], "valid": False,
    }
