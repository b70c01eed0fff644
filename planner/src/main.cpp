// proassist-planner TASKFILE: load the ground task once, then answer belief
// queries on stdin, one result line each on stdout (docs/native-planner.md,
// "Line protocol"). Exit status: 0 after "quit" or end of input, 2 when the
// task file cannot be read.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "cegar.hpp"

using namespace pa;

namespace {

struct Query {
    std::string id;
    Mode mode = Mode::Optimal;
    Limits limits;
    std::string debug;
    BeliefInput belief;
};

[[noreturn]] void protocol_error(const std::string& msg) { throw std::invalid_argument(msg); }

std::string next_line(std::istream& in) {
    std::string line;
    if (!std::getline(in, line)) protocol_error("input ended inside a query");
    return line;
}

void read_options(std::istringstream& head, Query& q) {
    std::string kv;
    while (head >> kv) {
        size_t eq = kv.find('=');
        if (eq == std::string::npos) protocol_error("expected key=value, got '" + kv + "'");
        std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
        try {
            if (k == "mode") {
                if (v == "optimal") q.mode = Mode::Optimal;
                else if (v == "satisficing") q.mode = Mode::Satisficing;
                else protocol_error("unknown mode '" + v + "'");
            } else if (k == "time") q.limits.time_s = std::stod(v);
            else if (k == "expansions") q.limits.expansions = std::stol(v);
            else if (k == "beliefs") q.limits.beliefs = std::stol(v);
            else if (k == "memory_mb") q.limits.memory_mb = std::stol(v);
            else if (k == "debug") q.debug = v;
            else protocol_error("unknown option '" + k + "'");
        } catch (const std::logic_error& e) {
            if (dynamic_cast<const std::invalid_argument*>(&e) && k == "mode") throw;
            protocol_error("bad value for " + k + ": '" + v + "'");
        }
    }
}

void read_belief(std::istream& in, int W, BeliefInput& b) {
    std::istringstream line(next_line(in));
    std::string kind;
    long n = -1;
    line >> kind >> n;
    if (n < 0) protocol_error("expected 'states N' or 'product N'");
    if (kind == "states") {
        if (n == 0) protocol_error("an empty belief");
        b.states.reserve(n * W);
        for (long i = 0; i < n; ++i) {
            std::vector<Word> s = parse_hex(next_line(in), W);
            b.states.insert(b.states.end(), s.begin(), s.end());
        }
    } else if (kind == "product") {
        b.product = true;
        std::istringstream base(next_line(in));
        std::string kw, hex;
        base >> kw >> hex;
        if (kw != "base") protocol_error("expected 'base HEX'");
        b.base = parse_hex(hex, W);
        for (long c = 0; c < n; ++c) {
            std::istringstream cl(next_line(in));
            long k = 0;
            cl >> kw >> hex >> k;
            if (kw != "comp" || k <= 0) protocol_error("expected 'comp MASK N HEX...'");
            Component comp;
            comp.mask = parse_hex(hex, W);
            for (long i = 0; i < k; ++i) {
                if (!(cl >> hex)) protocol_error("component has fewer choices than announced");
                std::vector<Word> s = parse_hex(hex, W);
                comp.choices.insert(comp.choices.end(), s.begin(), s.end());
            }
            b.comps.push_back(std::move(comp));
        }
    } else {
        protocol_error("expected 'states N' or 'product N'");
    }
    if (next_line(in) != "end") protocol_error("expected 'end'");
}

const char* status_word(Status s) {
    switch (s) {
        case Status::Solved: return "solved";
        case Status::Unsolvable: return "unsolvable";
        case Status::Limit: return "limit";
        default: return "failed";
    }
}

void answer(const std::string& id, const Outcome& o, const QueryStats& st, double secs) {
    std::ostringstream out;
    out << "result " << id << ' ' << status_word(o.status);
    if (o.status == Status::Solved) {
        out << " cost=" << o.cost << " plan=";
        for (size_t i = 0; i < o.plan.size(); ++i) out << (i ? "," : "") << o.plan[i];
    }
    if (!o.reason.empty()) out << " reason=" << o.reason;
    out << " expanded=" << o.expanded << " generated=" << o.generated << " iterations=" << st.iterations
        << " sample=" << st.sample << " time=" << secs << '\n';
    std::cout << out.str() << std::flush;
}

}  // namespace

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    std::cout.precision(17);
    if (argc != 2) {
        std::cerr << "usage: proassist-planner TASKFILE  (then queries on stdin)\n";
        return 2;
    }
    Task task;
    try {
        std::ifstream f(argv[1]);
        if (!f) throw std::runtime_error(std::string("cannot open ") + argv[1]);
        task = read_task(f);
    } catch (const std::exception& e) {
        std::cout << "error " << e.what() << std::endl;
        return 2;
    }
    Planner planner(task);
    std::cout << "ready 1 fluents=" << task.nfluents << " actions=" << task.actions.size() << std::endl;
    std::string line;
    while (std::getline(std::cin, line)) {
        std::istringstream head(line);
        std::string cmd, id;
        head >> cmd;
        if (cmd.empty()) continue;
        if (cmd == "quit") return 0;
        if (cmd == "ping") {
            std::cout << "pong" << std::endl;
            continue;
        }
        if (cmd != "query" || !(head >> id)) {
            std::cout << "error expected 'query ID ...', 'ping' or 'quit'" << std::endl;
            continue;
        }
        // the whole query first, up to its "end", so that a bad query never desynchronises the stream
        std::string body, l;
        bool ended = false;
        while (std::getline(std::cin, l)) {
            body += l + '\n';
            if (l == "end") {
                ended = true;
                break;
            }
        }
        if (!ended) return 0;  // input closed inside a query: nobody is listening
        Query q;
        q.id = id;
        try {
            read_options(head, q);
            std::istringstream in(body);
            read_belief(in, task.W, q.belief);
        } catch (const std::exception& e) {
            std::cout << "result " << id << " failed reason=protocol message=" << e.what() << std::endl;
            continue;
        }
        // Test hooks for the parent's crash and hang handling (tests/test_native_pool.py).
        if (q.debug == "crash") std::abort();
        if (q.debug == "hang")
            while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
        auto t0 = std::chrono::steady_clock::now();
        QueryStats st;
        Outcome o;
        try {
            o = planner.solve(q.belief, q.mode, q.limits, st);
        } catch (const std::bad_alloc&) {
            o.status = Status::Limit;
            o.reason = "memory";
        }
        answer(id, o, st, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return 0;
}
