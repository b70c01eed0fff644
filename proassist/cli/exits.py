"""Exit codes of every command, in one place (the README lists them)."""

OK = 0  # a plan was found / the plan is valid
UNSOLVABLE = 1  # conformant: no plan exists; validate*: the plan is invalid; cff build: the build failed
BAD_INPUT = 2  # a PDDL, plan or option error (file:line:col: message on stderr)
LIMIT = 3  # a time, expansion or memory limit was reached before an answer (or before its validation finished)
NO_ASSISTANCE = 4  # solve: no assistive joint plan (the reason is printed)
RUNS_FAILED = 5  # batch: some runs ended in an error or a timeout (each line gives the reason)
EXCEEDS_PLANNER = 6  # the problem is past the planner's fixed limits (Conformant-FF's ff.h): rebuild it larger
PLANNER_FAILED = 7  # H's planner crashed or answered out of protocol, on a retry too (the message says how)
INTERNAL = 70  # a bug in proassist (please report it with the input)
IO_ERROR = 74  # an output could not be written (full disk, read-only folder, closed pipe); what was printed stands
HANGUP = 129  # SIGHUP (128 + 1): workers stopped, temporary folders removed
INTERRUPTED = 130  # Ctrl-C, SIGINT (128 + 2)
TERMINATED = 143  # SIGTERM (128 + 15), e.g. `kill` or `timeout`
