#include "cli/flag_values.hpp"

#include "base/input_error.hpp"
#include "io/json_reader.hpp"

namespace stickslip::cli {

void refuse_flag_value(std::string_view flag, std::string_view what, const std::string& value,
                       const std::vector<std::string>& known) {
    std::string message = std::string(flag) + ": unknown " + std::string(what) + " '" + value + "'";
    if (const auto near = nearest_name(value, known)) message += "; did you mean '" + *near + "'?";
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(message + " (known: " + list + ")");
}

}  // namespace stickslip::cli
