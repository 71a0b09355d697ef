#include "map/map_files.hpp"

#include "map/map_theory.hpp"
#include "sim/metric_columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "base/input_file.hpp"
#include "io/results.hpp"

namespace stickslip::map {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr const char* kShardFormat = "stickslip-map-shard-1";

ordered_json number_or_null(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

double number_of(const ordered_json& j) {
    return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}
std::optional<double> optional_of(const ordered_json& j) {
    if (j.is_null()) return std::nullopt;
    return j.get<double>();
}

std::string num(double v) { return std::isfinite(v) ? format_exact(v) : ""; }
std::string opt(const std::optional<double>& v) { return v ? num(*v) : ""; }
/// A metric's CSV text: empty when the run has none (it diverged) or the value does not exist.
std::string metric_text(const RunOutcome& r, const MetricColumn& c) {
    if (!r.metrics) return c.kind == MetricKind::Flag ? "false" : "";
    const std::optional<double> v = c.get(*r.metrics);
    switch (c.kind) {
        case MetricKind::Real: return opt(v);
        case MetricKind::Count: return std::to_string(static_cast<int>(v.value_or(0)));
        case MetricKind::Flag: return v.value_or(0) != 0 ? "true" : "false";
    }
    return "";
}

/// A CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string q = "\"";
    for (const char ch : text) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

/// The columns an uncertain plant adds to each run (docs/maps.md), in map.json and map.csv
/// alike: the samples' counts per verdict, the share among those with a verdict and its 95 %
/// Wilson interval (null without a verdict), the first failed sample's message, and whether
/// the cell is in the robust envelope. Bit bounce only on a map whose bit cuts rock.
struct EnsembleColumn {
    const char* name;
    ordered_json (*value)(const EnsembleCounts&);
    bool coupled = false;
};

template <int EnsembleCounts::*Count>
ordered_json count_of(const EnsembleCounts& c) {
    return c.*Count;
}
template <int EnsembleCounts::*Count>
ordered_json share_of(const EnsembleCounts& c) {
    return c.verdicts() ? ordered_json(static_cast<double>(c.*Count) / c.verdicts()) : ordered_json(nullptr);
}
template <int EnsembleCounts::*Count>
ordered_json low_of(const EnsembleCounts& c) {
    return c.verdicts() ? ordered_json(wilson_interval(c.*Count, c.verdicts()).low) : ordered_json(nullptr);
}
template <int EnsembleCounts::*Count>
ordered_json high_of(const EnsembleCounts& c) {
    return c.verdicts() ? ordered_json(wilson_interval(c.*Count, c.verdicts()).high) : ordered_json(nullptr);
}

constexpr auto kStickSlip = &EnsembleCounts::stick_slip, kTorsional = &EnsembleCounts::torsional,
               kBitBounce = &EnsembleCounts::bit_bounce;

const EnsembleColumn kEnsembleColumns[] = {
    {"samples", count_of<&EnsembleCounts::samples>},
    {"stick_slip", count_of<kStickSlip>},
    {"p_stick_slip", share_of<kStickSlip>},
    {"p_low", low_of<kStickSlip>},
    {"p_high", high_of<kStickSlip>},
    {"samples_diverged", count_of<&EnsembleCounts::diverged>},
    {"samples_failed", count_of<&EnsembleCounts::failed>},
    {"sample_error", [](const EnsembleCounts& c) {
         return c.first_failure.empty() ? ordered_json(nullptr) : ordered_json(c.first_failure);
     }},
    {"torsional_oscillation", count_of<kTorsional>},
    {"p_torsional_oscillation", share_of<kTorsional>},
    {"p_torsional_oscillation_low", low_of<kTorsional>},
    {"p_torsional_oscillation_high", high_of<kTorsional>},
    {"bit_bounce", count_of<kBitBounce>, true},
    {"p_bit_bounce", share_of<kBitBounce>, true},
    {"p_bit_bounce_low", low_of<kBitBounce>, true},
    {"p_bit_bounce_high", high_of<kBitBounce>, true},
    {"robust", [](const EnsembleCounts& c) { return ordered_json(robust(c)); }},
};

/// A JSON value as a CSV field: "" for null, integers as such, reals exactly.
std::string ensemble_text(const ordered_json& v) {
    if (v.is_null()) return "";
    if (v.is_string()) return csv_field(v.get<std::string>());
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    return format_exact(v.get<double>());
}

ordered_json reach_json(const AxisReach& r) {
    ordered_json j;
    j["low"] = r.low ? ordered_json(*r.low) : ordered_json(nullptr);
    j["high"] = r.high ? ordered_json(*r.high) : ordered_json(nullptr);
    return j;
}

std::string read_text(const fs::path& file) {
    try {
        return read_regular_file(file);  // not a FIFO or a device: they could block
    } catch (const std::runtime_error& e) {
        throw RuntimeFailure(std::string("cannot read ") + e.what());
    }
}

/// Under an uncertain plant every (cell, sample) is in the merge exactly once: each run of a
/// shard holds the counts of exactly the map's samples, each sample with one verdict or none.
void check_samples(const MapSpec& spec, std::size_t job, const RunOutcome& r, const fs::path& shard) {
    if (!spec.uncertainty && !r.ensemble) return;
    const std::vector<double> at = spec.cell_values(job / spec.controllers.size());
    std::string run = controller_name(spec.controllers[job % spec.controllers.size()].kind);
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
        run += std::string(a ? ", " : " at ") + spec.axes[a].key + " = " + format_exact(at[a]);
    const auto refuse = [&](const std::string& what) {
        throw RuntimeFailure(shard.string() + ": run " + std::to_string(job) + " (" + run + ") " + what +
                             "; re-run this shard");
    };
    if (!spec.uncertainty) refuse("has samples, but the map has no uncertain plant");
    const int n = spec.uncertainty->samples;
    if (!r.ensemble) refuse("has no samples, the map " + std::to_string(n));
    const EnsembleCounts& e = *r.ensemble;
    if (e.samples != n) refuse("holds " + std::to_string(e.samples) + " samples, the map " + std::to_string(n) + " per run");
    const int verdicts = e.stick_slip + e.torsional;
    if (e.stick_slip < 0 || e.torsional < 0 || e.bit_bounce < 0 || e.diverged < 0 || e.failed < 0 ||
        verdicts > e.verdicts() || e.bit_bounce > e.verdicts())
        refuse("counts its " + std::to_string(n) + " samples more than once (stick_slip " + std::to_string(e.stick_slip) +
               ", torsional_oscillation " + std::to_string(e.torsional) + ", samples_diverged " +
               std::to_string(e.diverged) + ", samples_failed " + std::to_string(e.failed) + ")");
}

}  // namespace

std::string hash_text(std::uint64_t hash) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
    return buf;
}

