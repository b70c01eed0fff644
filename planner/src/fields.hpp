// Strict parsing of the fields of the task file and of queries: counts, hex
// masks over the fluents, non-negative decimal numbers. Every function throws
// FieldError (a one-line message quoting the field) rather than accept a value
// the planner cannot use: a mask with a bit at or past the fluent count, a
// count past its bound, a number that is not plain decimal, not finite or, for
// costs, not in the range docs/native-planner.md gives.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "task.hpp"

namespace pa {

struct FieldError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The largest fluent count: bit indices (64 * word + bit) stay within an int.
constexpr long MAX_FLUENTS = 1L << 30;
// The largest count of actions, terms, effects, states, components or choices.
constexpr long MAX_COUNT = (1L << 31) - 1;
// Action costs are 0 or normal doubles up to this: a sum of fewer than 10^18
// costs (more than any plan or relaxed plan the planner can hold) stays finite.
constexpr double MAX_COST = 1e290;

// The field quoted for a message: at most max characters, non-printable ones as '?'.
std::string quoted(const std::string& field, size_t max = 40);

// A decimal count in [0, max]: digits only, no sign.
long parse_count(const std::string& field, long max, const char* what);

// A hex mask (lower- or upper-case digits, no prefix) over nfluents fluents in W words.
std::vector<Word> parse_mask(const std::string& field, int W, int nfluents);

// A non-negative decimal number ("12", "0.5", "1e-3", "2.5E+10"; no sign, no
// "inf" or "nan", no hex floats), finite as a double.
double parse_number(const std::string& field, const char* what);

// An action cost: a number that is 0 or between the smallest normal double and MAX_COST.
double parse_cost(const std::string& field);

// Whitespace-separated fields of a line.
std::vector<std::string> split_fields(const std::string& line);

}  // namespace pa
