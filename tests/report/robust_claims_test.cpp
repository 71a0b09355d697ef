// The claims page's robust envelope claims (docs/report.md, docs/maps.md) on a small report with
// uncertain envelope maps: the robust verdicts against the maps' robust envelopes, the ranking's
// share per cell against every sample simulated again on its own, the page drawn cleanly, and a
// bad uncertain map refused with exit code 2 and its JSON path.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "paper/claims_dump.hpp"
#include "render/canvas.hpp"
#include "report/claim_words.hpp"
#include "report/data_files.hpp"
#include "report/page_check.hpp"
#include "report/pages.hpp"
#include "report/report_spec.hpp"
#include "report/runs.hpp"
#include "report_test_util.hpp"

namespace stickslip::report {
namespace {

namespace fs = std::filesystem;
using K = ControllerKind;

struct Robust {
    ReportSpec spec;
    std::vector<ScenarioRuns> runs;
    std::vector<MapRuns> maps;
    ReportContext ctx;
};

const Robust& robust_report() {
    static const Robust* r = [] {
        auto* x = new Robust;
        x->spec = load_report(test::fixtures() / "robust" / "report.json");
        x->runs = simulate_report(x->spec);
        x->maps = run_report_maps(x->spec, {.threads = 0, .cancel = nullptr, .progress = {}});
        x->ctx = ReportContext{&x->spec, &x->runs, {}, &x->maps};
        x->ctx.envelopes = envelope_inputs(x->maps);
        x->ctx.claims = compute_claims(x->runs, x->ctx.envelopes);
        return x;
    }();
    return *r;
}

const ClaimResult& find(const std::vector<ClaimResult>& claims, const std::string& id, const std::string& protocol, bool robust) {
    for (const ClaimResult& c : claims)
        if (c.id == id && c.protocol == protocol && c.robust == robust) return c;
    throw std::runtime_error("no claim " + id + " " + protocol);
}

// One test per costly fixture use (ctest runs each test in its own process): the verdicts, the
// too-few-samples map, the sample verdicts kept and the claims in metrics.json.
TEST(RobustReport, VerdictsAreTheClaimsOnTheRobustEnvelopes) {
    const Robust& r = robust_report();
    ASSERT_EQ(r.maps.size(), 2u);
    for (const MapRuns& m : r.maps) {
        EXPECT_TRUE(m.entry->spec.keep_sample_verdicts);
        for (const map::RunOutcome& o : m.runs)
            EXPECT_EQ(o.ensemble->sample_verdicts.size(), static_cast<std::size_t>(m.entry->spec.uncertainty->samples));
    }
    // `stickslip map` keeps the counts alone.
    EXPECT_FALSE(map::load_map(test::fixtures() / "robust" / "envelope-joint.json").keep_sample_verdicts);

    // The robust claims read the maps' own robust envelopes (map::envelope's robust_reach, the
    // figures map.json writes): evaluated again here from them, the verdicts agree.
    ASSERT_EQ(r.ctx.claims.size(), 12u) << paper::claims_dump(r.ctx.claims);  // 8 nominal, then 4 robust
    for (std::size_t i = 0; i < 8; ++i) EXPECT_FALSE(r.ctx.claims[i].robust);
    const MapRuns& joint = r.maps[0];
    const map::MapSpec& spec = joint.entry->spec;
    paper::EnvelopeInputs in;
    in.protocol = "joint";
    in.omega_ref_step_rad_s = 1.0;  // 9 to 11 in 3 points
    in.W_ob_step_N = 15000.0;       // 210 to 240 kN in 3
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
        const map::Envelope e = map::envelope(spec, joint.runs, c);
        in.controllers[spec.controllers[c].kind] = {e.robust_reach[0].low, e.robust_reach[1].high, 0.0};
    }
    const ClaimResult& c3 = find(r.ctx.claims, "C3e", "joint", true);
    const ClaimResult& c4 = find(r.ctx.claims, "C4e", "joint", true);
    EXPECT_EQ(c3.verdict, paper::evaluate_c3e(in).verdict) << paper::claims_dump({c3, paper::evaluate_c3e(in)});
    EXPECT_EQ(c4.verdict, paper::evaluate_c4e(in).verdict) << paper::claims_dump({c4, paper::evaluate_c4e(in)});
    ASSERT_EQ(c3.checks.size(), 1u);
    for (const paper::Measured& m : c3.checks[0].measured)
        EXPECT_EQ(m.value, in.controllers.at(*m.controller).reach_low_omega_ref) << controller_name(*m.controller);
    // The nominal twins stay the nominal map's.
    const ClaimResult& nominal = find(r.ctx.claims, "C3e", "joint", false);
    EXPECT_FALSE(nominal.ranking);
    std::printf("%s", paper::claims_dump({nominal, c3, find(r.ctx.claims, "C4e", "joint", false), c4}).c_str());

