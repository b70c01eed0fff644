// Query limits and the outcome every search reports.
#pragma once
#include <chrono>
#include <string>
#include <vector>

namespace pa {

enum class Mode { Optimal, Satisficing };

struct Limits {
    double time_s = 60;
    long expansions = -1;   // -1: none
    long beliefs = -1;      // stored belief nodes
    long memory_mb = -1;    // planner data (states, nodes, caches)
};

// 0, or more than NO_DEADLINE_S seconds: no limit (a longer one would overflow the clock).
constexpr double NO_DEADLINE_S = 1e9;

class Deadline {
public:
    explicit Deadline(double seconds)
        : start_(std::chrono::steady_clock::now()),
          end_(start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(
                            seconds > 0 && seconds < NO_DEADLINE_S ? seconds : NO_DEADLINE_S))) {}
    bool passed() const { return std::chrono::steady_clock::now() > end_; }
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_, end_;
};

enum class Status { Solved, Unsolvable, Limit, Failed };

struct Outcome {
    Status status = Status::Failed;
    std::string reason;  // limit: time|expansions|beliefs|memory|check; else a short word
    std::vector<int> plan;
    double cost = 0;
    long expanded = 0, generated = 0;
};

}  // namespace pa
