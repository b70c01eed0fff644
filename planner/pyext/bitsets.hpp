// Shared by the kernels that work on whole states (belief_space_kernel.cpp,
// hstar_kernel.cpp): the native planner's states as bit sets, its table that numbers them
// and its ground actions (planner/src/task.hpp, states.hpp: ground/task.py's
// GroundAction, a DNF precondition and conditional effects that read the state before
// the action, deletes before adds), read from Python.
#pragma once
#include "kernels.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

#include "../src/states.hpp"
#include "../src/task.hpp"

namespace pa_kernels {

using pa::Action;
using pa::Effect;
using pa::StateStore;
using pa::Term;
using pa::Word;
using Words = std::vector<Word>;

inline Word mix(Word h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
}

// little-endian bytes of at most nbytes into words; false with a Python error set
inline bool read_words(PyObject* x, Words& out, int words, int nbytes) {
    char* raw;
    Py_ssize_t len;
    if (PyBytes_AsStringAndSize(x, &raw, &len) < 0) return false;
    if (len > nbytes) {
        PyErr_SetString(PyExc_ValueError, "a mask longer than a state");
        return false;
    }
    out.assign(words, 0);
    std::memcpy(out.data(), raw, len);
    return true;
}

inline bool read_dnf(PyObject* seq, std::vector<Term>& out, int words, int nbytes) {
    return read_seq(seq, out, "pre", [&](PyObject* c, Term& term) {
        PyObject *p, *n;
        return PyArg_ParseTuple(c, "OO", &p, &n) && read_words(p, term.pos, words, nbytes) &&
               read_words(n, term.neg, words, nbytes);
    });
}

// [(pre: [(pos, neg)], effects: [(cond_pos, cond_neg, add, delete)])], each mask as bytes
// (kernels.py's task_bytes)
inline bool read_actions(PyObject* seq, std::vector<Action>& out, int words, int nbytes) {
    auto w = [&](PyObject* x, Words& m) { return read_words(x, m, words, nbytes); };
    return read_seq(seq, out, "actions", [&](PyObject* item, Action& act) {
        PyObject *pre, *effects;
        return PyArg_ParseTuple(item, "OO", &pre, &effects) && read_dnf(pre, act.pre.dnf, words, nbytes) &&
               read_seq(effects, act.effects, "effects", [&](PyObject* e, Effect& eff) {
                   PyObject *cp, *cn, *ad, *de;
                   return PyArg_ParseTuple(e, "OOOO", &cp, &cn, &ad, &de) && w(cp, eff.cpos) &&
                          w(cn, eff.cneg) && w(ad, eff.add) && w(de, eff.del);
               });
    });
}

// Python int <-> words (through int.to_bytes and int.from_bytes: the public API)
inline bool int_to_words(PyObject* x, Word* out, int words, int nbytes) {
    if (!PyLong_Check(x)) {
        PyErr_SetString(PyExc_TypeError, "a state is an int");
        return false;
    }
    PyObject* raw = PyObject_CallMethod(x, "to_bytes", "ns", Py_ssize_t(nbytes), "little");
    if (!raw) return false;
    std::fill(out, out + words, 0);
    std::memcpy(out, PyBytes_AS_STRING(raw), nbytes);
    Py_DECREF(raw);
    return true;
}

inline PyObject* words_to_int(const Word* s, int nbytes) {
    return PyObject_CallMethod(reinterpret_cast<PyObject*>(&PyLong_Type), "from_bytes", "y#s",
                               reinterpret_cast<const char*>(s), Py_ssize_t(nbytes), "little");
}

}  // namespace pa_kernels
