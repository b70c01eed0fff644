// proassist.planners._kernels.BeliefSpaceKernel: the reference planner's beliefs, their
// successors and their greedy representatives, compiled.
//
// The same computation as BeliefSpace in proassist/planners/belief_space.py and
// Symmetries._greedy in symmetry.py (the Python code is the specification;
// tests/test_belief_space.py checks that both give the same beliefs, successors and
// representatives, and equal keys for equal beliefs only): states are numbered once, a
// belief's key is the sorted numbers of its states (packed by key_bytes), and an
// action's successor of a belief is the set of its states' projected successors with
// the worlds merged that
// differ only in goal fluents nothing reads (world_merge.py). Each state's successor
// under each action is kept in one bounded table, as the Python StateMemos do; the
// swaps' images are made on the bits each time, which costs less than looking them up.
//
// A state is kept as bits and, once Python has asked for it or given it, as the Python
// int too, with a dict from the int to its number: a belief made in Python (a symmetric
// image) is keyed by dict look-ups.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "bitsets.hpp"

namespace pa_kernels {
namespace {

// a belief's key: its states' sorted numbers, each as its difference from the one before
// in 7-bit groups, low first, the high bit set on all but the last (LEB128). The
// numbers of a belief's states lie close together: ipc08-blocks-4's keys take 153
// bytes on average where 4 bytes a number took 612 (2026-12-17), and the search keeps
// every key it meets
PyObject* key_bytes(const std::vector<std::uint32_t>& nums) {
    std::string out;
    out.reserve(nums.size() + 4);
    std::uint32_t prev = 0;
    for (std::uint32_t x : nums) {
        std::uint32_t d = x - prev;
        prev = x;
        for (; d >= 0x80; d >>= 7) out.push_back(char(0x80 | (d & 0x7F)));
        out.push_back(char(d));
    }
    return PyBytes_FromStringAndSize(out.data(), Py_ssize_t(out.size()));
}

struct Space {
    int words = 0, nbytes = 0;
    std::vector<Action> actions;  // applicable where the DNF holds in every state
    Words mask, all_true, any_true, keep;  // keep: every fluent but the merged ones
    bool merges = false;

    // the states numbered, and their Python ints
    StateStore table{1};
    std::vector<PyObject*> ints;  // owned; nullptr until Python needs it
    PyObject* numbers = nullptr;  // dict: Python int -> its number

    // each (action, state)'s successor, keyed action << 32 | state, up to memo_limit
    // of them, then it starts again
    std::vector<Word> memo_keys;
    std::vector<std::uint32_t> memo_vals;
    std::size_t memo_count = 0, memo_limit = 1;

    // the symmetries, for greedy representatives (Symmetries._greedy in symmetry.py)
    using Pairs = std::vector<std::pair<int, int>>;
    int objects = 0, max_ties = 0;
    std::vector<Pairs> views;  // per fluent: (object's position, key)
    std::vector<Pairs> swaps;  // per swap: the fluents it exchanges
    std::vector<Ints> classes;  // per class of n objects: the swap of positions i, j at i·n + j
    Ints class_size;            // n per class
    std::vector<std::int64_t> view_vals;  // per state and object, once made
    std::vector<char> view_made;
    std::vector<Ints> by_object;

    Words scratch, sorted;
    Ints order;
    std::vector<std::uint32_t> nums, succ;

    ~Space() { drop_states(); Py_XDECREF(numbers); }

    const Word* state(std::uint32_t k) const { return table.get(int(k)); }
    std::uint32_t count() const { return std::uint32_t(table.size()); }

    void drop_states() {
        for (PyObject* o : ints) Py_XDECREF(o);
        ints.clear();
        table = StateStore(words);
        if (numbers) PyDict_Clear(numbers);
        view_vals.clear();
        view_made.clear();
        memo_keys.clear();
        memo_vals.clear();
        memo_count = 0;
    }

    // The number of state s (which must not point into the table), numbering it if new.
    std::uint32_t intern(const Word* s) {
        std::uint32_t k = std::uint32_t(table.intern(s));
        if (k == ints.size()) ints.push_back(nullptr);
        return k;
    }

