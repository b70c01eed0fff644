#include "belief_search.hpp"

#include <algorithm>
#include <cstring>
#include <queue>
#include <tuple>

namespace pa {
namespace {

struct Node {
    size_t off;
    int len;
    int parent;
    int action;
    double g;
    uint64_t hash;
};

uint64_t hash_ids(const int* ids, int n) {
    uint64_t h = 0xcbf29ce484222325ULL ^ static_cast<uint64_t>(n);
    for (int i = 0; i < n; ++i) {
        h ^= static_cast<uint64_t>(ids[i]);
        h *= 0x100000001b3ULL;
        h ^= h >> 29;
    }
    return h;
}

// Beliefs stored once; open addressing over node ids.
class BeliefTable {
public:
    BeliefTable() { slots_.assign(1 << 12, -1); }
    std::vector<Node> nodes;
    std::vector<int> pool;
    const int* ids(int node) const { return pool.data() + nodes[node].off; }
    // Existing node with these ids, or -1.
    int find(const int* ids, int n, uint64_t h) const {
        size_t mask = slots_.size() - 1;
        for (size_t i = h & mask;; i = (i + 1) & mask) {
            int k = slots_[i];
            if (k < 0) return -1;
            const Node& nd = nodes[k];
            if (nd.hash == h && nd.len == n && std::memcmp(this->ids(k), ids, n * sizeof(int)) == 0) return k;
        }
    }
    int insert(const int* ids, int n, uint64_t h, int parent, int action, double g) {
        int k = static_cast<int>(nodes.size());
        nodes.push_back({pool.size(), n, parent, action, g, h});
        pool.insert(pool.end(), ids, ids + n);
        place(k);
        if (nodes.size() * 2 > slots_.size()) {
            slots_.assign(slots_.size() * 2, -1);
            for (int j = 0; j < static_cast<int>(nodes.size()); ++j) place(j);
        }
        return k;
    }
    size_t bytes() const {
        return nodes.capacity() * sizeof(Node) + pool.capacity() * sizeof(int) + slots_.capacity() * sizeof(int);
    }

private:
    void place(int k) {
        size_t mask = slots_.size() - 1;
        size_t i = nodes[k].hash & mask;
        while (slots_[i] >= 0) i = (i + 1) & mask;
        slots_[i] = k;
    }
    std::vector<int> slots_;
};

struct Entry {
    double key1, key2;
    long tie;
    int node;
    double g;  // g when pushed (A*: stale if the node got cheaper since)
    bool operator>(const Entry& o) const { return std::tie(key1, key2, tie) > std::tie(o.key1, o.key2, o.tie); }
};
using Open = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

class Search {
public:
    Search(const Task& t, StateStore& s, Evaluator& e, Mode m, const Limits& l, const Deadline& d, size_t base)
        : task_(t), store_(s), eval_(e), mode_(m), lim_(l), deadline_(d), base_bytes_(base) {}

    Outcome run(const std::vector<int>& start) {
        int n0 = static_cast<int>(start.size());
        BeliefValue v = value(start.data(), n0);
        if (v.h == INF) return done(Status::Unsolvable, "dead-end");
        int root = table_.insert(start.data(), n0, hash_ids(start.data(), n0), -1, -1, 0);
        if (mode_ == Mode::Optimal) return astar(root, v);
        Outcome o = enforced_hill_climbing(start, v);
        if (o.status != Status::Unsolvable) return o;
        return lazy_greedy(root, v);  // hill climbing hit a dead end or a plateau it cannot leave
    }

private:
    // A*, eager evaluation, reopening on cheaper paths.
    Outcome astar(int root, BeliefValue v) {
        push(open_, root, v.h + 0, v.h);
        std::vector<int> succ;
        while (!open_.empty()) {
            Entry e = open_.top();
            open_.pop();
            int node = e.node;
            if (e.g > table_.nodes[node].g) continue;  // stale
            if (is_goal(node)) return solution(node);
            if (Outcome o; over_limit(o)) return o;
            ++expanded_;
            for (int a = 0; a < static_cast<int>(task_.actions.size()); ++a) {
                if (!successor(node, a, succ)) continue;
                ++generated_;
                if ((generated_ & 15) == 0 && deadline_.passed()) return done(Status::Limit, "time");
                double g = table_.nodes[node].g + task_.actions[a].cost;
                int n = static_cast<int>(succ.size());
                uint64_t h = hash_ids(succ.data(), n);
                int k = table_.find(succ.data(), n, h);
                if (k >= 0 && g >= table_.nodes[k].g) continue;
                BeliefValue bv = value(succ.data(), n);
                if (bv.h == INF) continue;
                if (k >= 0) {  // cheaper path: reopen
                    table_.nodes[k].g = g;
                    table_.nodes[k].parent = node;
                    table_.nodes[k].action = a;
                } else {
                    k = table_.insert(succ.data(), n, h, node, a, g);
                }
                push(open_, k, g + bv.h, bv.h);
            }
        }
        return done(Status::Unsolvable, "exhausted");
    }

