// Scenario loading: the built-in default, overrides, and every rejection rule (each must name
// the key, the value and the rule, and return nothing).
#include "model/scenario.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "model/closed_form.h"

namespace dynlift {
namespace {

// Replaces `key = ...` (first occurrence at the start of a line) in the default scenario.
std::string defaultWith(const std::string& key, const std::string& value) {
  std::string text = defaultScenarioToml();
  const std::regex line("(^|\n)" + key + " = [^\n#]*");
  std::smatch m;
  if (!std::regex_search(text, m, line)) ADD_FAILURE() << "no key " << key;
  return std::regex_replace(text, line, "$1" + key + " = " + value, std::regex_constants::format_first_only);
}

// Expects rejection with a message containing every fragment.
void expectRejected(const std::string& text, const std::vector<std::string>& fragments,
                    const std::vector<std::string>& overrides = {}) {
  try {
    parseScenario(text, "test.toml", overrides);
    ADD_FAILURE() << "accepted, expected rejection mentioning " << fragments.front();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    for (const std::string& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

TEST(Scenario, DefaultIsTheConventionsScenario) {
  const Scenario s = loadScenario("");
  EXPECT_EQ(s.robot.mass, 58.0);
  EXPECT_EQ(s.robot.inertia, 2.5);
  EXPECT_EQ(s.object.mass, 4.5);
  EXPECT_EQ(s.object.grasp, Vec2(0.54, 0.495));
  EXPECT_EQ(s.impact.torso_com, Vec2(0.05, 0.72));
  EXPECT_EQ(s.impact.lift_angle_deg, 135.0);
  EXPECT_EQ(s.preliminary.path_length, 0.15);
  EXPECT_EQ(s.preliminary.finish_time, 1.0);
  EXPECT_EQ(s.robot.toe - s.robot.heel, 0.2172);
  EXPECT_EQ(s.object.base_length, 0.3);
  EXPECT_EQ(s.object.com_from_edge, 0.15);
  EXPECT_EQ(s.object.mu, 0.4);
  EXPECT_EQ(s.robot.mu_foot, 0.8);
  // Conventions §8: the initial whole-system CoM is ahead of the toe but inside [S_h, S_b].
  EXPECT_GT(s.objectFarEdgeX(), s.robot.toe);
}

TEST(Scenario, TheDataFileIsTheCompiledInDefault) {
  std::ifstream in(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box.toml");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), defaultScenarioToml());
}

TEST(Scenario, EveryValueInTheDataFileNamesItsSource) {
  std::istringstream in(defaultScenarioToml());
  std::string line;
  while (std::getline(in, line))
    if (line.find(" = ") != std::string::npos && line[0] != '#') {
      EXPECT_NE(line.find('#'), std::string::npos) << "no source comment: " << line;
    }
}

TEST(Scenario, OverridesApplyInOrder) {
  const Scenario s = loadScenario("", {"object.mass=6", "impact.torso_com=[0.1, 0.7]", "object.mass=7"});
  EXPECT_EQ(s.object.mass, 7.0);
  EXPECT_EQ(s.impact.torso_com, Vec2(0.1, 0.7));
  EXPECT_EQ(loadScenario("", {"robot.mass=60"}).robot.mass, 60.0);  // integers are numbers
}

TEST(Scenario, OptionalKeysTakeTheirDefaults) {
  std::string text = std::regex_replace(defaultScenarioToml(), std::regex("\ninertia = 0.0[^\n]*"), "");
  text = std::regex_replace(text, std::regex("\nhandle = [^\n]*"), "");
  const Scenario s = parseScenario(text, "t");
  EXPECT_EQ(s.object.inertia, 0.0);
  EXPECT_EQ(s.object.handle, Vec2(0.15, 0.495));
}

TEST(ScenarioRejects, MissingFile) {
  try {
    loadScenario("/nonexistent/dir/scenario.toml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/scenario.toml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos);
  }
}

TEST(ScenarioRejects, TomlSyntaxError) {
  expectRejected(defaultWith("mass", "58.0 ]"), {"test.toml:", "TOML syntax error"});
  expectRejected("[robot\nmass = 1", {"TOML syntax error"});
}

TEST(ScenarioRejects, UnknownKey) {
  expectRejected(defaultScenarioToml() + "\n[robot2]\nmass = 1\n", {"unknown key 'robot2.mass'"});
  expectRejected("colour = 1\n" + defaultScenarioToml(), {"unknown key 'colour'"});
  expectRejected(std::regex_replace(defaultScenarioToml(), std::regex("\\[robot\\]"), "[robot]\nheight = 1.5"),
                 {"unknown key 'robot.height'"});
}

TEST(ScenarioRejects, MisspeltKeySuggestsTheRightOne) {
  expectRejected(std::regex_replace(defaultScenarioToml(), std::regex("\nmu_foot ="), "\nmu_fot ="),
                 {"unknown key 'robot.mu_fot'", "did you mean 'robot.mu_foot'"});
}

TEST(ScenarioRejects, MissingKey) {
  expectRejected(std::regex_replace(defaultScenarioToml(), std::regex("\nfinish_time = [^\n]*"), ""),
                 {"missing key preliminary.finish_time"});
}

TEST(ScenarioRejects, WrongTypes) {
  expectRejected(defaultWith("mass", "\"heavy\""), {"robot.mass", "must be a number"});
  expectRejected(defaultWith("grasp", "[0.5, 0.4, 0.1]"), {"object.grasp", "2 numbers"});
  expectRejected(defaultWith("grasp", "0.5"), {"object.grasp", "2 numbers"});
}

TEST(ScenarioRejects, NonPositiveMass) {
  expectRejected(defaultWith("mass", "0"), {"robot.mass = 0", "must be in [1, 1000] kg"});
}

TEST(ScenarioRejects, NonPositiveObjectMass) {
  expectRejected(defaultScenarioToml(), {"object.mass = -4.5", "must be in [0.001, 1000] kg"}, {"object.mass=-4.5"});
}

TEST(ScenarioRejects, NonPositiveInertia) {
  expectRejected(defaultScenarioToml(), {"robot.inertia = 0", "must be in (0, 1000] kg m^2"}, {"robot.inertia=0"});
  expectRejected(defaultScenarioToml(), {"object.inertia = -1", "must be in [0, 1000] kg m^2"}, {"object.inertia=-1"});
}

TEST(ScenarioRejects, NonPositiveFinishTime) {
  expectRejected(defaultScenarioToml(), {"preliminary.finish_time = -1", "must be in [0.05, 30] s"},
                 {"preliminary.finish_time=-1"});
}

TEST(ScenarioRejects, NonPositivePathLength) {
  expectRejected(defaultScenarioToml(), {"preliminary.path_length = 0", "must be in (0, 2] m"},
                 {"preliminary.path_length=0"});
}

TEST(ScenarioRejects, NanOrInfinityAnywhere) {
  for (const ScenarioKey& k : scenarioSchema()) {
    const std::string& key = k.key;
    const bool vec = k.count == 2;
    for (const char* bad : {"nan", "inf", "-inf"}) {
      const std::string value = vec ? std::string("[0.5, ") + bad + "]" : bad;
      expectRejected(defaultScenarioToml(), {key + " = ", "must be finite"}, {key + "=" + value});
    }
  }
}

TEST(ScenarioRejects, LiftAngleOutsideTheOpenHalfTurn) {
  for (const char* bad : {"0", "180", "-10", "200"})
    expectRejected(defaultScenarioToml(), {"impact.lift_angle_deg = ", "must be in (0, 180)"},
                   {std::string("impact.lift_angle_deg=") + bad});
}

TEST(ScenarioRejects, HeelNotBehindToe) {
  expectRejected(defaultScenarioToml(), {"robot.heel = 0.2", "behind the toe"}, {"robot.heel=0.2"});
  expectRejected(defaultScenarioToml(), {"robot.heel = 0.1086", "behind the toe"}, {"robot.heel=0.1086"});
}

TEST(ScenarioRejects, GraspBelowTheFloor) {
  expectRejected(defaultScenarioToml(), {"object.grasp = [0.54, -0.1]", "above the floor"},
                 {"object.grasp=[0.54, -0.1]"});
}

TEST(ScenarioRejects, WholeSystemCoMNotAheadOfB) {
  // D far enough back that A_x ≤ 0: nothing to lift.
  expectRejected(defaultScenarioToml(), {"impact.torso_com", "not ahead of B", "phi_A <= 0"},
                 {"impact.torso_com=[-0.1, 0.72]"});
}

TEST(ScenarioRejects, NonPositiveR_BFInTheChosenMode) {
  // φ = 85°: paper's |r_BF| = 0.024 m, printed's = −0.006 m.
  const Scenario s = loadScenario("", {"impact.lift_angle_deg=85"});
  EXPECT_GT(calcDesign(s, DesignMode::paper).r_BF, 0);
  try {
    calcDesign(s, DesignMode::printed);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* f : {"impact.lift_angle_deg = 85", "eq. (6)", "<= 0", "printed", "the exact design has one"})
      EXPECT_NE(msg.find(f), std::string::npos) << f << " not in " << msg;
  }
  // φ = 30°: even the paper reading puts F beyond B; the exact design is still fine.
  const Scenario s30 = loadScenario("", {"impact.lift_angle_deg=30"});
  EXPECT_THROW(calcDesign(s30, DesignMode::paper), InputError);
  EXPECT_GT(calcDesign(s30, DesignMode::exact).r_BF, 0);
}

// The library names the override, not the flag it came from; its quantity lets a front end
// name the flag (the command line's --set, tests/hostile_input_test.cc).
TEST(ScenarioRejects, MalformedSet) {
  for (const char* bad : {"object.mass", "=5", "object.mass=", "object.mass=[1,", "object.mass=abc"})
    expectRejected(defaultScenarioToml(), {"override", "malformed"}, {bad});
  expectRejected(defaultScenarioToml(), {"override", "unknown key 'object.colour'"}, {"object.colour=1"});
  expectRejected(defaultScenarioToml(), {"override", "object.mass", "must be a number"}, {"object.mass=\"x\""});
  try {
    parseScenario(defaultScenarioToml(), "t", {"object.mass=abc"});
    ADD_FAILURE() << "accepted a malformed override";
  } catch (const InputError& e) {
    EXPECT_EQ(e.quantity(), kOverrideQuantity);
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
}

TEST(Scenario, ArticulatedSectionsAreOptionalAsAWhole) {
  // Without [legs], [torso], [arms] the reduced model is complete.
  const std::string text = defaultScenarioToml();
  const std::string reduced = text.substr(0, text.find("\n[legs]"));
  EXPECT_FALSE(parseScenario(reduced, "t").has_articulated);
  EXPECT_TRUE(loadScenario("").has_articulated);
  // One of their keys asks for all of them.
  expectRejected(reduced + "\n[legs]\nankle_height = 0.105\n", {"missing key legs.shank_length", "articulated"});
  // The light-limb file is the default with 1e-4 limbs and the torso carrying I_rob.
  const Scenario light = loadScenario(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box_light_limbs.toml");
  const Scenario real = loadScenario("");
  EXPECT_DOUBLE_EQ(light.legs.thigh_mass, 1e-4 * real.legs.thigh_mass);
  EXPECT_DOUBLE_EQ(light.torso.inertia, light.robot.inertia);
  EXPECT_NEAR(light.torsoMass(), light.robot.mass, 1e-4 * (real.robot.mass - real.torsoMass()) + 1e-12);
  EXPECT_EQ(light.impact.torso_com, real.impact.torso_com);
  // The realistic limbs sum with the torso to m_rob, the torso keeping the majority (§II-A).
  EXPECT_GT(real.torsoMass(), 0.5 * real.robot.mass);
}

TEST(ScenarioRejects, BadArticulatedValues) {
  expectRejected(defaultScenarioToml(), {"legs.shank_length = -0.3", "must be in (0, 5] m"}, {"legs.shank_length=-0.3"});
  expectRejected(defaultScenarioToml(), {"arms.forearm_com = 1.5", "[0, 1]"}, {"arms.forearm_com=1.5"});
  expectRejected(defaultScenarioToml(), {"robot.mass", "limb masses"}, {"legs.thigh_mass=60"});
  expectRejected(defaultScenarioToml(), {"torso.inertia = 0"}, {"torso.inertia=0"});
}

// Each key's range comes from the schema table: just inside both ends is accepted (where no
// cross-key rule binds), just outside is rejected naming the key and the range.
TEST(ScenarioRanges, EveryKeyRejectsJustOutsideItsRange) {
  for (const ScenarioKey& k : scenarioSchema()) {
    SCOPED_TRACE(k.key);
    const double below = k.min_open ? k.min : std::nextafter(k.min, -1e308);
    const double above = k.max_open ? k.max : std::nextafter(k.max, 1e308);
    for (double bad : {below, above}) {
      Scenario s = loadScenario("");
      if (k.count == 1) {
        setScenarioValue(s, k.key, bad);
      } else {
        setScenarioValue(s, k.key + ".x", bad);
      }
      try {
        validateScenario(s);
        ADD_FAILURE() << k.key << " = " << bad << " was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(k.key), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("must be in"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(ScenarioRanges, SchemaCarriesUnitRangeDefaultAndRule) {
  const std::vector<ScenarioKey>& schema = scenarioSchema();
  const Scenario d = loadScenario("");
  for (const ScenarioKey& k : schema) {
    SCOPED_TRACE(k.key);
    EXPECT_LT(k.min, k.max);
    EXPECT_NE(k.rule.find("must be in"), std::string::npos);
    for (int i = 0; i < k.count; ++i) {  // the default scenario lies inside every range
      EXPECT_TRUE(k.min_open ? k.default_value[i] > k.min : k.default_value[i] >= k.min);
      EXPECT_TRUE(k.max_open ? k.default_value[i] < k.max : k.default_value[i] <= k.max);
    }
  }
  EXPECT_EQ(schema.front().key, "world.gravity");
  EXPECT_EQ(schema.front().unit, "m/s^2");
  EXPECT_EQ(schema.front().default_value[0], d.world.gravity);
}

// A link's inertia about its CoM cannot exceed m L^2 (all its mass at its length from the CoM).
TEST(ScenarioRejects, LinkInertiaAboveMassTimesLengthSquared) {
  expectRejected(defaultScenarioToml(), {"arms.forearm_inertia = 180", "m L^2 = 0.32856"}, {"arms.forearm_inertia=180"});
  expectRejected(defaultScenarioToml(), {"legs.thigh_inertia = 0.73", "m L^2 = 0.72"}, {"legs.thigh_inertia=0.73"});
  EXPECT_NO_THROW(loadScenario("", {"legs.thigh_inertia=0.7"}));
}

// Below ~1e-10 I_allB Simbody's factorization of G M^-1 G^T gives up (measured); the rule keeps
// a factor 1000 above that and leaves 0, the point mass, allowed.
TEST(ScenarioRejects, ObjectInertiaThatTheImpactCannotResolve) {
  expectRejected(defaultScenarioToml(), {"object.inertia = 1e-09", "point mass", "I_allB"}, {"object.inertia=1e-9"});
  EXPECT_NO_THROW(loadScenario("", {"object.inertia=0"}));
  EXPECT_NO_THROW(loadScenario("", {"object.inertia=1e-5"}));
}

// A --set value is one line: a newline could carry TOML of its own.
TEST(ScenarioRejects, OverrideWithANewline) {
  expectRejected(defaultScenarioToml(), {"must be one line"}, {"object.mass=6\nrobot.mass = 1"});
  expectRejected(defaultScenarioToml(), {"'object.mass...'", "must be one line"}, {"object.mass\n=6"});
}

TEST(ScenarioRejects, HandleThatIsNotTheGrasp) {
  expectRejected(defaultScenarioToml(), {"object.handle", "grasp point in the object frame"},
                 {"object.handle=[0.1, 0.495]"});
}

// scenarioValues() reads back, key by key, what setScenarioValue() wrote: a distinct number per
// component, so a key bound to the wrong member or component cannot pass.
TEST(ScenarioValues, ReadBackWhatSetScenarioValueWrote) {
  Scenario s = loadScenario("");
  const std::vector<ScenarioKey> schema = scenarioSchema();
  double next = 1.0;
  for (const ScenarioKey& k : schema) {
    if (k.count == 1) {
      setScenarioValue(s, k.key, next++);
    } else {
      setScenarioValue(s, k.key + ".x", next++);
      setScenarioValue(s, k.key + ".z", next++);
    }
  }
  const std::vector<ScenarioValue> values = scenarioValues(s);
  ASSERT_EQ(values.size(), schema.size());
  next = 1.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    SCOPED_TRACE(values[i].key);
    EXPECT_EQ(values[i].key, schema[i].key);
    EXPECT_EQ(values[i].count, schema[i].count);
    EXPECT_EQ(values[i].articulated, values[i].key.rfind("legs.", 0) == 0 ||
                                         values[i].key.rfind("torso.", 0) == 0 ||
                                         values[i].key.rfind("arms.", 0) == 0);
    EXPECT_EQ(values[i].value[0], next++);
    if (values[i].count == 2) {
      EXPECT_EQ(values[i].value[1], next++);
    }
  }
}

}  // namespace
}  // namespace dynlift

namespace dynlift {
namespace {

std::string rangeNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  std::string s = b;
  if (!s.empty() && s[0] == '-') s = "−" + s.substr(1);
  return s;
}

// The table docs/scenario.md must hold between its markers, made from the schema.
std::string rangesTable() {
  std::string t = "| key | unit | range | default | rule |\n|---|---|---|---|---|\n";
  for (const ScenarioKey& k : scenarioSchema()) {
    const std::string range = std::string(k.min_open ? "(" : "[") + rangeNumber(k.min) + ", " + rangeNumber(k.max) +
                              (k.max_open ? ")" : "]");
    const std::string def = k.count == 2 ? "[" + rangeNumber(k.default_value[0]) + ", " + rangeNumber(k.default_value[1]) + "]"
                                         : rangeNumber(k.default_value[0]);
    std::string rule = k.rule;
    for (std::size_t p = 0; (p = rule.find('|', p)) != std::string::npos; p += 2) rule.replace(p, 1, "\\|");
    t += "| `" + k.key + "` | " + (k.unit.empty() ? "1" : k.unit) + " | " + range + " | " + def +
         (k.required ? "" : " (optional)") + " | " + rule + " |\n";
  }
  return t;
}

// The reference's ranges are the validator's own, key for key.
TEST(ScenarioDocs, RangesTableIsTheSchema) {
  std::ifstream in(std::string(DYNLIFT_SOURCE_DIR) + "/docs/scenario.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- ranges: begin (tests/scenario_test.cc checks this table against the schema) -->\n";
  const std::string end = "<!-- ranges: end -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << "docs/scenario.md has no ranges table";
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), rangesTable())
      << "docs/scenario.md's ranges table differs from the schema; the schema's table is:\n" << rangesTable();
}

}  // namespace
}  // namespace dynlift
