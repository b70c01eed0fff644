// proassist.search._search: R's utility tree compiled (planner/src/search/utility_tree.cpp)
// behind a Python object, UtilityTreeCore. Built by pip install only; without it the
// Python search (search/mcts.py), which is the specification, runs instead.
#include "bitsets.hpp"
// (Python.h first)
#include <algorithm>
#include <memory>

#include "../src/search/utility_tree.hpp"

namespace pa_kernels {
namespace {

using pa::search::EffectNode;
using pa::search::Answer;
using pa::search::Evaluation;
using pa::search::Instance;
using pa::search::Params;
using pa::search::RobotAction;
using pa::search::UtilityTree;
using pa::search::View;

struct Core {
    Instance inst;
    Params params;
    int nbytes = 0;
    std::unique_ptr<UtilityTree> tree;
};

bool read_mask(PyObject* x, Words& out, int W, int nbytes) { return read_words(x, out, W, nbytes); }

// (kind, ...) nested tuples (search/compiled.py's _effect_tree) into inst.effects; the
// node's index, or -1 with a Python error set.
int read_effect(PyObject* t, Instance& inst, int nbytes) {
    int kind;
    PyObject *a = nullptr, *b = nullptr;
    if (!PyArg_ParseTuple(t, "i|OO", &kind, &a, &b)) return -1;
    EffectNode e;
    e.kind = EffectNode::Kind(kind);
    bool ok = true;
    switch (kind) {
    case EffectNode::Sets:
        ok = a && b && read_mask(a, e.add, inst.W, nbytes) && read_mask(b, e.del, inst.W, nbytes);
        break;
    case EffectNode::Unknown:
        ok = a && read_mask(a, e.add, inst.W, nbytes);
        break;
    case EffectNode::When: {
        ok = a && b && read_dnf(a, e.cond, inst.W, nbytes);
        int child = ok ? read_effect(b, inst, nbytes) : -1;
        ok = child >= 0;
        e.parts.push_back(child);
        break;
    }
    case EffectNode::OneOf:
    case EffectNode::All:
        ok = a && read_seq(a, e.parts, "parts", [&](PyObject* x, int& v) { return (v = read_effect(x, inst, nbytes)) >= 0; });
        break;
    default:
        PyErr_SetString(PyExc_ValueError, "unknown effect kind");
        return -1;
    }
    if (!ok) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "malformed effect tree");
        return -1;
    }
    inst.effects.push_back(std::move(e));
    return int(inst.effects.size()) - 1;
}

// (view, token, observe or None, variant precondition or None, variant effect or None)
bool read_view(PyObject* t, RobotAction& ra, Instance& inst, int nbytes) {
    int view, token;
    PyObject *observe, *vpre, *veff;
    if (!PyArg_ParseTuple(t, "iiOOO", &view, &token, &observe, &vpre, &veff)) return false;
    if (view < 0 || view > 3) {
        PyErr_SetString(PyExc_ValueError, "unknown view");
        return false;
    }
    ra.view = View(view);
    ra.token = token;
    ra.observe.assign(inst.W, 0);
    if (observe != Py_None) {
        if (!read_mask(observe, ra.observe, inst.W, nbytes)) return false;
        for (Word w : ra.observe) ra.observes |= w != 0;
    }
    if (ra.view == View::Variant) {
        if (vpre == Py_None || veff == Py_None || !read_dnf(vpre, ra.vpre, inst.W, nbytes)) {
            if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "a belief variant needs its filter and effect");
            return false;
        }
        ra.veffect = read_effect(veff, inst, nbytes);
        if (ra.veffect < 0) return false;
    }
    return true;
}

