// parameters.hpp -- run-time parameters: defaults in the problem, then an optional
// parameter file, then key=value overrides on the command line.
//
// A problem declares every parameter it reads, with its default, unit, meaning and
// allowed values:
//     par.add_real("gamma", 1.4, "-", "adiabatic index", above(1.0));
//     par.add_int("N", 400, "-", "particles per unit length, left state", at_least(8));
//     par.add_choice("kernel", "cubic", kernel_names(), "smoothing kernel");
// Then `par.parse(argc, argv)` reads `params=FILE` (lines `key = value`, `#` comments)
// and the `key=value` arguments, which win over the file. An unknown key, a key given
// twice (in the file, or on the command line), a value of the wrong kind or out of its
// range raises InputError with what is allowed, before the problem writes anything.
// Numbers are decimal (`16`, `-2.5e3`, a leading `+`); hexadecimal, `inf`, `nan` and
// values beyond the range of a double are refused. A value is parsed once, when it is
// checked, and that number is what the problem reads. The parameter file must be a
// readable regular file of at most 1 MiB (a UTF-8 byte-order mark is skipped). `help`
// lists every parameter. `write(path)` stores the resolved set, with units, beside the
// output, so that a run can be repeated exactly.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "errors.hpp"
#include "io.hpp"

namespace shatter {

// Allowed interval of a numeric parameter; open or closed at either end.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;

    bool contains(double x) const {
        if (!std::isfinite(x)) return false;
        if (lo_open ? !(x > lo) : !(x >= lo)) return false;
        if (hi_open ? !(x < hi) : !(x <= hi)) return false;
        return true;
    }
    std::string describe() const {
        std::ostringstream s;
        s.precision(10);
        const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
        if (has_lo && has_hi) {
            s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
        } else if (has_lo) {
            s << (lo_open ? "> " : ">= ") << lo;
        } else if (has_hi) {
            s << (hi_open ? "< " : "<= ") << hi;
        } else {
            s << "any finite number";
        }
        return s.str();
    }
};

inline Range any_value() { return {}; }
inline Range above(double x) { return {x, Range{}.hi, true, false}; }
inline Range at_least(double x) { return {x, Range{}.hi, false, false}; }
inline Range between(double lo, double hi) { return {lo, hi, false, false}; }
inline Range positive() { return above(0.0); }

class Parameters {
public:
    explicit Parameters(std::string problem) : problem_(std::move(problem)) {}

    void add_real(const std::string& key, double value, const std::string& unit,
                  const std::string& help, Range range = any_value()) {
        declare(key, Kind::real, format_number(value), unit, help, range, {});
    }
    void add_int(const std::string& key, long value, const std::string& unit,
                 const std::string& help, Range range = any_value()) {
        declare(key, Kind::integer, std::to_string(value), unit, help, range, {});
    }
    void add_bool(const std::string& key, bool value, const std::string& help) {
        declare(key, Kind::boolean, value ? "true" : "false", "-", help, {}, {"true", "false"});
    }
    void add_choice(const std::string& key, const std::string& value,
                    const std::vector<std::string>& choices, const std::string& help) {
        declare(key, Kind::choice, value, "-", help, {}, choices);
    }
    void add_text(const std::string& key, const std::string& value, const std::string& help) {
        declare(key, Kind::text, value, "-", help, {}, {});
    }

