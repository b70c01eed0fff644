// Interned states: each distinct state gets a dense id, so beliefs are sorted
// id vectors and per-state heuristic values are cached by id.
#pragma once
#include <cstdint>
#include <vector>

#include "task.hpp"

namespace pa {

class StateStore {
public:
    explicit StateStore(int W) : W_(W) { slots_.assign(1024, -1); }
    int W() const { return W_; }
    int size() const { return static_cast<int>(hashes_.size()); }
    const Word* get(int id) const { return pool_.data() + static_cast<size_t>(id) * W_; }
    // Id of the state s (inserted if new; s may not point into the store).
    int intern(const Word* s);
    // Id of the state s, or -1.
    int find(const Word* s) const;
    size_t bytes() const { return pool_.capacity() * sizeof(Word) + slots_.capacity() * sizeof(int); }

private:
    static uint64_t hash(const Word* s, int W);
    void grow();
    int W_;
    std::vector<Word> pool_;
    std::vector<uint64_t> hashes_;
    std::vector<int> slots_;  // open addressing, -1 = empty
};

}  // namespace pa