    // Eight samples are too few for a robust envelope.
    for (const char* id : {"C3e", "C4e"}) {
        const ClaimResult& c = find(r.ctx.claims, id, "design-point", true);
        EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
        EXPECT_NE(claim_reason(c).find("8 samples per cell: a robust envelope needs 35"), std::string::npos) << claim_reason(c);
        ASSERT_TRUE(c.ranking);  // the ranking's odds need no robust envelope
        EXPECT_EQ(c.ranking->cells.size(), 9u);
        EXPECT_EQ(c.ranking->samples, 8);
    }
    EXPECT_EQ(map::robust_min_samples(), 35);
}

// The rankings of C3e and C4e in each cell from scratch: every controller's sample s simulated
// on sample_scenario(spec, cell, s) -- one plant per (cell, s), whichever the controller. On the
// map of 8 samples (the ranking needs no robust envelope; 35 would cost four times as much).
TEST(RobustReport, RankingIsTheShareOfMatchedSamples) {
    const Robust& r = robust_report();
    const map::MapSpec& spec = r.maps[1].entry->spec;
    std::map<std::tuple<std::size_t, int, K>, std::optional<Vibration>> verdicts;
    for (std::size_t cell = 0; cell < spec.cell_count(); ++cell)
        for (int s = 0; s < spec.uncertainty->samples; ++s)
            for (const ControllerSpec& c : spec.controllers) {
                std::optional<Vibration> v;
                try {
                    v = vibration_of(simulate(map::sample_scenario(spec, cell, s), c, {.output_rate_hz = {}, .keep_trace = false}).metrics);
                } catch (const SimulationError&) {
                }
                verdicts[{cell, s, c.kind}] = v;
            }
    const auto out = [](const std::optional<Vibration>& v) { return v && *v != Vibration::StickSlip; };
    const auto in = [](const std::optional<Vibration>& v) { return v && *v == Vibration::StickSlip; };
    for (const char* id : {"C3e", "C4e"}) {
        const paper::RankingOdds& odds = *find(r.ctx.claims, id, "design-point", true).ranking;
        ASSERT_EQ(odds.cells.size(), spec.cell_count());
        int held = 0;
        for (std::size_t cell = 0; cell < spec.cell_count(); ++cell) {
            int samples = 0, holds = 0;
            for (int s = 0; s < spec.uncertainty->samples; ++s) {
                bool all = true, ranks = true;
                for (K k : odds.subjects) {
                    all = all && verdicts[{cell, s, k}].has_value();
                    ranks = ranks && out(verdicts[{cell, s, k}]);
                }
                for (K k : odds.others) {
                    all = all && verdicts[{cell, s, k}].has_value();
                    ranks = ranks && in(verdicts[{cell, s, k}]);
                }
                samples += all;
                holds += all && ranks;
            }
            EXPECT_EQ(odds.cells[cell].samples, samples) << id << " cell " << cell;
            EXPECT_EQ(odds.cells[cell].holds, holds) << id << " cell " << cell;
            held += holds;
        }
        std::printf("%s: ranking held in %d samples; %s\n", id, held, ranking_title(odds).c_str());
        EXPECT_GT(held, 0) << id << ": the fixture needs cells where the ranking holds in some samples";
    }
}

TEST(RobustReport, TheClaimsPageStatesThemCleanly) {
    const Robust& r = robust_report();
    EXPECT_NE(claims_summary(r.ctx.claims).find("; robust: "), std::string::npos) << claims_summary(r.ctx.claims);
    EXPECT_EQ(claims_summary(r.ctx.claims).find("of 12 claims"), std::string::npos);  // the robust ones counted apart
    const std::vector<PagePlan> pages = plan_pages(r.ctx);
    // The nominal claims' page, then the robust envelope claims' own page.
    std::vector<std::size_t> claim_pages;
    for (std::size_t i = 0; i < pages.size(); ++i)
        if (pages[i].kind == PageKind::Claims) claim_pages.push_back(i);
    ASSERT_EQ(claim_pages.size(), 2u);
    EXPECT_FALSE(pages[claim_pages[0]].robust);
    EXPECT_TRUE(pages[claim_pages[1]].robust);
    EXPECT_NE(pages[claim_pages[1]].file.find("-claims-robust.png"), std::string::npos) << pages[claim_pages[1]].file;
    for (const std::size_t claims : claim_pages) {
        for (const float width : {1920.0f, 960.0f}) {
            const bool robust_page = pages[claims].robust;
            render::Canvas canvas(width, width * 9 / 16);
            draw_page(canvas, r.ctx, pages, claims);
            const auto& texts = canvas.list().texts;
            int robust_heads = 0, ranking_lines = 0;
            for (std::size_t a = 0; a < texts.size(); ++a) {
                robust_heads += texts[a].text.find("Robust envelope") != std::string::npos;
                ranking_lines += texts[a].text.find("Ranking holds with P") != std::string::npos;
                EXPECT_TRUE(canvas.bounds().contains(texts[a].bounds)) << width << ": '" << texts[a].text << "' off the page";
                for (std::size_t b = a + 1; b < texts.size(); ++b)
                    EXPECT_FALSE(texts[a].bounds.inset(1).intersects(texts[b].bounds.inset(1)))
                        << width << ": '" << texts[a].text << "' overlaps '" << texts[b].text << "'";
            }
            if (width == 1920.0f)  // the pages' rules (docs/report.md), at the size pages are written
                for (const std::string& problem : page_layout_problems(canvas.list(), width, width * 9 / 16))
                    ADD_FAILURE() << pages[claims].file << ": " << problem;
            EXPECT_EQ(robust_heads, robust_page ? 4 : 0) << width;   // one per envelope card
            EXPECT_EQ(ranking_lines, robust_page ? 4 : 0) << width;  // each with its ranking odds
        }
    }
}

// A bad uncertainty in an envelope map: exit code 2, the report, the map and the JSON path
// named, nothing written.
TEST(RobustReport, ABadUncertainMapIsRefusedWithItsPath) {
    REQUIRE_CLI();
    const fs::path dir = test::scratch("robust-bad");
    const auto absolute = [](std::string text, const std::string& from, const fs::path& to) {
        for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to.string());
        return text;
    };
    const fs::path source = fs::path(STICKSLIP_SOURCE_DIR);
    for (const char* f : {"envelope-joint.json", "envelope-few.json"})
        test::write_text(dir / f, absolute(test::read_text(test::fixtures() / "robust" / f), "../../../../scenarios", source / "scenarios"));
    std::string map = test::read_text(dir / "envelope-joint.json");
    map.replace(map.find("\"samples\": 35"), 13, "\"samples\": 0");
    test::write_text(dir / "envelope-joint.json", map);
    test::write_text(dir / "report.json", absolute(test::read_text(test::fixtures() / "robust" / "report.json"), "../small",
                                                   test::fixtures() / "small"));
    const test::CliResult res = test::run_cli({"report", (dir / "report.json").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(res.exit_code, 2) << res.err;
    EXPECT_NE(res.err.find("report.json"), std::string::npos) << res.err;
    EXPECT_NE(res.err.find("$.maps[0]"), std::string::npos) << res.err;
    EXPECT_NE(res.err.find("envelope-joint.json"), std::string::npos) << res.err;
    EXPECT_NE(res.err.find("$.uncertainty.samples"), std::string::npos) << res.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace stickslip::report
