// stickslip map MAP.json --out DIR [--jobs N] [--shard I/N | --shard slurm] [--slurm-script [--dry-run]] [--strict] [--progress]
//               [--check-convergence]
// stickslip map merge DIR [--strict] [--check-convergence]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/draw_module.hpp"
#include "cli/view_args.hpp"
#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "base/interrupt.hpp"
#include "base/names.hpp"
#include "base/warnings.hpp"
#include "io/metrics_table.hpp"
#include "io/results.hpp"
#include "map/map_files.hpp"
#include "sim/convergence.hpp"

namespace stickslip::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kMaxShards = 100000;

struct MapArgs {
    std::vector<std::string> args;  // MAP.json, or: merge DIR
    std::string out;
    int threads = 0;
    std::string shard;
    bool slurm_script = false;
    bool strict = false;  // --strict: exit 1 when a run failed (the files are written all the same)
    bool check_convergence = false;  // the design cell of each controller again at half the step
    bool dry_run = false;   // --slurm-script --dry-run: the shard plan, no script
    bool progress = false;  // --progress: the progress line also where stderr is not a terminal
    std::string gl;  // --gl: map.png's GL back end
    int shards = 16;
    int throttle = 0;                     // 0: no limit
    const CLI::Option* shards_flag = nullptr;    // to tell "given" from the default
    const CLI::Option* throttle_flag = nullptr;
};

int parse_count(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || v < 0 || v > kMaxShards) throw InputError(what + ": '" + text + "' is not a whole number");
    return static_cast<int>(v);
}

/// "--shard I/N" or "--shard slurm" (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT).
map::ShardRange parse_shard(const std::string& text, std::size_t runs) {
    int index = 0, count = 0;
    if (text == "slurm") {
        const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
        const char* n = std::getenv("SLURM_ARRAY_TASK_COUNT");
        const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
        if (!id || !n)
            throw InputError("--shard slurm: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set "
                             "(run it inside a Slurm array job, or give --shard I/N)");
        index = parse_count(id, "SLURM_ARRAY_TASK_ID") - (min ? parse_count(min, "SLURM_ARRAY_TASK_MIN") : 0);
        count = parse_count(n, "SLURM_ARRAY_TASK_COUNT");
    } else {
        const auto slash = text.find('/');
        if (slash == std::string::npos)
            throw InputError("--shard " + text + ": expected I/N (shard I of N, 0 <= I < N) or 'slurm'");
        index = parse_count(text.substr(0, slash), "--shard " + text);
        count = parse_count(text.substr(slash + 1), "--shard " + text);
    }
    if (count < 1 || index < 0 || index >= count)
        throw InputError("--shard " + text + ": shard " + std::to_string(index) + " of " + std::to_string(count) +
                         " does not exist (expected 0 <= I < N)");
    return map::shard_range(runs, static_cast<std::size_t>(index), static_cast<std::size_t>(count));
}

void check_out_dir(const std::string& out) {
    std::error_code ec;
    if (fs::exists(out, ec) && !fs::is_directory(out, ec))
        throw InputError("--out " + out + ": exists and is not a folder");
}

/// "2 min 05 s", "41 s": a time left as a person reads it.
std::string duration_words(double s) {
    char b[32];
    if (s >= 3600) std::snprintf(b, sizeof b, "%.0f h %02.0f min", std::floor(s / 3600), std::floor(std::fmod(s, 3600) / 60));
    else if (s >= 60) std::snprintf(b, sizeof b, "%.0f min %02.0f s", std::floor(s / 60), std::floor(std::fmod(s, 60)));
    else std::snprintf(b, sizeof b, "%.0f s", s);
    return b;
}

