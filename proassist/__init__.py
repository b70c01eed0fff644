"""proassist: planning for proactive assistance (MA-COPP, Kulkarni et al., AAAI-21).

The Python API (docs/api.md) is what this package exports: load an instance or a
conformant problem, ``solve``, ``evaluate``, ``validate_joint_plan``, ``plan_conformant``,
``validate_conformant_plan``, and
the configurations and results they take and give. It is imported on first use, so
``import proassist`` stays cheap.

Data flows one way, one sub-package per stage (docs/architecture.md):
pddl -> ground -> belief -> planners -> search -> validate -> runs -> experiments ->
report -> cli.
"""

__version__ = "0.1.0"

__all__ = [
    "load_instance", "instance_from_strings", "load_conformant_problem", "conformant_from_strings",
    "solve", "evaluate", "validate_joint_plan", "plan_conformant", "validate_conformant_plan",
    "Instance", "ConformantProblem", "SolveResult", "EvaluateResult", "Validation", "ConformantResult",
    "LimitReached", "SolveConfig", "EvaluateConfig", "ConformantConfig", "ValidateConfig",
    "JointValidateConfig", "SearchParams", "PlannerConfig", "InputError", "PDDLError", "OptionError",
]

_WHERE = {"PlannerConfig": "planners.config", "InputError": "pddl.errors", "PDDLError": "pddl.errors",
          "OptionError": "config", "SolveConfig": "runs.config", "EvaluateConfig": "runs.config",
          "ConformantConfig": "runs.config", "ValidateConfig": "runs.config",
          "JointValidateConfig": "runs.config", "SearchParams": "search.params"}


def __getattr__(name: str):
    if name not in __all__:
        raise AttributeError(f"module 'proassist' has no attribute {name!r}")
    import importlib

    module = importlib.import_module(f".{_WHERE.get(name, 'api')}", __name__)
    return getattr(module, name)


def __dir__():
    return sorted(list(globals()) + __all__)
