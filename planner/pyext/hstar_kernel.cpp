// proassist.planners._kernels.HStarKernel: h*'s exploration of a state's space, compiled.
//
// The same computation as HStar._explore in proassist/planners/hstar.py (the
// specification; tests/test_kernels.py checks that both give the same values, overflow
// alike and spend the same work): every state reachable from s0 breadth-first, in the
// actions' order, not looking beyond states whose h* is known, a unit of work per
// applicability check and four per successor; past cap states or budget units it stops
// and gives back what it met; else Dijkstra backwards from the goal states and the known
// ones gives each met state its h*, which is kept.
#include <chrono>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "bitsets.hpp"

namespace pa_kernels {
namespace {

const double INF = HUGE_VAL;

struct Explorer {
    int words = 1, nbytes = 0;
    std::vector<Action> actions;
    std::vector<double> costs;
    std::vector<Conj> goal;  // a DNF
    StateTable known;  // states whose h* is settled, and their values
    std::vector<double> known_value;

    // one exploration's states and their predecessors
    StateTable met;
    std::vector<std::vector<std::pair<std::uint32_t, double>>> preds;
    Words cur, next, del;

    void settle(const Word* s, double v) {
        std::uint32_t k = known.intern(s);
        if (k == known_value.size()) known_value.push_back(v);  // (kept where already known)
    }

    enum Outcome { DONE, OVERFLOW, DEADLINE };