/// The progress line on stderr: runs done (an uncertain plant's samples count as runs), runs
/// per second and the time left. Where stderr is a terminal it redraws one line 5 times a
/// second and clears it at the end; with --progress elsewhere (a Slurm task's log) it writes
/// a line every 10 s and one at the end; else nothing, so no file gets it unasked.
run::Options run_options(const MapArgs& a, const map::MapSpec& spec, std::size_t jobs) {
    run::Options o;
    o.threads = a.threads;
    o.cancel = &interrupt_flag();
    const bool terminal = stderr_is_terminal();
    if (!terminal && !a.progress) return o;
    const std::size_t per_job = 1 + (spec.uncertainty ? static_cast<std::size_t>(spec.uncertainty->samples) : 0);
    const auto start = Clock::now();
    auto last = std::make_shared<Clock::time_point>(start);
    const auto every = terminal ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
    o.progress = [name = spec.name, start, last, jobs, per_job, terminal, every](std::size_t done, std::size_t) {
        const auto now = Clock::now();
        if (done != jobs && now - *last < every) return;
        *last = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const std::size_t runs = done * per_job, total = jobs * per_job;
        const double rate = elapsed > 0 ? runs / elapsed : 0.0;
        if (terminal && done == jobs) {
            std::fputs("\r\033[K", stderr);
        } else if (done == jobs) {
            std::fprintf(stderr, "map %s: %zu runs in %s (%.0f runs/s)\n", name.c_str(), total, duration_words(elapsed).c_str(),
                         rate);
        } else {
            std::fprintf(stderr, "%smap %s: %zu/%zu runs (%.0f %%), %.0f runs/s, %s left%s", terminal ? "\r\033[K" : "",
                         name.c_str(), runs, total, 100.0 * done / jobs, rate,
                         duration_words(rate > 0 ? (total - runs) / rate : 0.0).c_str(), terminal ? "" : "\n");
        }
        std::fflush(stderr);
    };
    return o;
}

/// Page text for a terminal: "ω_{ref}" (a subscript on the page) as "ω_ref".
std::string terminal_text(std::string s) {
    for (std::size_t at = s.find("_{"); at != std::string::npos; at = s.find("_{", at)) {
        const std::size_t end = s.find('}', at);
        if (end == std::string::npos) break;
        s.erase(end, 1);
        s.erase(at + 1, 1);
    }
    return s;
}

void print_envelopes(const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs) {
    std::printf("%s (%zu cells x %zu controllers)\n", terminal_text(spec.title).c_str(), spec.cell_count(),
                spec.controllers.size());
    for (std::size_t c = 0; c < spec.controllers.size(); ++c)
        std::printf("  %-11s %s\n", controller_name(spec.controllers[c].kind),
                    terminal_text(render_module().envelope_summary(spec, map::envelope(spec, runs, c))).c_str());
}

/// Each controller's design cell (the envelope's) again at half the step: a line each, on
/// stdout when the two agree, a warning when not (docs/model.md §8).
void report_convergence(const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs) {
    const std::size_t n_c = spec.controllers.size();
    const auto verdicts = run::map_jobs<ConvergenceVerdict>(n_c, [&](std::size_t c) {
        const std::vector<int> d = map::envelope(spec, runs, c).design;
        const std::size_t cell = spec.axes.size() == 1 ? static_cast<std::size_t>(d[0])
                                                       : static_cast<std::size_t>(d[0]) * spec.axes[1].values.size() + d[1];
        std::string who = std::string(controller_name(spec.controllers[c].kind)) + " at the design cell (";
        const std::vector<double> at = spec.cell_values(cell);
        for (std::size_t a = 0; a < spec.axes.size(); ++a)
            who += (a ? ", " : "") + spec.axes[a].key + " = " + shortest_number(at[a]);
        who += ")";
        const map::RunOutcome& r = runs[cell * n_c + c];
        if (!r.metrics) return convergence_verdict(who, nullptr, "its run at the map's step did not finish: " + r.error);
        return check_and_judge(who, spec.cells[cell], map::scale_gains(spec.controllers[c], spec.gain_scale(cell)),
                               *r.metrics);
    });
    std::fflush(stdout);
    for (const ConvergenceVerdict& v : verdicts) {
        if (v.converged) std::printf("%s\n", v.text.c_str());
        else warn(v.text);
    }
    std::fflush(stdout);
}

