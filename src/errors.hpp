// errors.hpp -- the two ways a run can fail, and the exit codes a user sees.
//
//   InputError      bad input: unknown parameter, impossible value, missing file.
//                   Raised before anything is written; exit code 2.
//   NonFiniteError  a NaN or inf appeared in a particle quantity during the run; the
//                   message names the particle, the quantity and the time, and the last
//                   good snapshot on disk is kept; exit code 3.
// Any other exception is a bug or a system error (disk full): exit code 1.
#pragma once

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

namespace shatter {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct NonFiniteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Runs a problem's body and turns its exceptions into a message and an exit code.
template <class Body>
int guarded_main(const char* program, Body&& body) {
    try {
        body();
        return 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: error: %s\n", program, e.what());
        return 2;
    } catch (const NonFiniteError& e) {
        std::fprintf(stderr, "%s: error: %s\n", program, e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", program, e.what());
        return 1;
    }
}

}  // namespace shatter
