"""What a run reads: files, or a model already loaded (the Python API's instances)."""

from __future__ import annotations

from ..pddl.loader import ConformantModel, MacoppModel, load_conformant, load_macopp


def macopp(problem, robot_domain: str | None = None, human_domain: str | None = None, strict: bool = False) -> tuple:
    """(MacoppModel, the name a record gives it): ``problem`` is a path or a MacoppModel
    (then already read, ``strict`` or not)."""
    model = problem if isinstance(problem, MacoppModel) else load_macopp(problem, robot_domain, human_domain, strict)
    return model, model.source


def conformant(domain, problem=None, strict: bool = False) -> tuple:
    """(ConformantModel, the name a record gives it): ``domain`` a ConformantModel, or
    the paths of a domain and a problem."""
    model = domain if isinstance(domain, ConformantModel) else load_conformant(domain, problem, strict)
    return model, model.source