    // make(), which numbers a state, kept under key
    template <class Make>
    std::uint32_t cached(Word key, Make make) {
        if (memo_count >= memo_limit) {
            std::fill(memo_keys.begin(), memo_keys.end(), ~Word(0));
            memo_count = 0;
        }
        if (memo_keys.empty() || memo_count * 2 >= memo_keys.size())
            rehash_memo(std::max<std::size_t>(1024, memo_keys.size() * 2));
        std::size_t m = memo_keys.size() - 1;
        std::size_t i = mix(key) & m;
        while (memo_keys[i] != ~Word(0)) {
            if (memo_keys[i] == key) return memo_vals[i];
            i = (i + 1) & m;
        }
        std::uint32_t t = make();
        memo_keys[i] = key;
        memo_vals[i] = t;
        ++memo_count;
        return t;
    }

    std::uint32_t successor(int a, std::uint32_t k) { return cached((Word(a) << 32) | k, [&] { return apply(a, k); }); }

    // t (a state's bits) with the fluents swap sw exchanges exchanged
    void swap_bits(int sw, Word* t) const {
        for (auto [i, j] : swaps[sw])
            if ((t[i >> 6] >> (i & 63) & 1) != (t[j >> 6] >> (j & 63) & 1)) {
                t[i >> 6] ^= Word(1) << (i & 63);
                t[j >> 6] ^= Word(1) << (j & 63);
            }
    }

    std::uint32_t apply(int a, std::uint32_t k) {
        pa::apply_action(actions[a], state(k), scratch.data(), words);
        for (int w = 0; w < words; ++w) scratch[w] &= mask[w];
        return intern(scratch.data());
    }

    void rehash_memo(std::size_t size) {
        std::vector<Word> old_keys(size, ~Word(0));
        std::vector<std::uint32_t> old_vals(size);
        old_keys.swap(memo_keys);
        old_vals.swap(memo_vals);
        std::size_t m = size - 1;
        for (std::size_t j = 0; j < old_keys.size(); ++j)
            if (old_keys[j] != ~Word(0)) {
                std::size_t i = mix(old_keys[j]) & m;
                while (memo_keys[i] != ~Word(0)) i = (i + 1) & m;
                memo_keys[i] = old_keys[j];
                memo_vals[i] = old_vals[j];
            }
    }

    bool applicable(const Action& act, const std::vector<std::uint32_t>& b, const Words& known_true,
                    const Words& some_true) const {
        if (act.pre.dnf.size() == 1) {  // one conjunction: it holds in every state iff on what is known
            const Term& c = act.pre.dnf[0];
            for (int w = 0; w < words; ++w)
                if ((c.pos[w] & ~known_true[w]) || (c.neg[w] & some_true[w])) return false;
            return true;
        }
        for (std::uint32_t k : b)
            if (!pa::dnf_holds(act.pre.dnf, state(k), words)) return false;
        return true;
    }

    // succ (the successors' numbers) with the worlds merged that differ only in the
    // merged fluents: all_true where all of them hold it, any_true where one does.
    void merge_worlds() {
        auto core_less = [this](std::uint32_t x, std::uint32_t y) {
            const Word *a = state(x), *b = state(y);
            for (int w = 0; w < words; ++w) {
                Word u = a[w] & keep[w], v = b[w] & keep[w];
                if (u != v) return u < v;
            }
            return false;
        };
        std::sort(succ.begin(), succ.end(), core_less);
        std::size_t out = 0;
        for (std::size_t i = 0; i < succ.size();) {
            std::size_t j = i + 1;
            while (j < succ.size() && !core_less(succ[i], succ[j])) ++j;
            if (j - i == 1) {
                succ[out++] = succ[i];
            } else {
                Words& m = scratch;
                const Word* first = state(succ[i]);
                for (int w = 0; w < words; ++w) m[w] = first[w];
                for (std::size_t r = i + 1; r < j; ++r) {
                    const Word* s = state(succ[r]);
                    for (int w = 0; w < words; ++w)
                        m[w] = (m[w] & keep[w]) | (m[w] & s[w] & all_true[w]) | ((m[w] | s[w]) & any_true[w]);
                }
                succ[out++] = intern(m.data());
            }
            i = j;
        }
        succ.resize(out);
    }