    // Greedy best-first with lazy evaluation: a belief is evaluated when it is
    // taken from an open list, its successors enter with its value; helpful
    // successors also enter the preferred list, which is taken from alternately
    // and 1000 times in a row after each new best value.
    Outcome lazy_greedy(int root, BeliefValue v) {
        push(open_, root, v.h, v.tie);
        std::vector<int> succ;
        std::vector<char> preferred(task_.actions.size(), 0);
        std::vector<char> closed;
        double best = INF;
        long boost = 0, turn = 0;
        while (!open_.empty() || !pref_.empty()) {
            Open* q = &open_;
            if (!pref_.empty() && (boost > 0 || (++turn & 1) == 0 || open_.empty())) q = &pref_;
            if (boost > 0 && q == &pref_) --boost;
            int node = q->top().node;
            q->pop();
            if (closed.size() <= static_cast<size_t>(node)) closed.resize(node + 1, 0);
            if (closed[node]) continue;
            closed[node] = 1;
            const int* ids = table_.ids(node);
            int len = table_.nodes[node].len;
            std::vector<int> helpful;
            BeliefValue bv = value(ids, len, &helpful);
            if (bv.h == INF) continue;
            if (is_goal(node)) return solution(node);
            if (Outcome o; over_limit(o)) return o;
            if (bv.h < best) {
                best = bv.h;
                boost += 1000;
            }
            ++expanded_;
            for (int a : helpful) preferred[a] = 1;
            // helpful actions first, so they win ties
            std::vector<int> order(helpful);
            for (int a = 0; a < static_cast<int>(task_.actions.size()); ++a)
                if (!preferred[a]) order.push_back(a);
            for (int a : order) {
                if (!successor(node, a, succ)) continue;
                ++generated_;
                if ((generated_ & 15) == 0 && deadline_.passed()) return done(Status::Limit, "time");
                int n = static_cast<int>(succ.size());
                uint64_t h = hash_ids(succ.data(), n);
                if (table_.find(succ.data(), n, h) >= 0) continue;
                int k = table_.insert(succ.data(), n, h, node, a, table_.nodes[node].g + task_.actions[a].cost);
                push(open_, k, bv.h, bv.tie);
                if (preferred[a]) push(pref_, k, bv.h, bv.tie);
            }
            for (int a : helpful) preferred[a] = 0;
        }
        return done(Status::Unsolvable, "exhausted");
    }

    // Enforced hill-climbing on helpful actions (as in FF and Conformant-FF):
    // breadth-first from the current belief until a strictly better one, commit
    // to it, repeat. Unsolvable here only means "fall back to best-first".
    Outcome enforced_hill_climbing(const std::vector<int>& start, BeliefValue v) {
        std::vector<int> cur = start, succ, plan;
        std::vector<int> cur_helpful;
        value(cur.data(), static_cast<int>(cur.size()), &cur_helpful);
        double cost = 0;
        while (true) {
            std::vector<std::vector<int>> helpful_of{cur_helpful};
            BeliefTable local;
            int root = local.insert(cur.data(), static_cast<int>(cur.size()),
                                    hash_ids(cur.data(), static_cast<int>(cur.size())), -1, -1, 0);
            if (all_goal(local.ids(root), local.nodes[root].len)) {
                Outcome o = done(Status::Solved, "");
                o.plan = plan;
                o.cost = cost;
                return o;
            }
            int found = -1;
            for (size_t next = 0; next < local.nodes.size() && found < 0; ++next) {
                int node = static_cast<int>(next);
                if (Outcome o; over_limit(o)) return o;
                ++expanded_;
                std::vector<int> helpful = std::move(helpful_of[node]);
                for (int a : helpful) {
                    if (!successor(local, node, a, succ)) continue;
                    ++generated_;
                    if ((generated_ & 15) == 0 && deadline_.passed()) return done(Status::Limit, "time");
                    int n = static_cast<int>(succ.size());
                    uint64_t h = hash_ids(succ.data(), n);
                    if (local.find(succ.data(), n, h) >= 0) continue;
                    std::vector<int> child_helpful;
                    BeliefValue bv = value(succ.data(), n, &child_helpful);
                    if (bv.h == INF) continue;
                    int k = local.insert(succ.data(), n, h, node, a, local.nodes[node].g + task_.actions[a].cost);
                    helpful_of.push_back(std::move(child_helpful));
                    if (bv.h < v.h || (bv.h == v.h && bv.tie < v.tie)) {
                        v = bv;
                        found = k;
                        cur_helpful = std::move(helpful_of[k]);
                        break;
                    }
                }
            }
            if (found < 0) return done(Status::Unsolvable, "plateau");
            std::vector<int> step;
            for (int k = found; local.nodes[k].parent >= 0; k = local.nodes[k].parent)
                step.push_back(local.nodes[k].action);
            plan.insert(plan.end(), step.rbegin(), step.rend());
            cost += local.nodes[found].g;
            cur.assign(local.ids(found), local.ids(found) + local.nodes[found].len);
        }
    }

