#include "task.hpp"

#include <sstream>
#include <stdexcept>

namespace pa {

std::vector<Word> parse_hex(const std::string& hex, int W) {
    std::vector<Word> out(W, 0);
    int nd = static_cast<int>(hex.size());
    for (int k = 0; k < nd; ++k) {
        char c = hex[nd - 1 - k];
        Word v;
        if (c >= '0' && c <= '9') v = c - '0';
        else if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
        else if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
        else throw std::runtime_error("bad hex digit in '" + hex + "'");
        if (v == 0) continue;
        int word = k / 16;
        if (word >= W) throw std::runtime_error("mask '" + hex + "' wider than the fluents");
        out[word] |= v << (4 * (k % 16));
    }
    return out;
}

std::vector<int> bits_of(const std::vector<Word>& m) {
    std::vector<int> out;
    for (size_t i = 0; i < m.size(); ++i)
        for (Word w = m[i]; w; w &= w - 1) out.push_back(static_cast<int>(i * 64 + __builtin_ctzll(w)));
    return out;
}

namespace {

struct Reader {
    explicit Reader(std::istream& i) : in(i) {}
    std::istream& in;
    int line = 0;
    std::istringstream cur;

    bool next(std::string& keyword) {
        std::string text;
        while (std::getline(in, text)) {
            ++line;
            if (text.empty()) continue;
            cur.clear();
            cur.str(text);
            cur >> keyword;
            return true;
        }
        return false;
    }
    void expect(const std::string& kw) {
        std::string got;
        if (!next(got) || got != kw) fail("expected '" + kw + "', got '" + got + "'");
    }
    [[noreturn]] void fail(const std::string& msg) const {
        throw std::runtime_error("task line " + std::to_string(line) + ": " + msg);
    }
    long integer() {
        long v;
        if (!(cur >> v)) fail("expected an integer");
        return v;
    }
    std::string word() {
        std::string w;
        if (!(cur >> w)) fail("expected a field");
        return w;
    }
    std::string rest() {
        std::string r;
        std::getline(cur, r);
        size_t b = r.find_first_not_of(' ');
        return b == std::string::npos ? "" : r.substr(b);
    }
};

std::vector<Term> read_dnf(Reader& r, int W) {
    long k = r.integer();
    if (k < 0) r.fail("negative term count");
    std::vector<Term> out(k);
    for (Term& t : out) {
        t.pos = parse_hex(r.word(), W);
        t.neg = parse_hex(r.word(), W);
    }
    return out;
}

}  // namespace

Task read_task(std::istream& in) {
    Reader r(in);
    Task t;
    std::string kw;
    if (!r.next(kw) || kw != "proassist-task") r.fail("not a proassist task file");
    if (r.integer() != 1) r.fail("unsupported task format version (this planner reads 1)");
    r.expect("fluents");
    t.nfluents = static_cast<int>(r.integer());
    if (t.nfluents < 0) r.fail("negative fluent count");
    t.W = t.nfluents == 0 ? 1 : (t.nfluents + 63) / 64;
    for (int i = 0; i < t.nfluents; ++i) {
        r.expect("fluent");
        t.fluents.push_back(r.rest());
    }
    r.expect("actions");
    long m = r.integer();
    for (long i = 0; i < m; ++i) {
        Action a;
        r.expect("action");
        std::string c = r.word();
        try {
            a.cost = std::stod(c);
        } catch (...) {
            r.fail("bad cost '" + c + "'");
        }
        a.name = r.rest();
        r.expect("pre");
        a.pre = read_dnf(r, t.W);
        r.expect("effects");
        long e = r.integer();
        for (long j = 0; j < e; ++j) {
            r.expect("eff");
            Effect ef;
            ef.cpos = parse_hex(r.word(), t.W);
            ef.cneg = parse_hex(r.word(), t.W);
            ef.add = parse_hex(r.word(), t.W);
            ef.del = parse_hex(r.word(), t.W);
            a.effects.push_back(std::move(ef));
        }
        t.actions.push_back(std::move(a));
    }
    r.expect("goal");
    t.goal = read_dnf(r, t.W);
    r.expect("end");
    return t;
}

}  // namespace pa