ordered_json outcome_to_json(const RunOutcome& r) {
    ordered_json j = r.metrics ? metrics_to_json(*r.metrics) : ordered_json::object();
    j["diverged_at_s"] = r.diverged_at_s ? number_or_null(*r.diverged_at_s) : ordered_json(nullptr);
    if (r.failed_at_s) j["failed_at_s"] = number_or_null(*r.failed_at_s);
    if (!r.error.empty()) j["error"] = r.error;
    if (r.ensemble)
        for (const EnsembleColumn& c : kEnsembleColumns)
            if (r.ensemble->coupled || !c.coupled) j[c.name] = c.value(*r.ensemble);
    return j;
}

RunOutcome outcome_from_json(const ordered_json& j) {
    RunOutcome r;
    r.diverged_at_s = optional_of(j.at("diverged_at_s"));
    if (j.contains("failed_at_s")) r.failed_at_s = number_of(j.at("failed_at_s"));
    if (j.contains("error")) r.error = j.at("error").get<std::string>();
    if (j.contains("samples")) {  // the shares and intervals follow from the counts
        EnsembleCounts e;
        e.samples = j.at("samples").get<int>();
        e.stick_slip = j.at("stick_slip").get<int>();
        e.diverged = j.at("samples_diverged").get<int>();
        e.failed = j.at("samples_failed").get<int>();
        e.torsional = j.at("torsional_oscillation").get<int>();
        e.coupled = j.contains("bit_bounce");
        if (e.coupled) e.bit_bounce = j.at("bit_bounce").get<int>();
        if (!j.at("sample_error").is_null()) e.first_failure = j.at("sample_error").get<std::string>();
        r.ensemble = e;
    }
    if (!j.contains("ssi")) {
        if (!r.diverged_at_s && !r.failed_at_s)
            throw RuntimeFailure("a run with neither metrics nor diverged_at_s nor failed_at_s");
        return r;
    }
    Metrics m;
    for (const MetricColumn& c : kMetricColumns) {
        if (c.coupled && !j.contains(c.name)) continue;  // a run of the Karnopp law has none
        if (c.coupled) m.coupled = true;
        const ordered_json& v = j.at(c.name);
        switch (c.kind) {
            case MetricKind::Real: c.set(m, optional_of(v)); break;
            case MetricKind::Count: c.set(m, v.get<int>()); break;
            case MetricKind::Flag: c.set(m, v.get<bool>() ? 1.0 : 0.0); break;
        }
    }
    r.metrics = m;
    return r;
}

