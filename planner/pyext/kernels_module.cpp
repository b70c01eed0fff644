// proassist.planners._kernels: the reference planner's per-state heuristics, its
// landmark count and its beliefs' successors, compiled (lmcut_kernel.cpp, hmax_kernel.cpp,
// hstar_kernel.cpp, landmark_count_kernel.cpp, belief_space_kernel.cpp). Built by pip
// install only; the Python modules fall back to their own code, which is the
// specification, without it.
#include "kernels.hpp"

namespace {
PyModuleDef module_def = {PyModuleDef_HEAD_INIT, "_kernels",
                          "LM-cut, h_max and h* of one state, the landmark count, and beliefs' "
                          "successors, compiled (see lmcut.py, hmax.py, hstar.py, belief_landmarks.py, "
                          "belief_space.py).",
                          -1};
}

PyMODINIT_FUNC PyInit__kernels(void) {
    PyObject* m = PyModule_Create(&module_def);
    if (!m) return nullptr;
    if (!pa_kernels::add_lmcut_type(m) || !pa_kernels::add_hmax_type(m) ||
        !pa_kernels::add_belief_space_type(m) || !pa_kernels::add_landmark_count_type(m) ||
        !pa_kernels::add_hstar_type(m)) {
        Py_DECREF(m);
        return nullptr;
    }
    return m;
}
