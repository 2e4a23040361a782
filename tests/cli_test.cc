// End-to-end tests of the `dynlift` executable: the JSON of `design` against 40-digit
// reference values, and the exit-2 contract for bad input (one line on stderr, no stdout).
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <regex>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/closed_form.h"
#include "tests/random_scenario.h"
#include "tests/run_command.h"

namespace dynlift {
namespace {

using testing::runDynlift;

// The default scenario (conventions §8) evaluated from the formulas of conventions §4 and §6
// in 40-digit arithmetic (mpmath), rounded to 20 digits.
const std::map<std::string, std::map<std::string, std::vector<double>>> kReference = {
    {"paper", {
      {"lift_angle_deg", {135.0}},
      {"finish_time", {1.0}},
      {"A", {0.08528, 0.7038}},
      {"D0", {0.15606601717798212866, 0.61393398282201787134}},
      {"m_all", {62.5}},
      {"phi_A", {0.12058293282448547097}},
      {"r_AB", {0.70894789540557915391}},
      {"I_all", {3.7140676}},
      {"I_allB", {35.1270125}},
      {"L_B", {14.888495332349962337}},
      {"r_BE", {0.73185551852807668775}},
      {"r_AC", {0.50036758328253040417}},
      {"r_BF", {0.55796381889868092055}},
      {"r_BF_printed", {0.23148793524554628358}},
      {"r_BF_exact", {0.55796381889868092055}},
      {"r_ACx", {0.1738916996293957672}},
      {"omega_all_post", {0.64252665547706964612}},
      {"v_allz_post", {0.35850662643418283742}},
      {"S_c_half", {0.5}},
      {"V_c_half", {1.2752581729027112975}},
      {"v_robz_pre", {0.38257745187081338924}},
      {"omega_rob_pre", {1.0743036513197571419}},
      {"alpha", {0.3}},
      {"beta", {0.84242051856405953115}},
      {"V_rob_pre", {-0.27052311054692216005, 0.27052311054692216005, 1.0743036513197571419}},
      {"finish_time_consistent", {0.99030770746797916885}},
      {"C_s", {0.47653487962853375383, 0.55636274902029417407}},
      {"z_lift", {0.55636274902029417407}},
    }},
    {"printed", {
      {"lift_angle_deg", {135.0}},
      {"finish_time", {1.0}},
      {"A", {0.08528, 0.7038}},
      {"D0", {0.15606601717798212866, 0.61393398282201787134}},
      {"m_all", {62.5}},
      {"phi_A", {0.12058293282448547097}},
      {"r_AB", {0.70894789540557915391}},
      {"I_all", {3.7140676}},
      {"I_allB", {35.1270125}},
      {"L_B", {14.888495332349962337}},
      {"r_BE", {0.73185551852807668775}},
      {"r_AC", {0.50036758328253040417}},
      {"r_BF", {0.23148793524554628358}},
      {"r_BF_printed", {0.23148793524554628358}},
      {"r_BF_exact", {0.55796381889868092055}},
      {"r_ACx", {0.1738916996293957672}},
      {"omega_all_post", {2.107886429916245798}},
      {"v_allz_post", {0.48795027739341764182}},
      {"S_c_half", {0.5}},
      {"V_c_half", {1.2752581729027112975}},
      {"v_robz_pre", {0.38257745187081338924}},
      {"omega_rob_pre", {3.2512817555548980685}},
      {"alpha", {0.3}},
      {"beta", {2.5495086600028686569}},
      {"V_rob_pre", {-0.27052311054692216005, 0.27052311054692216005, 3.2512817555548980685}},
      {"finish_time_consistent", {0.72759847014056465205}},
      {"C_s", {0.47653487962853375383, 0.55636274902029417407}},
      {"z_lift", {0.55636274902029417407}},
    }},
    {"exact", {
      {"lift_angle_deg", {173.09110686784746364}},
      {"finish_time", {1.1815264138268452588}},
      {"A", {0.08528, 0.7038}},
      {"D0", {0.19891080244988227624, 0.70195636085119926042}},
      {"m_all", {62.5}},
      {"phi_A", {0.12058293282448547097}},
      {"r_AB", {0.70894789540557915391}},
      {"I_all", {3.7140676}},
      {"I_allB", {35.1270125}},
      {"L_B", {14.888495332349962337}},
      {"r_BE", {0.55636274902029417407}},
      {"r_AC", {0.50036758328253040417}},
      {"r_BF", {0.70894789540557915391}},
      {"r_BF_printed", {0.055995165737763769896}},
      {"r_BF_exact", {0.70894789540557915391}},
      {"r_ACx", {-0.15258514638528497984}},
      {"omega_all_post", {0.42384746873506428528}},
      {"v_allz_post", {0.30048577093270583549}},
      {"S_c_half", {0.5}},
      {"V_c_half", {1.2752581729027112975}},
      {"v_robz_pre", {0.32379932212576059859}},
      {"omega_rob_pre", {0.54074671984953869048}},
      {"alpha", {0.3}},
      {"beta", {0.5010017157844923822}},
      {"V_rob_pre", {-0.32144811260316621118, 0.038950120833756769664, 0.54074671984953869048}},
      {"finish_time_consistent", {1.1815264138268452588}},
      {"C_s", {0.47653487962853375383, 0.55636274902029417407}},
      {"z_lift", {0.55636274902029417407}},
    }},};

double jsonNumber(const nlohmann::json& j) { return j.get<double>(); }

class DesignJson : public ::testing::TestWithParam<std::string> {};

TEST_P(DesignJson, MatchesTheReferenceValuesTo1e12) {
  const std::string mode = GetParam();
  const testing::CommandResult r = runDynlift("design --json --mode " + mode);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("mode"), mode);
  for (const auto& [key, expected] : kReference.at(mode)) {
    ASSERT_TRUE(j.contains(key)) << key;
    std::vector<double> got;
    if (j.at(key).is_array())
      for (const auto& x : j.at(key)) got.push_back(jsonNumber(x));
    else
      got.push_back(jsonNumber(j.at(key)));
    ASSERT_EQ(got.size(), expected.size()) << key;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const double scale = std::max(std::abs(expected[i]), 1e-300);
      EXPECT_LE(std::abs(got[i] - expected[i]), 1e-12 * scale)
          << mode << " " << key << "[" << i << "] = " << got[i] << ", reference " << expected[i];
    }
  }
}