ordered_json map_json(const MapSpec& spec, const std::vector<RunOutcome>& runs) {
    ordered_json j;
    j["map"] = spec.name;
    j["title"] = spec.title;
    j["spec_hash"] = hash_text(spec.hash);
    j["scenario"] = spec.base.name;
    j["controllers"] = ordered_json::array();
    for (const auto& c : spec.controllers) {
        ordered_json cj;
        cj["controller"] = controller_name(c.kind);
        cj["gains"] = controller_gains_to_json(c);
        if (c.sampled) cj["law"] = sampled_law_to_json(*c.sampled);
        j["controllers"].push_back(cj);
    }
    j["axes"] = ordered_json::array();
    for (const Axis& a : spec.axes) {
        ordered_json aj;
        aj["key"] = a.key;
        aj["unit"] = a.unit;
        aj["from"] = a.from;
        aj["to"] = a.to;
        aj["count"] = a.count;
        aj["spacing"] = a.log ? "log" : "linear";
        aj["design_value"] = a.base;
        aj["values"] = a.values;
        j["axes"].push_back(aj);
    }
    j["marks"] = ordered_json::array();
    for (const Mark& m : spec.marks) {
        ordered_json mj;
        mj["label"] = m.label;
        for (std::size_t a = 0; a < spec.axes.size(); ++a) mj[spec.axes[a].key] = m.at[a];
        j["marks"].push_back(mj);
    }
    if (spec.uncertainty) j["uncertainty"] = uncertainty_to_json(*spec.uncertainty);
    const int omega_axis = find_axis(spec, "drive.omega_ref"), wob_axis = find_axis(spec, "plant.W_ob");
    ordered_json env = ordered_json::object();
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
        const Envelope e = envelope(spec, runs, c);
        ordered_json ej;
        if (omega_axis >= 0)
            ej["reach_low_omega_ref"] = e.reach[omega_axis].low ? ordered_json(*e.reach[omega_axis].low) : ordered_json(nullptr);
        if (wob_axis >= 0)
            ej["reach_high_W_ob"] = e.reach[wob_axis].high ? ordered_json(*e.reach[wob_axis].high) : ordered_json(nullptr);
        ej["suppressed_fraction"] = e.suppressed_fraction;
        ej["failed_runs"] = e.failed_runs;
        if (e.robust_cells) {  // P(stick-slip) <= 5 % with the interval's upper end below 10 %
            ej["robust_cells"] = *e.robust_cells;
            ej["robust_fraction"] = spec.cell_count() ? static_cast<double>(*e.robust_cells) / spec.cell_count() : 0.0;
        }
        ordered_json design, reach;
        for (std::size_t a = 0; a < spec.axes.size(); ++a) {
            design[spec.axes[a].key] = spec.axes[a].values[static_cast<std::size_t>(e.design[a])];
            reach[spec.axes[a].key] = reach_json(e.reach[a]);
        }
        ej["design_cell"] = design;
        ej["reach"] = reach;
        if (e.robust_cells) {  // the reach figures read on the robust envelope instead (docs/maps.md)
            if (omega_axis >= 0) ej["robust_reach_low_omega_ref"] = reach_json(e.robust_reach[omega_axis])["low"];
            if (wob_axis >= 0) ej["robust_reach_high_W_ob"] = reach_json(e.robust_reach[wob_axis])["high"];
            ordered_json robust_reach;
            for (std::size_t a = 0; a < spec.axes.size(); ++a) robust_reach[spec.axes[a].key] = reach_json(e.robust_reach[a]);
            ej["robust_reach"] = robust_reach;
        }
        env[controller_name(spec.controllers[c].kind)] = ej;
    }
    j["envelope"] = env;
    j["cells"] = ordered_json::array();
    const std::size_t n_c = spec.controllers.size();
    // A bit that cuts rock: the theory each cell is drawn against (docs/model.md §12).
    const std::vector<int> theory = steady_drilling_roots(spec);
    if (!theory.empty())
        j["theory"] = "steady_drilling_unstable_roots: roots of chi(s) in the right half-plane (lumped plant, ideal "
                      "speed source; 0: steady drilling stable, -1: no steady drilling)";
    for (std::size_t cell = 0; cell < spec.cell_count(); ++cell) {
        ordered_json cj;
        const std::vector<double> at = spec.cell_values(cell);
        for (std::size_t a = 0; a < spec.axes.size(); ++a) cj[spec.axes[a].key] = at[a];
        if (!theory.empty()) cj["steady_drilling_unstable_roots"] = theory[cell];
        ordered_json results;
        for (std::size_t c = 0; c < n_c; ++c) results[controller_name(spec.controllers[c].kind)] = outcome_to_json(runs[cell * n_c + c]);
        cj["results"] = results;
        j["cells"].push_back(cj);
    }
    return j;
}

