// libFuzzer target: the map-file loader (map/map_spec, `stickslip map MAP.json`). The loader
// reads files only, so each input is written to WORK/maps/x/fuzz.json, where
// "../../scenarios/NAME.json" (as in reports/maps/) reaches the shipped scenarios.
// Invariant: a file it accepts gives a grid within the documented limits (1-2 axes, values
// from `from` to `to`, one valid scenario per cell, at most max_runs runs) and loads again
// to the same spec (hash, cells, values); a file it refuses gives an InputError naming the
// file and a JSON path.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "fuzz_check.hpp"
#include "io/results.hpp"
#include "io/scenario_writer.hpp"
#include "map/map_spec.hpp"

namespace {
using namespace stickslip;
namespace fs = std::filesystem;

/// WORK/maps/x/fuzz.json, with WORK/scenarios linked to the source tree's scenarios.
const fs::path& map_file() {
    static const fs::path file = [] {
        const fs::path work = fs::temp_directory_path() / ("stickslip-fuzz-map-" + std::to_string(::getpid()));
        fs::create_directories(work / "maps" / "x");
        std::error_code ec;
        fs::create_directory_symlink(fs::path(STICKSLIP_SOURCE_DIR) / "scenarios", work / "scenarios", ec);
        return work / "maps" / "x" / "fuzz.json";
    }();
    return file;
}

void require(bool ok, const char* what, const map::MapSpec& m) {
    if (!ok) fuzz::finding(what, m.title + " (" + std::to_string(m.cell_count()) + " cells)");
}

void check_limits(const map::MapSpec& m) {
    require(!m.axes.empty() && m.axes.size() <= 2, "one or two axes", m);
    std::size_t cells = 1;
    for (const map::Axis& a : m.axes) {
        require(a.count >= 1 && a.count <= map::map_limits::max_axis_count, "axis count", m);
        require(static_cast<int>(a.values.size()) == a.count, "one value per grid point", m);
        require(a.values.front() == a.from && a.values.back() == a.to, "grid from `from` to `to`", m);
        for (const double v : a.values) require(std::isfinite(v), "finite grid values", m);
        cells *= a.values.size();
    }
    require(m.cells.size() == cells, "one scenario per cell", m);
    require(!m.controllers.empty(), "at least one controller", m);
    require(m.run_count() <= static_cast<std::size_t>(map::map_limits::max_runs), "run budget", m);
    require(m.marks.size() <= map::map_limits::max_marks, "mark count", m);
    for (const map::Mark& mark : m.marks) require(mark.at.size() == m.axes.size(), "a mark value per axis", m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path& file = map_file();
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    std::optional<map::MapSpec> first;
    if (!fuzz::loads([&] { first.emplace(map::load_map(file)); }, file.string())) return 0;
    check_limits(*first);
    std::optional<map::MapSpec> second;
    try {
        second.emplace(map::load_map(file));
    } catch (const std::exception& e) {
        fuzz::finding("the same map file refused on a second load", e.what());
    }
    require(second->hash == first->hash && second->cells.size() == first->cells.size(), "same spec on reload", *first);
    for (std::size_t i = 0; i < first->cells.size(); i += 1 + first->cells.size() / 16)
        require(dump_json(scenario_to_json(first->cells[i])) == dump_json(scenario_to_json(second->cells[i])),
                "same cell scenarios on reload", *first);
    return 0;
}
