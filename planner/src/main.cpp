// proassist-planner TASKFILE: load the ground task once, then answer belief
// queries on stdin, one result line each on stdout (docs/native-planner.md,
// "Line protocol"). Exit status: 0 after "quit" or end of input; 2 when the
// task file cannot be opened or is refused (one line "error MESSAGE" on stdout)
// or on a usage error; 3 when loading the task runs out of memory.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "cegar.hpp"
#include "fields.hpp"
#include "query.hpp"

using namespace pa;

namespace {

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
    out.precision(17);  // costs read back exactly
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
    std::unique_ptr<Planner> planner;
    try {
        std::ifstream f(argv[1]);
        if (!f) throw std::runtime_error("cannot open " + quoted(argv[1], 4096));
        task = read_task(f);
        planner = std::make_unique<Planner>(task);
    } catch (const std::bad_alloc&) {
        std::cout << "error out of memory while loading the task" << std::endl;
        return 3;
    } catch (const std::exception& e) {
        std::cout << "error " << e.what() << std::endl;
        return 2;
    }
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
        std::vector<std::string> body;
        bool ended = false;
        for (std::string l; std::getline(std::cin, l);) {
            body.push_back(l);
            if (l == "end") {
                ended = true;
                break;
            }
        }
        if (!ended) return 0;  // input closed inside a query: nobody is listening
        Query q;
        q.id = id;
        try {
            std::vector<std::string> opts = split_fields(line);
            read_options(std::vector<std::string>(opts.begin() + 2, opts.end()), q);
            read_belief(body, task.W, task.nfluents, q.belief);
        } catch (const std::exception& e) {  // QueryError, or bad_alloc on a huge belief
            std::cout << "result " << id << " failed reason=protocol message=" << e.what() << std::endl;
            continue;
        }
        // Test hooks for the parent's crash and hang handling (tests/test_native_pool.py);
        // debug=split: every product check by case splitting (tests/test_huge_beliefs.py).
        if (q.debug == "crash") std::abort();
        if (q.debug == "hang")
            while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
        auto t0 = std::chrono::steady_clock::now();
        QueryStats st;
        Outcome o;
        try {
            o = planner->solve(q.belief, q.mode, q.limits, st, q.debug == "split" ? 0 : CHECK_BUDGET);
        } catch (const std::bad_alloc&) {
            o.status = Status::Limit;
            o.reason = "memory";
        } catch (const std::exception& e) {  // a bug: answer it rather than die
            std::cout << "result " << id << " failed reason=internal message=" << e.what() << std::endl;
            continue;
        }
        answer(id, o, st, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return 0;
}
