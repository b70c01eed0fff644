// Shared by the compiled kernels: reading Python sequences into vectors, a state's bits,
// and the functions that add each kernel's type to the module.
#pragma once
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <vector>

namespace pa_kernels {

using Ints = std::vector<int>;

inline bool read_ints(PyObject* seq, Ints& out, const char* what) {
    PyObject* fast = PySequence_Fast(seq, what);
    if (!fast) return false;
    Py_ssize_t k = PySequence_Fast_GET_SIZE(fast);
    out.resize(k);
    for (Py_ssize_t i = 0; i < k; ++i) {
        long v = PyLong_AsLong(PySequence_Fast_GET_ITEM(fast, i));
        if (v == -1 && PyErr_Occurred()) {
            Py_DECREF(fast);
            return false;
        }
        out[i] = int(v);
    }
    Py_DECREF(fast);
    return true;
}

inline bool read_int_lists(PyObject* seq, std::vector<Ints>& out, const char* what) {
    PyObject* fast = PySequence_Fast(seq, what);
    if (!fast) return false;
    Py_ssize_t k = PySequence_Fast_GET_SIZE(fast);
    out.resize(k);
    for (Py_ssize_t i = 0; i < k; ++i)
        if (!read_ints(PySequence_Fast_GET_ITEM(fast, i), out[i], what)) {
            Py_DECREF(fast);
            return false;
        }
    Py_DECREF(fast);
    return true;
}

inline bool read_doubles(PyObject* seq, std::vector<double>& out, const char* what) {
    PyObject* fast = PySequence_Fast(seq, what);
    if (!fast) return false;
    Py_ssize_t k = PySequence_Fast_GET_SIZE(fast);
    out.resize(k);
    for (Py_ssize_t i = 0; i < k; ++i) {
        out[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(fast, i));
        if (PyErr_Occurred()) {
            Py_DECREF(fast);
            return false;
        }
    }
    Py_DECREF(fast);
    return true;
}

inline bool in_range(const std::vector<Ints>& lists, int hi) {
    for (const Ints& l : lists)
        for (int v : l)
            if (v < 0 || v >= hi) return false;
    return true;
}

// bit f of a state given as little-endian bytes (Python's int.to_bytes)
inline bool bit(const unsigned char* s, Py_ssize_t len, int f) {
    Py_ssize_t byte = f >> 3;
    return byte < len && (s[byte] >> (f & 7) & 1);
}

// The kernels' types, added to the module by its init function.
bool add_lmcut_type(PyObject* module);
bool add_hmax_type(PyObject* module);

}  // namespace pa_kernels
