#include "fields.hpp"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace pa {

std::string quoted(const std::string& field, size_t max) {
    std::string out = "'";
    for (size_t i = 0; i < field.size() && i < max; ++i) {
        unsigned char c = static_cast<unsigned char>(field[i]);
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (field.size() > max) out += "...";
    return out + "'";
}

long parse_count(const std::string& field, long max, const char* what) {
    if (field.empty()) throw FieldError(std::string("expected ") + what);
    long v = 0;
    for (char c : field) {
        if (c < '0' || c > '9') throw FieldError(std::string("expected ") + what + " (digits), got " + quoted(field));
        v = v * 10 + (c - '0');
        if (v > max)
            throw FieldError(std::string(what) + " " + quoted(field) + " is larger than " + std::to_string(max));
    }
    return v;
}

std::vector<Word> parse_mask(const std::string& field, int W, int nfluents) {
    if (field.empty()) throw FieldError("expected a hex mask");
    std::vector<Word> out(W, 0);
    const int nd = static_cast<int>(field.size());
    for (int k = 0; k < nd; ++k) {
        char c = field[nd - 1 - k];
        Word v;
        if (c >= '0' && c <= '9') v = c - '0';
        else if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
        else if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
        else throw FieldError("bad hex digit in mask " + quoted(field));
        if (v == 0) continue;
        long bit = 4L * k + 63 - __builtin_clzll(v);
        if (bit >= nfluents)
            throw FieldError("mask " + quoted(field) + " sets fluent " + std::to_string(bit) + ", but there are " +
                             std::to_string(nfluents) + " fluents");
        out[k / 16] |= v << (4 * (k % 16));
    }
    return out;
}

double parse_number(const std::string& field, const char* what) {
    // digits [. digits] [e|E [+|-] digits], at least one digit before the exponent
    size_t i = 0, n = field.size(), digits = 0;
    while (i < n && field[i] >= '0' && field[i] <= '9') ++i, ++digits;
    if (i < n && field[i] == '.') {
        ++i;
        while (i < n && field[i] >= '0' && field[i] <= '9') ++i, ++digits;
    }
    bool ok = digits > 0;
    if (ok && i < n && (field[i] == 'e' || field[i] == 'E')) {
        ++i;
        if (i < n && (field[i] == '+' || field[i] == '-')) ++i;
        size_t e0 = i;
        while (i < n && field[i] >= '0' && field[i] <= '9') ++i;
        ok = i > e0;
    }
    if (!ok || i != n)
        throw FieldError(std::string("expected ") + what + " (a non-negative decimal number), got " + quoted(field));
    errno = 0;
    double v = std::strtod(field.c_str(), nullptr);
    if (!std::isfinite(v)) throw FieldError(std::string(what) + " " + quoted(field) + " is not a finite double");
    return v;
}

double parse_cost(const std::string& field) {
    double v = parse_number(field, "a cost");
    bool nonzero_digits = false;
    for (char c : field) {
        if (c == 'e' || c == 'E') break;
        nonzero_digits = nonzero_digits || (c >= '1' && c <= '9');
    }
    if ((v == 0 && nonzero_digits) || (v != 0 && v < DBL_MIN))
        throw FieldError("cost " + quoted(field) + " is below the smallest normal double (2.2250738585072014e-308)");
    if (v > MAX_COST) throw FieldError("cost " + quoted(field) + " is above the largest allowed cost (1e290)");
    return v;
}

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; in >> f;) out.push_back(std::move(f));
    return out;
}

}  // namespace pa
