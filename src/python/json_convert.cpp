#include <cmath>

#include "bindings.hpp"

namespace stickslip::python {

py::object to_python(const nlohmann::ordered_json& j) {
    switch (j.type()) {
        case nlohmann::ordered_json::value_t::null: return py::none();
        case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
        case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
        case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
        case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
        case nlohmann::ordered_json::value_t::string: return py::str(j.get_ref<const std::string&>());
        case nlohmann::ordered_json::value_t::array: {
            py::list list;
            for (const auto& v : j) list.append(to_python(v));
            return list;
        }
        case nlohmann::ordered_json::value_t::object: {
            py::dict dict;
            for (auto it = j.begin(); it != j.end(); ++it) dict[py::str(it.key())] = to_python(it.value());
            return dict;
        }
        default: return py::none();
    }
}

nlohmann::ordered_json to_json(py::handle v, const std::string& where) {
    if (v.is_none()) return nullptr;
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
    if (py::isinstance<py::int_>(v)) return v.cast<std::int64_t>();
    if (py::isinstance<py::float_>(v)) return v.cast<double>();
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::dict>(v)) {
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        for (const auto& [key, value] : v.cast<py::dict>()) {
            if (!py::isinstance<py::str>(key))
                throw py::type_error(where + ": keys must be strings, found " + std::string(py::repr(key)));
            const std::string k = key.cast<std::string>();
            j[k] = to_json(value, where + "." + k);
        }
        return j;
    }
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
        nlohmann::ordered_json j = nlohmann::ordered_json::array();
        std::size_t i = 0;
        for (const auto& item : v) j.push_back(to_json(item, where + "[" + std::to_string(i++) + "]"));
        return j;
    }
    // numpy scalars and other numbers: anything float() accepts.
    if (py::hasattr(v, "__float__")) return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
    throw py::type_error(where + ": " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                         " has no JSON form (expected dict, list, str, number, bool or None)");
}

}  // namespace stickslip::python
