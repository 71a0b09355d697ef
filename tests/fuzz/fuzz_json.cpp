// libFuzzer target: the strict JSON reader alone (io/json_reader).
// Invariant: a document it accepts is an object that serialises and parses back equal;
// a document it refuses gives an InputError naming the file and a JSON path.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "fuzz_check.hpp"
#include "io/json_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stickslip;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::optional<json::Document> doc;
    if (!fuzz::loads([&] { doc.emplace(json::Document::parse(text, fuzz::kFile)); })) return 0;
    const json::Json& first = doc->json();
    if (!first.is_object()) fuzz::finding("accepted a top level that is not an object", first.dump());
    // Serialised (non-ASCII as \u escapes, as the writer might), it must read back equal.
    const std::string again = first.dump(1, ' ', true);
    std::optional<json::Document> doc2;
    try {
        doc2.emplace(json::Document::parse(again, fuzz::kFile));
    } catch (const std::exception& e) {
        fuzz::finding("its own serialisation is refused", e.what());
    }
    if (doc2->json() != first) fuzz::finding("serialised and read back differs", again);
    return 0;
}
