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
        Outcome out;
        BeliefValue v = value(start.data(), static_cast<int>(start.size()));
        if (v.h == INF) return done(Status::Unsolvable, "dead-end");
        int root = table_.insert(start.data(), static_cast<int>(start.size()),
                                 hash_ids(start.data(), static_cast<int>(start.size())), -1, -1, 0);
        push(root, v, false);
        best_h_ = v.h;
        std::vector<int> succ;
        std::vector<char> preferred(task_.actions.size(), 0);
        while (true) {
            int node;
            double g_pushed;
            if (!pop(node, g_pushed)) return done(Status::Unsolvable, "exhausted");
            Node nd = table_.nodes[node];
            if (mode_ == Mode::Optimal && g_pushed > nd.g) continue;  // stale
            if (closed_.size() <= static_cast<size_t>(node)) closed_.resize(node + 1, 0);
            if (mode_ == Mode::Satisficing && closed_[node]) continue;
            closed_[node] = 1;
            if (is_goal(node)) return solution(node);
            if (lim_.expansions >= 0 && expanded_ >= lim_.expansions) return done(Status::Limit, "expansions");
            ++expanded_;
            std::vector<int> helpful;
            if (mode_ == Mode::Satisficing) {
                helpful = eval_.helpful(table_.ids(node), nd.len);
                for (int a : helpful) preferred[a] = 1;
            }
            for (int a = 0; a < static_cast<int>(task_.actions.size()); ++a) {
                if (!successor(node, a, succ)) continue;
                ++generated_;
                if ((generated_ & 15) == 0 && deadline_.passed()) return done(Status::Limit, "time");
                const Node& cur = table_.nodes[node];
                double g = cur.g + task_.actions[a].cost;
                uint64_t h = hash_ids(succ.data(), static_cast<int>(succ.size()));
                int k = table_.find(succ.data(), static_cast<int>(succ.size()), h);
                if (k >= 0) {
                    if (mode_ == Mode::Satisficing || g >= table_.nodes[k].g) continue;
                    table_.nodes[k].g = g;  // cheaper path: reopen
                    table_.nodes[k].parent = node;
                    table_.nodes[k].action = a;
                    push(k, value(table_.ids(k), table_.nodes[k].len), false);
                    continue;
                }
                BeliefValue bv = value(succ.data(), static_cast<int>(succ.size()));
                if (bv.h == INF) continue;
                k = table_.insert(succ.data(), static_cast<int>(succ.size()), h, node, a, g);
                push(k, bv, preferred[a]);
                if (mode_ == Mode::Satisficing && bv.h < best_h_) {
                    best_h_ = bv.h;
                    boost_ += 1000;
                }
                if (lim_.beliefs >= 0 && static_cast<long>(table_.nodes.size()) > lim_.beliefs)
                    return done(Status::Limit, "beliefs");
                if (lim_.memory_mb >= 0 && (generated_ & 255) == 0 &&
                    static_cast<long>((bytes() >> 20)) > lim_.memory_mb)
                    return done(Status::Limit, "memory");
            }
            for (int a : helpful) preferred[a] = 0;
        }
    }

private:
    size_t bytes() const { return base_bytes_ + table_.bytes() + store_.bytes() + eval_.bytes(); }

    BeliefValue value(const int* ids, int n) {
        return mode_ == Mode::Optimal ? eval_.optimal(ids, n) : eval_.satisficing(ids, n);
    }

    void push(int node, const BeliefValue& v, bool preferred) {
        const Node& nd = table_.nodes[node];
        long t = ++tie_;
        if (mode_ == Mode::Optimal) {
            open_.push({nd.g + v.h, v.h, t, node, nd.g});
        } else {
            open_.push({v.h, v.tie, t, node, nd.g});
            if (preferred) pref_.push({v.h, v.tie, t, node, nd.g});
        }
    }

    bool pop(int& node, double& g) {
        Open* q = &open_;
        if (mode_ == Mode::Satisficing && !pref_.empty()) {
            if (boost_ > 0) {
                --boost_;
                q = &pref_;
            } else if ((++turn_ & 1) == 0) {
                q = &pref_;
            }
        }
        if (q->empty()) q = q == &open_ ? &pref_ : &open_;
        if (q->empty()) return false;
        node = q->top().node;
        g = q->top().g;
        q->pop();
        return true;
    }

    bool is_goal(int node) {
        const int* ids = table_.ids(node);
        for (int i = 0; i < table_.nodes[node].len; ++i)
            if (!eval_.goal(ids[i])) return false;
        return true;
    }

    // The successor belief of node under a, or false when a is not applicable.
    bool successor(int node, int a, std::vector<int>& out) {
        const Action& act = task_.actions[a];
        int n = table_.nodes[node].len;
        int W = task_.W;
        const int* ids = table_.ids(node);
        for (int i = 0; i < n; ++i)
            if (!dnf_holds(act.pre, store_.get(ids[i]), W)) return false;
        out.resize(n);
        buf_.resize(W);
        for (int i = 0; i < n; ++i) {
            apply_action(act, store_.get(table_.ids(node)[i]), buf_.data(), W);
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
    std::vector<char> closed_;
    std::vector<Word> buf_;
    long tie_ = 0, expanded_ = 0, generated_ = 0, boost_ = 0, turn_ = 0;
    double best_h_ = INF;
};

}  // namespace

Outcome belief_search(const Task& task, StateStore& store, Evaluator& eval, const std::vector<int>& start,
                      Mode mode, const Limits& limits, const Deadline& deadline, size_t base_bytes) {
    Search s(task, store, eval, mode, limits, deadline, base_bytes);
    return s.run(start);
}

}  // namespace pa
