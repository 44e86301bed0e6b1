// parameters.cpp -- the bodies of parameters.hpp (what each does: the comments there).
#include "core/parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "core/io.hpp"

namespace shatter {

std::string Range::describe() const {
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

bool Parameters::parse(int argc, char** argv) {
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

void Parameters::set(const std::string& key, const std::string& value, const std::string& where) {
    auto it = entries_.find(key);
    if (it == entries_.end()) {
        const std::string nearest = nearest_key(key);
        throw InputError("unknown parameter '" + shown(key) + "' (" + where + ")" +
                         (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") + "; allowed: " + key_list());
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

std::string Parameters::text(const std::string& key) const {
    const Entry& e = find(key);
    if (e.kind != Kind::choice && e.kind != Kind::text) {
        throw std::logic_error("parameter '" + key + "' is not text");
    }
    return e.value;
}

std::string Parameters::to_text() const {
    std::ostringstream s;
    s << "# parameters of " << problem_ << " (resolved: defaults < file < command line)\n";
    for (const auto& key : order_) {
        const Entry& e = entries_.at(key);
        s << key << " = " << e.value << "    # [" << e.unit << "] " << e.help << "\n";
    }
    return s.str();
}

void Parameters::write(const std::string& path) const { write_file_atomically(path, to_text()); }

void Parameters::mark_run_control(const std::string& key) {
    find(key);
    control_.insert(key);
}

std::string Parameters::run_control_list() const {
    std::string list;
    for (const auto& key : order_) {
        if (control_.count(key)) list += (list.empty() ? "" : ", ") + key;
    }
    return list;
}

void Parameters::print_help() const {
    std::printf("%s parameters (key=value on the command line, each key once, or params=FILE; "
                "the command line wins over the file):\n", problem_.c_str());
    for (const auto& key : order_) {
        const Entry& e = entries_.at(key);
        std::printf("  %-16s default %-14s [%s] %s; allowed: %s\n", key.c_str(),
                    e.value.c_str(), e.unit.c_str(), e.help.c_str(), allowed(e).c_str());
    }
}

std::string Parameters::format_number(double x) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, x);
    return ec == std::errc() ? std::string(text, end) : std::string("nan");
}

void Parameters::declare(const std::string& key, Kind kind, const std::string& value,
             const std::string& unit, const std::string& help, Range range,
             std::vector<std::string> choices) {
    if (entries_.count(key)) throw std::logic_error("parameter '" + key + "' declared twice");
    Entry e{kind, value, unit, help, range, std::move(choices), 0.0, false, {}};
    e.number = checked_value(key, e, value);  // a default outside its own range is a bug
    entries_.emplace(key, e);
    order_.push_back(key);
}

std::string Parameters::allowed(const Entry& e) {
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

double Parameters::checked_value(const std::string& key, const Entry& e, const std::string& value) const {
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

std::string Parameters::file_text(const std::string& path) const {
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

void Parameters::read_file(const std::string& path) {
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

const Parameters::Entry& Parameters::find(const std::string& key) const {
    auto it = entries_.find(key);
    if (it == entries_.end()) throw std::logic_error("parameter '" + key + "' not declared");
    return it->second;
}

const Parameters::Entry& Parameters::entry(const std::string& key, Kind kind) const {
    const Entry& e = find(key);
    if (e.kind != kind) throw std::logic_error("parameter '" + key + "' read as wrong kind");
    return e;
}

namespace {
// The number of single-character insertions, deletions, substitutions and swaps of two
// neighbours that turn a into b (the optimal string alignment distance).
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t change = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + change});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}
}  // namespace

std::string Parameters::nearest_key(const std::string& key) const {
    // a typo, not another word: at most 2 edits, and at most a third of the key's length
    const std::size_t allowed = std::min<std::size_t>(2, std::max<std::size_t>(1, key.size() / 3));
    std::string nearest;
    std::size_t best = allowed + 1;
    for (const auto& k : order_) {
        const std::size_t distance = edit_distance(key, k);
        if (distance < best) best = distance, nearest = k;
    }
    return nearest;
}

std::string Parameters::key_list() const {
    std::string s;
    for (const auto& k : order_) s += (s.empty() ? "" : ", ") + k;
    return s;
}

}  // namespace shatter
