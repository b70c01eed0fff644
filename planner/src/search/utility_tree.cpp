#include "utility_tree.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace pa::search {

void Instance::finish() {
    int tokens = 0;
    for (const RobotAction& ra : robot) {
        if (ra.view == View::Token) tokens = std::max(tokens, ra.token + 1);
        if (ra.view == View::Variant && (ra.veffect < 0 || ra.veffect >= int(effects.size())))
            throw std::invalid_argument("a belief variant without its effect tree");
    }
    by_token.assign(tokens, {});
    for (size_t i = 0; i < robot.size(); ++i)
        if (robot[i].view == View::Token) {
            if (robot[i].token < 0) throw std::invalid_argument("a token view without its token");
            by_token[robot[i].token].push_back(int(i));
        }
    for (const EffectNode& e : effects)
        for (int part : e.parts)
            if (part < 0 || part >= int(effects.size())) throw std::invalid_argument("an effect tree out of range");
}

UtilityTree::UtilityTree(const Instance& inst, const Params& p)
    : inst_(inst), p_(p), rng_(p.seed), side_(inst.side), side_target_(inst.side_target),
      help_target_(inst.help_target), states_(inst.W), beliefs_(inst.W), buf_(inst.W),
      buf2_(inst.W) {}

int UtilityTree::successor(const Action& a, int state) {
    apply_action(a, states_.get(state), buf_.data(), inst_.W);
    return states_.intern(buf_.data());
}

void UtilityTree::outcomes(int n, const Word* s, std::vector<Words>& out) const {
    const int W = inst_.W;
    const EffectNode& e = inst_.effects[n];
    auto pair_of = [W](const Word* add, const Word* del) {
        Words w(2 * W, 0);
        if (add) std::copy(add, add + W, w.begin());
        if (del) std::copy(del, del + W, w.begin() + W);
        return w;
    };
    switch (e.kind) {
    case EffectNode::Sets:
        out.push_back(pair_of(e.add.data(), e.del.data()));
        return;
    case EffectNode::Unknown:
        out.push_back(pair_of(e.add.data(), nullptr));
        out.push_back(pair_of(nullptr, e.add.data()));
        return;
    case EffectNode::When:
        if (dnf_holds(e.cond, s, W))
            outcomes(e.parts[0], s, out);
        else
            out.push_back(pair_of(nullptr, nullptr));
        return;
    case EffectNode::OneOf:
        for (int part : e.parts) outcomes(part, s, out);
        return;
    case EffectNode::All: {
        std::vector<Words> acc{pair_of(nullptr, nullptr)}, mine, next;
        for (int part : e.parts) {
            mine.clear();
            outcomes(part, s, mine);
            next.clear();
            for (const Words& a : acc)
                for (const Words& b : mine) {
                    Words c(2 * W);
                    for (int i = 0; i < 2 * W; ++i) c[i] = a[i] | b[i];
                    next.push_back(std::move(c));
                }
            std::sort(next.begin(), next.end());
            next.erase(std::unique(next.begin(), next.end()), next.end());
            acc.swap(next);
        }
        for (Words& w : acc) out.push_back(std::move(w));
        return;
    }
    }
}

