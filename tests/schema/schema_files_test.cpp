// The schemas of docs/schemas/ are what `stickslip schema KIND` prints: a test fails when a
// loader's limit, a table or the registry changed and the committed schema did not.
// Regenerate with STICKSLIP_UPDATE_DOCS=1 ctest -R SchemaFiles.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../cli/run_cli.hpp"
#include "schema/drawn_schemas.hpp"
#include "schema/schemas.hpp"

namespace stickslip {
namespace {

namespace fs = std::filesystem;

std::string generated(const std::string& kind) {
    if (const auto local = schema::local_schema(kind)) return schema::text(*local);
    return schema::drawn_schema_text(kind);
}

fs::path committed(const std::string& kind) {
    return fs::path(STICKSLIP_SOURCE_DIR) / "docs" / "schemas" / (kind + ".schema.json");
}

std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(SchemaFiles, CommittedSchemasAreGenerated) {
    const char* update = std::getenv("STICKSLIP_UPDATE_DOCS");
    for (const std::string& kind : schema::schema_kinds()) {
        const std::string text = generated(kind);
        ASSERT_FALSE(text.empty()) << kind;
        if (update && *update && std::string(update) != "0") {
            fs::create_directories(committed(kind).parent_path());
            std::ofstream(committed(kind), std::ios::binary) << text;
            continue;
        }
        EXPECT_EQ(read(committed(kind)), text)
            << committed(kind) << " is stale: regenerate with STICKSLIP_UPDATE_DOCS=1 ctest -R SchemaFiles";
    }
}

TEST(SchemaFiles, EveryKindIsAnObjectWithTheSchemaKey) {
    for (const std::string& kind : schema::schema_kinds()) {
        const auto s = nlohmann::ordered_json::parse(generated(kind));
        EXPECT_EQ(s["$schema"], schema::kDialect) << kind;
        EXPECT_EQ(s["type"], "object") << kind;
        EXPECT_EQ(s["additionalProperties"], false) << kind;
        EXPECT_EQ(s["properties"]["$schema"]["type"], "string") << kind;
    }
}

TEST(SchemaCommand, PrintsTheSameBytesAsTheCommittedSchemas) {
    for (const std::string& kind : schema::schema_kinds()) {
        const auto r = testing::run_cli("schema " + kind);
        EXPECT_EQ(r.exit_code, 0) << kind << ": " << r.out;
        EXPECT_EQ(r.out, generated(kind)) << kind;
    }
}

TEST(SchemaCommand, RefusesAnUnknownKindWithAHint) {
    const auto r = testing::run_cli("schema scenari");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find("stickslip: error: unknown schema kind 'scenari'; did you mean 'scenario'?"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("scenario, report, map, gains, check, lesson"), std::string::npos) << r.out;
    EXPECT_EQ(testing::run_cli("schema").exit_code, 2);
}

}  // namespace
}  // namespace stickslip
