// stickslip schema KIND: the JSON Schema (draft 2020-12) of an input file format on stdout, for
// editors (docs/schemas.md). Scenario, gain-set and map schemas are built here; the report,
// check and lesson schemas in stickslip-video.so, where those loaders and their tables are.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "base/input_error.hpp"
#include "base/names.hpp"
#include "cli/commands.hpp"
#include "schema/schemas.hpp"
#ifdef STICKSLIP_HAVE_RENDER
#include "cli/draw_module.hpp"
#endif

namespace stickslip::cli {
namespace {

std::string kinds_list() {
    std::string list;
    for (const std::string& k : schema::schema_kinds()) list += (list.empty() ? "" : ", ") + k;
    return list;
}

int run_schema(const std::string& kind) {
    const auto& kinds = schema::schema_kinds();
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
        std::string what = "unknown schema kind '" + kind + "'";
        if (const auto near = nearest_name(kind, kinds)) what += "; did you mean '" + *near + "'?";
        throw InputError(what + " (expected one of: " + kinds_list() + ")");
    }
    std::string text;
    if (const auto local = schema::local_schema(kind)) {
        text = schema::text(*local);
    } else {
#ifdef STICKSLIP_HAVE_RENDER
        text = video_module().schema(kind);
#else
        throw InputError("the " + kind + " schema is not in this build (built with STICKSLIP_RENDER=OFF: no " + kind +
                         " files are read)");
#endif
    }
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : kExitFailure;
}

}  // namespace

void add_schema_command(CLI::App& app, std::function<int()>& action) {
    auto kind = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("schema", "Print the JSON Schema of an input file format, for editors (docs/schemas.md)");
    cmd->add_option("kind", *kind, "The format: " + kinds_list())->required();
    cmd->footer("The schema (draft 2020-12) goes to stdout. A file names it with a top-level \"$schema\" key, which "
                "every loader ignores. Some rules only the loader checks (docs/schemas.md). The report, check and "
                "lesson schemas open stickslip-video.so. Exit codes: 0 printed; 2 an unknown kind.");
    cmd->callback([kind, &action] { action = [kind] { return run_schema(*kind); }; });
}

}  // namespace stickslip::cli