/// Names the failed runs on stderr. Their cells are written like any other; the command exits
/// 0 (1 with --strict, once everything is written).
int finish(const MapArgs& a, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs, std::size_t first) {
    std::fflush(stdout);  // after the envelope lines
    // A controller whose torque never moves the bit in any cell: a unit slip, said once.
    const std::size_t n_c = spec.controllers.size();
    for (std::size_t c = 0; c < n_c; ++c) {
        std::size_t ran = 0, low = 0;
        for (std::size_t i = 0; i < runs.size(); ++i)
            if ((first + i) % n_c == c && runs[i].metrics) {
                ++ran;
                low += torque_too_low(spec.cells[(first + i) / n_c], *runs[i].metrics);
            }
        if (ran > 0 && low == ran)
            warn("map " + spec.name + ": " + controller_name(spec.controllers[c].kind) + ": in every run the top-drive "
                 "torque stayed under half the torque that frees a stuck bit (mu_sb W_ob R_b): the bit cannot turn. A law "
                 "returning kN m where N m is meant gives a thousandth of the torque");
    }
    const std::string report = map::failed_runs_report("stickslip: warning: map " + spec.name, spec, runs, first);
    if (report.empty()) return 0;
    std::fputs(report.c_str(), stderr);
    if (!a.strict) return 0;
    std::fprintf(stderr, "stickslip: failed: map %s: runs failed (--strict); the files are written\n", spec.name.c_str());
    return kExitFailure;
}

/// map.png, map.json and map.csv in DIR (each written atomically).
void write_outputs(const fs::path& dir, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw RuntimeFailure("cannot create " + dir.string() + ": " + ec.message());
    // All three under temporary names first, renamed together: never a partial set.
    const fs::path names[] = {dir / "map.png", dir / "map.json", dir / "map.csv"};
    std::vector<fs::path> temps;
    struct Cleanup {
        std::vector<fs::path>& files;
        ~Cleanup() {
            std::error_code ignored;
            for (const auto& f : files) fs::remove(f, ignored);
        }
    } cleanup{temps};
    for (const auto& n : names) temps.push_back(temporary_sibling(n));
    render_module().write_map_png(temps[0], spec, runs);  // the renderer is loaded only now
    // After the picture: the GL renderer's memory and the JSON's are never held at once.
    write_file_atomically(temps[1], dump_json(map::map_json(spec, runs)));
    write_file_atomically(temps[2], map::map_csv(spec, runs));
    if (interrupt_flag().load()) throw run::Cancelled();
    for (std::size_t i = 0; i < temps.size(); ++i) {
        fs::rename(temps[i], names[i], ec);
        if (ec) throw RuntimeFailure("cannot write " + names[i].string() + ": " + ec.message());
    }
    temps.clear();
}

int run_merge(const MapArgs& a) {
    if (a.args.size() != 2) throw InputError("map merge: expected one folder: stickslip map merge DIR");
    const fs::path dir = a.args[1];
    const map::MergedMap merged = map::merge_shards(dir);
    render_module().start_gl();  // map.png: a bad or missing GL back end fails before any file is written
    const PolledInterrupts polled;  // write_outputs polls the flag and removes its temporaries
    write_outputs(dir, merged.spec, merged.runs);  // Cancelled: main() exits 128 + signal
    print_envelopes(merged.spec, merged.runs);
    if (a.check_convergence) report_convergence(merged.spec, merged.runs);
    std::fprintf(stderr, "merged shards of %s into %s\n", merged.spec.name.c_str(), dir.string().c_str());
    return finish(a, merged.spec, merged.runs, 0);
}