    bool all_goal(const int* ids, int n) {
        for (int i = 0; i < n; ++i)
            if (!eval_.goal(ids[i])) return false;
        return true;
    }

    bool over_limit(Outcome& o) {
        if (lim_.expansions >= 0 && expanded_ >= lim_.expansions) o = done(Status::Limit, "expansions");
        else if (deadline_.passed()) o = done(Status::Limit, "time");
        else if (lim_.beliefs >= 0 && static_cast<long>(table_.nodes.size()) > lim_.beliefs)
            o = done(Status::Limit, "beliefs");
        else if (lim_.memory_mb >= 0 && static_cast<long>(bytes() >> 20) > lim_.memory_mb)
            o = done(Status::Limit, "memory");
        else return false;
        return true;
    }

    size_t bytes() const { return base_bytes_ + table_.bytes() + store_.bytes() + eval_.bytes(); }

    BeliefValue value(const int* ids, int n, std::vector<int>* helpful = nullptr) {
        return mode_ == Mode::Optimal ? eval_.optimal(ids, n) : eval_.satisficing(ids, n, helpful);
    }

    void push(Open& q, int node, double key1, double key2) {
        q.push({key1, key2, ++tie_, node, table_.nodes[node].g});
    }

    bool is_goal(int node) { return all_goal(table_.ids(node), table_.nodes[node].len); }

    // The successor belief of node under a, or false when a is not applicable.
    bool successor(int node, int a, std::vector<int>& out) { return successor(table_, node, a, out); }
    bool successor(const BeliefTable& table, int node, int a, std::vector<int>& out) {
        const Action& act = task_.actions[a];
        int n = table.nodes[node].len;
        int W = task_.W;
        const int* ids = table.ids(node);
        for (int i = 0; i < n; ++i)
            if (!holds(act.pre, store_.get(ids[i]), W)) return false;
        out.resize(n);
        buf_.resize(W);
        for (int i = 0; i < n; ++i) {
            apply_action(act, store_.get(ids[i]), buf_.data(), W);
            out[i] = store_.intern(buf_.data());  // may move the store, never the table
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return true;
    }

    Outcome solution(int node) {
        Outcome out = done(Status::Solved, "");
        out.cost = table_.nodes[node].g;
        for (int k = node; table_.nodes[k].parent >= 0; k = table_.nodes[k].parent)
            out.plan.push_back(table_.nodes[k].action);
        std::reverse(out.plan.begin(), out.plan.end());
        return out;
    }

    Outcome done(Status s, const char* reason) {
        Outcome o;
        o.status = s;
        o.reason = reason;
        o.expanded = expanded_;
        o.generated = generated_;
        return o;
    }

    const Task& task_;
    StateStore& store_;
    Evaluator& eval_;
    Mode mode_;
    const Limits& lim_;
    const Deadline& deadline_;
    size_t base_bytes_;
    BeliefTable table_;
    Open open_, pref_;
    std::vector<Word> buf_;
    long tie_ = 0, expanded_ = 0, generated_ = 0;
};

}  // namespace

Outcome belief_search(const Task& task, StateStore& store, Evaluator& eval, const std::vector<int>& start,
                      Mode mode, const Limits& limits, const Deadline& deadline, size_t base_bytes) {
    Search s(task, store, eval, mode, limits, deadline, base_bytes);
    return s.run(start);
}

}  // namespace pa
