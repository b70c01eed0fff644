// proassist.planners._kernels.LMCutKernel: LM-cut of one state, compiled.
//
// The same computation as proassist/planners/lmcut.py (_compute, _hmax, _lower,
// _cut, _sharpen), step for step and with the same rules on ties, over the relaxed
// operators that LMCut.__init__ builds; the Python code is the specification, and
// tests/test_kernels.py checks that both give the same values and the same cuts.
// It exists because LM-cut of each new world is most of the reference planner's
// time on logistics and grid (docs/pddl-frontend.md). Plain CPython API: no
// dependency beyond the interpreter's headers.
#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "kernels.hpp"

namespace pa_kernels {
namespace {

constexpr double EPS = 1e-9;  // lmcut.EPS
const double INF = HUGE_VAL;

using Heap = std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                                 std::greater<std::pair<double, int>>>;  // heapq on (d, f)

struct Relaxed {
    int n = 0, n_fluents = 0, true_fluent = 0, goal_fluent = 0;
    bool keep_ties = false;
    std::vector<Ints> op_pre, op_add, watch, adders, ops_of, adder_actions;
    Ints op_action;
    std::vector<double> action_cost;
    std::vector<std::pair<int, int>> neg_of;  // (f, the fluent "f is false")

    // the state of one computation
    std::vector<double> dist, cost;
    Ints pcf, missing;
    std::vector<Ints> chosen;  // fluent -> the operators whose precondition choice it is
    std::vector<char> flag, zone, seen, kept;

    // operator o reached at cost c: its effects get cheaper where that is less
    void relax(int o, double c, Heap& heap) {
        for (int g : op_add[o])
            if (c < dist[g]) {
                dist[g] = c;
                heap.emplace(c, g);
            }
    }

    void hmax(const Ints& init) {
        dist.assign(n, INF);
        pcf.assign(op_pre.size(), -1);
        for (Ints& c : chosen) c.clear();
        missing.resize(op_pre.size());
        for (size_t o = 0; o < op_pre.size(); ++o) missing[o] = int(op_pre[o].size());
        flag.assign(n, 0);  // done
        Heap heap;
        for (int f : init) {
            dist[f] = 0.0;
            heap.emplace(0.0, f);
        }
        while (!heap.empty()) {
            auto [d, f] = heap.top();
            heap.pop();
            if (flag[f]) continue;
            flag[f] = 1;
            for (int o : watch[f]) {
                if (--missing[o] == 0) {
                    pcf[o] = f;
                    chosen[f].push_back(o);
                    relax(o, d + cost[op_action[o]], heap);
                }
            }
        }
    }

    void lower(const Ints& cheaper) {
        Heap heap;
        for (int a : cheaper)
            for (int o : ops_of[a])
                if (pcf[o] >= 0) relax(o, dist[pcf[o]] + cost[a], heap);
        Ints snapshot;
        while (!heap.empty()) {
            auto [d, f] = heap.top();
            heap.pop();
            if (d > dist[f]) continue;
            snapshot = chosen[f];  // choices move while this runs
            for (int o : snapshot) {
                double top = dist[f];
                int choice = f;
                for (int q : op_pre[o])
                    if (dist[q] > top || (dist[q] == top && q > choice && !keep_ties)) {
                        top = dist[q];
                        choice = q;
                    }
                if (choice != f) {
                    pcf[o] = choice;
                    Ints& from = chosen[f];
                    from.erase(std::find(from.begin(), from.end(), o));
                    chosen[choice].push_back(o);
                }
                relax(o, top + cost[op_action[o]], heap);
            }
        }
    }

    Ints cut(const Ints& init) {
        zone.assign(n, 0);
        zone[goal_fluent] = 1;
        Ints stack{goal_fluent};
        while (!stack.empty()) {
            int g = stack.back();
            stack.pop_back();
            for (int o : adders[g]) {
                int p = pcf[o];
                if (p >= 0 && !zone[p] && cost[op_action[o]] <= EPS) {
                    zone[p] = 1;
                    stack.push_back(p);
                }
            }
        }
        seen.assign(n, 0);
        for (int f : init) seen[f] = 1;
        stack = init;
        Ints out;
        while (!stack.empty()) {
            int f = stack.back();
            stack.pop_back();
            for (int o : chosen[f]) {
                bool crosses = false;
                for (int g : op_add[o]) {
                    if (zone[g])
                        crosses = true;
                    else if (!seen[g]) {
                        seen[g] = 1;
                        stack.push_back(g);
                    }
                }
                if (crosses) out.push_back(o);
            }
        }
        return out;
    }