    // Reads `params=FILE` first, then every other key=value argument (which wins over the
    // file; a key given twice on the command line is refused).
    // Returns false if the user asked for `help` (the list has been printed).
    bool parse(int argc, char** argv) {
        std::vector<std::pair<std::string, std::string>> overrides;
        std::map<std::string, std::string> seen;  // command-line key -> its first value
        std::string params_file;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            if (arg == "help" || arg == "--help" || arg == "-h") {
                print_help();
                return false;
            }
            const auto eq = arg.find('=');
            if (eq == std::string::npos || eq == 0) {
                throw InputError("argument '" + shown(arg) + "' is not of the form key=value "
                                 "(try 'help' for the list of parameters)");
            }
            const std::string key = arg.substr(0, eq), value = arg.substr(eq + 1);
            if (seen.count(key)) {
                throw InputError("parameter '" + shown(key) + "' is given twice on the command line (" +
                                 shown(key + "=" + seen[key]) + " and " + shown(arg) + "); give it once");
            }
            seen[key] = value;
            if (key == "params") {
                params_file = value;
            } else {
                overrides.emplace_back(key, value);
            }
        }
        if (seen.count("params")) read_file(params_file);
        for (const auto& [key, value] : overrides) set(key, value, "command line");
        return true;
    }

    // Sets one value from `where` (a file line, or "command line"). A key may be set once
    // in the file and once on the command line (which wins), not twice in one place.
    void set(const std::string& key, const std::string& value, const std::string& where) {
        auto it = entries_.find(key);
        if (it == entries_.end()) {
            throw InputError("unknown parameter '" + shown(key) + "' (" + where + "); allowed: " + key_list());
        }
        Entry& e = it->second;
        const bool same_place = e.given && (where == "command line") == (e.where == "command line");
        if (same_place) {
            throw InputError("parameter '" + key + "' is given twice (" + e.where + " and " + where +
                             "); give it once");
        }
        e.number = checked_value(key, e, value);
        e.value = value;
        e.given = true;
        e.where = where;
    }

    // Whether the user set this parameter (in a file or on the command line).
    bool given(const std::string& key) const {
        const auto it = entries_.find(key);
        return it != entries_.end() && it->second.given;
    }

    // The number checked when the value was set (never parsed again).
    double real(const std::string& key) const { return entry(key, Kind::real).number; }
    long integer(const std::string& key) const { return static_cast<long>(entry(key, Kind::integer).number); }
    bool flag(const std::string& key) const { return entry(key, Kind::boolean).value == "true"; }
    std::string text(const std::string& key) const {
        const Entry& e = find(key);
        if (e.kind != Kind::choice && e.kind != Kind::text) {
            throw std::logic_error("parameter '" + key + "' is not text");
        }
        return e.value;
    }

    // The resolved set, one `key = value  # [unit] meaning` line each; readable back
    // with params=FILE.
    std::string to_text() const {
        std::ostringstream s;
        s << "# parameters of " << problem_ << " (resolved: defaults < file < command line)\n";
        for (const auto& key : order_) {
            const Entry& e = entries_.at(key);
            s << key << " = " << e.value << "    # [" << e.unit << "] " << e.help << "\n";
        }
        return s.str();
    }
    void write(const std::string& path) const { write_file_atomically(path, to_text()); }

    // A key that steers the run -- when it ends, what it prints and writes -- without
    // entering its arithmetic: a restart (restart.hpp) may change it.
    void mark_run_control(const std::string& key) {
        find(key);
        control_.insert(key);
    }
    bool run_control(const std::string& key) const { return control_.count(key) > 0; }
    std::string run_control_list() const {
        std::string list;
        for (const auto& key : order_) {
            if (control_.count(key)) list += (list.empty() ? "" : ", ") + key;
        }
        return list;
    }

    void print_help() const {
        std::printf("%s parameters (key=value on the command line, each key once, or params=FILE; "
                    "the command line wins over the file):\n", problem_.c_str());
        for (const auto& key : order_) {
            const Entry& e = entries_.at(key);
            std::printf("  %-16s default %-14s [%s] %s; allowed: %s\n", key.c_str(),
                        e.value.c_str(), e.unit.c_str(), e.help.c_str(), allowed(e).c_str());
        }
    }

