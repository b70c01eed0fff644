// Counterexample-guided planning for large beliefs (after CPCES, Grastien &
// Scala 2020): plan for a sample of the belief's states, check the plan on the
// whole belief, add states where it fails, repeat. A plan for a subset costs at
// most what one for the whole belief costs, so in optimal mode a sample plan
// that passes the check is optimal for the whole belief; a sample without a
// plan proves the belief unsolvable.
#pragma once
#include <memory>

#include "belief_input.hpp"
#include "evaluator.hpp"
#include "limits.hpp"
#include "plan_check.hpp"

namespace pa {

struct QueryStats {
    int iterations = 0;
    size_t sample = 0;
};

// Beliefs up to this size are searched whole, without sampling.
constexpr size_t WHOLE_BELIEF = 32;
// At most this many states join the sample per round.
constexpr size_t MAX_COUNTEREXAMPLES = 64;

class Planner {
public:
    explicit Planner(const Task& t);
    // enumerate: see check_plan (the default, or 0 to split every group: a test hook)
    Outcome solve(const BeliefInput& belief, Mode mode, const Limits& limits, QueryStats& stats,
                  long double enumerate = CHECK_BUDGET);

private:
    void reset_caches_if_large(const Limits& limits);
    const Task& task_;
    std::unique_ptr<StateStore> store_;
    std::unique_ptr<Evaluator> eval_;
};

}  // namespace pa
