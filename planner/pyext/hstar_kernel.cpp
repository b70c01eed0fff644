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
    std::vector<Term> goal;  // a DNF
    StateStore known{1};  // states whose h* is settled, and their values
    std::vector<double> known_value;

    // one exploration's states and their predecessors
    StateStore met{1};
    std::vector<std::vector<std::pair<int, double>>> preds;
    Words cur, next;

    void settle(const Word* s, double v) {
        if (std::size_t(known.intern(s)) == known_value.size()) known_value.push_back(v);  // (else kept)
    }

    enum Outcome { DONE, OVERFLOW, DEADLINE };

    Outcome explore(const Word* s0, std::size_t cap, long long budget, double seconds, long long& work) {
        auto start = std::chrono::steady_clock::now();
        met = StateStore(words);
        preds.clear();
        met.intern(s0);
        preds.emplace_back();
        std::vector<int> frontier{0}, nxt;
        long long explored = 0;
        work = 0;
        while (!frontier.empty()) {
            nxt.clear();
            for (int k : frontier) {
                if (!(++explored & 255) && seconds >= 0 &&
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
                    return DEADLINE;
                const Word* s = met.get(k);
                if (known.find(s) >= 0) continue;  // already known: no need to look beyond it
                work += static_cast<long long>(actions.size());
                std::copy(s, s + words, cur.begin());  // (met grows below)
                for (std::size_t a = 0; a < actions.size(); ++a) {
                    if (!pa::dnf_holds(actions[a].pre.dnf, cur.data(), words)) continue;
                    work += 4;
                    pa::apply_action(actions[a], cur.data(), next.data(), words);
                    int before = met.size(), t = met.intern(next.data());
                    if (t == before) {
                        preds.emplace_back();
                        nxt.push_back(t);
                    }
                    preds[t].emplace_back(k, costs[a]);
                }
                if (std::size_t(met.size()) > cap || work > budget) return OVERFLOW;
            }
            frontier.swap(nxt);
        }
        std::vector<double> dist(met.size(), INF);
        std::vector<char> done(met.size(), 0);
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
        for (int k = 0; k < met.size(); ++k) {
            const Word* s = met.get(k);
            int j = known.find(s);
            if (pa::dnf_holds(goal, s, words))
                heap.emplace(0.0, k);
            else if (j >= 0)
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
        for (int k = 0; k < met.size(); ++k) settle(met.get(k), dist[k]);  // (known is another store)
        return DONE;
    }
};

bool fill(Explorer* ex, int nbytes, PyObject* actions, PyObject* costs, PyObject* goal) {
    ex->nbytes = nbytes;
    ex->words = std::max(1, (nbytes + 7) / 8);
    int W = ex->words;
    ex->known = StateStore(W);
    if (!read_actions(actions, ex->actions, W, nbytes) || !read_doubles(costs, ex->costs, "costs") ||
        !read_dnf(goal, ex->goal, W, nbytes))
        return false;
    if (ex->costs.size() != ex->actions.size()) {
        PyErr_SetString(PyExc_ValueError, "a cost per action");
        return false;
    }
    ex->cur.assign(W, 0);
    ex->next.assign(W, 0);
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

// The met states as Python ints (and their values where values is set): a new list, or
// nullptr with a Python error set.
PyObject* met_states(Explorer* ex, PyObject** values) {
    Py_ssize_t n = ex->met.size();
    PyObject* states = PyList_New(n);
    if (!states) return nullptr;
    if (values && !(*values = PyList_New(n))) {
        Py_DECREF(states);
        return nullptr;
    }
    for (Py_ssize_t k = 0; k < n; ++k) {
        PyObject* x = words_to_int(ex->met.get(int(k)), ex->nbytes);
        PyObject* v = nullptr;
        if (x && values) {
            v = PyFloat_FromDouble(ex->known_value[ex->known.find(ex->met.get(int(k)))]);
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
    Explorer* ex = kernel_of<Explorer>(self);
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
    Explorer* ex = kernel_of<Explorer>(self);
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
