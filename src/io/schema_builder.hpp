#pragma once
// A small builder of JSON Schemas (draft 2020-12) for the input files: each key's type, its
// bounds as the loader's Range or limit gives them, and a description with the SI unit and
// the range in words, so that an editor shows what the loader would say. Keys keep the order
// they are added in, so a schema prints the same bytes every time.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"

namespace stickslip::schema {

using Json = nlohmann::ordered_json;

/// The dialect every schema declares.
inline constexpr const char* kDialect = "https://json-schema.org/draft/2020-12/schema";

/// A number in `range`: "Top-drive inertia, in kg m^2, > 0" with minimum / exclusiveMinimum /
/// maximum / exclusiveMaximum.
Json number(std::string_view what, const json::Range& range);
/// A whole number from min to max (a loader's Object::integer).
Json integer(std::string_view what, std::int64_t min, std::int64_t max, std::string_view unit = {});
/// A string of at most max_length bytes (the loader counts bytes; JSON Schema characters).
Json string(std::string_view what, std::size_t max_length, std::size_t min_length = 0);
/// One line of text: no control characters.
Json one_line(std::string_view what, std::size_t max_length, std::size_t min_length = 0);
/// One of a table's names.
Json name_of(std::string_view what, const std::vector<std::string>& names);
Json boolean(std::string_view what);
/// An array of `items`, min_items to max_items long.
Json array(std::string_view what, Json items, std::size_t max_items, std::size_t min_items = 0);
/// The same, each item at most once (a loader's "each once").
Json unique_array(std::string_view what, Json items, std::size_t max_items, std::size_t min_items = 0);
/// s with "default": value (and the default said in its description).
Json with_default(Json s, const Json& value);

/// "> 0 and <= 3600": a Range's bounds in words (empty for any number).
std::string bounds(const json::Range& range);

/// A JSON object's schema: its keys in order, required or not; closed (additionalProperties
/// false, as the loaders' Object::allow_only and finish refuse other keys) unless opened.
class ObjectSchema {
public:
    explicit ObjectSchema(std::string_view what);
    ObjectSchema& key(std::string_view name, Json schema);
    ObjectSchema& required(std::string_view name, Json schema);
    /// Keys other than the named ones: their schema (default: refused).
    ObjectSchema& others(Json schema);
    /// Extra keywords (if/then/else, oneOf, not, ...), after the properties.
    ObjectSchema& rule(std::string_view keyword, Json value);
    Json build() const;

private:
    Json properties_ = Json::object();
    std::vector<std::string> required_;
    Json others_ = false;
    Json rules_ = Json::object();
    std::string what_;
};

/// The whole file: the dialect, a title, and the top-level "$schema" key (a string, ignored by
/// every loader) before the file's own keys. `doc`: the docs page of the format.
Json document(std::string_view title, std::string_view doc, const ObjectSchema& root);

/// The schema as `stickslip schema` prints it: two-space indents, a final newline.
std::string text(const Json& schema);

}  // namespace stickslip::schema