    Outcome explore(const Word* s0, std::size_t cap, long long budget, double seconds, long long& work) {
        auto start = std::chrono::steady_clock::now();
        met.clear();
        preds.clear();
        met.intern(s0);
        preds.emplace_back();
        std::vector<std::uint32_t> frontier{0}, nxt;
        long long explored = 0;
        work = 0;
        while (!frontier.empty()) {
            nxt.clear();
            for (std::uint32_t k : frontier) {
                if (!(++explored & 255) && seconds >= 0 &&
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
                    return DEADLINE;
                const Word* s = met.state(k);
                if (known.find(s) != NONE) continue;  // already known: no need to look beyond it
                work += static_cast<long long>(actions.size());
                std::copy(s, s + words, cur.begin());  // (met grows below)
                for (std::size_t a = 0; a < actions.size(); ++a) {
                    if (!holds(actions[a].pre, cur.data(), words)) continue;
                    work += 4;
                    apply(actions[a], cur.data(), words, next.data(), del.data());
                    std::uint32_t before = met.count, t = met.intern(next.data());
                    if (t == before) {
                        preds.emplace_back();
                        nxt.push_back(t);
                    }
                    preds[t].emplace_back(k, costs[a]);
                }
                if (met.count > cap || work > budget) return OVERFLOW;
            }
            frontier.swap(nxt);
        }
        std::vector<double> dist(met.count, INF);
        std::vector<char> done(met.count, 0);
        using Entry = std::pair<double, std::uint32_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
        for (std::uint32_t k = 0; k < met.count; ++k) {
            const Word* s = met.state(k);
            std::uint32_t j = known.find(s);
            if (holds(goal, s, words))
                heap.emplace(0.0, k);
            else if (j != NONE)
                heap.emplace(known_value[j], k);
        }
        while (!heap.empty()) {
            auto [d, k] = heap.top();
            heap.pop();
            if (done[k]) continue;
            done[k] = 1;
            dist[k] = d;
            for (auto [p, c] : preds[k])
                if (!done[p]) heap.emplace(d + c, p);
        }
        for (std::uint32_t k = 0; k < met.count; ++k) {
            std::copy(met.state(k), met.state(k) + words, cur.begin());
            settle(cur.data(), dist[k]);
        }
        return DONE;
    }
};

bool fill(Explorer* ex, int nbytes, PyObject* actions, PyObject* costs, PyObject* goal) {
    ex->nbytes = nbytes;
    ex->words = ex->known.words = ex->met.words = std::max(1, (nbytes + 7) / 8);
    int W = ex->words;
    bool ok = read_seq(actions, ex->actions, "actions", [&](PyObject* item, Action& act) {
        PyObject *pre, *effects;
        return PyArg_ParseTuple(item, "OO", &pre, &effects) && read_action(pre, effects, act, W, nbytes);
    });
    if (!ok || !read_doubles(costs, ex->costs, "costs") || !read_dnf(goal, ex->goal, W, nbytes)) return false;
    if (ex->costs.size() != ex->actions.size()) {
        PyErr_SetString(PyExc_ValueError, "a cost per action");
        return false;
    }
    ex->cur.assign(W, 0);
    ex->next.assign(W, 0);
    ex->del.assign(W, 0);
    return true;
}

int hstar_init(PyObject* self, PyObject* args, PyObject*) {
    int nbytes;
    PyObject *actions, *costs, *goal;
    if (!PyArg_ParseTuple(args, "iOOO", &nbytes, &actions, &costs, &goal)) return -1;
    if (nbytes < 0) {
        PyErr_SetString(PyExc_ValueError, "negative state size");
        return -1;
    }
    return holder_init<Explorer>(self, [&](Explorer* ex) { return fill(ex, nbytes, actions, costs, goal); });
}

Explorer* explorer_of(PyObject* self) {
    Explorer* ex = reinterpret_cast<Holder<Explorer>*>(self)->kernel;
    if (!ex) PyErr_SetString(PyExc_RuntimeError, "kernel not initialised");
    return ex;
}

// The met states as Python ints (and their values where values is set): a new list, or
// nullptr with a Python error set.
PyObject* met_states(Explorer* ex, PyObject** values) {
    Py_ssize_t n = ex->met.count;
    PyObject* states = PyList_New(n);
    if (!states) return nullptr;
    if (values && !(*values = PyList_New(n))) {
        Py_DECREF(states);
        return nullptr;
    }
    for (Py_ssize_t k = 0; k < n; ++k) {
        PyObject* x = words_to_int(ex->met.state(std::uint32_t(k)), ex->nbytes);
        PyObject* v = nullptr;
        if (x && values) {
            v = PyFloat_FromDouble(ex->known_value[ex->known.find(ex->met.state(std::uint32_t(k)))]);
        }
        if (!x || (values && !v)) {
            Py_XDECREF(x);
            Py_DECREF(states);
            if (values) Py_DECREF(*values);
            return nullptr;
        }
        PyList_SET_ITEM(states, k, x);
        if (values) PyList_SET_ITEM(*values, k, v);
    }
    return states;
}

PyObject* hstar_explore(PyObject* self, PyObject* args) {
    Explorer* ex = explorer_of(self);
    PyObject* raw;
    Py_ssize_t cap;
    long long budget;
    double seconds;
    if (!ex || !PyArg_ParseTuple(args, "OnLd", &raw, &cap, &budget, &seconds)) return nullptr;
    long long work = 0;
    Explorer::Outcome outcome = Explorer::DONE;
    if (!guarded([&] {
            Words s0;
            if (!read_words(raw, s0, ex->words, ex->nbytes)) return false;
            outcome = ex->explore(s0.data(), std::size_t(std::max<Py_ssize_t>(0, cap)), budget, seconds, work);
            return true;
        }))
        return nullptr;
    if (outcome == Explorer::DEADLINE) return Py_BuildValue("(sL)", "deadline", work);
    PyObject* values = nullptr;
    PyObject* states = met_states(ex, outcome == Explorer::DONE ? &values : nullptr);
    if (!states) return nullptr;
    if (outcome == Explorer::OVERFLOW) return Py_BuildValue("(sLN)", "overflow", work, states);
    return Py_BuildValue("(sLNN)", "done", work, states, values);
}

PyObject* hstar_know(PyObject* self, PyObject* args) {
    Explorer* ex = explorer_of(self);
    PyObject* raw;
    double v;
    if (!ex || !PyArg_ParseTuple(args, "Od", &raw, &v)) return nullptr;
    if (!guarded([&] {
            Words s;
            if (!read_words(raw, s, ex->words, ex->nbytes)) return false;
            ex->settle(s.data(), v);
            return true;
        }))
        return nullptr;
    Py_RETURN_NONE;
}

PyMethodDef hstar_methods[] = {
    {"explore", hstar_explore, METH_VARARGS,
     "explore(state bytes, cap, budget, seconds or -1) -> ('done', work, states, h* values) | "
     "('overflow', work, states met) | ('deadline', work)"},
    {"know", hstar_know, METH_VARARGS, "know(state bytes, value): h* settled outside an exploration"},
    {nullptr, nullptr, 0, nullptr}};

PyTypeObject HStarType = {PyVarObject_HEAD_INIT(nullptr, 0)};

}  // namespace

bool add_hstar_type(PyObject* module) {
    return add_holder_type<Explorer>(module, HStarType, "proassist.planners._kernels.HStarKernel", "HStarKernel",
                                     "HStarKernel(state bytes, [(pre, effects)], costs, goal)", hstar_init,
                                     hstar_methods);
}

}  // namespace pa_kernels
