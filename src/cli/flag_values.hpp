#pragma once
// Refusing a flag value from a fixed list the way the file loaders refuse a key: with the
// nearest allowed value as a hint.
#include <string>
#include <string_view>
#include <vector>

namespace stickslip::cli {

/// Throws InputError "FLAG: unknown WHAT 'VALUE'; did you mean 'X'? (known: A, B, C)"; the
/// hint only when a known value is a few edits away (nearest_name, base/names.hpp).
[[noreturn]] void refuse_flag_value(std::string_view flag, std::string_view what, const std::string& value,
                                    const std::vector<std::string>& known);

}  // namespace stickslip::cli