// B_t from B_{t-1} after R executed ra (belief/update.py's update)
int UtilityTree::update(int belief, const RobotAction& ra, int true_next) {
    const int W = inst_.W;
    std::vector<Word>& out = scratch_;
    out.clear();
    const int n = beliefs_.count(belief);
    const Word* b = beliefs_.states(belief);  // stays valid: nothing is interned until the end
    auto add = [&](const Word* s) { out.insert(out.end(), s, s + W); };
    switch (ra.view) {
    case View::Variant: {
        std::vector<Words> outs;
        for (int k = 0; k < n; ++k) {
            const Word* w = b + size_t(k) * W;
            if (!dnf_holds(ra.vpre, w, W)) continue;
            outs.clear();
            outcomes(ra.veffect, w, outs);
            for (const Words& o : outs) {
                for (int i = 0; i < W; ++i) buf2_[i] = (w[i] & ~o[W + i]) | o[i];
                add(buf2_.data());
            }
        }
        break;
    }
    case View::Null:
        out.assign(b, b + size_t(n) * W);
        break;
    case View::Token:
        for (int k = 0; k < n; ++k) {
            const Word* s = b + size_t(k) * W;
            for (int c : inst_.by_token[ra.token]) {
                const Action& a = inst_.robot[c].act;
                if (!holds(a.pre, s, W)) continue;
                apply_action(a, s, buf2_.data(), W);
                add(buf2_.data());
            }
        }
        break;
    case View::Full:
        for (int k = 0; k < n; ++k) {
            const Word* s = b + size_t(k) * W;
            if (!holds(ra.act.pre, s, W)) continue;
            apply_action(ra.act, s, buf2_.data(), W);
            add(buf2_.data());
        }
        break;
    }
    if (ra.observes) {
        const Word* t = states_.get(true_next);
        size_t kept = 0;
        for (size_t k = 0; k < out.size(); k += W) {
            bool same = true;
            for (int i = 0; i < W && same; ++i) same = ((out[k + i] ^ t[i]) & ra.observe[i]) == 0;
            if (same) std::copy(out.begin() + k, out.begin() + k + W, out.begin() + kept), kept += W;
        }
        out.resize(kept);
    }
    return beliefs_.intern(out);
}

int UtilityTree::projected(int belief) {
    auto hit = projection_.find(belief);
    if (hit != projection_.end()) return hit->second;
    const int W = inst_.W;
    bool merging = false;
    for (int i = 0; i < W; ++i) merging |= inst_.free[i] != 0;
    const int n = beliefs_.count(belief);
    const Word* b = beliefs_.states(belief);
    std::vector<Word>& out = scratch_;
    out.assign(size_t(n) * W, 0);
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < W; ++i) out[size_t(k) * W + i] = b[size_t(k) * W + i] & inst_.mask[i];
    if (merging) {  // planners/world_merge.py: one world per core, its free goal fluents folded
        std::vector<std::pair<Words, Words>> by_core;
        for (int k = 0; k < n; ++k) {
            Words x(out.begin() + size_t(k) * W, out.begin() + size_t(k + 1) * W), core(W);
            for (int i = 0; i < W; ++i) core[i] = x[i] & ~inst_.free[i];
            by_core.emplace_back(std::move(core), std::move(x));
        }
        std::stable_sort(by_core.begin(), by_core.end(),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
        out.clear();
        for (size_t i = 0; i < by_core.size();) {
            Words m = by_core[i].second;
            size_t j = i + 1;
            for (; j < by_core.size() && by_core[j].first == by_core[i].first; ++j) {
                const Words& s = by_core[j].second;
                for (int w = 0; w < W; ++w)
                    m[w] = by_core[i].first[w] | (m[w] & s[w] & inst_.all_true[w]) | ((m[w] | s[w]) & inst_.any_true[w]);
            }
            out.insert(out.end(), m.begin(), m.end());
            i = j;
        }
    }
    int p = beliefs_.intern(out);
    projection_[belief] = p;
    return p;
}

const std::vector<int>& UtilityTree::untried(int n) {
    Node& node = nodes_[n];
    if (!node.untried_known) {
        node.untried_known = true;
        if (node.depth + 1 < p_.budget && beliefs_.count(node.belief) > 0)
            for (size_t i = 0; i < inst_.robot.size(); ++i)
                if (applicable(inst_.robot[i].act, node.state)) node.untried.push_back(int(i));
    }
    return nodes_[n].untried;
}

int UtilityTree::pick(int n) {
    std::vector<int>& un = nodes_[n].untried;
    if (!(p_.guided && inst_.has_side)) {
        int j = int(rng_.randrange(uint32_t(un.size())));
        int i = un[j];
        un.erase(un.begin() + j);
        return i;
    }
    if (!nodes_[n].h_known) {
        nodes_[n].h_known = true;
        std::vector<double> dist;
        for (int i : un) dist.push_back(side_goal_h(successor(inst_.robot[i].act, nodes_[n].state)));
        nodes_[n].untried_h = std::move(dist);
    }
    std::vector<double>& dist = nodes_[n].untried_h;
    double best = *std::min_element(dist.begin(), dist.end());
    std::vector<int> ties;
    for (size_t j = 0; j < dist.size(); ++j)
        if (dist[j] == best) ties.push_back(int(j));
    int j = ties[rng_.randrange(uint32_t(ties.size()))];
    int i = un[j];
    dist.erase(dist.begin() + j);
    un.erase(un.begin() + j);
    return i;
}