/// A word for the shell: 'it''s' style single quotes.
std::string shell_quote(const std::string& word) {
    std::string q = "'";
    for (const char ch : word) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

/// "48 runs", or under an uncertain plant "4756 runs and their 998760 samples (1003516 runs)".
std::string runs_words(const map::MapSpec& spec) {
    const std::size_t jobs = spec.run_count();
    if (!spec.uncertainty) return std::to_string(jobs) + " runs";
    const std::size_t samples = jobs * static_cast<std::size_t>(spec.uncertainty->samples);
    return std::to_string(jobs) + " runs and their " + std::to_string(samples) + " samples (" + std::to_string(jobs + samples) +
           " runs)";
}

void print_slurm_script(const MapArgs& a, const map::MapSpec& spec) {
    const int shards = a.shards;
    if (shards < 1 || shards > kMaxShards) throw InputError("--shards: expected 1 to " + std::to_string(kMaxShards));
    if (a.throttle < 0) throw InputError("--throttle: expected 0 (no limit) or more");
    const std::string map_file = fs::absolute(spec.file).lexically_normal().string();
    const std::string out = fs::absolute(a.out).lexically_normal().string();
    // Slurm opens each task's --output file in DIR before the script's own mkdir runs: a
    // missing DIR would fail every task, so it is made now.
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw RuntimeFailure("cannot create " + out + ": " + ec.message());
    const std::string exe = fs::canonical("/proc/self/exe").string();
    std::printf("#!/bin/bash\n"
                "# Slurm array job for the stick-slip map %s: %s in %d shards.\n"
                "# Submit:  sbatch THIS_FILE\n"
                "# Then:    %s map merge %s   (after every task ended; or submit it with\n"
                "#          sbatch --dependency=afterok:JOBID --wrap '%s map merge %s')\n"
                "# Re-run some shards (e.g. 3 and 7): sbatch --array=3,7 THIS_FILE\n"
                "#SBATCH --job-name=stickslip-map-%s\n"
                "#SBATCH --array=0-%d%s\n"
                "#SBATCH --cpus-per-task=2\n"
                "#SBATCH --output=%s/slurm-%%A_%%a.out\n"
                "set -euo pipefail\n"
                "mkdir -p -- %s\n"
                // The shard count is written in, not read from SLURM_ARRAY_TASK_COUNT: a re-run of some
                // tasks (--array=3,7) is a smaller array but must cut the map the same way.
                "exec %s map %s --out %s --shard \"${SLURM_ARRAY_TASK_ID}/%d\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n",
                spec.name.c_str(), runs_words(spec).c_str(), shards, exe.c_str(), out.c_str(), exe.c_str(), out.c_str(),
                spec.name.c_str(), shards - 1, a.throttle > 0 ? ("%" + std::to_string(a.throttle)).c_str() : "",
                out.c_str(), shell_quote(out).c_str(), shell_quote(exe).c_str(), shell_quote(map_file).c_str(),
                shell_quote(out).c_str(), shards);
}

/// --slurm-script --dry-run: the shard plan the script would run, nothing made or written.
/// Under an uncertain plant a job's runs are its nominal run and its samples.
void print_shard_plan(const MapArgs& a, const map::MapSpec& spec) {
    if (a.shards < 1 || a.shards > kMaxShards) throw InputError("--shards: expected 1 to " + std::to_string(kMaxShards));
    const std::size_t jobs = spec.run_count(), n_c = spec.controllers.size();
    const std::size_t per_job = 1 + (spec.uncertainty ? static_cast<std::size_t>(spec.uncertainty->samples) : 0);
    std::printf("map %s: %zu jobs (%zu cells x %zu controllers), %zu runs each (the nominal run%s): %zu runs in %d shards\n",
                spec.name.c_str(), jobs, spec.cell_count(), n_c, per_job, per_job > 1 ? " and its samples" : "",
                jobs * per_job, a.shards);
    std::printf("%-7s %-15s %-15s %s\n", "shard", "jobs", "cells", "runs");
    for (int i = 0; i < a.shards; ++i) {
        const map::ShardRange r = map::shard_range(jobs, static_cast<std::size_t>(i), static_cast<std::size_t>(a.shards));
        char job_range[40] = "-", cell_range[40] = "-";
        if (r.end > r.first) {
            std::snprintf(job_range, sizeof job_range, "%zu-%zu", r.first, r.end - 1);
            std::snprintf(cell_range, sizeof cell_range, "%zu-%zu", r.first / n_c, (r.end - 1) / n_c);
        }
        std::printf("%-7d %-15s %-15s %zu\n", i, job_range, cell_range, (r.end - r.first) * per_job);
    }
}

int run_map_command(const MapArgs& a) {
    use_gl_flag(a.gl);  // map.png's back end, for the map or its merge
    if (!a.args.empty() && a.args[0] == "merge") return run_merge(a);
    if (a.args.size() != 1) throw InputError("map: expected one map file (or: stickslip map merge DIR)");
    if (a.out.empty()) throw InputError("map: --out DIR is required");
    if (a.threads < 0 || a.threads > 256) throw InputError("--jobs " + std::to_string(a.threads) + ": expected 0 (all cores) to 256");
    const PolledInterrupts polled;  // the runner polls the flag; main() maps Cancelled to 128 + signal
    const map::MapSpec spec = map::load_map(a.args[0]);
    check_out_dir(a.out);
    if (a.check_convergence && (!a.shard.empty() || a.slurm_script))
        throw InputError("--check-convergence goes with the whole map or its merge (map merge DIR --check-convergence), "
                         "not with --shard or --slurm-script");
    if (!a.slurm_script && (a.shards_flag->count() > 0 || a.throttle_flag->count() > 0))
        throw InputError("--shards and --throttle go with --slurm-script (the array script); a single shard is --shard I/N");
    if (a.dry_run && !a.slurm_script) throw InputError("--dry-run goes with --slurm-script (it prints the script's shard plan)");
    if (a.slurm_script && a.dry_run) {
        print_shard_plan(a, spec);
        return 0;
    }
    if (a.slurm_script) {
        print_slurm_script(a, spec);
        return 0;
    }
    const map::ShardRange range = a.shard.empty() ? map::ShardRange{0, 1, 0, spec.run_count()}
                                                  : parse_shard(a.shard, spec.run_count());
    if (a.shard.empty()) {
        // map.png needs the renderer and its GL back end: fail now, not after the runs.
        find_draw_module(kRenderModuleFile);
        render_module().start_gl();
    }
    const std::vector<map::RunOutcome> runs =
        map::run_map(spec, range.first, range.end, run_options(a, spec, range.end - range.first));
    if (!a.shard.empty()) {
        map::write_shard(a.out, spec, range, runs);
        std::fprintf(stderr, "shard %zu/%zu of %s: runs %zu-%zu written to %s\n", range.index, range.count,
                     spec.name.c_str(), range.first, range.end, map::shard_file(a.out, range).string().c_str());
        return finish(a, spec, runs, range.first);
    }
    write_outputs(a.out, spec, runs);  // Cancelled: main() exits 128 + signal
    print_envelopes(spec, runs);
    if (a.check_convergence) report_convergence(spec, runs);
    return finish(a, spec, runs, 0);
}

}  // namespace

