// The refusal of a scenario text, for the loader tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "base/input_error.hpp"
#include "io/scenario_json.hpp"

namespace stickslip::testing {

/// The message with which parse_scenario refuses `text` read as `file`; a test failure if it
/// accepts the text.
inline std::string scenario_refusal(const std::string& text, const std::string& file = "s.json") {
    try {
        parse_scenario(text, file);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
}

}  // namespace stickslip::testing