// h_max of a true state to R's side goal (guidance.py's HMax, remembered by state as it is)
double UtilityTree::side_goal_h(int state) {
    auto hit = side_h_.find(state);
    if (hit != side_h_.end()) return hit->second;
    const Word* s = states_.get(state);
    return side_h_[state] = side_.compute([s](int f) { return test_bit(s, f); });
}

bool UtilityTree::dominated(int child, int by) const {
    const Node &c = nodes_[child], &b = nodes_[by];
    if (c.state != b.state || c.k < b.k) return false;
    return beliefs_.contains(b.belief, states_.get(b.state)) && beliefs_.subset(b.belief, c.belief);
}

// mcts.py's _ask_children: the children's projected beliefs, into the round's batch
void UtilityTree::speculate(int n) {
    nodes_[n].speculated = true;
    for (int i : std::vector<int>(untried(n))) {
        const RobotAction& ra = inst_.robot[i];
        gather(update(nodes_[n].belief, ra, successor(ra.act, nodes_[n].state)));
    }
}

// mcts.py's _gather: whether the planner has to be asked about the belief's projection
// for this search; then it is in the round's batch
bool UtilityTree::gather(int belief) {
    if (beliefs_.count(belief) == 0) return false;
    int proj = projected(belief);
    if (answers_.count(proj)) return false;
    if (std::find(round_.begin(), round_.end(), proj) == round_.end()) round_.push_back(proj);
    return true;
}

bool UtilityTree::ask_round(const Ask& ask) {
    std::vector<int> batch;
    batch.swap(round_);
    if (batch.empty()) return true;
    std::vector<Answer> got;
    if (!ask(batch, got) || got.size() != batch.size()) return false;
    for (size_t j = 0; j < batch.size(); ++j) (got[j].cacheable ? answers_ : failed_).emplace(batch[j], std::move(got[j]));
    return true;
}

int UtilityTree::expand(int n) {
    untried(n);
    if (p_.speculate && !nodes_[n].speculated) speculate(n);
    while (!nodes_[n].untried.empty()) {
        int i = pick(n);
        const RobotAction& ra = inst_.robot[i];
        const Node& parent = nodes_[n];
        int next = successor(ra.act, parent.state);
        int belief = update(parent.belief, ra, next);
        ++generated_;
        int step = (p_.count_observable_only && ra.view == View::Null && !ra.observes) ? 0 : 1;
        nodes_.emplace_back(next, belief, parent.depth + 1, parent.k + step, n, i);
        int c = int(nodes_.size()) - 1;
        auto seen = table_.find(key(next, belief));
        if ((seen != table_.end() && seen->second <= nodes_[c].k) || dominated(c, n)) {
            nodes_.pop_back();
            continue;
        }
        table_[key(next, belief)] = nodes_[c].k;
        nodes_[n].children.emplace_back(i, c);
        nodes_[c].exhausted = untried(c).empty();
        return c;
    }
    return -1;
}

// selection.py's select_child: the child with the highest UCT score among those not
// exhausted and evaluated (ties: the first expanded), -1 for none
int UtilityTree::select_child(int n, int it) const {
    const double eps = p_.epsilon, C = p_.exploration, loss = -p_.epsilon * p_.failure_cost;
    const double log_it = std::log(double(std::max(it, 1)));
    int best = -1;
    double best_score = -HUGE_VAL;
    for (const auto& [action, c] : nodes_[n].children) {
        const Node& ch = nodes_[c];
        if (ch.exhausted || ch.eval < 0) continue;
        double visits = ch.visits, u = ch.utility;
        if (ch.pending) visits += ch.pending, u += ch.pending * loss;  // the round's virtual losses
        double score = visits == 0 ? HUGE_VAL : u / (visits + eps) + C * std::sqrt(log_it / visits);
        if (score > best_score) {
            best = c;
            best_score = score;
        }
    }
    return best;
}

