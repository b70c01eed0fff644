"""Exit codes of every command, in one place (the README lists them)."""

OK = 0  # a plan was found / the plan is valid
UNSOLVABLE = 1  # conformant: no plan exists; validate*: the plan is invalid; cff build: the build failed
BAD_INPUT = 2  # a PDDL, plan or option error (file:line:col: message on stderr)
LIMIT = 3  # a time, expansion or memory limit was reached before an answer
NO_ASSISTANCE = 4  # solve: no assistive joint plan (the reason is printed)
RUNS_FAILED = 5  # batch: some runs ended in an error or a timeout (each line gives the reason)
EXCEEDS_PLANNER = 6  # the problem is past the planner's fixed limits (Conformant-FF's ff.h): rebuild it larger
INTERNAL = 70  # a bug in proassist (please report it with the input)
INTERRUPTED = 130  # Ctrl-C
