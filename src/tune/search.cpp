#include "tune/search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "sim/controller_registry.hpp"

namespace stickslip::tune {
namespace {

constexpr std::array<unsigned, 8> kPrimes = {2, 3, 5, 7, 11, 13, 17, 19};

/// Exact powers of ten 10^0 .. 10^22 (all representable).
double exact_pow10(int e) {
    double p = 1.0;
    for (int i = 0; i < e; ++i) p *= 10.0;
    return p;
}

struct Point {
    std::vector<double> values;  ///< snapped gains
    std::vector<double> logs;    ///< log10 of the snapped gains
};

class Searcher {
public:
    Searcher(const ControllerSpec& base, const std::vector<Scenario>& scenarios, const SearchOptions& o)
        : base_(base), kind_(base.kind), scenarios_(scenarios), o_(o), space_(search_space(base)) {
        for (const auto& p : space_) {
            lo_.push_back(std::log10(p.low));
            hi_.push_back(std::log10(p.high));
        }
    }

    Point point_at(std::vector<double> logs) const {
        Point p;
        for (std::size_t i = 0; i < logs.size(); ++i) {
            const double x = std::clamp(logs[i], lo_[i], hi_[i]);
            const double v = std::clamp(snap3(std::pow(10.0, x)), space_[i].low, space_[i].high);
            p.values.push_back(v);
            p.logs.push_back(std::log10(v));
        }
        return p;
    }

    /// Scores the points not seen before (at most `allowance` of them, in order); returns
    /// the index into evals_ of each point, or -1 for one left out by the allowance.
    std::vector<long> score(const std::vector<Point>& points, int allowance, const char* phase) {
        std::vector<long> index(points.size(), -1);
        std::vector<ControllerSpec> fresh;
        std::vector<std::size_t> fresh_of;
        std::map<std::vector<double>, std::size_t> pending;
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (auto it = seen_.find(points[i].values); it != seen_.end()) {
                index[i] = static_cast<long>(it->second);
                continue;
            }
            if (pending.count(points[i].values)) continue;
            if (static_cast<int>(fresh.size()) >= allowance) continue;
            pending[points[i].values] = fresh.size();
            fresh.push_back(make_spec(base_, points[i].values));
            fresh_of.push_back(i);
        }
        auto results = evaluate_all(fresh, scenarios_, o_.threads, o_.weights, o_.robust);
        for (std::size_t j = 0; j < results.size(); ++j) {
            const std::size_t at = evals_.size();
            seen_[points[fresh_of[j]].values] = at;
            evals_.push_back({points[fresh_of[j]], std::move(results[j])});
            if (best_ < 0 || evals_[at].second.objective() < evals_[static_cast<std::size_t>(best_)].second.objective())
                best_ = static_cast<long>(at);
        }
        for (std::size_t i = 0; i < points.size(); ++i)
            if (index[i] < 0)
                if (auto it = seen_.find(points[i].values); it != seen_.end()) index[i] = static_cast<long>(it->second);
        if (o_.progress && !fresh.empty())
            o_.progress({kind_, static_cast<int>(evals_.size()), o_.budget, evals_[static_cast<std::size_t>(best_)].second.objective(), phase});
        return index;
    }

    SearchResult run() {
        const std::size_t d = space_.size();
        const int budget = std::max(o_.budget, 1);
        const int global = std::clamp(static_cast<int>(std::lround(budget * o_.global_share)), 1, budget);

        // 1. Halton points over the log box, in batches so progress can be shown.
        std::vector<Point> halton;
        for (int i = 1; static_cast<int>(halton.size()) < global; ++i) {
            std::vector<double> logs(d);
            for (std::size_t k = 0; k < d; ++k)
                logs[k] = lo_[k] + radical_inverse(static_cast<unsigned long>(i), kPrimes[k]) * (hi_[k] - lo_[k]);
            halton.push_back(point_at(logs));
        }
        constexpr std::size_t kBatch = 64;
        for (std::size_t b = 0; b < halton.size(); b += kBatch) {
            const std::vector<Point> chunk(halton.begin() + static_cast<long>(b),
                                           halton.begin() + static_cast<long>(std::min(halton.size(), b + kBatch)));
            score(chunk, global - static_cast<int>(evals_.size()), "global");
        }
        const int global_done = static_cast<int>(evals_.size());

        // 2. Starts: best global points, each at least min_separation from those picked.
        std::vector<std::size_t> order(evals_.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return evals_[a].second.objective() < evals_[b].second.objective();
        });
        std::vector<std::size_t> starts;
        for (std::size_t i : order) {
            if (static_cast<int>(starts.size()) >= o_.starts) break;
            bool far = true;
            for (std::size_t s : starts) {
                double dist = 0.0;
                for (std::size_t k = 0; k < d; ++k)
                    dist = std::max(dist, std::abs(evals_[i].first.logs[k] - evals_[s].first.logs[k]) / (hi_[k] - lo_[k]));
                far = far && dist >= o_.min_separation;
            }
            if (far) starts.push_back(i);
        }

        // 3. Compass search from each start; unused allowance passes to the next start.
        int left = budget - global_done;
        for (std::size_t n = 0; n < starts.size(); ++n) {
            const int share = left / static_cast<int>(starts.size() - n);
            left -= share;
            left += refine(starts[n], share);
        }

