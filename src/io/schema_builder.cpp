#include "io/schema_builder.hpp"

#include "base/names.hpp"

namespace stickslip::schema {

std::string bounds(const json::Range& r) {
    std::string s;
    if (r.min) s += (r.min_exclusive ? "> " : ">= ") + shortest_number(*r.min);
    if (r.min && r.max) s += " and ";
    if (r.max) s += (r.max_exclusive ? "< " : "<= ") + shortest_number(*r.max);
    return s;
}

Json number(std::string_view what, const json::Range& range) {
    std::string d(what);
    d += range.unit.empty() ? ", dimensionless" : ", in " + std::string(range.unit);
    if (const std::string b = bounds(range); !b.empty()) d += ", " + b;
    Json s = {{"type", "number"}, {"description", d}};
    if (range.min) s[range.min_exclusive ? "exclusiveMinimum" : "minimum"] = *range.min;
    if (range.max) s[range.max_exclusive ? "exclusiveMaximum" : "maximum"] = *range.max;
    return s;
}

Json integer(std::string_view what, std::int64_t min, std::int64_t max, std::string_view unit) {
    std::string d(what);
    if (!unit.empty()) d += ", in " + std::string(unit);
    d += ", a whole number from " + std::to_string(min) + " to " + std::to_string(max);
    return {{"type", "integer"}, {"description", d}, {"minimum", min}, {"maximum", max}};
}

Json string(std::string_view what, std::size_t max_length, std::size_t min_length) {
    Json s = {{"type", "string"}, {"description", std::string(what)}};
    if (min_length > 0) s["minLength"] = min_length;
    s["maxLength"] = max_length;
    return s;
}

Json one_line(std::string_view what, std::size_t max_length, std::size_t min_length) {
    Json s = string(what, max_length, min_length);
    s["pattern"] = "^[^\\u0000-\\u001F\\u007F]*$";
    return s;
}

Json name_of(std::string_view what, const std::vector<std::string>& names) {
    return {{"type", "string"}, {"description", std::string(what)}, {"enum", names}};
}

Json boolean(std::string_view what) { return {{"type", "boolean"}, {"description", std::string(what)}}; }

Json array(std::string_view what, Json items, std::size_t max_items, std::size_t min_items) {
    Json s = {{"type", "array"}, {"description", std::string(what)}, {"items", std::move(items)}};
    if (min_items > 0) s["minItems"] = min_items;
    s["maxItems"] = max_items;
    return s;
}

Json unique_array(std::string_view what, Json items, std::size_t max_items, std::size_t min_items) {
    Json s = array(what, std::move(items), max_items, min_items);
    s["uniqueItems"] = true;
    return s;
}

Json with_default(Json s, const Json& value) {
    s["default"] = value;
    std::string d = s.value("description", std::string());
    s["description"] = d + " (default " + (value.is_number() ? shortest_number(value.get<double>()) : value.dump()) + ")";
    return s;
}

ObjectSchema::ObjectSchema(std::string_view what) : what_(what) {}

ObjectSchema& ObjectSchema::key(std::string_view name, Json schema) {
    properties_[std::string(name)] = std::move(schema);
    return *this;
}

ObjectSchema& ObjectSchema::required(std::string_view name, Json schema) {
    required_.emplace_back(name);
    return key(name, std::move(schema));
}

ObjectSchema& ObjectSchema::others(Json schema) {
    others_ = std::move(schema);
    return *this;
}

ObjectSchema& ObjectSchema::rule(std::string_view keyword, Json value) {
    rules_[std::string(keyword)] = std::move(value);
    return *this;
}

Json ObjectSchema::build() const {
    Json s = {{"type", "object"}};
    if (!what_.empty()) s["description"] = what_;
    s["properties"] = properties_;
    if (!required_.empty()) s["required"] = required_;
    s["additionalProperties"] = others_;
    for (const auto& [k, v] : rules_.items()) s[k] = v;
    return s;
}

Json document(std::string_view title, std::string_view doc, const ObjectSchema& root) {
    Json body = root.build();
    Json props = {{"$schema", string("The JSON Schema of this file, for editors (e.g. \"../docs/schemas/...\"); "
                                     "ignored by stickslip", 4096)}};
    for (const auto& [k, v] : body["properties"].items()) props[k] = v;
    body["properties"] = std::move(props);
    Json s = {{"$schema", kDialect}, {"title", std::string(title)}};
    body["description"] = body.value("description", std::string()) + " (" + std::string(doc) + ")";
    for (const auto& [k, v] : body.items()) s[k] = v;
    return s;
}

std::string text(const Json& schema) { return schema.dump(2) + "\n"; }

}  // namespace stickslip::schema