private:
    enum class Kind { real, integer, boolean, choice, text };
    struct Entry {
        Kind kind;
        std::string value, unit, help;
        Range range;
        std::vector<std::string> choices;
        double number = 0.0;  // a real or integer value, as checked
        bool given = false;
        std::string where;    // where it was given: "command line" or FILE:LINE
    };

    static constexpr std::size_t max_file_bytes = 1 << 20;  // a parameter file is small



    static std::string format_number(double x) {
        std::ostringstream s;
        s.precision(17);
        s << x;
        return s.str();
    }

    void declare(const std::string& key, Kind kind, const std::string& value,
                 const std::string& unit, const std::string& help, Range range,
                 std::vector<std::string> choices) {
        if (entries_.count(key)) throw std::logic_error("parameter '" + key + "' declared twice");
        Entry e{kind, value, unit, help, range, std::move(choices), 0.0, false, {}};
        e.number = checked_value(key, e, value);  // a default outside its own range is a bug
        entries_.emplace(key, e);
        order_.push_back(key);
    }

    static std::string allowed(const Entry& e) {
        switch (e.kind) {
            case Kind::real: return "real " + e.range.describe();
            case Kind::integer: return "integer " + e.range.describe();
            case Kind::text: return "any text";
            default: {
                std::string s;
                for (const auto& c : e.choices) s += (s.empty() ? "" : "|") + c;
                return s;
            }
        }
    }

    // Checks a value against its entry and returns its number (0 for non-numbers).
    double checked_value(const std::string& key, const Entry& e, const std::string& value) const {
        const std::string bad = "parameter " + shown(key + "=" + value) + " is invalid; allowed: " + allowed(e);
        switch (e.kind) {
            case Kind::real: {
                double x;
                if (!parse_decimal(value, x)) throw InputError(bad + " (not a decimal number)");
                if (!e.range.contains(x)) throw InputError(bad);
                return x;
            }
            case Kind::integer: {
                long n;
                if (!parse_decimal(value, n)) throw InputError(bad + " (not a decimal integer)");
                if (std::abs(n) > 1000000000000000L || !e.range.contains(static_cast<double>(n))) {
                    throw InputError(bad);
                }
                return static_cast<double>(n);
            }
            case Kind::boolean:
            case Kind::choice: {
                bool found = false;
                for (const auto& c : e.choices) found = found || c == value;
                if (!found) throw InputError(bad);
                return 0.0;
            }
            case Kind::text:
                if (value.empty()) throw InputError(bad + " (non-empty)");
                for (char c : value) {
                    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
                        throw InputError(bad + " (no control characters)");
                    }
                }
                return 0.0;
        }
        return 0.0;
    }

    // A decimal number (double or long), all of the text: an optional sign, digits, a
    // point, an exponent. (std::from_chars reads no hexadecimal and reports overflow; inf
    // and nan are read as doubles and then refused by Range::contains.)
    template <class T>
    static bool parse_decimal(const std::string& text, T& x) {
        const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
        const char* end = text.data() + text.size();
        if (begin == end) return false;
        const auto [ptr, ec] = std::from_chars(begin, end, x);
        return ec == std::errc() && ptr == end;
    }

    // The parameter file: a readable regular file (a symbolic link to one is fine) of at
    // most max_file_bytes, read whole before any line is used.
    std::string file_text(const std::string& path) const {
        namespace fs = std::filesystem;
        const std::string name = "parameter file '" + shown(path) + "'";
        std::error_code ec;
        const fs::file_status status = fs::status(path, ec);
        if (path.empty() || ec || !fs::exists(status)) {
            throw InputError("cannot read " + name + ": " + (path.empty() ? "no file named" : "no such file"));
        }
        if (!fs::is_regular_file(status)) {
            throw InputError("cannot read " + name + ": not a regular file (a directory or a device)");
        }
        const auto bytes = fs::file_size(path, ec);
        if (ec || bytes > max_file_bytes) {
            throw InputError("cannot read " + name + ": larger than " + std::to_string(max_file_bytes) + " bytes");
        }
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError("cannot read " + name + ": permission denied");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (in.bad()) throw InputError("cannot read " + name + ": read error");
        if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
        if (text.find('\0') != std::string::npos) throw InputError(name + " is not text (a NUL byte)");
        return text;
    }

    void read_file(const std::string& path) {
        std::istringstream in(file_text(path));
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            line = line.substr(0, line.find('#'));
            const auto eq = line.find('=');
            const auto trim = [](std::string s) {
                const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
                return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
            };
            const std::string where = shown(path) + ":" + std::to_string(number);
            if (trim(line).empty()) continue;
            if (eq == std::string::npos) {
                throw InputError(where + ": expected 'key = value', got '" + shown(trim(line)) + "'");
            }
            if (trim(line.substr(0, eq)) == "params") throw InputError(where + ": a parameter file cannot name another");
            set(trim(line.substr(0, eq)), trim(line.substr(eq + 1)), where);
        }
    }

    const Entry& find(const std::string& key) const {
        auto it = entries_.find(key);
        if (it == entries_.end()) throw std::logic_error("parameter '" + key + "' not declared");
        return it->second;
    }
    const Entry& entry(const std::string& key, Kind kind) const {
        const Entry& e = find(key);
        if (e.kind != kind) throw std::logic_error("parameter '" + key + "' read as wrong kind");
        return e;
    }
    std::string key_list() const {
        std::string s;
        for (const auto& k : order_) s += (s.empty() ? "" : ", ") + k;
        return s;
    }

    std::string problem_;
    std::map<std::string, Entry> entries_;
    std::vector<std::string> order_;
    std::set<std::string> control_;
};

}  // namespace shatter
