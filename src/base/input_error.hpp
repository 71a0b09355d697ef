#pragma once
// Bad input from a user (scenario file, report file, command-line flag): exit code 2.
#include <stdexcept>
#include <string>

namespace stickslip {

/// Refused input. what() is the whole message: file, JSON path, what was expected.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A failure while running (I/O, divergence, encoder): exit code 1.
struct RuntimeFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace stickslip
