// errors.hpp -- the ways a run can end, and the exit codes a user sees.
//
//   0               the run finished; its result line is finite.
//   InputError      the input is refused: an unknown or repeated key, an impossible
//                   value, a run too large for the memory or too long for max_steps, an
//                   unreadable parameter file, an output directory that cannot be written.
//                   Raised before anything is written; exit code 2. Running out of memory
//                   (std::bad_alloc) is reported the same way: the run asked for too much.
//   RunError        the run started and failed: a NaN or inf in a particle quantity
//                   (NonFiniteError: the message names the particle, the quantity and the
//                   time), a collapsed time step, max_steps or max_cpu_s reached, a result
//                   that is not finite. The snapshots already written are kept; exit code 3.
// Any other exception is an internal fault (a bug) or a system error (disk full): exit 1.
#pragma once

#include <concepts>
#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>

namespace shatter {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct RunError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct NonFiniteError : RunError {
    using RunError::RunError;
};

// A number in a message: four significant digits for a real, every digit for an integer.
inline std::string show(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", x);
    return buffer;
}
template <std::integral T>
std::string show(T n) {
    return std::to_string(n);
}

// A user's text as it appears in a message: at most 80 characters, control characters as '?'.
inline std::string shown(const std::string& text) {
    std::string s = text.size() > 80 ? text.substr(0, 77) + "..." : text;
    for (char& c : s) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    }
    return s;
}

// Prints "program: error: message" to standard error; a message that already starts with
// "program: " (a problem naming itself) is not prefixed twice.
inline void print_error(const char* program, const std::string& message) {
    const std::string prefix = std::string(program) + ": ";
    const bool named = message.compare(0, prefix.size(), prefix) == 0;
    std::fprintf(stderr, "%s: error: %s\n", program, (named ? message.substr(prefix.size()) : message).c_str());
}

// Runs a problem's body and turns its exceptions into a message and an exit code. Standard
// output is line-buffered, also when redirected: a long run's log grows as it runs.
template <class Body>
int guarded_main(const char* program, Body&& body) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // every line reaches a log file when printed
    try {
        body();
        return 0;
    } catch (const InputError& e) {
        print_error(program, e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        print_error(program, "not enough memory for this run (std::bad_alloc); use fewer particles");
        return 2;
    } catch (const RunError& e) {
        print_error(program, e.what());
        return 3;
    } catch (const std::exception& e) {
        print_error(program, e.what());
        return 1;
    }
}

}  // namespace shatter
