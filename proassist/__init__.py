"""proassist: planning for proactive assistance (MA-COPP, Kulkarni et al., AAAI-21).

Data flows one way, one sub-package per stage:
pddl (text -> parsed model) -> ground (ground task, bitset states) -> belief
(B0, H's belief update) -> planners (H's conformant planners) -> search (R's MCTS
and secondary search) -> validate (independent checks) -> report (tables, plots).
"""

__version__ = "0.1.0"
