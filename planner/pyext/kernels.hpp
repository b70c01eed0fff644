// Shared by the compiled kernels: reading Python sequences into vectors, a state's bits,
// the Python object that owns a kernel, and the functions that add each kernel's type.
#pragma once
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <new>
#include <vector>

namespace pa_kernels {

using Ints = std::vector<int>;

// A Python sequence into a vector, each item by convert(item, slot) (false on a Python error).
template <class T, class Convert>
bool read_seq(PyObject* seq, std::vector<T>& out, const char* what, Convert convert) {
    PyObject* fast = PySequence_Fast(seq, what);
    if (!fast) return false;
    Py_ssize_t k = PySequence_Fast_GET_SIZE(fast);
    out.resize(k);
    bool ok = true;
    for (Py_ssize_t i = 0; i < k && ok; ++i) ok = convert(PySequence_Fast_GET_ITEM(fast, i), out[i]);
    Py_DECREF(fast);
    return ok;
}

inline bool read_ints(PyObject* seq, Ints& out, const char* what) {
    return read_seq(seq, out, what, [](PyObject* x, int& v) {
        long l = PyLong_AsLong(x);
        v = int(l);
        return !(l == -1 && PyErr_Occurred());
    });
}

inline bool read_int_lists(PyObject* seq, std::vector<Ints>& out, const char* what) {
    return read_seq(seq, out, what, [what](PyObject* x, Ints& v) { return read_ints(x, v, what); });
}

inline bool read_doubles(PyObject* seq, std::vector<double>& out, const char* what) {
    return read_seq(seq, out, what, [](PyObject* x, double& v) {
        v = PyFloat_AsDouble(x);
        return !PyErr_Occurred();
    });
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

// The Python object that owns one kernel of type T (its relaxed task and scratch space).
template <class T>
struct Holder {
    PyObject_HEAD
    T* kernel;
};

// tp_init's body: the holder's kernel replaced by a new one that fill(T*) sets up (false
// with a Python error set).
template <class T, class Fill>
int holder_init(PyObject* self, Fill&& fill) {
    T* made = nullptr;
    if (!guarded([&] {
            made = new T();
            return fill(made);
        })) {
        delete made;
        return -1;
    }
    auto holder = reinterpret_cast<Holder<T>*>(self);
    delete holder->kernel;
    holder->kernel = made;
    return 0;
}

template <class T>
void holder_dealloc(PyObject* self) {
    delete reinterpret_cast<Holder<T>*>(self)->kernel;
    Py_TYPE(self)->tp_free(self);
}

// The holder's kernel, or nullptr with a Python error set.
template <class T>
T* kernel_of(PyObject* self) {
    T* kernel = reinterpret_cast<Holder<T>*>(self)->kernel;
    if (!kernel) PyErr_SetString(PyExc_RuntimeError, "kernel not initialised");
    return kernel;
}

// The start of compute(state): the holder's kernel and the state's bytes, or nullptr with
// a Python error set.
template <class T>
T* holder_kernel(PyObject* self, PyObject* arg, const unsigned char*& data, Py_ssize_t& len) {
    T* kernel = kernel_of<T>(self);
    if (!kernel) return nullptr;
    char* raw;
    if (PyBytes_AsStringAndSize(arg, &raw, &len) < 0) return nullptr;
    data = reinterpret_cast<const unsigned char*>(raw);
    return kernel;
}

// Holder<T>'s static type, readied and added to the module as ``attr``.
template <class T>
bool add_holder_type(PyObject* module, PyTypeObject& type, const char* name, const char* attr,
                     const char* doc, initproc init, PyMethodDef* methods) {
    type.tp_name = name;
    type.tp_basicsize = sizeof(Holder<T>);
    type.tp_flags = Py_TPFLAGS_DEFAULT;
    type.tp_doc = doc;
    type.tp_new = PyType_GenericNew;
    type.tp_init = init;
    type.tp_dealloc = holder_dealloc<T>;
    type.tp_methods = methods;
    if (PyType_Ready(&type) < 0) return false;
    Py_INCREF(&type);
    if (PyModule_AddObject(module, attr, reinterpret_cast<PyObject*>(&type)) < 0) {
        Py_DECREF(&type);
        return false;
    }
    return true;
}

// The kernels' types, added to the module by its init function.
bool add_lmcut_type(PyObject* module);
bool add_hmax_type(PyObject* module);
bool add_belief_space_type(PyObject* module);
bool add_landmark_count_type(PyObject* module);
bool add_hstar_type(PyObject* module);

}  // namespace pa_kernels
