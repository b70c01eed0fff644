#include "query.hpp"

#include "fields.hpp"

namespace pa {

namespace {

[[noreturn]] void refuse(const std::string& msg) { throw QueryError(msg); }

// parse() (a parser of fields.hpp), its error the query's.
template <class Parse>
auto checked(Parse parse) {
    try {
        return parse();
    } catch (const FieldError& e) {
        refuse(e.what());
    }
}

long count(const std::string& field, const char* what, long max = MAX_COUNT) {
    return checked([&] { return parse_count(field, max, what); });
}

std::vector<Word> mask(const std::string& field, int W, int nfluents) {
    return checked([&] { return parse_mask(field, W, nfluents); });
}

}  // namespace

void read_options(const std::vector<std::string>& fields, Query& q) {
    for (const std::string& kv : fields) {
        size_t eq = kv.find('=');
        if (eq == std::string::npos) refuse("expected key=value, got " + quoted(kv));
        std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
        if (k == "mode") {
            if (v == "optimal") q.mode = Mode::Optimal;
            else if (v == "satisficing") q.mode = Mode::Satisficing;
            else refuse("unknown mode " + quoted(v));
        } else if (k == "time") {
            q.limits.time_s = checked([&] { return parse_number(v, "a time"); });
        } else if (k == "expansions") q.limits.expansions = count(v, "an expansion limit", MAX_OPTION);
        else if (k == "beliefs") q.limits.beliefs = count(v, "a belief limit", MAX_OPTION);
        else if (k == "memory_mb") q.limits.memory_mb = count(v, "a memory limit", MAX_MEMORY_MB);
        else if (k == "debug") {
            if (v != "crash" && v != "hang" && v != "split") refuse("unknown debug value " + quoted(v));
            q.debug = v;
        } else refuse("unknown option " + quoted(k));
    }
}

void read_belief(const std::vector<std::string>& lines, int W, int nfluents, BeliefInput& b) {
    size_t at = 0;
    auto next = [&]() -> std::vector<std::string> {
        if (at >= lines.size()) refuse("the query ends before its 'end'");
        return split_fields(lines[at++]);
    };
    std::vector<std::string> head = next();
    if (head.size() != 2 || (head[0] != "states" && head[0] != "product"))
        refuse("expected 'states N' or 'product N'");
    long n = count(head[1], "a count");
    if (head[0] == "states") {
        if (n == 0) refuse("an empty belief");
        if (static_cast<size_t>(n) + 2 > lines.size()) refuse("fewer states than announced");  // head, states, end
        b.states.reserve(static_cast<size_t>(n) * W);
        for (long i = 0; i < n; ++i) {
            std::vector<std::string> f = next();
            if (f.size() != 1) refuse("expected one hex state a line, got " + std::to_string(f.size()) + " fields");
            std::vector<Word> s = mask(f[0], W, nfluents);
            b.states.insert(b.states.end(), s.begin(), s.end());
        }
    } else {
        b.product = true;
        std::vector<std::string> base = next();
        if (base.size() != 2 || base[0] != "base") refuse("expected 'base HEX'");
        b.base = mask(base[1], W, nfluents);
        std::vector<Word> taken(W, 0);  // fluents of the components so far: they must be disjoint
        for (long c = 0; c < n; ++c) {
            std::vector<std::string> f = next();
            if (f.size() < 3 || f[0] != "comp") refuse("expected 'comp MASK K HEX1 ... HEXK'");
            Component comp;
            comp.mask = mask(f[1], W, nfluents);
            long k = count(f[2], "a choice count");
            if (k == 0) refuse("a component without choices");
            if (static_cast<long>(f.size()) - 3 != k)
                refuse("component announces " + std::to_string(k) + " choices and has " + std::to_string(f.size() - 3));
            for (int i = 0; i < W; ++i) {
                if (taken[i] & comp.mask[i]) refuse("components overlap");
                taken[i] |= comp.mask[i];
            }
            comp.choices.reserve(static_cast<size_t>(k) * W);
            for (long i = 0; i < k; ++i) {
                std::vector<Word> s = mask(f[3 + i], W, nfluents);
                for (int w = 0; w < W; ++w)
                    if (s[w] & ~comp.mask[w]) refuse("choice " + quoted(f[3 + i]) + " sets fluents outside its component");
                comp.choices.insert(comp.choices.end(), s.begin(), s.end());
            }
            b.comps.push_back(std::move(comp));
        }
    }
    std::vector<std::string> end = next();
    if (end.size() != 1 || end[0] != "end") refuse("expected 'end'");
    if (at != lines.size()) refuse("text after 'end'");
}

}  // namespace pa