    // A belief's successors: [(action index, key)] for each applicable action that
    // changes it, in the actions' order. False with a Python error set.
    bool successors(const std::vector<std::uint32_t>& b, PyObject* out) {
        Words known_true(words, ~Word(0)), some_true(words, 0);
        for (std::uint32_t k : b) {
            const Word* s = state(k);
            for (int w = 0; w < words; ++w) {
                known_true[w] &= s[w];
                some_true[w] |= s[w];
            }
        }
        for (std::size_t a = 0; a < actions.size(); ++a) {
            if (!applicable(actions[a], b, known_true, some_true)) continue;
            succ.clear();
            for (std::uint32_t k : b) succ.push_back(successor(int(a), k));
            if (merges) merge_worlds();
            std::sort(succ.begin(), succ.end());
            succ.erase(std::unique(succ.begin(), succ.end()), succ.end());
            if (succ == b) continue;  // a self-loop (uts: a travel from where no world is)
            PyObject* item = Py_BuildValue("(nN)", Py_ssize_t(a), key_bytes(succ));
            if (!item) return false;
            int bad = PyList_Append(out, item);
            Py_DECREF(item);
            if (bad) return false;
        }
        return true;
    }

    // For each object of the classes, view_hash (symmetry.py) of the sorted keys of what
    // holds of it in state k, 0 where nothing does.
    const std::int64_t* views_of(std::uint32_t k) {
        if (view_made.size() < count()) {
            view_made.resize(count(), 0);
            view_vals.resize(std::size_t(count()) * objects, 0);
        }
        std::int64_t* out = view_vals.data() + std::size_t(k) * objects;
        if (view_made[k]) return out;
        by_object.resize(objects);
        for (Ints& keys : by_object) keys.clear();
        const Word* s = state(k);
        for (int w = 0; w < words; ++w)
            for (Word m = s[w]; m; m &= m - 1) {
                std::size_t f = std::size_t(w) * 64 + __builtin_ctzll(m);
                if (f < views.size())
                    for (auto [o, key] : views[f]) by_object[o].push_back(key);
            }
        for (int o = 0; o < objects; ++o) {
            Ints& keys = by_object[o];
            if (keys.empty()) continue;  // (out[o] is 0)
            std::sort(keys.begin(), keys.end());
            Word h = 0x2A5C3B1;
            for (int key : keys) h = ((h * 0x01000193) ^ Word(key + 1)) & 0x3FFFFFFF;
            out[o] = std::int64_t(h);
        }
        view_made[k] = 1;
        return out;
    }

    // states' bits: a < b as Python ints
    bool bits_less(const Word* a, const Word* b) const {
        for (int w = words - 1; w >= 0; --w)
            if (a[w] != b[w]) return a[w] < b[w];
        return false;
    }

    // rows (states' bits end to end) sorted as Python ints
    void sort_rows(Words& rows) {
        if (words == 1) {
            std::sort(rows.begin(), rows.end());
            return;
        }
        std::size_t n = rows.size() / words;
        order.resize(n);
        for (std::size_t i = 0; i < n; ++i) order[i] = int(i);
        std::sort(order.begin(), order.end(), [&](int x, int y) {
            return bits_less(&rows[std::size_t(x) * words], &rows[std::size_t(y) * words]);
        });
        sorted.resize(rows.size());
        for (std::size_t i = 0; i < n; ++i)
            std::copy_n(&rows[std::size_t(order[i]) * words], words, &sorted[i * words]);
        rows.swap(sorted);
    }

    // sorted rows a < b as tuples of Python ints (as many rows in both)
    bool rows_less(const Words& a, const Words& b) const {
        for (std::size_t i = 0; i < a.size(); i += words)
            for (int w = words - 1; w >= 0; --w)
                if (a[i + w] != b[i + w]) return a[i + w] < b[i + w];
        return false;
    }

