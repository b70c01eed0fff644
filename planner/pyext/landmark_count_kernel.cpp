// proassist.planners._kernels.LandmarkCountKernel: the landmark bound of a belief where
// every action costs the same, compiled.
//
// The same computation as the uniform-cost branch of landmark_bound in
// proassist/planners/belief_landmarks.py (the specification; tests/test_kernels.py checks
// that both count alike): the belief's landmarks, small ones first and then older ones,
// each taken when none of its actions was taken before. The landmarks are numbered as
// LMCut numbers them (add() in the order of LMCut._number).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "kernels.hpp"

namespace pa_kernels {
namespace {

struct Landmarks {
    std::vector<Ints> actions;  // number -> its actions
    std::vector<char> spent;    // per action, within count()
    std::vector<char> listed;   // per landmark, within count()
    bool dirty = false;         // spent or listed not cleared (an allocation failed in count())
    std::vector<std::int64_t> order;

    // found: a sequence of sequences of landmark numbers (each state's cuts). -1 with a
    // Python error set.
    Py_ssize_t count(PyObject* found) {
        if (dirty) {
            std::fill(spent.begin(), spent.end(), 0);
            std::fill(listed.begin(), listed.end(), 0);
        }
        dirty = true;
        order.clear();
        PyObject* outer = PySequence_Fast(found, "found");
        if (!outer) return -1;
        bool ok = true;
        for (Py_ssize_t i = 0; ok && i < PySequence_Fast_GET_SIZE(outer); ++i) {
            PyObject* inner = PySequence_Fast(PySequence_Fast_GET_ITEM(outer, i), "cuts");
            if (!inner) {
                ok = false;
                break;
            }
            for (Py_ssize_t j = 0; j < PySequence_Fast_GET_SIZE(inner); ++j) {
                long k = PyLong_AsLong(PySequence_Fast_GET_ITEM(inner, j));
                if (k < 0 || std::size_t(k) >= actions.size()) {
                    if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "a landmark not numbered here");
                    ok = false;
                    break;
                }
                if (!listed[k]) {  // most landmarks are every state's
                    listed[k] = 1;
                    order.push_back(std::int64_t(actions[k].size()) << 32 | k);  // LMCut's landmark_key
                }
            }
            Py_DECREF(inner);
        }
        Py_DECREF(outer);
        for (std::int64_t key : order) listed[key & 0xFFFFFFFF] = 0;
        if (!ok) return -1;
        std::sort(order.begin(), order.end());
        Py_ssize_t taken = 0;
        for (std::int64_t key : order) {
            const Ints& acts = actions[key & 0xFFFFFFFF];
            bool free = std::none_of(acts.begin(), acts.end(), [this](int a) { return spent[a]; });
            if (free) {
                for (int a : acts) spent[a] = 1;
                ++taken;
            }
        }
        for (std::int64_t key : order)
            for (int a : actions[key & 0xFFFFFFFF]) spent[a] = 0;
        dirty = false;
        return taken;
    }
};

int count_init(PyObject* self, PyObject* args, PyObject*) {
    int n_actions;
    if (!PyArg_ParseTuple(args, "i", &n_actions)) return -1;
    if (n_actions < 0) {
        PyErr_SetString(PyExc_ValueError, "negative number of actions");
        return -1;
    }
    return holder_init<Landmarks>(self, [&](Landmarks* lm) {
        lm->spent.assign(n_actions, 0);
        return true;
    });
}

PyObject* count_add(PyObject* self, PyObject* arg) {
    Landmarks* lm = kernel_of<Landmarks>(self);
    Ints acts;
    if (!lm || !guarded([&] { return read_ints(arg, acts, "actions"); })) return nullptr;
    for (int a : acts)
        if (a < 0 || std::size_t(a) >= lm->spent.size()) {
            PyErr_SetString(PyExc_ValueError, "an action out of range");
            return nullptr;
        }
    if (!guarded([&] {
            lm->actions.push_back(std::move(acts));
            lm->listed.push_back(0);
            return true;
        }))
        return nullptr;
    return PyLong_FromSize_t(lm->actions.size() - 1);
}

PyObject* count_count(PyObject* self, PyObject* arg) {
    Landmarks* lm = kernel_of<Landmarks>(self);
    Py_ssize_t taken = -1;
    if (!lm || !guarded([&] { return (taken = lm->count(arg)) >= 0; })) return nullptr;
    return PyLong_FromSsize_t(taken);
}

PyMethodDef count_methods[] = {
    {"add", count_add, METH_O, "add(actions) -> the new landmark's number"},
    {"count", count_count, METH_O, "count([each state's landmark numbers]) -> landmarks taken"},
    {nullptr, nullptr, 0, nullptr}};

PyTypeObject CountType = {PyVarObject_HEAD_INIT(nullptr, 0)};

}  // namespace

bool add_landmark_count_type(PyObject* module) {
    return add_holder_type<Landmarks>(module, CountType, "proassist.planners._kernels.LandmarkCountKernel",
                                      "LandmarkCountKernel", "LandmarkCountKernel(number of actions)",
                                      count_init, count_methods);
}

}  // namespace pa_kernels