TEST_P(DesignJson, HasEveryKeyOfTheSpec) {
  const testing::CommandResult r = runDynlift("design --json --mode " + GetParam());
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"mode", "lift_angle_deg", "finish_time", "A", "D0", "m_all", "phi_A", "r_AB", "I_all",
        "I_allB", "L_B", "r_BE", "r_AC", "r_BF", "r_BF_printed", "r_BF_exact", "r_ACx",
        "omega_all_post", "v_allz_post", "S_c_half", "V_c_half", "v_robz_pre", "omega_rob_pre",
        "alpha", "beta", "V_rob_pre", "finish_time_consistent", "C_s", "z_lift"})
    EXPECT_TRUE(j.contains(key)) << key;
}

INSTANTIATE_TEST_SUITE_P(AllModes, DesignJson, ::testing::Values("paper", "printed", "exact"));

TEST(DesignCli, RandomScenariosThroughSetAndFileGiveTheLibraryNumbers) {
  std::mt19937 rng(42);
  for (int i = 0; i < 12; ++i) {
    const DesignMode mode = static_cast<DesignMode>(i % 3);
    const Scenario s = testing::randomScenario(rng, mode);
    char sets[1024];
    std::snprintf(sets, sizeof sets,
                  "--set world.gravity=%.17g --set robot.mass=%.17g --set robot.inertia=%.17g "
                  "--set object.mass=%.17g --set object.inertia=%.17g "
                  "--set object.com_from_edge=%.17g --set object.base_length=%.17g "
                  "--set 'object.grasp=[%.17g, %.17g]' --set 'object.handle=[%.17g, %.17g]' "
                  "--set 'impact.torso_com=[%.17g, %.17g]' --set impact.torso_pitch_deg=%.17g "
                  "--set impact.lift_angle_deg=%.17g --set preliminary.path_length=%.17g "
                  "--set preliminary.finish_time=%.17g",
                  s.world.gravity, s.robot.mass, s.robot.inertia, s.object.mass, s.object.inertia,
                  s.object.com_from_edge, s.object.base_length, s.object.grasp.x(),
                  s.object.grasp.y(), s.object.handle.x(), s.object.handle.y(),
                  s.impact.torso_com.x(), s.impact.torso_com.y(), s.impact.torso_pitch_deg,
                  s.impact.lift_angle_deg, s.preliminary.path_length, s.preliminary.finish_time);
    const testing::CommandResult r =
        runDynlift(std::string("design --json --mode ") + toString(mode) + " " + sets);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const Design d = calcDesign(s, mode);
    EXPECT_DOUBLE_EQ(j.at("L_B").get<double>(), d.L_B);
    EXPECT_DOUBLE_EQ(j.at("omega_rob_pre").get<double>(), d.omega_rob_pre);
    EXPECT_DOUBLE_EQ(j.at("finish_time").get<double>(), d.finish_time);
  }
}

TEST(DesignCli, HumanTableListsEquationsValuesAndUnits) {
  const testing::CommandResult r = runDynlift("design");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* f : {"(1)", "(5)", "(6)", "(8)", "(13)", "(14)", "14.88849533", "kg m^2/s", "rad/s"})
    EXPECT_NE(r.out.find(f), std::string::npos) << f;
}

TEST(DesignCli, ScenarioFileIsRead) {
  const std::string path = testing::writeTempFile(
      std::regex_replace(defaultScenarioToml(), std::regex("mass = 4.5"), "mass = 3.0"));
  const testing::CommandResult r = runDynlift("design --json --scenario " + path);
  std::remove(path.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("m_all").get<double>(), 61.0);
}

