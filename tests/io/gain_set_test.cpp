// Gain-set files and the TF-SMC `form`: a scenario's "controllers" may name a gain-set file
// (relative to the scenario file); both are read strictly, errors name the file and JSON path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "base/input_error.hpp"
#include "io/results.hpp"
#include "io/scenario_json.hpp"

namespace stickslip {
namespace {

namespace fs = std::filesystem;

struct GainSetDir {
    fs::path path = fs::path(STICKSLIP_BINARY_DIR) / ("gain_set_test_" + std::to_string(::getpid()));
    GainSetDir() { fs::create_directories(path / "gains"); }
    ~GainSetDir() { fs::remove_all(path); }
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return path / name;
    }
};

const char* kGainSet = R"({
  "description": "test set",
  "tuned_on": ["nominal"],
  "budget": 10,
  "controllers": {
    "smc": {"lambda": 0.5, "epsilon": 1, "eta": 2},
    "tf-smc": {"form": "reaching", "lambda": 0.4, "epsilon": 0.5, "eta": 0.3, "boundary": 2},
    "pid": {"K_p": 100, "K_i": 200, "K_d": 3}
  }
})";

std::string scenario_naming(const std::string& controllers) {
    return R"({"name": "s", "drive": {"omega_ref": 9.32}, "controllers": )" + controllers + "}";
}

/// The message of the InputError `f` throws; fails the test if it throws nothing else.
template <class F>
std::string refusal_of(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
}

TEST(GainSet, LoadsInFileOrderWithForms) {
    GainSetDir dir;
    const auto specs = load_gain_set(dir.write("gains/set.json", kGainSet));
    ASSERT_EQ(specs.size(), 3u);
    EXPECT_EQ(specs[0].kind, ControllerKind::Smc);
    EXPECT_EQ(specs[0].gain("eta"), 2.0);
    EXPECT_EQ(specs[1].kind, ControllerKind::TfSmc);
    EXPECT_EQ(specs[1].choice("form"), "reaching");
    EXPECT_EQ(specs[1].gain("boundary"), 2.0);
    EXPECT_EQ(specs[2].kind, ControllerKind::Pid);
    EXPECT_EQ(specs[2].gain("N"), 20.0);
}

TEST(GainSet, AScenarioNamesItRelativeToItsOwnFile) {
    GainSetDir dir;
    dir.write("gains/set.json", kGainSet);
    const Scenario s = load_scenario(dir.write("s.json", scenario_naming(R"("gains/set.json")")));
    EXPECT_EQ(s.gain_set, "gains/set.json");
    ASSERT_EQ(s.controllers.size(), 3u);
    EXPECT_EQ(s.controllers[1].choice("form"), "reaching");
    // The same gains inline give the same specs.
    const Scenario inline_gains = parse_scenario(
        scenario_naming(R"({"smc": {"lambda": 0.5, "epsilon": 1, "eta": 2},
            "tf-smc": {"form": "reaching", "lambda": 0.4, "epsilon": 0.5, "eta": 0.3, "boundary": 2},
            "pid": {"K_p": 100, "K_i": 200, "K_d": 3}})"),
        "inline.json");
    EXPECT_TRUE(inline_gains.gain_set.empty());
    ASSERT_EQ(inline_gains.controllers.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_EQ(controller_gains_to_json(inline_gains.controllers[i]), controller_gains_to_json(s.controllers[i]));
}

TEST(GainSet, TheShippedScenariosShareTheJointSet) {
    const fs::path root = fs::path(STICKSLIP_SOURCE_DIR) / "scenarios";
    const auto joint = load_gain_set(root / "gains" / "joint.json");
    ASSERT_EQ(joint.size(), 4u);
    for (const char* name : {"nominal", "low-speed", "high-wob"}) {
        const Scenario s = load_scenario(root / (std::string(name) + ".json"));
        EXPECT_EQ(s.gain_set, "gains/joint.json") << name;
        ASSERT_EQ(s.controllers.size(), joint.size()) << name;
        for (std::size_t i = 0; i < joint.size(); ++i)
            EXPECT_EQ(controller_gains_to_json(s.controllers[i]), controller_gains_to_json(joint[i])) << name;
    }
    const auto design = load_gain_set(root / "gains" / "design-point.json");
    EXPECT_EQ(design.size(), 4u);
}

