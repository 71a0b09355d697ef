#pragma once
// What a map writes: map.json (spec, grid, every run's metrics, envelope figures), map.csv
// (tidy: one row per controller and cell) and, for Slurm array jobs, one shard file per
// task under DIR/shards/ that `map merge` joins into the same bytes a single run writes.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "map/map_run.hpp"

namespace stickslip::map {

nlohmann::ordered_json map_json(const MapSpec& spec, const std::vector<RunOutcome>& runs);
std::string map_csv(const MapSpec& spec, const std::vector<RunOutcome>& runs);

nlohmann::ordered_json outcome_to_json(const RunOutcome& run);
/// Inverse of outcome_to_json (numbers read back exactly).
RunOutcome outcome_from_json(const nlohmann::ordered_json& j);

/// Shard `index` of `count`: jobs [first, end), contiguous, sizes differing by at most one.
struct ShardRange {
    std::size_t index = 0, count = 1, first = 0, end = 0;
};
ShardRange shard_range(std::size_t runs, std::size_t index, std::size_t count);

/// DIR/shards/shard-IIII-of-NNNN.json
std::filesystem::path shard_file(const std::filesystem::path& dir, const ShardRange& range);

/// Writes the shard atomically (a re-run replaces it).
void write_shard(const std::filesystem::path& dir, const MapSpec& spec, const ShardRange& range,
                 const std::vector<RunOutcome>& runs);

struct MergedMap {
    MapSpec spec;
    std::vector<RunOutcome> runs;  ///< every job, in job order
};

/// Reads every shard under DIR/shards/ and reloads their map file. RuntimeFailure when a
/// shard is missing (naming the indices), duplicated, cut differently or from another spec.
MergedMap merge_shards(const std::filesystem::path& dir);

/// "%016llx" of the spec hash.
std::string hash_text(std::uint64_t hash);

}  // namespace stickslip::map