void add_map_command(CLI::App& app, std::function<int()>& action) {
    auto a = std::make_shared<MapArgs>();
    CLI::App* cmd = app.add_subcommand(
        "map", "Stick-slip map: every controller over a grid of operating points or gain scales (docs/model.md §7)");
    cmd->footer(
        "Writes DIR/map.json (spec, grid, every run's metrics, envelope figures), DIR/map.csv (one row per "
        "controller and cell) and DIR/map.png (1920x1080).\n"
        "Cluster: --shard I/N (or --shard slurm in a Slurm array job) computes one share into DIR/shards/; "
        "'stickslip map merge DIR' joins the shards into the same files, byte for byte; --slurm-script prints "
        "an sbatch array script.\n"
        "A run whose controller fails (a plugin's step returning non-zero or crashing, a non-finite torque, a "
        "Python law raising) fails its cell alone: the cell is recorded with the time and message, drawn violet, "
        "counted, and named on stderr; the map goes on and exits 0 (1 with --strict).");
    cmd->add_option("args", a->args, "MAP.json, or: merge DIR")->required();
    cmd->add_option("--out", a->out, "Output folder (created if missing)");
    cmd->add_option("--jobs,--threads", a->threads,
                    "Worker threads (default 0: all cores); results do not depend on it (--threads: the same, its former name)");
    cmd->add_option("--shard", a->shard, "Compute only shard I of N (I/N, 0-based), or 'slurm' for the array task");
    cmd->add_flag("--slurm-script", a->slurm_script, "Print an sbatch array script for this map and exit");
    cmd->add_flag("--check-convergence", a->check_convergence,
                  "Run each controller's design cell again at half the step and say whether the metrics agree "
                  "(docs/model.md §8)");
    cmd->add_flag("--progress", a->progress,
                  "The progress line (runs done, runs per second, time left) also where stderr is not a terminal: a line "
                  "every 10 s and one at the end (a terminal always gets it, redrawn in place)");
    cmd->add_flag("--strict", a->strict,
                  "Exit 1 when a run failed (after writing every file; without it: 0, the failed runs named on stderr)");
    cmd->add_flag("--dry-run", a->dry_run,
                  "With --slurm-script: print the shard plan (each shard's jobs, cells and runs) instead of the script; "
                  "nothing is made");
    add_gl_option(*cmd, a->gl);
    a->shards_flag = cmd->add_option("--shards", a->shards, "With --slurm-script: the array size (default 16)");
    a->throttle_flag = cmd->add_option("--throttle", a->throttle, "With --slurm-script: at most this many tasks at once (sbatch %)");
    cmd->callback([a, &action] { action = [a] { return run_map_command(*a); }; });
}

}  // namespace stickslip::cli