bool fill(Core* core, PyObject* args) {
    int nbytes;
    PyObject *actions, *views, *masks, *side, *human, *params;
    if (!PyArg_ParseTuple(args, "iOOOOOO", &nbytes, &actions, &views, &masks, &side, &human, &params)) return false;
    Instance& inst = core->inst;
    core->nbytes = nbytes;
    inst.W = std::max(1, (nbytes + 7) / 8);
    std::vector<pa::Action> acts;
    if (!read_actions(actions, acts, inst.W, nbytes)) return false;
    inst.robot.resize(acts.size());
    for (size_t i = 0; i < acts.size(); ++i) inst.robot[i].act = std::move(acts[i]);
    size_t next = 0;
    std::vector<char> read;  // one slot a view; the views land in inst.robot
    if (!read_seq(views, read, "views", [&](PyObject* v, char&) {
            if (next >= inst.robot.size()) {
                PyErr_SetString(PyExc_ValueError, "more views than actions");
                return false;
            }
            return read_view(v, inst.robot[next++], inst, nbytes);
        }))
        return false;
    if (next != inst.robot.size()) {
        PyErr_SetString(PyExc_ValueError, "a view for every action");
        return false;
    }
    PyObject *m, *f, *at, *an;
    if (!PyArg_ParseTuple(masks, "OOOO", &m, &f, &at, &an) || !read_mask(m, inst.mask, inst.W, nbytes) ||
        !read_mask(f, inst.free, inst.W, nbytes) || !read_mask(at, inst.all_true, inst.W, nbytes) ||
        !read_mask(an, inst.any_true, inst.W, nbytes))
        return false;
    {  // R's unary relaxed operators, R's side goal and the help target, each terms or None
        PyObject *conds, *adds, *costs, *goal, *help;
        int n;
        if (!PyArg_ParseTuple(side, "OOOOOi", &conds, &adds, &costs, &goal, &help, &n)) return false;
        inst.side.n = n;
        if (!(read_int_lists(conds, inst.side.conds, "conds") && read_int_lists(adds, inst.side.adds, "adds") &&
              read_doubles(costs, inst.side.costs, "costs")))
            return false;
        if (goal != Py_None) {
            if (!read_int_lists(goal, inst.side.goal, "goal")) return false;
            inst.has_side = inst.side_target.exists = true;
            inst.side_target.goal = inst.side.goal;
        }
        if (help != Py_None) {
            if (!read_int_lists(help, inst.help_target.goal, "help")) return false;
            inst.help_target.exists = inst.help_target.partial = true;
        }
        if (!inst.side.index() || !in_range(inst.help_target.goal, n)) {
            PyErr_SetString(PyExc_ValueError, "inconsistent operators of R");
            return false;
        }
    }
    PyObject *hactions, *goal, *robot_goal;
    if (!PyArg_ParseTuple(human, "OOOd", &hactions, &goal, &robot_goal, &inst.unassisted) ||
        !read_actions(hactions, inst.human, inst.W, nbytes) || !read_dnf(goal, inst.goal, inst.W, nbytes))
        return false;
    if (robot_goal != Py_None) {
        if (!read_dnf(robot_goal, inst.robot_goal, inst.W, nbytes)) return false;
        inst.has_robot_goal = true;
    }
    Params& p = core->params;
    int count_observable_only;
    unsigned long long seed;
    int speculate, complete, guided;
    if (!PyArg_ParseTuple(params, "iidddddpKdpppi", &p.budget, &p.iterations, &p.reward, &p.failure_cost,
                          &p.epsilon, &p.exploration, &p.alpha, &count_observable_only, &seed, &p.time_limit,
                          &speculate, &complete, &guided, &p.query_batch))
        return false;
    p.complete = complete;
    p.guided = guided;
    p.count_observable_only = count_observable_only;
    p.speculate = speculate;
    p.seed = seed;
    try {
        inst.finish();
    } catch (const std::invalid_argument& e) {
        PyErr_SetString(PyExc_ValueError, e.what());
        return false;
    }
    core->tree = std::make_unique<UtilityTree>(inst, p);
    return true;
}

int core_init(PyObject* self, PyObject* args, PyObject*) {
    return holder_init<Core>(self, [&](Core* core) { return fill(core, args); });
}

PyObject* state_int(Core* core, int id) { return words_to_int(core->tree->state(id), core->nbytes); }