TEST(GainSet, ErrorsNameTheGainSetFileAndPath) {
    GainSetDir dir;
    const fs::path bad = dir.write("gains/bad.json", R"({"controllers": {"smc": {"lamda": 0.5, "epsilon": 1, "eta": 2}}})");
    std::string m = refusal_of([&] { load_gain_set(bad); });
    EXPECT_EQ(m.rfind(bad.string(), 0), 0u) << m;
    EXPECT_NE(m.find("$.controllers.smc.lamda"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'lambda'"), std::string::npos) << m;

    // Named from a scenario: the gain-set file and path first, then which scenario named it.
    const fs::path s = dir.write("s.json", scenario_naming(R"("gains/bad.json")"));
    m = refusal_of([&] { load_scenario(s); });
    EXPECT_EQ(m.rfind(bad.string(), 0), 0u) << m;
    EXPECT_NE(m.find(s.string() + ": $.controllers"), std::string::npos) << m;

    const fs::path missing = dir.write("m.json", scenario_naming(R"("gains/none.json")"));
    m = refusal_of([&] { load_scenario(missing); });
    EXPECT_EQ(m.rfind(missing.string() + ": $.controllers", 0), 0u) << m;
    EXPECT_NE(m.find("no such file"), std::string::npos) << m;

    m = refusal_of([&] { load_scenario(dir.write("e.json", scenario_naming(R"("")"))); });
    EXPECT_NE(m.find("$.controllers: the path is empty"), std::string::npos) << m;
    m = refusal_of([&] { load_scenario(dir.write("n.json", scenario_naming("3"))); });
    EXPECT_NE(m.find("$.controllers"), std::string::npos) << m;
}

TEST(GainSet, RefusesWhatIsNotAClosedLoopGainSet) {
    const auto refused = [](const std::string& text, const std::string& fragment) {
        const std::string m = refusal_of([&] { parse_gain_set(text, "g.json"); });
        EXPECT_EQ(m.rfind("g.json", 0), 0u) << m;
        EXPECT_NE(m.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << m;
    };
    refused(R"({})", "$.controllers");
    refused(R"({"controllers": {}})", "$.controllers: an empty object");
    refused(R"({"controllers": {"open-loop": {}}})", "$.controllers.open-loop");
    refused(R"({"controllers": {"pid": {"K_p": 1, "K_i": 1}}})", "$.controllers.pid.K_d");
    refused(R"({"controllers": {"pid": {"K_p": 1, "K_i": 1, "K_d": 0}}, "gains": 1})", "$.gains: unknown key");
    refused(R"({"controllers": {"pid": {"K_p": 1, "K_i": 1, "K_d": 0}}, "budget": 0})", "$.budget");
    refused(R"({"controllers": {"pid": {"K_p": 1, "K_i": 1, "K_d": 0}}, "tuned_on": [1]})", "$.tuned_on[0]");
}

TEST(TfSmcForm, DefaultsToPaperAndAcceptsReaching) {
    const auto specs = parse_gain_set(R"({"controllers": {
        "tf-smc": {"lambda": 1, "epsilon": 1, "eta": 1},
        "tf-smc-pid": {"form": "reaching", "lambda": 1, "epsilon": 1, "eta": 1, "K_p": 1, "K_i": 1, "K_d": 1}}})",
                                      "g.json");
    ASSERT_EQ(specs.size(), 2u);
    EXPECT_EQ(specs[0].choice("form"), "paper");
    EXPECT_EQ(specs[1].choice("form"), "reaching");
    // Results name the form of the TF kinds, and only theirs.
    EXPECT_EQ(controller_gains_to_json(specs[0])["form"], "paper");
    EXPECT_EQ(controller_gains_to_json(specs[1])["form"], "reaching");
    const ControllerSpec smc = default_spec(ControllerKind::Smc);
    EXPECT_FALSE(controller_gains_to_json(smc).contains("form"));
}

TEST(TfSmcForm, RefusesUnknownFormsAndFormsOnOtherControllers) {
    std::string m = refusal_of([] {
        parse_gain_set(R"({"controllers": {"tf-smc": {"form": "reach", "lambda": 1, "epsilon": 1, "eta": 1}}})", "g.json");
    });
    EXPECT_NE(m.find("$.controllers.tf-smc.form: unknown form 'reach'"), std::string::npos) << m;
    EXPECT_NE(m.find("\"reaching\""), std::string::npos) << m;
    m = refusal_of([] {
        parse_gain_set(R"({"controllers": {"smc": {"form": "paper", "lambda": 1, "epsilon": 1, "eta": 1}}})", "g.json");
    });
    EXPECT_NE(m.find("$.controllers.smc.form"), std::string::npos) << m;
    EXPECT_NE(m.find("tf-smc and tf-smc-pid"), std::string::npos) << m;
    m = refusal_of([] { parse_gain_set(R"({"controllers": {"pid": {"form": "paper", "K_p": 1, "K_i": 1, "K_d": 1}}})", "g.json"); });
    EXPECT_NE(m.find("$.controllers.pid.form"), std::string::npos) << m;
    m = refusal_of([] {
        parse_gain_set(R"({"controllers": {"tf-smc": {"form": 1, "lambda": 1, "epsilon": 1, "eta": 1}}})", "g.json");
    });
    EXPECT_NE(m.find("$.controllers.tf-smc.form"), std::string::npos) << m;
}

}  // namespace
}  // namespace stickslip
