// The query reader of the line protocol (docs/native-planner.md): the options
// of a "query ID ..." line and its belief body. Every field is checked like the
// task file's (fields.hpp): a bad query throws QueryError with a one-line
// message, answered "failed reason=protocol", and the stream stays in step.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "belief_input.hpp"
#include "limits.hpp"

namespace pa {

struct QueryError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

struct Query {
    std::string id;
    Mode mode = Mode::Optimal;
    Limits limits;
    std::string debug;  // "", or a test hook: "crash", "hang" (the pool's tests), "split"
    BeliefInput belief;
};

// The largest value of expansions= and beliefs=, and of memory_mb= (its bytes fit a size_t).
constexpr long MAX_OPTION = 1L << 62;
constexpr long MAX_MEMORY_MB = 1L << 40;

// key=value options (the fields after "query ID").
void read_options(const std::vector<std::string>& fields, Query& q);
// The body up to its "end" line, for a task of W words over nfluents fluents.
void read_belief(const std::vector<std::string>& lines, int W, int nfluents, BeliefInput& b);

}  // namespace pa