    // Symmetries._greedy: b's representative (sorted numbers) into rep, the swaps
    // applied into applied. The images are made on the states' bits, and only the
    // representative's states are numbered: uts_k-08 spent 55% of its search here
    // when every image was a look-up in the table (py-spy, 2026-12-17).
    void greedy(const std::vector<std::uint32_t>& b, std::vector<std::uint32_t>& rep, Ints& applied) {
        std::vector<std::int64_t> invariants(objects, 0);
        for (std::uint32_t k : b) {
            const std::int64_t* v = views_of(k);
            for (int o = 0; o < objects; ++o) invariants[o] += v[o];
        }
        Words st(b.size() * words);
        for (std::size_t i = 0; i < b.size(); ++i) std::copy_n(state(b[i]), words, &st[i * words]);
        Ints ties;
        int start = 0;
        for (std::size_t c = 0; c < classes.size(); ++c) {
            const Ints& swap_of = classes[c];
            int n = class_size[c];
            std::int64_t* keys = invariants.data() + start;  // follows the objects as they are swapped
            start += n;
            for (int i = 0; i + 1 < n; ++i) {
                int j = i;
                for (int t = i + 1; t < n; ++t)
                    if (keys[t] < keys[j]) j = t;
                if (keys[j] != keys[i]) {
                    int k = swap_of[i * n + j];
                    for (std::size_t r = 0; r < st.size(); r += words) swap_bits(k, &st[r]);
                    applied.push_back(k);
                    std::swap(keys[i], keys[j]);
                }
            }
            for (int i = 0; i + 1 < n; ++i)
                if (keys[i] == keys[i + 1]) ties.push_back(swap_of[i * n + i + 1]);
        }
        sort_rows(st);
        bool improved = !ties.empty() && int(ties.size()) <= max_ties;
        Words img;
        while (improved) {
            improved = false;
            for (int k : ties) {
                img = st;
                for (std::size_t r = 0; r < img.size(); r += words) swap_bits(k, &img[r]);
                sort_rows(img);
                if (rows_less(img, st)) {
                    st.swap(img);
                    applied.push_back(k);
                    improved = true;
                }
            }
        }
        rep.clear();
        for (std::size_t r = 0; r < st.size(); r += words) rep.push_back(intern(&st[r]));
        std::sort(rep.begin(), rep.end());
    }

    // The number of the Python int x, numbering it if new. False with a Python error set.
    bool number(PyObject* x, std::uint32_t& k) {
        PyObject* found = PyDict_GetItemWithError(numbers, x);
        if (found) {
            k = std::uint32_t(PyLong_AsUnsignedLong(found));
            return true;
        }
        if (PyErr_Occurred()) return false;
        if (!int_to_words(x, scratch.data(), words, nbytes)) return false;
        k = intern(scratch.data());
        return remember(k, x);
    }

    // Keeps x as the Python int of state k.
    bool remember(std::uint32_t k, PyObject* x) {
        PyObject* n = PyLong_FromUnsignedLong(k);
        if (!n) return false;
        int bad = PyDict_SetItem(numbers, x, n);
        Py_DECREF(n);
        if (bad) return false;
        if (!ints[k]) {
            Py_INCREF(x);
            ints[k] = x;
        }
        return true;
    }