        SearchResult r;
        r.kind = kind_;
        r.space = space_;
        r.best_values = evals_[static_cast<std::size_t>(best_)].first.values;
        r.best = evals_[static_cast<std::size_t>(best_)].second;
        r.evaluations = static_cast<int>(evals_.size());
        r.global_evaluations = global_done;
        r.local_evaluations = r.evaluations - global_done;
        r.global_suppressed.assign(scenarios_.size(), 0);
        for (int i = 0; i < global_done; ++i) {
            bool all = true;
            const auto& parts = evals_[static_cast<std::size_t>(i)].second.scenarios;
            for (std::size_t k = 0; k < parts.size(); ++k) {
                const bool ok = parts[k].metrics && parts[k].metrics->suppressed;
                r.global_suppressed[k] += ok ? 1 : 0;
                all = all && ok;
            }
            r.global_suppressed_all += all ? 1 : 0;
        }
        return r;
    }

private:
    /// Compass search from evals_[start] with at most `allowance` new evaluations; returns
    /// the allowance it did not use.
    int refine(std::size_t start, int allowance) {
        const std::size_t d = space_.size();
        std::size_t at = start;
        std::vector<double> step(d);
        for (std::size_t k = 0; k < d; ++k) step[k] = o_.initial_step * (hi_[k] - lo_[k]);
        while (allowance > 0) {
            if (*std::max_element(step.begin(), step.end()) < o_.min_step_decades) break;
            std::vector<Point> poll;
            for (std::size_t k = 0; k < d; ++k) {
                if (step[k] < o_.min_step_decades) continue;
                for (const double sign : {+1.0, -1.0}) {
                    std::vector<double> logs = evals_[at].first.logs;
                    logs[k] += sign * step[k];
                    Point p = point_at(logs);
                    if (p.values != evals_[at].first.values) poll.push_back(std::move(p));
                }
            }
            const int before = static_cast<int>(evals_.size());
            const auto index = score(poll, allowance, "local");
            allowance -= static_cast<int>(evals_.size()) - before;
            std::size_t next = at;
            for (const long i : index)
                if (i >= 0 && evals_[static_cast<std::size_t>(i)].second.objective() < evals_[next].second.objective())
                    next = static_cast<std::size_t>(i);
            if (next != at) {
                at = next;
            } else {
                bool complete = true;  // halve only after a full poll, not one cut by the budget
                for (const long i : index) complete = complete && i >= 0;
                if (!complete) break;
                for (double& s : step) s *= 0.5;
            }
        }
        return allowance;
    }

    ControllerSpec base_;
    ControllerKind kind_;
    const std::vector<Scenario>& scenarios_;
    SearchOptions o_;
    std::vector<Parameter> space_;
    std::vector<double> lo_, hi_;
    std::vector<std::pair<Point, Evaluation>> evals_;
    std::map<std::vector<double>, std::size_t> seen_;
    long best_ = -1;
};

}  // namespace

// The boxes are the registry entries' tune ranges (src/sim/controllers/); a user controller's
// gain without a box of its own is searched a decade either side of its value when that is > 0.
std::vector<Parameter> search_space(const ControllerSpec& base) {
    std::vector<Parameter> space;
    const ControllerEntry& e = controller_entry(base.kind);
    for (std::size_t i = 0; i < e.gains.size(); ++i) {
        const GainSpec& g = e.gains[i];
        if (g.tune)
            space.push_back({g.name, g.tune->low, g.tune->high, g.unit});
        else if (is_user_controller(base.kind) && i < base.gains.size() && base.gains[i] > 0.0)
            space.push_back({g.name, base.gains[i] / 10.0, base.gains[i] * 10.0, g.unit});
    }
    if (space.empty()) throw std::invalid_argument(std::string(controller_name(base.kind)) + " has no gains to search");
    return space;
}

std::vector<Parameter> search_space(ControllerKind kind) { return search_space(default_spec(kind)); }

ControllerSpec make_spec(const ControllerSpec& base, const std::vector<double>& values) {
    const auto space = search_space(base);
    if (values.size() != space.size()) throw std::invalid_argument("make_spec: wrong number of gains");
    ControllerSpec spec = base;
    for (std::size_t i = 0; i < space.size(); ++i) spec.set_gain(space[i].name, values[i]);
    return spec;
}

ControllerSpec make_spec(ControllerKind kind, const std::vector<double>& values) {
    return make_spec(default_spec(kind), values);
}

std::vector<double> spec_values(const ControllerSpec& spec) {
    std::vector<double> v;
    for (const Parameter& p : search_space(spec)) v.push_back(spec.gain(p.name));
    return v;
}

double snap3(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument("snap3: needs a positive finite number");
    // Find e with 100 <= v * 10^e < 1000 using exact powers of ten; then round the mantissa.
    int e = 0;
    double scaled = v;
    while (scaled < 99.95 && e < 22) scaled = v * exact_pow10(++e);
    while (scaled >= 999.5 && e > -22) {
        --e;
        scaled = e >= 0 ? v * exact_pow10(e) : v / exact_pow10(-e);
    }
    const double mantissa = std::round(scaled);
    return e >= 0 ? mantissa / exact_pow10(e) : mantissa * exact_pow10(-e);
}

double radical_inverse(unsigned long index, unsigned base) {
    double result = 0.0, scale = 1.0 / base;
    while (index > 0) {
        result += static_cast<double>(index % base) * scale;
        index /= base;
        scale /= base;
    }
    return result;
}

SearchResult search_gains(const ControllerSpec& base, const std::vector<Scenario>& scenarios,
                          const SearchOptions& options) {
    if (scenarios.empty()) throw std::invalid_argument("search_gains: no scenarios");
    for (const auto& s : scenarios)
        if (s.drive.open_loop) throw std::invalid_argument("search_gains: scenario '" + s.name + "' is open loop");
    Searcher searcher(base, scenarios, options);
    return searcher.run();
}

SearchResult search_gains(ControllerKind kind, const std::vector<Scenario>& scenarios, const SearchOptions& options) {
    return search_gains(default_spec(kind), scenarios, options);
}

}  // namespace stickslip::tune