std::string map_csv(const MapSpec& spec, const std::vector<RunOutcome>& runs) {
    std::string out = "controller";
    for (const Axis& a : spec.axes) out += "," + a.key;
    // The metrics (kMetricColumns), then when the run diverged or failed, and why.
    // A bit–rock metric only on a map whose bit cuts rock (docs/model.md §12).
    const bool coupled = spec.base.bit_rock.has_value();
    for (const MetricColumn& m : kMetricColumns)
        if (coupled || !m.coupled) out += std::string(",") + m.name;
    out += ",diverged_at_s,failed_at_s,error";
    if (spec.uncertainty)
        for (const EnsembleColumn& c : kEnsembleColumns)
            if (coupled || !c.coupled) out += std::string(",") + c.name;
    out += "\n";
    const std::size_t n_c = spec.controllers.size();
    for (std::size_t c = 0; c < n_c; ++c)
        for (std::size_t cell = 0; cell < spec.cell_count(); ++cell) {
            out += controller_name(spec.controllers[c].kind);
            for (const double v : spec.cell_values(cell)) out.append(",").append(format_exact(v));
            const RunOutcome& r = runs[cell * n_c + c];
            for (const MetricColumn& m : kMetricColumns)
                if (coupled || !m.coupled) out.append(",").append(metric_text(r, m));
            out.append(",").append(opt(r.diverged_at_s)).append(",").append(opt(r.failed_at_s));
            out.append(",").append(csv_field(r.error));
            if (spec.uncertainty)
                for (const EnsembleColumn& e : kEnsembleColumns)
                    if (coupled || !e.coupled) out.append(",").append(r.ensemble ? ensemble_text(e.value(*r.ensemble)) : "");
            out.append("\n");
        }
    return out;
}

ShardRange shard_range(std::size_t runs, std::size_t index, std::size_t count) {
    return {index, count, runs * index / count, runs * (index + 1) / count};
}

fs::path shard_file(const fs::path& dir, const ShardRange& r) {
    char name[64];
    std::snprintf(name, sizeof name, "shard-%04zu-of-%04zu.json", r.index, r.count);
    return dir / "shards" / name;
}

void write_shard(const fs::path& dir, const MapSpec& spec, const ShardRange& range, const std::vector<RunOutcome>& runs) {
    ordered_json j;
    j["format"] = kShardFormat;
    j["map_file"] = fs::absolute(spec.file).lexically_normal().string();
    j["spec_hash"] = hash_text(spec.hash);
    j["shard"] = range.index;
    j["shards"] = range.count;
    j["first_run"] = range.first;
    j["end_run"] = range.end;
    j["runs"] = ordered_json::array();
    for (const RunOutcome& r : runs) j["runs"].push_back(outcome_to_json(r));
    std::error_code ec;
    fs::create_directories(dir / "shards", ec);
    if (ec) throw RuntimeFailure("cannot create " + (dir / "shards").string() + ": " + ec.message());
    write_file_atomically(shard_file(dir, range), dump_json(j));
}