    // The Python int of state k (new reference), made from its bits if not yet at hand.
    PyObject* py_state(std::uint32_t k) {
        if (!ints[k]) {
            PyObject* x = words_to_int(state(k), nbytes);
            if (!x) return nullptr;
            bool ok = remember(k, x);
            Py_DECREF(x);
            if (!ok) return nullptr;
        }
        Py_INCREF(ints[k]);
        return ints[k];
    }
};

bool fill(Space* sp, int nbytes, PyObject* actions, PyObject* mask, PyObject* all_true, PyObject* any_true,
          Py_ssize_t memo_limit) {
    sp->nbytes = nbytes;
    sp->words = std::max(1, (nbytes + 7) / 8);
    int W = sp->words;
    auto words = [&](PyObject* x, Words& out) { return read_words(x, out, W, nbytes); };
    if (!words(mask, sp->mask) || !words(all_true, sp->all_true) || !words(any_true, sp->any_true)) return false;
    sp->keep.resize(W);
    for (int w = 0; w < W; ++w) {
        sp->keep[w] = ~(sp->all_true[w] | sp->any_true[w]);
        sp->merges = sp->merges || sp->all_true[w] || sp->any_true[w];
    }
    if (!read_actions(actions, sp->actions, W, nbytes)) return false;
    sp->numbers = PyDict_New();
    if (!sp->numbers) return false;
    sp->memo_limit = std::size_t(std::max<Py_ssize_t>(1, memo_limit));
    sp->scratch.assign(W, 0);
    sp->drop_states();
    return true;
}

int space_init(PyObject* self, PyObject* args, PyObject*) {
    int nbytes;
    PyObject *actions, *mask, *all_true, *any_true;
    Py_ssize_t memo_limit;
    if (!PyArg_ParseTuple(args, "iOOOOn", &nbytes, &actions, &mask, &all_true, &any_true, &memo_limit)) return -1;
    if (nbytes < 0) {
        PyErr_SetString(PyExc_ValueError, "negative state size");
        return -1;
    }
    return holder_init<Space>(self, [&](Space* sp) { return fill(sp, nbytes, actions, mask, all_true, any_true,
                                                                 memo_limit); });
}

// a key's numbers, checked against the states numbered
bool read_key(Space* sp, PyObject* key, std::vector<std::uint32_t>& out) {
    char* raw;
    Py_ssize_t len;
    if (PyBytes_AsStringAndSize(key, &raw, &len) < 0) return false;
    out.clear();
    std::uint64_t prev = 0, d = 0;
    int shift = 0;
    bool well_formed = true;
    for (Py_ssize_t i = 0; i < len && well_formed; ++i) {
        auto byte = static_cast<unsigned char>(raw[i]);
        d |= std::uint64_t(byte & 0x7F) << shift;
        shift += 7;
        if (byte & 0x80) {
            well_formed = shift < 35;
            continue;
        }
        // increasing numbers of 32 bits, as key_bytes writes them
        well_formed = (out.empty() || d > 0) && prev + d <= 0xFFFFFFFFu;
        prev += d;
        out.push_back(std::uint32_t(prev));
        d = 0;
        shift = 0;
    }
    if (!well_formed || shift) {
        PyErr_SetString(PyExc_ValueError, "not a belief key");
        return false;
    }
    for (std::uint32_t k : out)
        if (k >= sp->count()) {
            PyErr_SetString(PyExc_ValueError, "a belief key of states not numbered here");
            return false;
        }
    return true;
}

PyObject* space_key(PyObject* self, PyObject* belief) {
    Space* sp = kernel_of<Space>(self);
    if (!sp) return nullptr;
    PyObject* it = PyObject_GetIter(belief);
    if (!it) return nullptr;
    std::vector<std::uint32_t>& nums = sp->nums;
    nums.clear();
    bool ok = guarded([&] {
        while (PyObject* x = PyIter_Next(it)) {
            std::uint32_t k;
            bool got = sp->number(x, k);
            Py_DECREF(x);
            if (!got) return false;
            nums.push_back(k);
        }
        return !PyErr_Occurred();
    });
    Py_DECREF(it);
    if (!ok) return nullptr;
    std::sort(nums.begin(), nums.end());
    return key_bytes(nums);
}

PyObject* space_belief(PyObject* self, PyObject* key) {
    Space* sp = kernel_of<Space>(self);
    std::vector<std::uint32_t> nums;
    if (!sp || !read_key(sp, key, nums)) return nullptr;
    PyObject* out = PyFrozenSet_New(nullptr);
    if (!out) return nullptr;
    for (std::uint32_t k : nums) {
        PyObject* x = sp->py_state(k);
        if (!x || PySet_Add(out, x) < 0) {
            Py_XDECREF(x);
            Py_DECREF(out);
            return nullptr;
        }
        Py_DECREF(x);
    }
    return out;
}

PyObject* space_successors(PyObject* self, PyObject* key) {
    Space* sp = kernel_of<Space>(self);
    std::vector<std::uint32_t> b;
    if (!sp || !guarded([&] { return read_key(sp, key, b); })) return nullptr;
    PyObject* out = PyList_New(0);
    if (!out) return nullptr;
    if (!guarded([&] { return sp->successors(b, out); })) {
        Py_DECREF(out);
        return nullptr;
    }
    return out;
}

bool read_pairs(PyObject* seq, std::vector<Space::Pairs>& out, const char* what) {
    return read_seq(seq, out, what, [what](PyObject* item, Space::Pairs& pairs) {
        return read_seq(item, pairs, what, [](PyObject* p, std::pair<int, int>& v) {
            return PyArg_ParseTuple(p, "ii", &v.first, &v.second) != 0;
        });
    });
}

PyObject* space_set_symmetries(PyObject* self, PyObject* args) {
    Space* sp = kernel_of<Space>(self);
    int objects, max_ties;
    PyObject *views, *swaps, *classes;
    if (!sp || !PyArg_ParseTuple(args, "iOOOi", &objects, &views, &swaps, &classes, &max_ties)) return nullptr;
    bool ok = guarded([&] {
        if (!read_pairs(views, sp->views, "views") || !read_pairs(swaps, sp->swaps, "swaps") ||
            !read_int_lists(classes, sp->classes, "classes"))
            return false;
        int nfluents = sp->words * 64, nswaps = int(sp->swaps.size());
        bool fits = objects >= 0 && sp->views.size() <= std::size_t(nfluents);
        for (auto& v : sp->views)
            for (auto [o, key] : v) fits = fits && 0 <= o && o < objects && key >= 0;
        for (auto& sw : sp->swaps)
            for (auto [i, j] : sw) fits = fits && 0 <= i && i < nfluents && 0 <= j && j < nfluents;
        int total = 0;
        sp->class_size.clear();
        for (const Ints& c : sp->classes) {
            int n = 0;
            while (n * n < int(c.size())) ++n;
            fits = fits && n * n == int(c.size());
            sp->class_size.push_back(n);
            total += n;
            for (int i = 0; i < n && fits; ++i)
                for (int j = 0; j < n; ++j)
                    fits = fits && (i == j || (0 <= c[i * n + j] && c[i * n + j] < nswaps));
        }
        if (!fits || total != objects) {
            PyErr_SetString(PyExc_ValueError, "inconsistent symmetries");
            return false;
        }
        sp->objects = objects;
        sp->max_ties = max_ties;
        sp->view_vals.clear();
        sp->view_made.clear();
        return true;
    });
    if (!ok) return nullptr;
    Py_RETURN_NONE;
}

PyObject* space_greedy(PyObject* self, PyObject* key) {
    Space* sp = kernel_of<Space>(self);
    std::vector<std::uint32_t> b, rep;
    Ints applied;
    if (!sp || !guarded([&] {
            if (!read_key(sp, key, b)) return false;
            sp->greedy(b, rep, applied);
            return true;
        }))
        return nullptr;
    PyObject* swaps = PyList_New(Py_ssize_t(applied.size()));
    if (!swaps) return nullptr;
    for (std::size_t i = 0; i < applied.size(); ++i) {
        PyObject* k = PyLong_FromLong(applied[i]);
        if (!k) {
            Py_DECREF(swaps);
            return nullptr;
        }
        PyList_SET_ITEM(swaps, Py_ssize_t(i), k);
    }
    PyObject* packed = key_bytes(rep);
    if (!packed) {
        Py_DECREF(swaps);
        return nullptr;
    }
    return Py_BuildValue("(NN)", packed, swaps);
}

PyObject* space_begin(PyObject* self, PyObject* arg) {
    Space* sp = kernel_of<Space>(self);
    if (!sp) return nullptr;
    Py_ssize_t limit = PyLong_AsSsize_t(arg);
    if (limit == -1 && PyErr_Occurred()) return nullptr;
    if (Py_ssize_t(sp->count()) > limit && !guarded([&] {
            sp->drop_states();
            return true;
        }))
        return nullptr;
    Py_RETURN_NONE;
}

PyObject* space_size(PyObject* self, PyObject*) {
    Space* sp = kernel_of<Space>(self);
    return sp ? PyLong_FromUnsignedLong(sp->count()) : nullptr;
}

PyMethodDef space_methods[] = {
    {"key", space_key, METH_O, "key(belief: iterable of states) -> bytes"},
    {"belief", space_belief, METH_O, "belief(key) -> frozenset of states"},
    {"successors", space_successors, METH_O,
     "successors(key) -> [(action index, key)]: the applicable actions that change the belief"},
    {"begin", space_begin, METH_O, "begin(limit): a new search; the states are forgotten beyond limit"},
    {"size", space_size, METH_NOARGS, "size() -> states numbered"},
    {"set_symmetries", space_set_symmetries, METH_VARARGS,
     "set_symmetries(*Symmetries.greedy_tables()): the swaps for greedy()"},
    {"greedy", space_greedy, METH_O,
     "greedy(key) -> (representative's key, [swaps applied]), as Symmetries._greedy"},
    {nullptr, nullptr, 0, nullptr}};

PyTypeObject SpaceType = {PyVarObject_HEAD_INIT(nullptr, 0)};

}  // namespace

bool add_belief_space_type(PyObject* module) {
    return add_holder_type<Space>(module, SpaceType, "proassist.planners._kernels.BeliefSpaceKernel",
                                  "BeliefSpaceKernel",
                                  "BeliefSpaceKernel(state bytes, [(pre, effects)], mask, all_true, any_true, "
                                  "successors kept)",
                                  space_init, space_methods);
}

}  // namespace pa_kernels
