#include "plan_shorten.hpp"

#include <algorithm>
#include <map>

namespace pa {
namespace {

// The beliefs along the plan (explicit words, sorted unique), or empty if it fails.
using Belief = std::vector<Word>;

bool step(const Task& task, const Belief& b, int a, Belief& out) {
    int W = task.W;
    const Action& act = task.actions[a];
    size_t n = b.size() / W;
    std::vector<std::vector<Word>> next;
    next.reserve(n);
    std::vector<Word> buf(W);
    for (size_t i = 0; i < n; ++i) {
        if (!holds(act.pre, &b[i * W], W)) return false;
        apply_action(act, &b[i * W], buf.data(), W);
        next.push_back(buf);
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    out.clear();
    for (auto& s : next) out.insert(out.end(), s.begin(), s.end());
    return true;
}

// Do plan's steps from `from` on reach the goal from every state of b?
bool valid_from(const Task& task, const Belief& b0, const std::vector<int>& plan, size_t from) {
    Belief b = b0, nb;
    for (size_t t = from; t < plan.size(); ++t) {
        if (!step(task, b, plan[t], nb)) return false;
        b.swap(nb);
    }
    for (size_t i = 0; i < b.size(); i += task.W)
        if (!holds(task.goal, &b[i], task.W)) return false;
    return true;
}

}  // namespace

std::vector<int> shorten_plan(const Task& task, const StateStore& store, const std::vector<int>& states,
                              std::vector<int> plan, const Deadline& deadline) {
    int W = task.W;
    Belief b0;
    std::vector<std::vector<Word>> init;
    for (int id : states) init.emplace_back(store.get(id), store.get(id) + W);
    std::sort(init.begin(), init.end());
    for (auto& s : init) b0.insert(b0.end(), s.begin(), s.end());
    // loops: jump from the first visit of a belief to its last
    std::map<Belief, size_t> last;
    std::vector<Belief> along{b0};
    Belief b = b0, nb;
    for (int a : plan) {
        if (!step(task, b, a, nb)) return plan;  // not a plan for these states: leave it
        b.swap(nb);
        along.push_back(b);
    }
    for (size_t i = 0; i < along.size(); ++i) last[along[i]] = i;
    std::vector<int> cut;
    for (size_t i = 0; i < plan.size();) {
        size_t j = last[along[i]];
        if (j > i) {
            i = j;
            continue;
        }
        cut.push_back(plan[i]);
        ++i;
    }
    plan.swap(cut);
    // single steps, while any goes, from the last one back: dropping step i leaves the
    // beliefs before it as they were, so the rest is simulated from the one before i
    for (bool changed = true; changed;) {
        changed = false;
        along.assign(1, b0);
        for (size_t t = 0; t + 1 < plan.size(); ++t) {
            step(task, along.back(), plan[t], nb);
            along.push_back(nb);
        }
        for (size_t i = plan.size(); i-- > 0;) {
            if (deadline.passed()) return plan;  // valid as it is, only longer than it could be
            if (task.actions[plan[i]].cost >= 0 && valid_from(task, along[i], plan, i + 1)) {
                plan.erase(plan.begin() + static_cast<long>(i));
                changed = true;
            }
        }
    }
    return plan;
}

}  // namespace pa
