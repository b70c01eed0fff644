#include "task.hpp"

#include <stdexcept>

#include "fields.hpp"

namespace pa {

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

// One line at a time, as fields; every failure names the line.
struct Reader {
    explicit Reader(std::istream& i) : in(i) {}
    std::istream& in;
    long line = 0;
    std::string text;                 // the current line
    std::vector<std::string> fields;  // its fields
    size_t pos = 0;                   // next field

    bool next_line() {
        while (std::getline(in, text)) {
            ++line;
            fields = split_fields(text);
            pos = 0;
            if (!fields.empty()) return true;
        }
        return false;
    }
    // The next non-empty line, which must start with kw.
    void expect(const char* kw) {
        if (!next_line()) fail(std::string("the file ends where '") + kw + "' was expected");
        if (fields[0] != kw) fail(std::string("expected '") + kw + "', got " + quoted(fields[0]));
        pos = 1;
    }
    [[noreturn]] void fail(const std::string& msg) const {
        throw std::runtime_error("task line " + std::to_string(line) + ": " + msg);
    }
    const std::string& field(const char* what) {
        if (pos >= fields.size()) fail(std::string("expected ") + what + " after " + quoted(fields[pos - 1]));
        return fields[pos++];
    }
    // The next field through parse (fields.hpp), its error given this line.
    template <class Parse>
    auto next(const char* what, Parse parse) {
        const std::string& f = field(what);
        try {
            return parse(f);
        } catch (const FieldError& e) {
            fail(e.what());
        }
    }
    long count(const char* what, long max = MAX_COUNT) {
        return next(what, [&](const std::string& f) { return parse_count(f, max, what); });
    }
    std::vector<Word> mask(const Task& t) {
        return next("a hex mask", [&](const std::string& f) { return parse_mask(f, t.W, t.nfluents); });
    }
    double cost() { return next("a cost", parse_cost); }
    void end_of_line() const {
        if (pos < fields.size()) fail("unexpected " + quoted(fields[pos]) + " at the end of the line");
    }
    // The text of the line after its first field(s) (a name), trimmed.
    std::string rest() const {
        size_t i = 0;
        for (size_t k = 0; k < pos; ++k) {
            i = text.find_first_not_of(" \t\r\v\f", i);
            i = text.find_first_of(" \t\r\v\f", i);
        }
        size_t b = text.find_first_not_of(" \t\r\v\f", i == std::string::npos ? text.size() : i);
        size_t e = text.find_last_not_of(" \t\r\v\f");
        return b == std::string::npos ? "" : text.substr(b, e + 1 - b);
    }
};

// "K POS1 NEG1 ... POSK NEGK", the terms of a DNF, the rest of the line.
std::vector<Term> read_dnf(Reader& r, const Task& t, long k) {
    if (static_cast<long>(r.fields.size() - r.pos) != 2 * k)
        r.fail("expected " + std::to_string(k) + " terms (" + std::to_string(2 * k) + " masks), got " +
               std::to_string(r.fields.size() - r.pos) + " masks");
    std::vector<Term> out(k);
    for (Term& term : out) {
        term.pos = r.mask(t);
        term.neg = r.mask(t);
    }
    return out;
}

// N nodes "and|or POS NEG K" in postfix order: a node's kids are the K latest nodes
// not yet taken, and exactly the last node is left over, the root.
std::shared_ptr<const Formula> read_formula(Reader& r, const Task& t) {
    auto f = std::make_shared<Formula>();
    long n = r.count("a node count");
    if (n == 0) r.fail("a formula without nodes");
    std::vector<int> open;
    for (long i = 0; i < n; ++i) {
        Formula::Node node;
        const std::string& kind = r.field("'and' or 'or'");
        if (kind != "and" && kind != "or") r.fail("expected 'and' or 'or', got " + quoted(kind));
        node.conj = kind == "and";
        node.pos = bits_of(r.mask(t));
        node.neg = bits_of(r.mask(t));
        long k = r.count("a kid count");
        if (k > static_cast<long>(open.size())) r.fail("a formula node has more kids than nodes before it");
        node.kids.assign(open.end() - k, open.end());
        open.resize(open.size() - k);
        open.push_back(static_cast<int>(i));
        f->nodes.push_back(std::move(node));
    }
    if (open.size() != 1) r.fail("a formula's nodes do not form one tree");
    return f;
}

// Whether the next field is "formula" (taken), which only version 2 allows.
bool formula_next(Reader& r, int version) {
    if (r.pos >= r.fields.size() || r.fields[r.pos] != "formula") return false;
    if (version < 2) r.fail("a formula condition in a version 1 task file");
    ++r.pos;
    return true;
}

// "K POS NEG ..." (a DNF) or, in version 2, "formula N NODE ...", and nothing else on the line.
Condition read_condition(Reader& r, const Task& t, int version) {
    Condition c;
    if (formula_next(r, version)) c.formula = read_formula(r, t);
    else c.dnf = read_dnf(r, t, r.count("a term count"));
    r.end_of_line();
    return c;
}

// "CPOS CNEG ADD DEL" or, in version 2, "formula ADD DEL N NODE ...".
Effect read_effect(Reader& r, const Task& t, int version) {
    Effect ef;
    if (formula_next(r, version)) {
        ef.cpos.assign(t.W, 0);
        ef.cneg.assign(t.W, 0);
        ef.add = r.mask(t);
        ef.del = r.mask(t);
        ef.cond = read_formula(r, t);
    } else {
        ef.cpos = r.mask(t);
        ef.cneg = r.mask(t);
        ef.add = r.mask(t);
        ef.del = r.mask(t);
    }
    r.end_of_line();
    return ef;
}

}  // namespace

Task read_task(std::istream& in) {
    Reader r(in);
    Task t;
    if (!r.next_line() || r.fields[0] != "proassist-task") r.fail("not a proassist task file");
    r.pos = 1;
    const std::string& v = r.field("a format version");
    if (v != "1" && v != "2") r.fail("unsupported task format version (this planner reads 1 and 2)");
    const int version = v[0] - '0';
    r.end_of_line();
    r.expect("fluents");
    t.nfluents = static_cast<int>(r.count("a fluent count", MAX_FLUENTS));
    r.end_of_line();
    t.W = t.nfluents == 0 ? 1 : (t.nfluents + 63) / 64;
    for (int i = 0; i < t.nfluents; ++i) {
        r.expect("fluent");
        t.fluents.push_back(r.rest());
    }
    r.expect("actions");
    long m = r.count("an action count");
    r.end_of_line();
    for (long i = 0; i < m; ++i) {
        Action a;
        r.expect("action");
        a.cost = r.cost();
        a.name = r.rest();
        if (a.name.empty()) r.fail("expected an action name after the cost");
        r.expect("pre");
        a.pre = read_condition(r, t, version);
        r.expect("effects");
        long e = r.count("an effect count");
        r.end_of_line();
        for (long j = 0; j < e; ++j) {
            r.expect("eff");
            a.effects.push_back(read_effect(r, t, version));
        }
        t.actions.push_back(std::move(a));
    }
    r.expect("goal");
    t.goal = read_condition(r, t, version);
    r.expect("end");
    r.end_of_line();
    if (r.next_line()) r.fail("unexpected " + quoted(r.fields[0]) + " after 'end'");
    return t;
}

}  // namespace pa