MergedMap merge_shards(const fs::path& dir) {
    const fs::path folder = dir / "shards";
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw RuntimeFailure(folder.string() + ": no shards (write them with stickslip map MAP.json --out " +
                             dir.string() + " --shard I/N)");
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.path().extension() == ".json" && entry.path().filename().string().rfind("shard-", 0) == 0)
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw RuntimeFailure(folder.string() + ": no shard files");

    std::map<std::size_t, ordered_json> shards;
    std::map<std::size_t, fs::path> files_of_shard;
    std::string map_file, hash;
    std::size_t count = 0;
    for (const fs::path& f : files) {
        ordered_json j;
        try {
            j = ordered_json::parse(read_text(f));
        } catch (const nlohmann::json::exception& e) {
            throw RuntimeFailure(f.string() + ": not a shard file (" + e.what() + ")");
        }
        if (!j.is_object() || j.value("format", "") != kShardFormat)
            throw RuntimeFailure(f.string() + ": not a stickslip map shard");
        std::size_t index = 0, n = 0;
        try {  // a damaged shard is named, not reported as a bare JSON error
            index = j.at("shard").get<std::size_t>();
            n = j.at("shards").get<std::size_t>();
            if (map_file.empty()) {
                map_file = j.at("map_file").get<std::string>();
                hash = j.at("spec_hash").get<std::string>();
                count = n;
            }
            j.at("spec_hash").get<std::string>();
        } catch (const nlohmann::json::exception& e) {
            throw RuntimeFailure(f.string() + ": damaged shard (" + e.what() + ")");
        }
        if (j.at("spec_hash").get<std::string>() != hash)
            throw RuntimeFailure(f.string() + ": from another map spec (hash " + j.at("spec_hash").get<std::string>() +
                                 ", the others " + hash + "); remove the stale shards");
        if (n != count)
            throw RuntimeFailure(f.string() + ": cut into " + std::to_string(n) + " shards, the others into " +
                                 std::to_string(count) + "; remove the stale shards");
        if (const auto [at, fresh] = shards.emplace(index, std::move(j)); !fresh)
            throw RuntimeFailure(f.string() + ": shard " + std::to_string(index) + " given twice (also in " +
                                 files_of_shard.at(index).string() + "); remove one");
        files_of_shard.emplace(index, f);
    }
    std::string missing;
    for (std::size_t i = 0; i < count; ++i)
        if (!shards.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (!missing.empty())
        throw RuntimeFailure(folder.string() + ": missing shard indices " + missing + " of " + std::to_string(count) +
                             " (re-run them with --shard I/" + std::to_string(count) + ")");

    MergedMap merged{load_map(map_file), {}};
    if (hash_text(merged.spec.hash) != hash)
        throw RuntimeFailure(map_file + " changed since the shards were written (hash " + hash_text(merged.spec.hash) +
                             ", the shards " + hash + "); re-run the shards");
    for (auto& [index, j] : shards) {
        const ShardRange expect = shard_range(merged.spec.run_count(), index, count);
        bool right_runs = false;
        try {
            right_runs = j.at("first_run").get<std::size_t>() == expect.first &&
                         j.at("end_run").get<std::size_t>() == expect.end && j.at("runs").size() == expect.end - expect.first;
            if (right_runs)
                for (const auto& r : j.at("runs")) merged.runs.push_back(outcome_from_json(r));
        } catch (const std::exception& e) {
            throw RuntimeFailure(shard_file(dir, expect).string() + ": damaged shard (" + e.what() + ")");
        }
        if (!right_runs)
            throw RuntimeFailure(shard_file(dir, expect).string() + ": holds the wrong runs for shard " +
                                 std::to_string(index) + "/" + std::to_string(count));
        for (std::size_t job = expect.first; job < expect.end; ++job)
            check_samples(merged.spec, job, merged.runs[job], shard_file(dir, expect));
    }
    return merged;
}

}  // namespace stickslip::map