// mcts.py's _select
int UtilityTree::select(int it) {
    int n = 0;
    while (untried(n).empty()) {
        int next = select_child(n, it);
        if (next < 0) return nodes_[n].pending ? -1 : n;
        n = next;
    }
    return n;
}

void UtilityTree::pend(int n, int d) {
    for (; n >= 0; n = nodes_[n].parent) nodes_[n].pending += d;
}

bool UtilityTree::evaluate(int n, const Ask& ask) {
    ++evaluations_;
    int e = evaluation_of(nodes_[n].state, nodes_[n].belief, ask);
    if (e < 0) return false;
    nodes_[n].eval = e;
    evals_[e].in_tree = true;
    return true;
}

int UtilityTree::evaluation_of(int state, int belief, const Ask& ask) {
    const int proj = projected(belief);
    uint64_t k = key(state, proj);
    auto hit = eval_of_.find(k);
    if (hit != eval_of_.end()) return hit->second;
    Evaluation ev;
    if (!judge(state, belief, proj, ask, ev)) return -1;
    evals_.push_back(ev);
    return eval_of_[k] = int(evals_.size()) - 1;
}

// evaluation.py's judge
bool UtilityTree::judge(int state, int belief, int proj, const Ask& ask, Evaluation& ev) {
    if (beliefs_.count(belief) == 0) {
        ev.reason = Reason::EmptyBelief;
        return true;
    }
    const Answer* got = nullptr;
    auto known = answers_.find(proj);
    if (known != answers_.end()) got = &known->second;
    auto failed = judging_batch_ ? failed_.find(proj) : failed_.end();
    if (!got && failed != failed_.end()) got = &failed->second;
    std::vector<Answer> fresh;
    if (!got) {
        if (!ask({proj}, fresh) || fresh.size() != 1) return false;
        if (fresh[0].cacheable)
            got = &answers_.emplace(proj, fresh[0]).first->second;
        else if (judging_batch_)
            got = &failed_.emplace(proj, fresh[0]).first->second;
        else
            got = &fresh[0];
    }
    const Answer& r = *got;
    ev.answer = r.id;
    if (!r.solved) {
        ev.reason = Reason::Planner;
        return true;
    }
    ev.cost = r.cost;
    if (!(r.cost < inst_.unassisted)) {
        ev.reason = Reason::NotCheaper;
        return true;
    }
    if (!reaches_goal(state, r.plan)) {
        ev.reason = Reason::MissesGoal;
        return true;
    }
    ev.success = true;
    if (inst_.has_robot_goal && !dnf_holds(inst_.robot_goal, states_.get(state), inst_.W)) {
        ev.reason = Reason::SideGoalOpen;
        return true;
    }
    ev.valid = true;
    return true;
}

bool UtilityTree::reaches_goal(int state, const std::vector<int>& plan) {
    const int W = inst_.W;
    Words a(states_.get(state), states_.get(state) + W), b(W);
    for (int i : plan) {
        if (i < 0 || i >= int(inst_.human.size()) || !holds(inst_.human[i].pre, a.data(), W)) return false;
        apply_action(inst_.human[i], a.data(), b.data(), W);
        a.swap(b);
    }
    return dnf_holds(inst_.goal, a.data(), W);
}

double UtilityTree::value(int n) const {
    const Node& node = nodes_[n];
    const Evaluation& ev = evals_[node.eval];
    if (ev.success) return p_.reward - p_.epsilon * (p_.alpha * node.k + (1.0 - p_.alpha) * ev.cost);
    return -p_.epsilon * p_.failure_cost;
}

void UtilityTree::backpropagate(int n, double v) {
    bool valid = evals_[nodes_[n].eval].valid;
    for (; n >= 0; n = nodes_[n].parent) {
        Node& node = nodes_[n];
        node.visits += 1;
        node.utility += v;
        if (valid && v > node.best_valid) node.best_valid = v;
    }
}

void UtilityTree::mark_exhausted(int n) {
    for (; n >= 0; n = nodes_[n].parent) {
        if (!untried(n).empty()) return;
        for (const auto& [action, c] : nodes_[n].children)
            if (!nodes_[c].exhausted) return;
        nodes_[n].exhausted = true;
    }
}

