// proassist.planners._kernels.HMaxKernel: h_max of one state, compiled.
//
// The same computation as HMax._compute in proassist/planners/hmax.py, over the
// operators HMax.__init__ builds (the Python code is the specification;
// tests/test_kernels.py checks that both give the same values). The value is
// the cheapest goal term's largest fact distance, which does not depend on the order
// in which equal distances are settled.
#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "kernels.hpp"

namespace pa_kernels {
namespace {

const double INF = HUGE_VAL;

struct Operators {
    int n = 0;
    std::vector<Ints> conds, adds, watch, goal, goal_of;
    std::vector<double> costs;
    Ints free_ops;

    // scratch, kept between calls
    std::vector<double> dist, reached;
    Ints missing, goal_left;
    std::vector<char> done;

    double compute(const unsigned char* s, Py_ssize_t len) {
        if (goal.empty()) return INF;
        for (const Ints& t : goal)
            if (t.empty()) return 0.0;
        dist.assign(n, INF);
        reached.assign(conds.size(), 0.0);
        missing.resize(conds.size());
        for (size_t u = 0; u < conds.size(); ++u) missing[u] = int(conds[u].size());
        goal_left.resize(goal.size());
        for (size_t k = 0; k < goal.size(); ++k) goal_left[k] = int(goal[k].size());
        done.assign(n, 0);
        std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                            std::greater<std::pair<double, int>>> heap;
        auto fire = [&](int u, double base) {
            double c = base + costs[u];
            for (int g : adds[u])
                if (c < dist[g]) {
                    dist[g] = c;
                    heap.emplace(c, g);
                }
        };
        for (int f = 0; f < n; ++f)
            if (bit(s, len, f)) {
                dist[f] = 0.0;
                heap.emplace(0.0, f);
            }
        for (int u : free_ops) fire(u, 0.0);
        while (!heap.empty()) {
            auto [d, f] = heap.top();
            heap.pop();
            if (done[f] || d > dist[f]) continue;
            done[f] = 1;
            for (int k : goal_of[f])
                if (--goal_left[k] == 0) return d;  // terms complete in cost order
            for (int u : watch[f]) {
                if (d > reached[u]) reached[u] = d;
                if (--missing[u] == 0) fire(u, reached[u]);
            }
        }
        return INF;
    }
};

// The operators from the constructor's arguments; false with a Python error set.
bool fill(Operators* ops, PyObject* conds, PyObject* adds, PyObject* costs, PyObject* goal, int n) {
    ops->n = n;
    bool ok = read_int_lists(conds, ops->conds, "conds") && read_int_lists(adds, ops->adds, "adds") &&
              read_doubles(costs, ops->costs, "costs") && read_int_lists(goal, ops->goal, "goal");
    if (ok && !(n >= 0 && ops->conds.size() == ops->adds.size() && ops->conds.size() == ops->costs.size() &&
                in_range(ops->conds, n) && in_range(ops->adds, n) && in_range(ops->goal, n))) {
        PyErr_SetString(PyExc_ValueError, "inconsistent operators");
        ok = false;
    }
    if (!ok) return false;
    ops->watch.resize(n);
    ops->goal_of.resize(n);
    for (size_t u = 0; u < ops->conds.size(); ++u) {
        for (int f : ops->conds[u]) ops->watch[f].push_back(int(u));
        if (ops->conds[u].empty()) ops->free_ops.push_back(int(u));
    }
    for (size_t k = 0; k < ops->goal.size(); ++k)
        for (int f : ops->goal[k]) ops->goal_of[f].push_back(int(k));
    return true;
}

int hmax_init(PyObject* self, PyObject* args, PyObject*) {
    PyObject *conds, *adds, *costs, *goal;
    int n;
    if (!PyArg_ParseTuple(args, "OOOOi", &conds, &adds, &costs, &goal, &n)) return -1;
    return holder_init<Operators>(self, [&](Operators* ops) { return fill(ops, conds, adds, costs, goal, n); });
}

PyObject* hmax_compute(PyObject* self, PyObject* arg) {
    const unsigned char* data;
    Py_ssize_t len;
    Operators* ops = holder_kernel<Operators>(self, arg, data, len);
    if (!ops) return nullptr;
    double v = 0.0;
    if (!guarded([&] {
            v = ops->compute(data, len);
            return true;
        }))
        return nullptr;
    return PyFloat_FromDouble(v);
}

PyMethodDef hmax_methods[] = {
    {"compute", hmax_compute, METH_O, "compute(state as little-endian bytes) -> h_max"},
    {nullptr, nullptr, 0, nullptr}};

PyTypeObject HMaxType = {PyVarObject_HEAD_INIT(nullptr, 0)};

}  // namespace

bool add_hmax_type(PyObject* module) {
    return add_holder_type<Operators>(module, HMaxType, "proassist.planners._kernels.HMaxKernel", "HMaxKernel",
                                      "HMaxKernel(conds, adds, costs, goal terms, n)", hmax_init, hmax_methods);
}

}  // namespace pa_kernels