    // whether each of the action's cut operators needs a fluent false in s that only
    // kept actions add
    bool needs_kept(const unsigned char* s, Py_ssize_t len, const Ints& ops) const {
        for (int o : ops) {
            bool found = false;
            for (int f : op_pre[o]) {
                if (f >= n_fluents || bit(s, len, f)) continue;
                bool all_kept = true;
                for (int a : adder_actions[f])
                    if (!kept[a]) {
                        all_kept = false;
                        break;
                    }
                if (all_kept) {
                    found = true;
                    break;
                }
            }
            if (!found) return false;
        }
        return true;
    }

    // the cut as a landmark: lmcut.py's _sharpen
    Ints sharpen(const unsigned char* s, Py_ssize_t len, const Ints& cut_ops, const Ints& actions) {
        std::vector<Ints> ops(actions.size());  // per action of the cut (sorted), its cut operators
        for (int o : cut_ops)
            ops[std::lower_bound(actions.begin(), actions.end(), op_action[o]) - actions.begin()].push_back(o);
        std::vector<char> dropped(actions.size(), 0);
        for (size_t i = 0; i < actions.size(); ++i) {
            dropped[i] = 1;  // the trial: those dropped so far and this one
            bool any_kept = false;
            for (size_t j = 0; j < actions.size(); ++j) {
                kept[actions[j]] = !dropped[j];
                any_kept |= !dropped[j];
            }
            bool ok = any_kept;
            for (size_t j = 0; j < actions.size() && ok; ++j)
                if (dropped[j]) ok = needs_kept(s, len, ops[j]);
            if (!ok) dropped[i] = 0;
        }
        for (int a : actions) kept[a] = 0;
        Ints out;
        for (size_t i = 0; i < actions.size(); ++i)
            if (!dropped[i]) out.push_back(actions[i]);
        return out;
    }

