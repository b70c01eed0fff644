// Shared by the compiled kernels: reading Python sequences into vectors, a state's bits,
// and the functions that add each kernel's type to the module.
#pragma once
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <new>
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

// Runs fn, which may allocate; under proassist's memory cap an allocation can fail, and
// that must reach Python as a MemoryError (the planner reports a memory limit), never
// abort the process. False when fn fails or memory ran out, with the Python error set.
template <class F>
bool guarded(F&& fn) {
    try {
        return fn();
    } catch (const std::bad_alloc&) {
        PyErr_NoMemory();
        return false;
    }
}

// Readies a kernel's static type and adds it to the module as ``attr``.
inline bool add_type(PyObject* module, PyTypeObject& type, const char* attr) {
    if (PyType_Ready(&type) < 0) return false;
    Py_INCREF(&type);
    if (PyModule_AddObject(module, attr, reinterpret_cast<PyObject*>(&type)) < 0) {
        Py_DECREF(&type);
        return false;
    }
    return true;
}

// The argument of a kernel's compute(): a state as bytes.
inline bool state_bytes(PyObject* arg, const unsigned char*& data, Py_ssize_t& len) {
    char* raw;
    if (PyBytes_AsStringAndSize(arg, &raw, &len) < 0) return false;
    data = reinterpret_cast<const unsigned char*>(raw);
    return true;
}

// The kernels' types, added to the module by its init function.
bool add_lmcut_type(PyObject* module);
bool add_hmax_type(PyObject* module);

}  // namespace pa_kernels
