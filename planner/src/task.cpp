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

void Formula::add_reads(int i, std::vector<Word>& m) const {
    const Node& n = nodes[i];
    for (int f : n.pos) m[f >> 6] |= Word(1) << (f & 63);
    for (int f : n.neg) m[f >> 6] |= Word(1) << (f & 63);
    for (int k : n.kids) add_reads(k, m);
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

long count(Reader& r, const std::string& w, const char* what) {
    size_t used = 0;
    long k = -1;
    try {
        k = std::stol(w, &used);
    } catch (const std::logic_error&) {
        used = 0;
    }
    if (used != w.size() || k < 0) r.fail(std::string("expected a ") + what + " count, got '" + w + "'");
    return k;
}

// N nodes "and|or POS NEG K" in postfix order: a node's kids are the K latest nodes
// not yet taken, and exactly the last node is left over, the root.
std::shared_ptr<const Formula> read_formula(Reader& r, int W) {
    auto f = std::make_shared<Formula>();
    long n = count(r, r.word(), "node");
    if (n == 0) r.fail("a formula without nodes");
    std::vector<int> open;
    for (long i = 0; i < n; ++i) {
        Formula::Node node;
        std::string kind = r.word();
        if (kind != "and" && kind != "or") r.fail("expected 'and' or 'or', got '" + kind + "'");
        node.conj = kind == "and";
        node.pos = bits_of(parse_hex(r.word(), W));
        node.neg = bits_of(parse_hex(r.word(), W));
        long k = count(r, r.word(), "kid");
        if (k > static_cast<long>(open.size())) r.fail("a formula node has more kids than nodes before it");
        node.kids.assign(open.end() - k, open.end());
        open.resize(open.size() - k);
        open.push_back(static_cast<int>(i));
        f->nodes.push_back(std::move(node));
    }
    if (open.size() != 1) r.fail("a formula's nodes do not form one tree");
    return f;
}

// Reads the next field into w; whether it is "formula", which only version 2 allows.
bool formula_next(Reader& r, std::string& w, int version) {
    w = r.word();
    if (w != "formula") return false;
    if (version < 2) r.fail("a formula condition in a version 1 task file");
    return true;
}

// "K POS NEG ..." (a DNF) or, in version 2, "formula N NODE ...".
Condition read_condition(Reader& r, int W, int version) {
    Condition c;
    std::string w;
    if (formula_next(r, w, version)) {
        c.formula = read_formula(r, W);
        return c;
    }
    c.dnf.resize(count(r, w, "term"));
    for (Term& t : c.dnf) {
        t.pos = parse_hex(r.word(), W);
        t.neg = parse_hex(r.word(), W);
    }
    return c;
}

// "CPOS CNEG ADD DEL" or, in version 2, "formula ADD DEL N NODE ...".
Effect read_effect(Reader& r, int W, int version) {
    Effect ef;
    std::string w;
    if (formula_next(r, w, version)) {
        ef.cpos.assign(W, 0);
        ef.cneg.assign(W, 0);
        ef.add = parse_hex(r.word(), W);
        ef.del = parse_hex(r.word(), W);
        ef.cond = read_formula(r, W);
        return ef;
    }
    ef.cpos = parse_hex(w, W);
    ef.cneg = parse_hex(r.word(), W);
    ef.add = parse_hex(r.word(), W);
    ef.del = parse_hex(r.word(), W);
    return ef;
}

}  // namespace

Task read_task(std::istream& in) {
    Reader r(in);
    Task t;
    std::string kw;
    if (!r.next(kw) || kw != "proassist-task") r.fail("not a proassist task file");
    long version = r.integer();
    if (version != 1 && version != 2) r.fail("unsupported task format version (this planner reads 1 and 2)");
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
        a.pre = read_condition(r, t.W, static_cast<int>(version));
        r.expect("effects");
        long e = r.integer();
        for (long j = 0; j < e; ++j) {
            r.expect("eff");
            a.effects.push_back(read_effect(r, t.W, static_cast<int>(version)));
        }
        t.actions.push_back(std::move(a));
    }
    r.expect("goal");
    t.goal = read_condition(r, t.W, static_cast<int>(version));
    r.expect("end");
    return t;
}

}  // namespace pa