int UtilityTree::run(int root_state, int root_belief, const Ask& ask, const Stop& stop) {
    nodes_.clear();
    table_.clear();
    round_.clear();
    failed_.clear();
    judging_batch_ = false;
    completion_ = Candidate();
    nodes_.emplace_back(root_state, root_belief, 0, 0, -1, -1);
    table_[key(root_state, root_belief)] = 0;
    using clock = std::chrono::steady_clock;
    const auto deadline = clock::now() + std::chrono::duration_cast<clock::duration>(
                                             std::chrono::duration<double>(p_.time_limit));
    int it = 0;
    while (it < p_.iterations) {
        // mcts.py's run: a round of iterations until Q beliefs wait for H's planner
        std::vector<int> waiting;
        const int done = it;
        while (it < p_.iterations && int(round_.size()) < p_.query_batch) {
            if (nodes_[0].exhausted || (p_.time_limit > 0 && clock::now() > deadline)) break;
            int n = select(it + 1);
            if (n < 0) break;  // only the round's waiting leaves are left to descend to
            ++it;
            int c = expand(n);
            if (c < 0) {
                mark_exhausted(n);
            } else if (!gather(nodes_[c].belief)) {  // answered already: no need to wait
                if (!evaluate_leaf(c, ask)) return -1;
            } else {
                waiting.push_back(c);
                pend(c, 1);
            }
            if (stop && stop(it)) return -1;
        }
        if (it == done) break;
        failed_.clear();
        judging_batch_ = true;
        if (!ask_round(ask)) return -1;
        for (int c : waiting) {
            pend(c, -1);
            if (!evaluate_leaf(c, ask)) return -1;
        }
        judging_batch_ = false;
        failed_.clear();
    }
    return it;
}

bool UtilityTree::evaluate_leaf(int c, const Ask& ask) {
    if (!evaluate(c, ask)) return false;
    const Evaluation ev = evals_[nodes_[c].eval];
    if (p_.complete && ev.success) {
        if (side_target_.exists && !ev.valid && !complete(c, side_target_, ask)) return false;
        if (help_target_.exists && !complete(c, help_target_, ask)) return false;
    }
    backpropagate(c, value(c));
    return true;
}

// h_add of a state to the target over R's unary operators (search/completion.py's
// additive: the least fixpoint, every operator's sum taken in the same order)
double UtilityTree::distance(Target& target, int state) {
    auto hit = target.distance.find(state);
    if (hit != target.distance.end()) return hit->second;
    const UnaryHMax& o = side_;
    const Word* s = states_.get(state);
    std::vector<double> d(o.n, HUGE_VAL);
    for (int f = 0; f < o.n; ++f)
        if (test_bit(s, f)) d[f] = 0.0;
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t u = 0; u < o.conds.size(); ++u) {
            double c = o.costs[u];
            for (int f : o.conds[u]) c += d[f];
            if (c >= HUGE_VAL) continue;
            for (int g : o.adds[u])
                if (c < d[g]) {
                    d[g] = c;
                    changed = true;
                }
        }
    }
    double best = HUGE_VAL;
    for (const std::vector<int>& term : target.goal) {
        double c = 0.0;
        for (int f : term) c += d[f];
        best = std::min(best, c);
    }
    return target.distance[state] = best;
}

// An act that leaves the true state as it is and that H perceives (fully, or through
// :observe): a display or a report, which can only tell her something.
bool UtilityTree::revealing(const RobotAction& ra) const {
    return ra.act.effects.empty() && (ra.observes || ra.view == View::Full);
}