PyObject* belief_set(Core* core, int id) {
    PyObject* items = PyList_New(0);
    if (!items) return nullptr;
    const pa::search::BeliefTable& table = core->tree->beliefs();
    for (int k = 0; k < table.count(id); ++k) {
        PyObject* x = words_to_int(table.states(id) + size_t(k) * core->inst.W, core->nbytes);
        if (!x || PyList_Append(items, x) < 0) {
            Py_XDECREF(x);
            Py_DECREF(items);
            return nullptr;
        }
        Py_DECREF(x);
    }
    PyObject* out = PyFrozenSet_New(items);
    Py_DECREF(items);
    return out;
}

// run(root state, root belief, ask, progress) -> iterations; ask(projected beliefs) -> per
// belief (solved, cost, H's plan as action indices, the answer's id, whether to keep it);
// progress(iteration) or None
PyObject* core_run(PyObject* self, PyObject* args) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    PyObject *root, *belief, *ask, *progress;
    if (!PyArg_ParseTuple(args, "OOOO", &root, &belief, &ask, &progress)) return nullptr;
    UtilityTree& tree = *core->tree;
    const int W = core->inst.W;
    Words buf(W);
    int result = -1;
    bool ok = guarded([&] {
        if (!int_to_words(root, buf.data(), W, core->nbytes)) return false;
        int root_id = tree.add_state(buf.data());
        std::vector<Words> states;
        if (!read_seq(belief, states, "belief", [&](PyObject* s, Words& w) {
                w.assign(W, 0);
                return int_to_words(s, w.data(), W, core->nbytes);
            }))
            return false;
        std::vector<Word> flat;
        for (const Words& w : states) flat.insert(flat.end(), w.begin(), w.end());
        int belief_id = tree.add_belief(std::move(flat));
        auto asking = [&](const std::vector<int>& beliefs, std::vector<Answer>& out) {
            PyObject* items = PyList_New(0);
            if (!items) return false;
            for (int bel : beliefs) {
                PyObject* b = belief_set(core, bel);
                if (!b || PyList_Append(items, b) < 0) {
                    Py_XDECREF(b);
                    Py_DECREF(items);
                    return false;
                }
                Py_DECREF(b);
            }
            PyObject* r = PyObject_CallFunctionObjArgs(ask, items, nullptr);
            Py_DECREF(items);
            if (!r) return false;
            bool parsed = read_seq(r, out, "answers", [](PyObject* x, Answer& a) {
                int solved, cacheable;
                PyObject* plan;
                if (!PyArg_ParseTuple(x, "pdOip", &solved, &a.cost, &plan, &a.id, &cacheable) ||
                    !read_ints(plan, a.plan, "plan"))
                    return false;
                a.solved = solved;
                a.cacheable = cacheable;
                return true;
            });
            Py_DECREF(r);
            return parsed;
        };
        auto stop = [&](int it) {
            if ((it & 63) == 0 && PyErr_CheckSignals() < 0) return true;
            if (progress == Py_None) return false;
            PyObject* r = PyObject_CallFunction(progress, "i", it);
            Py_XDECREF(r);
            return r == nullptr;
        };
        result = tree.run(root_id, belief_id, asking, stop);
        return result >= 0;
    });
    if (!ok) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_RuntimeError, "the compiled search stopped");
        return nullptr;
    }
    return PyLong_FromLong(result);
}

PyObject* core_best(PyObject* self, PyObject* args) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    int n, by_mean;
    if (!PyArg_ParseTuple(args, "ip", &n, &by_mean)) return nullptr;
    return PyLong_FromLong(core->tree->best_node(n, by_mean));
}

// node(i) -> (parent, action, state, belief id, depth, k, visits, utility, best_valid,
// evaluation id, exhausted, children's node ids)
PyObject* core_node(PyObject* self, PyObject* arg) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    long i = PyLong_AsLong(arg);
    if (i == -1 && PyErr_Occurred()) return nullptr;
    if (i < 0 || i >= core->tree->nodes()) {
        PyErr_SetString(PyExc_IndexError, "no such node");
        return nullptr;
    }
    const pa::search::Node& n = core->tree->node(int(i));
    PyObject* kids = PyList_New(0);
    if (!kids) return nullptr;
    for (const auto& [action, c] : n.children) {
        PyObject* x = PyLong_FromLong(c);
        if (!x || PyList_Append(kids, x) < 0) {
            Py_XDECREF(x);
            Py_DECREF(kids);
            return nullptr;
        }
        Py_DECREF(x);
    }
    PyObject* state = state_int(core, n.state);
    if (!state) {
        Py_DECREF(kids);
        return nullptr;
    }
    return Py_BuildValue("iiNiiiiddiON", n.parent, n.action, state, n.belief, n.depth, n.k, n.visits, n.utility,
                         n.best_valid, n.eval, n.exhausted ? Py_True : Py_False, kids);
}