    // (value, [landmark as sorted action indices]); the landmarks are empty for a dead end
    double compute(const unsigned char* s, Py_ssize_t len, std::vector<Ints>& landmarks) {
        Ints init;
        for (int f = 0; f < n_fluents; ++f)
            if (bit(s, len, f)) init.push_back(f);
        for (auto [f, nf] : neg_of)
            if (!bit(s, len, f)) init.push_back(nf);
        init.push_back(true_fluent);
        cost = action_cost;
        hmax(init);
        if (dist[goal_fluent] == INF) return INF;
        double total = 0.0;
        Ints actions;
        while (dist[goal_fluent] > EPS) {
            Ints ops = cut(init);
            actions.clear();
            for (int o : ops) actions.push_back(op_action[o]);
            std::sort(actions.begin(), actions.end());
            actions.erase(std::unique(actions.begin(), actions.end()), actions.end());
            double m = INF;
            for (int a : actions) m = std::min(m, cost[a]);
            total += m;
            for (int a : actions) cost[a] -= m;
            landmarks.push_back(sharpen(s, len, ops, actions));
            lower(actions);
        }
        return total;
    }
};

// The relaxed task from the constructor's arguments; false with a Python error set.
bool fill(Relaxed* r, PyObject* pre, PyObject* add, PyObject* action, PyObject* costs, PyObject* neg,
          int n, int n_fluents, int true_fluent, int goal_fluent, int keep_ties) {
    r->n = n;
    r->n_fluents = n_fluents;
    r->true_fluent = true_fluent;
    r->goal_fluent = goal_fluent;
    r->keep_ties = keep_ties;
    std::vector<Ints> neg_pairs;
    bool ok = read_int_lists(pre, r->op_pre, "op_pre") && read_int_lists(add, r->op_add, "op_add") &&
              read_ints(action, r->op_action, "op_action") && read_int_lists(neg, neg_pairs, "neg_of");
    ok = ok && read_doubles(costs, r->action_cost, "action_cost");
    int n_actions = int(r->action_cost.size());
    if (ok && !(r->op_pre.size() == r->op_add.size() && r->op_pre.size() == r->op_action.size() &&
                in_range(r->op_pre, n) && in_range(r->op_add, n) && in_range({r->op_action}, n_actions) &&
                in_range(neg_pairs, n) && 0 <= n_fluents && n_fluents <= n && 0 <= true_fluent &&
                true_fluent < n && 0 <= goal_fluent && goal_fluent < n)) {
        PyErr_SetString(PyExc_ValueError, "inconsistent relaxed task");
        ok = false;
    }
    for (const Ints& p : neg_pairs)
        if (ok && p.size() != 2) {
            PyErr_SetString(PyExc_ValueError, "neg_of holds pairs");
            ok = false;
        }
    if (!ok) return false;
    for (const Ints& p : neg_pairs) r->neg_of.emplace_back(p[0], p[1]);
    r->watch.resize(n);
    r->adders.resize(n);
    r->chosen.resize(n);
    r->ops_of.resize(n_actions);
    r->adder_actions.resize(n);
    for (size_t o = 0; o < r->op_pre.size(); ++o) {
        for (int f : r->op_pre[o]) r->watch[f].push_back(int(o));
        for (int g : r->op_add[o]) {
            r->adders[g].push_back(int(o));
            r->adder_actions[g].push_back(r->op_action[o]);
        }
        r->ops_of[r->op_action[o]].push_back(int(o));
    }
    for (Ints& a : r->adder_actions) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
    }
    r->kept.assign(n_actions, 0);
    return true;
}

int kernel_init(PyObject* self, PyObject* args, PyObject*) {
    PyObject *pre, *add, *action, *costs, *neg;
    int n, n_fluents, true_fluent, goal_fluent, keep_ties;
    if (!PyArg_ParseTuple(args, "OOOOOiiiip", &pre, &add, &action, &costs, &neg, &n, &n_fluents,
                          &true_fluent, &goal_fluent, &keep_ties))
        return -1;
    return holder_init<Relaxed>(self, [&](Relaxed* r) {
        return fill(r, pre, add, action, costs, neg, n, n_fluents, true_fluent, goal_fluent, keep_ties);
    });
}

PyObject* kernel_compute(PyObject* self, PyObject* arg) {
    const unsigned char* data;
    Py_ssize_t len;
    Relaxed* r = holder_kernel<Relaxed>(self, arg, data, len);
    if (!r) return nullptr;
    std::vector<Ints> landmarks;
    double v = 0.0;
    if (!guarded([&] {
            v = r->compute(data, len, landmarks);
            return true;
        }))
        return nullptr;
    if (v == INF) return Py_BuildValue("(dO)", v, Py_None);
    PyObject* cuts = PyTuple_New(Py_ssize_t(landmarks.size()));
    if (!cuts) return nullptr;
    for (size_t i = 0; i < landmarks.size(); ++i) {
        PyObject* t = PyTuple_New(Py_ssize_t(landmarks[i].size()));
        if (!t) {
            Py_DECREF(cuts);
            return nullptr;
        }
        PyTuple_SET_ITEM(cuts, i, t);  // cuts owns t from here
        for (size_t j = 0; j < landmarks[i].size(); ++j) {
            PyObject* a = PyLong_FromLong(landmarks[i][j]);
            if (!a) {
                Py_DECREF(cuts);
                return nullptr;
            }
            PyTuple_SET_ITEM(t, j, a);
        }
    }
    return Py_BuildValue("(dN)", v, cuts);
}

PyMethodDef kernel_methods[] = {
    {"compute", kernel_compute, METH_O,
     "compute(state as little-endian bytes) -> (value, cuts as tuples of actions, or None at a dead end)"},
    {nullptr, nullptr, 0, nullptr}};

PyTypeObject KernelType = {PyVarObject_HEAD_INIT(nullptr, 0)};

}  // namespace

bool add_lmcut_type(PyObject* module) {
    return add_holder_type<Relaxed>(module, KernelType, "proassist.planners._kernels.LMCutKernel", "LMCutKernel",
                                    "LMCutKernel(op_pre, op_add, op_action, action_cost, neg_of, n, n_fluents, "
                                    "true_fluent, goal_fluent, keep_ties)",
                                    kernel_init, kernel_methods);
}

}  // namespace pa_kernels