// Bad input: exit 2, one line on stderr naming key, value and rule, nothing on stdout.
struct BadInput {
  std::string name, args, fragment;
};

class DesignCliRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(DesignCliRejects, ExitTwoWithOneLine) {
  const testing::CommandResult r = runDynlift("design --json " + GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().fragment), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DesignCliRejects,
    ::testing::Values(
        BadInput{"missing_file", "--scenario /no/such.toml", "cannot read"},
        BadInput{"unknown_key", "--set robot.colour=1", "unknown key 'robot.colour'"},
        BadInput{"bad_mode", "--mode fancy", "--mode = 'fancy'"},
        BadInput{"malformed_set", "--set object.mass", "malformed"},
        BadInput{"nan", "--set object.mass=nan", "object.mass = nan"},
        BadInput{"negative_mass", "--set robot.mass=-1", "robot.mass = -1"},
        BadInput{"lift_angle", "--set impact.lift_angle_deg=180", "impact.lift_angle_deg = 180"},
        BadInput{"phi_A", "--set 'impact.torso_com=[-0.2, 0.7]'", "impact.torso_com"},
        BadInput{"r_BF", "--mode printed --set impact.lift_angle_deg=85", "the exact design has one"},
        BadInput{"unknown_option", "--frobnicate", "frobnicate"}),
    [](const auto& info) { return info.param.name; });

// `dynlift keys --json` is scenarioSchema(), field by field, key by key, in schema order.
TEST(KeysCli, JsonIsTheSchemaFieldByField) {
  const testing::CommandResult r = runDynlift("keys --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  const std::vector<ScenarioKey>& schema = scenarioSchema();
  ASSERT_EQ(j.size(), schema.size());
  const auto end = [](const nlohmann::json& v, double x) {
    return std::isinf(x) ? v.is_null() : v.get<double>() == x;
  };
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const ScenarioKey& k = schema[i];
    const nlohmann::json& o = j[i];
    EXPECT_EQ(o.at("key").get<std::string>(), k.key);
    EXPECT_EQ(o.at("count").get<int>(), k.count) << k.key;
    EXPECT_EQ(o.at("unit").get<std::string>(), k.unit) << k.key;
    EXPECT_TRUE(end(o.at("min"), k.min)) << k.key;
    EXPECT_TRUE(end(o.at("max"), k.max)) << k.key;
    EXPECT_EQ(o.at("min_open").get<bool>(), k.min_open) << k.key;
    EXPECT_EQ(o.at("max_open").get<bool>(), k.max_open) << k.key;
    if (k.count == 2) {
      EXPECT_EQ(o.at("default")[0].get<double>(), k.default_value[0]) << k.key;
      EXPECT_EQ(o.at("default")[1].get<double>(), k.default_value[1]) << k.key;
    } else {
      EXPECT_EQ(o.at("default").get<double>(), k.default_value[0]) << k.key;
    }
    EXPECT_EQ(o.at("optional").get<bool>(), !k.required) << k.key;
    EXPECT_EQ(o.at("articulated").get<bool>(), k.articulated) << k.key;
    EXPECT_EQ(o.at("rule").get<std::string>(), k.rule) << k.key;
  }
}

// Every schema key is listed with its unit and optionality, and the defaults the schema gives
// are the built-in scenario's own, as the TOML parser reads them (scenarioValues()).
TEST(KeysCli, TableListsEveryKeyWithItsUnitAndDefault) {
  const testing::CommandResult r = runDynlift("keys");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const ScenarioKey& k : scenarioSchema()) {
    const std::size_t at = r.out.find("\n" + k.key + " ");
    ASSERT_NE(at, std::string::npos) << k.key;
    const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
    if (!k.unit.empty()) {
      EXPECT_NE(line.find(" " + k.unit + " "), std::string::npos) << line;
    }
    if (!k.required) {
      EXPECT_NE(line.find("(optional)"), std::string::npos) << line;
    }
  }
  for (const ScenarioValue& v : scenarioValues(loadScenario(""))) {
    const ScenarioKey& k = *std::find_if(scenarioSchema().begin(), scenarioSchema().end(),
                                         [&](const ScenarioKey& x) { return x.key == v.key; });
    EXPECT_EQ(v.value[0], k.default_value[0]) << k.key;
    if (k.count == 2) {
      EXPECT_EQ(v.value[1], k.default_value[1]) << k.key;
    }
  }
}

// `--help` of the commands that take --set points to `keys`.
TEST(KeysCli, SetHelpPointsToKeys) {
  for (const char* cmd : {"simulate --help", "design --help"}) {
    const testing::CommandResult r = runDynlift(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("dynlift keys"), std::string::npos) << cmd << ":\n" << r.out;
  }
}

}  // namespace
}  // namespace dynlift