PyObject* core_belief(PyObject* self, PyObject* arg) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    long i = PyLong_AsLong(arg);
    if (i == -1 && PyErr_Occurred()) return nullptr;
    return belief_set(core, int(i));
}

// reasons() -> [(reason code, answer id)] of the evaluations that are not valid ends
PyObject* core_reasons(PyObject* self, PyObject*) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    PyObject* out = PyList_New(0);
    if (!out) return nullptr;
    for (const Evaluation& ev : core->tree->evaluations_made()) {
        if (ev.valid || !ev.in_tree) continue;
        PyObject* x = Py_BuildValue("ii", int(ev.reason), ev.answer);
        if (!x || PyList_Append(out, x) < 0) {
            Py_XDECREF(x);
            Py_DECREF(out);
            return nullptr;
        }
        Py_DECREF(x);
    }
    return out;
}

// completion() -> (k, H's cost, R's actions from the root) of the best valid completion, or None
PyObject* core_completion(PyObject* self, PyObject*) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    const pa::search::Candidate& c = core->tree->completion();
    if (!c.found) Py_RETURN_NONE;
    PyObject* path = PyList_New(0);
    if (!path) return nullptr;
    for (int a : c.path) {
        PyObject* x = PyLong_FromLong(a);
        if (!x || PyList_Append(path, x) < 0) {
            Py_XDECREF(x);
            Py_DECREF(path);
            return nullptr;
        }
        Py_DECREF(x);
    }
    return Py_BuildValue("idN", c.k, c.cost, path);
}

PyObject* core_stats(PyObject* self, PyObject*) {
    Core* core = kernel_of<Core>(self);
    if (!core) return nullptr;
    return Py_BuildValue("{s:l,s:l,s:i}", "generated", core->tree->generated(), "evaluations",
                         core->tree->evaluations(), "nodes", core->tree->nodes());
}

PyMethodDef core_methods[] = {
    {"run", core_run, METH_VARARGS, "run(root state, root belief, evaluate, progress) -> iterations"},
    {"best", core_best, METH_VARARGS, "best(n, by_mean) -> the secondary search's node, or -1"},
    {"node", core_node, METH_O, "node(i) -> the node's fields"},
    {"belief", core_belief, METH_O, "belief(id) -> frozenset of states"},
    {"stats", core_stats, METH_NOARGS, "stats() -> generated, evaluations, nodes"},
    {"completion", core_completion, METH_NOARGS, "completion() -> (k, H's cost, path) of the best valid completion, or None"},
    {"reasons", core_reasons, METH_NOARGS, "reasons() -> [(reason, answer id)] of the nodes that are not valid ends"},
    {nullptr, nullptr, 0, nullptr}};

PyTypeObject CoreType = {PyVarObject_HEAD_INIT(nullptr, 0)};

PyModuleDef module_def = {PyModuleDef_HEAD_INIT, "_search",
                          "R's utility tree, compiled (see proassist/search/mcts.py, the specification).", -1};

}  // namespace
}  // namespace pa_kernels

PyMODINIT_FUNC PyInit__search(void) {
    PyObject* m = PyModule_Create(&pa_kernels::module_def);
    if (!m) return nullptr;
    if (!pa_kernels::add_holder_type<pa_kernels::Core>(
            m, pa_kernels::CoreType, "proassist.search._search.UtilityTreeCore", "UtilityTreeCore",
            "UtilityTreeCore(nbytes, actions, views, masks, side, human, params)", pa_kernels::core_init,
            pa_kernels::core_methods)) {
        Py_DECREF(m);
        return nullptr;
    }
    return m;
}
