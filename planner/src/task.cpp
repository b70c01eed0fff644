#include "task.hpp"

#include <stdexcept>

#include "fields.hpp"

namespace pa {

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

// "K POS1 NEG1 ... POSK NEGK" on the rest of the line, and nothing else.
std::vector<Term> read_dnf(Reader& r, const Task& t) {
    long k = r.count("a term count");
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

}  // namespace

Task read_task(std::istream& in) {
    Reader r(in);
    Task t;
    if (!r.next_line() || r.fields[0] != "proassist-task") r.fail("not a proassist task file");
    r.pos = 1;
    if (r.field("a format version") != "1") r.fail("unsupported task format version (this planner reads 1)");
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
        a.pre = read_dnf(r, t);
        r.expect("effects");
        long e = r.count("an effect count");
        r.end_of_line();
        for (long j = 0; j < e; ++j) {
            r.expect("eff");
            Effect ef;
            ef.cpos = r.mask(t);
            ef.cneg = r.mask(t);
            ef.add = r.mask(t);
            ef.del = r.mask(t);
            r.end_of_line();
            a.effects.push_back(std::move(ef));
        }
        t.actions.push_back(std::move(a));
    }
    r.expect("goal");
    t.goal = read_dnf(r, t);
    r.expect("end");
    r.end_of_line();
    if (r.next_line()) r.fail("unexpected " + quoted(r.fields[0]) + " after 'end'");
    return t;
}

}  // namespace pa
