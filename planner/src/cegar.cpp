#include "cegar.hpp"

#include <algorithm>

#include "belief_search.hpp"
#include "plan_check.hpp"
#include "plan_shorten.hpp"

namespace pa {

namespace {
constexpr size_t CACHE_RESET_BYTES = size_t(1) << 30;
}

Planner::Planner(const Task& t)
    : task_(t), store_(std::make_unique<StateStore>(t.W)), eval_(std::make_unique<Evaluator>(t, *store_)) {}

void Planner::reset_caches_if_large(const Limits& limits) {
    size_t cap = CACHE_RESET_BYTES;
    if (limits.memory_mb > 0) cap = std::min(cap, (size_t(limits.memory_mb) << 20) / 4);
    if (store_->bytes() + eval_->bytes() <= cap) return;
    eval_.reset();
    store_ = std::make_unique<StateStore>(task_.W);
    eval_ = std::make_unique<Evaluator>(task_, *store_);
}

Outcome Planner::solve(const BeliefInput& belief, Mode mode, const Limits& limits, QueryStats& stats,
                       long double enumerate) {
    reset_caches_if_large(limits);
    Deadline deadline(limits.time_s);
    int W = task_.W;
    std::vector<int> sample;
    bool whole = !belief.product && belief.states.size() / W <= WHOLE_BELIEF;
    if (whole) {
        for (size_t i = 0; i < belief.states.size(); i += W) sample.push_back(store_->intern(&belief.states[i]));
    } else if (belief.product) {
        std::vector<Word> s(W);
        belief.compose(std::vector<int>(belief.comps.size(), 0), s.data(), W);
        sample.push_back(store_->intern(s.data()));
    } else {
        sample.push_back(store_->intern(belief.states.data()));
    }
    size_t input_bytes = (belief.states.size() + belief.base.size()) * sizeof(Word);
    for (const Component& c : belief.comps) input_bytes += (c.choices.size() + c.mask.size()) * sizeof(Word);
    Outcome total;
    while (true) {
        std::sort(sample.begin(), sample.end());
        sample.erase(std::unique(sample.begin(), sample.end()), sample.end());
        ++stats.iterations;
        stats.sample = sample.size();
        Limits left = limits;  // the expansion limit is for the whole query
        if (left.expansions >= 0) left.expansions = std::max(0L, limits.expansions - total.expanded);
        Outcome out = belief_search(task_, *store_, *eval_, sample, mode, left, deadline, input_bytes);
        total.expanded += out.expanded;
        total.generated += out.generated;
        out.expanded = total.expanded;
        out.generated = total.generated;
        if (out.status == Status::Solved && mode == Mode::Satisficing) {
            out.plan = shorten_plan(task_, *store_, sample, out.plan, deadline);
            out.cost = 0;
            for (int a : out.plan) out.cost += task_.actions[a].cost;
        }
        if (out.status != Status::Solved || whole) return out;
        // product beliefs: one per failing group of checks (several from a group decided by
        // case splitting), diverse by construction; listed
        // beliefs: as many as the sample has (geometric growth, few rounds), spread out
        size_t cex = belief.product ? MAX_COUNTEREXAMPLES : std::min(sample.size(), MAX_COUNTEREXAMPLES);
        CheckResult cr = check_plan(task_, belief, out.plan, cex, deadline, enumerate);
        if (!cr.decided) {  // only when time ran out: the check is exact and has no other bound
            out.status = Status::Limit;
            out.reason = "time";
            out.plan.clear();
            return out;
        }
        if (cr.counterexamples.empty()) return out;
        for (const auto& s : cr.counterexamples) sample.push_back(store_->intern(s.data()));
    }
}

}  // namespace pa