// search/completion.py's complete: the target completed greedily from node c, and the
// completion with a revealing act at its last point where one applies; valid ends are
// offered as candidates.
bool UtilityTree::complete(int c, Target& target, const Ask& ask) {
    int state = nodes_[c].state, belief = nodes_[c].belief, depth = nodes_[c].depth, k = nodes_[c].k;
    std::vector<int> acts, states{state}, beliefs{belief};
    double h = distance(target, state);
    while (h > 0 && depth + 1 < p_.budget) {
        int best = -1, best_state = -1;
        double best_h = h;
        for (size_t i = 0; i < inst_.robot.size(); ++i) {
            if (!applicable(inst_.robot[i].act, state)) continue;
            int next = successor(inst_.robot[i].act, state);
            double hn = distance(target, next);
            if (hn < best_h) {
                best = int(i);
                best_state = next;
                best_h = hn;
            }
        }
        if (best < 0) break;  // stuck: no action brings R closer
        const RobotAction& ra = inst_.robot[best];
        belief = update(belief, ra, best_state);
        if (beliefs_.count(belief) == 0) return true;
        state = best_state;
        h = best_h;
        ++depth;
        k += (p_.count_observable_only && ra.view == View::Null && !ra.observes) ? 0 : 1;
        acts.push_back(best);
        states.push_back(state);
        beliefs.push_back(belief);
    }
    if (h > 0 && !(target.partial && !acts.empty())) return true;
    if (!offer(c, acts, state, belief, k, ask)) return false;
    if (depth + 1 >= p_.budget) return true;
    for (int j = int(acts.size()); j >= 0; --j) {
        bool any = false;
        for (size_t i = 0; i < inst_.robot.size(); ++i) {
            const RobotAction& ra = inst_.robot[i];
            if (!revealing(ra) || !applicable(ra.act, states[j])) continue;
            any = true;
            std::vector<int> tail(acts.begin(), acts.begin() + j);
            tail.push_back(int(i));
            int bel = update(beliefs[j], ra, states[j]);
            for (size_t t = j; t < acts.size() && beliefs_.count(bel) > 0; ++t) {
                bel = update(bel, inst_.robot[acts[t]], states[t + 1]);
                tail.push_back(acts[t]);
            }
            if (beliefs_.count(bel) > 0 && !offer(c, tail, state, bel, k + 1, ask)) return false;
        }
        if (any) break;
    }
    return true;
}

bool UtilityTree::offer(int c, const std::vector<int>& tail, int state, int belief, int k, const Ask& ask) {
    int e = evaluation_of(state, belief, ask);
    if (e < 0) return false;
    if (!evals_[e].valid) return true;
    double j = p_.alpha * k + (1.0 - p_.alpha) * evals_[e].cost;
    if (completion_.found && !(j < completion_.j || (j == completion_.j && k < completion_.k))) return true;
    completion_.found = true;
    completion_.j = j;
    completion_.cost = evals_[e].cost;
    completion_.k = k;
    completion_.path.clear();
    for (int n = c; n > 0; n = nodes_[n].parent) completion_.path.push_back(nodes_[n].action);
    std::reverse(completion_.path.begin(), completion_.path.end());
    completion_.path.insert(completion_.path.end(), tail.begin(), tail.end());
    return true;
}

int UtilityTree::best_node(int best_children, bool rank_by_mean) const {
    const double eps = p_.epsilon;
    int best = -1;
    double best_j = 0.0;
    int best_k = 0;
    long order = 0, best_order = 0;
    std::vector<int> queue{0};
    std::vector<int> kids;
    for (size_t head = 0; head < queue.size(); ++head) {
        int n = queue[head];
        ++order;
        const Node& node = nodes_[n];
        if (n != 0 && node.eval >= 0 && evals_[node.eval].valid) {
            double j = p_.alpha * node.k + (1.0 - p_.alpha) * evals_[node.eval].cost;
            if (best < 0 || std::make_tuple(j, node.k, order) < std::make_tuple(best_j, best_k, best_order)) {
                best = n;
                best_j = j;
                best_k = node.k;
                best_order = order;
            }
        }
        kids.clear();
        for (const auto& [action, c] : node.children) kids.push_back(c);
        auto mean = [&](int c) { return nodes_[c].utility / (nodes_[c].visits + eps); };
        std::stable_sort(kids.begin(), kids.end(), [&](int a, int b) {
            if (!rank_by_mean && nodes_[a].best_valid != nodes_[b].best_valid)
                return nodes_[a].best_valid > nodes_[b].best_valid;
            if (mean(a) != mean(b)) return mean(a) > mean(b);
            return nodes_[a].visits > nodes_[b].visits;
        });
        for (int i = 0; i < int(kids.size()) && i < best_children; ++i) queue.push_back(kids[i]);
    }
    return best;
}

}  // namespace pa::search
