#include "model/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "default_scenario.h"
#include "model/text_file.h"

namespace dynlift {
namespace {

// The physically meaningful values of one key: [lo, hi] with either end open.
struct ValueRange {
  double lo, hi;
  bool lo_open, hi_open;
};
constexpr ValueRange positiveUpTo(double hi) { return {0, hi, true, false}; }  // (0, hi]
constexpr ValueRange closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr ValueRange open(double lo, double hi) { return {lo, hi, true, true}; }

// Ranges shared by many keys. Lengths: a humanoid and a box are metres, not kilometres; 5 m is
// far above any link, and keeps every square and product of the closed form far from overflow.
constexpr double kMaxLength = 5;        // m
constexpr double kMaxMass = 1000;       // kg
constexpr double kMaxInertia = 1000;    // kg m²
constexpr double kMaxFriction = 10;     // μ: rubber on rubber is ~1; 10 is a generous cap
constexpr ValueRange kLength = positiveUpTo(kMaxLength);
constexpr ValueRange kPosition = closed(-kMaxLength, kMaxLength);
constexpr ValueRange kLinkMass = positiveUpTo(kMaxMass);
constexpr ValueRange kInertia = positiveUpTo(kMaxInertia);
constexpr ValueRange kFriction = positiveUpTo(kMaxFriction);
constexpr ValueRange kFraction = closed(0, 1);
constexpr ValueRange kJointAngle = open(-180, 180);
// Smallest nonzero I_obj, and smallest I_rob, relative to I_allB (see validateScenario()).
constexpr double kMinObjectInertiaRatio = 1e-7;

// One scenario value: its dotted key, where it lives in the struct, how many numbers, its unit
// and range (each component of an [x, z] pair in the same range) and why the range is that.
struct Field {
  std::string key;
  double* target;
  int count;  // 1: a number; 2: an array [x, z]
  bool required;
  bool articulated;  // required only when the articulated sections are present
  const char* unit;
  ValueRange range;
  const char* reason;
};

// The one schema table: every key, its unit, its range and the reason for the range.
std::vector<Field> bindFields(Scenario& s) {
  constexpr bool req = true, opt = false, art = true, red = false;
  return {
      {"world.gravity", &s.world.gravity, 1, req, red, "m/s^2", closed(0.1, 100),
       "gravity points down, -z; below 0.1 the robot hardly presses on the floor, above 100 no robot stands"},
      {"robot.mass", &s.robot.mass, 1, req, red, "kg", closed(1, kMaxMass), "m_rob, a humanoid's mass"},
      {"robot.inertia", &s.robot.inertia, 1, req, red, "kg m^2", kInertia, "I_rob, an inertia about the CoM"},
      {"robot.heel", &s.robot.heel, 1, req, red, "m", closed(-1, 1), "S_h, x of the heel; a foot is shorter than 2 m"},
      {"robot.toe", &s.robot.toe, 1, req, red, "m", closed(-1, 1), "S_t, x of the toe; a foot is shorter than 2 m"},
      {"robot.mu_foot", &s.robot.mu_foot, 1, req, red, "", kFriction, "a friction coefficient"},
      {"object.mass", &s.object.mass, 1, req, red, "kg", closed(1e-3, kMaxMass),
       "m_obj; below 1 g there is nothing to lift, and Simbody's impact factorization loses a body "
       "lighter than ~1e-9 of the robot"},
      {"object.inertia", &s.object.inertia, 1, opt, red, "kg m^2", closed(0, kMaxInertia),
       "I_obj about C, 0 is a point mass (default)"},
      {"object.grasp", s.object.grasp.data(), 2, req, red, "m", kPosition, "C, a point of the workspace"},
      {"object.base_length", &s.object.base_length, 1, req, red, "m", kLength, "d_obj, a length"},
      {"object.com_from_edge", &s.object.com_from_edge, 1, req, red, "m", kLength, "x_obj, a length"},
      {"object.handle", s.object.handle.data(), 2, opt, red, "m", kPosition,
       "the grasp point in the object frame (default [com_from_edge, grasp z])"},
      {"object.mu", &s.object.mu, 1, req, red, "", kFriction, "a friction coefficient"},
      {"impact.torso_com", s.impact.torso_com.data(), 2, req, red, "m", kPosition, "D, a point of the workspace"},
      {"impact.torso_pitch_deg", &s.impact.torso_pitch_deg, 1, req, red, "deg", open(-90, 90),
       "the torso leans less than horizontal"},
      {"impact.lift_angle_deg", &s.impact.lift_angle_deg, 1, req, red, "deg", open(0, 180),
       "the box is lifted upwards (90..180 is towards the robot)"},
      {"preliminary.path_length", &s.preliminary.path_length, 1, req, red, "m", positiveUpTo(2),
       "|r_D0D|, the torso's run-up: longer than the robot is tall is no posture"},
      {"preliminary.finish_time", &s.preliminary.finish_time, 1, req, red, "s", closed(kMinFinishTime, kMaxFinishTime),
       "t_f; the preliminary motion (t_f/2) spans at least 25 samples at the default 1 ms, and a motion "
       "longer than 30 s is no dynamic lift"},
      {"legs.ankle_height", &s.legs.ankle_height, 1, req, art, "m", kLength, "a length"},
      {"legs.shank_length", &s.legs.shank_length, 1, req, art, "m", kLength, "a link length"},
      {"legs.thigh_length", &s.legs.thigh_length, 1, req, art, "m", kLength, "a link length"},
      {"legs.foot_mass", &s.legs.foot_mass, 1, req, art, "kg", kLinkMass, "a mass"},
      {"legs.shank_mass", &s.legs.shank_mass, 1, req, art, "kg", kLinkMass, "a mass"},
      {"legs.shank_inertia", &s.legs.shank_inertia, 1, req, art, "kg m^2", kInertia, "an inertia about the CoM"},
      {"legs.shank_com", &s.legs.shank_com, 1, req, art, "", kFraction, "a fraction of the link from its proximal joint"},
      {"legs.thigh_mass", &s.legs.thigh_mass, 1, req, art, "kg", kLinkMass, "a mass"},
      {"legs.thigh_inertia", &s.legs.thigh_inertia, 1, req, art, "kg m^2", kInertia, "an inertia about the CoM"},
      {"legs.thigh_com", &s.legs.thigh_com, 1, req, art, "", kFraction, "a fraction of the link from its proximal joint"},
      {"torso.inertia", &s.torso.inertia, 1, req, art, "kg m^2", kInertia, "an inertia about the CoM"},
      {"torso.hip", s.torso.hip.data(), 2, req, art, "m", kPosition, "J3 from D in the torso frame"},
      {"torso.shoulder", s.torso.shoulder.data(), 2, req, art, "m", kPosition, "J5 from D in the torso frame"},
      {"torso.chest_angle_deg", &s.torso.chest_angle_deg, 1, req, art, "deg", kJointAngle, "a joint angle"},
      {"arms.upper_arm_length", &s.arms.upper_arm_length, 1, req, art, "m", kLength, "a link length"},
      {"arms.forearm_length", &s.arms.forearm_length, 1, req, art, "m", kLength, "a link length"},
      {"arms.hand_length", &s.arms.hand_length, 1, req, art, "m", closed(0, kMaxLength), "a length"},
      {"arms.wrist_angle_deg", &s.arms.wrist_angle_deg, 1, req, art, "deg", kJointAngle, "a joint angle"},
      {"arms.upper_arm_mass", &s.arms.upper_arm_mass, 1, req, art, "kg", kLinkMass, "a mass"},
      {"arms.upper_arm_inertia", &s.arms.upper_arm_inertia, 1, req, art, "kg m^2", kInertia, "an inertia about the CoM"},
      {"arms.upper_arm_com", &s.arms.upper_arm_com, 1, req, art, "", kFraction, "a fraction of the link from its proximal joint"},
      {"arms.forearm_mass", &s.arms.forearm_mass, 1, req, art, "kg", kLinkMass, "a mass"},
      {"arms.forearm_inertia", &s.arms.forearm_inertia, 1, req, art, "kg m^2", kInertia, "an inertia about the CoM"},
      {"arms.forearm_com", &s.arms.forearm_com, 1, req, art, "", kFraction, "a fraction of the link from its proximal joint"},
      // Forward dynamics (`simulate --forward`): optional, defaults in scenario.h, all assumed.
      {"control.kp", &s.control.kp, 1, opt, red, "1/s^2", closed(0, 1e6),
       "omega_c^2 of the computed-torque law; 1e6 is a 1 kHz joint bandwidth"},
      {"control.kd", &s.control.kd, 1, opt, red, "1/s", closed(0, 1e4), "2 zeta omega_c, a velocity gain"},
      {"control.torque_limit", &s.control.torque_limit, 1, opt, red, "N m", positiveUpTo(1e5), "a joint torque bound"},
      {"control.foot_cop_target", &s.control.foot_cop_target, 1, opt, red, "m", closed(-1, 1),
       "the foot CoP the hand force aims for before the impact, inside the foot (heel < x < toe)"},
      {"contact.stiffness", &s.contact.stiffness, 1, opt, red, "Pa", positiveUpTo(1e12),
       "Hunt-Crossley plane-strain modulus; 1e12 is stiffer than steel"},
      {"contact.dissipation", &s.contact.dissipation, 1, opt, red, "s/m", closed(0, 100), "Hunt-Crossley dissipation"},
      {"contact.transition_velocity", &s.contact.transition_velocity, 1, opt, red, "m/s", positiveUpTo(1),
       "Stribeck stick-slip transition velocity"},
      {"contact.radius", &s.contact.radius, 1, opt, red, "m", positiveUpTo(0.1), "radius of the contact spheres"},
      {"contact.lock_stiffness", &s.contact.lock_stiffness, 1, opt, red, "N m/rad", positiveUpTo(1e9),
       "the compliant arm lock at t_f/2"},
      {"contact.lock_damping", &s.contact.lock_damping, 1, opt, red, "N m s/rad", closed(0, 1e7), "its damping"},
      {"contact.accuracy", &s.contact.accuracy, 1, opt, red, "", positiveUpTo(0.1),
       "relative accuracy of the error-controlled integrator"},
  };
}

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string fmt(const Vec2& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + "]"; }

std::string fmtField(const Field& f) {
  return f.count == 1 ? fmt(*f.target) : fmt(Vec2(f.target[0], f.target[1]));
}

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string \"" + *n.value<std::string>() + "\"";
    case toml::node_type::boolean: return *n.value<bool>() ? "true" : "false";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    default: return "a number";
  }
}

// Levenshtein distance, for "did you mean" on misspelt keys.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string unknownKeyMessage(const std::string& where, const std::string& key,
                              const std::vector<Field>& fields) {
  std::string best;
  std::size_t best_d = 3;  // suggest only close misspellings
  for (const Field& f : fields) {
    const std::size_t d = editDistance(key, f.key);
    if (d < best_d) best_d = d, best = f.key;
  }
  std::string msg = where + "unknown key '" + key + "'";
  if (!best.empty()) msg += " (did you mean '" + best + "'?)";
  return msg + ": keys are not ignored, every key must be one of the schema's (see data/hrp2_box.toml)";
}

// A TOML number as a double. toml++ gives no double for an integer that no double holds
// exactly (beyond 2^53); such an integer is read as the nearest double, which its range then judges.
double numberOf(const toml::node& n) {
  if (const std::optional<double> d = n.value<double>()) return *d;
  return static_cast<double>(*n.value<std::int64_t>());
}

// Reads one value into a field. `shown` is how the user wrote the key (for the message).
void assign(const Field& f, const toml::node& n, const std::string& where) {
  if (f.count == 1) {
    if (!n.is_number())
      throw InputError(where + f.key + " = " + typeName(n) + ": must be a number");
    *f.target = numberOf(n);
    return;
  }
  const toml::array* a = n.as_array();
  if (a == nullptr || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    throw InputError(where + f.key + " = " + (a ? "an array of " + std::to_string(a->size()) +
                                                      " element(s)"
                                                : typeName(n)) +
                     ": must be an array of 2 numbers [x, z]");
  f.target[0] = numberOf((*a)[0]);
  f.target[1] = numberOf((*a)[1]);
}

void fail(const std::string& key, const std::string& value, const std::string& rule) {
  throw InputError("invalid scenario: " + key + " = " + value + ": " + rule);
}

std::string rangeText(const ValueRange& r) {
  return std::string(r.lo_open ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + (r.hi_open ? ")" : "]");
}

bool inRange(double v, const ValueRange& r) {
  return (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
}

std::string ruleText(const Field& f) {
  return "must be in " + rangeText(f.range) + (*f.unit ? std::string(" ") + f.unit : std::string()) +
         (f.count == 2 ? " (each component)" : "") + " (" + f.reason + ")";
}

// A link of length L whose mass m lies along it has at most the inertia of two point masses
// m/2 at its ends, m L²/4, about its CoM; m L² leaves room for the link's width and still
// rejects inertias that no link of that length and mass can have.
void checkLinkInertia(const char* key, double I, double m, double L, const char* link) {
  if (!(I <= m * L * L))
    fail(key, fmt(I),
         std::string("must be <= m L^2 = ") + fmt(m * L * L) + " kg m^2 (" + link +
             "): no link of that mass and length has a larger inertia about its CoM");
}

void validateArticulated(const Scenario& s) {
  if (!(s.torsoMass() > 0))
    fail("robot.mass", fmt(s.robot.mass),
         "must exceed the limb masses (" + fmt(s.robot.mass - s.torsoMass()) + " kg): the torso keeps the rest");
  checkLinkInertia("legs.shank_inertia", s.legs.shank_inertia, s.legs.shank_mass, s.legs.shank_length,
                   "legs.shank_mass, legs.shank_length");
  checkLinkInertia("legs.thigh_inertia", s.legs.thigh_inertia, s.legs.thigh_mass, s.legs.thigh_length,
                   "legs.thigh_mass, legs.thigh_length");
  checkLinkInertia("arms.upper_arm_inertia", s.arms.upper_arm_inertia, s.arms.upper_arm_mass,
                   s.arms.upper_arm_length, "arms.upper_arm_mass, arms.upper_arm_length");
  // The forearm carries the hand (J7 is held): its length reaches the grasp point.
  checkLinkInertia("arms.forearm_inertia", s.arms.forearm_inertia, s.arms.forearm_mass,
                   s.arms.forearm_length + s.arms.hand_length,
                   "arms.forearm_mass, arms.forearm_length + arms.hand_length");
}

// The [control] and [contact] tables of the forward simulation.
// The ranges of the forward-dynamics keys are in the schema table; this is the rule between keys.
void validateForward(const Scenario& s) {
  if (!(s.control.foot_cop_target > s.robot.heel && s.control.foot_cop_target < s.robot.toe))
    fail("control.foot_cop_target", fmt(s.control.foot_cop_target), "must lie inside the foot, robot.heel < x < robot.toe");
}

// [uncertainty]: each entry's rules, in the order checkUncertainty() checks them.
constexpr double kMaxPercent = 100;
constexpr double kMaxTimeOffset = 0.1;  // s: a 100 ms error of the impact instant is no longer timing
constexpr double kTruncation = 3;       // a normal draw beyond 3 sigma is redrawn

enum RuleIndex { kRuleKey, kRuleText, kRulePercent, kRuleTimeOffset, kRuleSupport };

std::string uncertaintyText(const std::string& key, const std::string& text) {
  return "uncertainty." + key + " = \"" + text + "\"";
}

// One entry from its text "SHAPE SPREAD[%]" (spaces around % allowed).
Uncertainty parseUncertainty(const std::string& key, const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string shape, number, rest;
  in >> shape >> number;
  std::getline(in, rest);
  rest.erase(std::remove(rest.begin(), rest.end(), ' '), rest.end());
  Uncertainty u;
  u.key = key;
  bool ok = shape == "normal" || shape == "uniform";
  u.shape = shape == "uniform" ? Uncertainty::Shape::uniform : Uncertainty::Shape::normal;
  if (!number.empty() && number.back() == '%') {
    number.pop_back();
    u.percent = true;
  }
  if (rest == "%" && !u.percent) {
    u.percent = true;
    rest.clear();
  }
  char* end = nullptr;
  u.spread = number.empty() ? 0 : std::strtod(number.c_str(), &end);
  ok = ok && !number.empty() && end != nullptr && *end == '\0' && rest.empty() && std::isfinite(u.spread) && u.spread > 0;
  if (!ok)
    throw InputError(where + "invalid scenario: " + uncertaintyText(key, text) + ": " + uncertaintyRules()[kRuleText].rule);
  return u;
}

// Replaces the entry of the same key, or appends.
void putUncertainty(Scenario& s, const Uncertainty& u) {
  for (Uncertainty& e : s.uncertainty)
    if (e.key == u.key) {
      e = u;
      return;
    }
  s.uncertainty.push_back(u);
}

// The file's [uncertainty] entries. TOML keeps `object.mass` (a table object holding mass) and
// `"object.mass"` (one quoted key) apart, but both name the key object.mass: a key given twice
// is refused, never one of them silently dropped. `spelled` holds how each key was written.
void collectUncertainty(Scenario& s, const toml::table& t, const std::string& prefix, const std::string& where,
                        std::map<std::string, std::string>& spelled, const std::string& spelled_prefix = "") {
  for (auto&& [name, node] : t) {
    const std::string part(name.str());
    const std::string key = prefix + part;
    // How the user wrote it: a part holding a dot was a quoted key.
    const std::string as_written =
        spelled_prefix + (part.find('.') != std::string::npos || part.empty() ? "\"" + part + "\"" : part);
    if (const toml::table* sub = node.as_table()) {
      collectUncertainty(s, *sub, key + ".", where, spelled, as_written + ".");
      continue;
    }
    if (!node.is_string())
      throw InputError(where + "invalid scenario: uncertainty." + key + " = " + typeName(node) + ": " +
                       uncertaintyRules()[kRuleText].rule);
    const auto [it, fresh] = spelled.emplace(key, as_written);
    if (!fresh)
      throw InputError(where + "invalid scenario: uncertainty." + key + " is given twice (as " + it->second + " and as " +
                       as_written + " in [uncertainty]): each key once");
    putUncertainty(s, parseUncertainty(key, *node.value<std::string>(), where));
  }
}

// The field of a scalar key or a component, and which component.
const Field* findScalar(const std::vector<Field>& fields, const std::string& key, int& component) {
  for (const Field& f : fields) {
    if (f.count == 1 && key == f.key) return component = 0, &f;
    if (f.count == 2 && (key == f.key + ".x" || key == f.key + ".z")) return component = key.back() == 'x' ? 0 : 1, &f;
  }
  return nullptr;
}

// The rules of each entry alone, and, with `with_nominal`, those that depend on the nominal
// value of its key: a percentage of a zero nominal, draws beyond the key's range. Only a study
// needs the latter (the other commands ignore the table), so a key may be set to the end of its
// range without touching the table.
void checkUncertainty(const Scenario& s, bool with_nominal) {
  Scenario copy = s;
  const std::vector<Field> fields = bindFields(copy);
  const std::vector<UncertaintyRule>& rules = uncertaintyRules();
  for (const Uncertainty& u : s.uncertainty) {
    if (u.key == kImpactTimeOffsetKey) {
      if (u.percent || !(u.reach(0) <= kMaxTimeOffset)) fail("uncertainty." + u.key, "\"" + u.text() + "\"", rules[kRuleTimeOffset].rule);
      continue;
    }
    int c = 0;
    const Field* f = findScalar(fields, u.key, c);
    if (f == nullptr) fail("uncertainty." + u.key, "\"" + u.text() + "\"", rules[kRuleKey].rule);
    // A scenario stripped of its articulated robot in code keeps the table; parseScenario()
    // refuses such an entry in a file without the robot.
    if (f->articulated && !s.has_articulated) continue;
    const double nominal = f->target[c];
    if (!(u.spread > 0 && std::isfinite(u.spread))) fail("uncertainty." + u.key, "\"" + u.text() + "\"", rules[kRuleText].rule);
    if (u.percent && (!(u.spread <= kMaxPercent) || (with_nominal && nominal == 0)))
      fail("uncertainty." + u.key, "\"" + u.text() + "\"",
           rules[kRulePercent].rule + " (nominal " + fmt(nominal) + (*f->unit ? std::string(" ") + f->unit : "") + ")");
    if (!with_nominal) continue;
    const double lo = nominal - u.reach(nominal), hi = nominal + u.reach(nominal);
    if (!inRange(lo, f->range) || !inRange(hi, f->range))
      fail("uncertainty." + u.key, "\"" + u.text() + "\"",
           rules[kRuleSupport].rule + ": nominal " + fmt(nominal) + " -> [" + fmt(lo) + ", " + fmt(hi) + "], the key " +
               ruleText(*f));
  }
}

}  // namespace

const std::string& defaultScenarioToml() {
  static const std::string text = generated::kDefaultScenarioToml;
  return text;
}

const std::vector<ScenarioKey>& scenarioSchema() {
  static const std::vector<ScenarioKey> keys = [] {
    // Defaults are the built-in scenario's values (object.inertia and object.handle included).
    Scenario d = loadScenario("");
    std::vector<ScenarioKey> out;
    for (const Field& f : bindFields(d))
      out.push_back({f.key, f.count, f.unit, f.range.lo, f.range.hi, f.range.lo_open, f.range.hi_open,
                     {f.target[0], f.count == 2 ? f.target[1] : 0.0}, f.required, f.articulated, ruleText(f)});
    return out;
  }();
  return keys;
}

double Uncertainty::absoluteSpread(double nominal) const { return percent ? spread / 100 * std::abs(nominal) : spread; }

double Uncertainty::reach(double nominal) const {
  return (shape == Shape::normal ? kTruncation : 1.0) * absoluteSpread(nominal);
}

std::string Uncertainty::text() const {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", spread);
  return std::string(shape == Shape::normal ? "normal " : "uniform ") + b + (percent ? "%" : "");
}

void validateUncertaintyForStudy(const Scenario& s) { checkUncertainty(s, true); }

const std::vector<UncertaintyRule>& uncertaintyRules() {
  static const std::vector<UncertaintyRule> rules = {
      {"key", "must be a scalar scenario key, one component of an [x, z] key (KEY.x or KEY.z) or impact.time_offset; "
              "a key of [legs], [torso], [arms] needs the articulated robot"},
      {"value", "must be a string \"SHAPE SPREAD\" or \"SHAPE SPREAD%\": SHAPE normal (SPREAD is sigma; draws beyond 3 "
                "sigma are redrawn) or uniform (SPREAD is the half-width), SPREAD a positive number in the key's unit "
                "(dynlift keys) or a percentage of the nominal value"},
      {"percentage", "a percentage must be in (0, 100] of a nonzero nominal value"},
      {"impact.time_offset", "must be absolute (its nominal is 0), reaching at most 0.1 s (3 sigma, or the half-width)"},
      {"support", "every value it can draw (nominal +- 3 sigma, or +- the half-width) must lie in the key's range"},
  };
  return rules;
}

double getScenarioValue(const Scenario& scenario, const std::string& key) {
  if (key == kImpactTimeOffsetKey) return 0;
  Scenario s = scenario;
  const std::vector<Field> fields = bindFields(s);
  int c = 0;
  if (const Field* f = findScalar(fields, key, c)) return f->target[c];
  for (const Field& f : fields)
    if (f.count == 2 && key == f.key)
      throw InputError("key '" + key + "' is an [x, z] pair: name one component, " + key + ".x or " + key + ".z");
  throw InputError(unknownKeyMessage("", key, fields));
}

std::vector<ScenarioValue> scenarioValues(const Scenario& scenario) {
  Scenario s = scenario;  // bindFields() hands out writable pointers
  std::vector<ScenarioValue> values;
  for (const Field& f : bindFields(s)) {
    values.push_back({f.key, f.count, f.articulated, {f.target[0], f.count == 2 ? f.target[1] : 0.0}});
  }
  return values;
}

void setScenarioValue(Scenario& s, const std::string& key, double value) {
  const std::vector<Field> fields = bindFields(s);
  for (const Field& f : fields) {
    if (f.count == 1 && key == f.key) {
      *f.target = value;
      return;
    }
    if (f.count == 2 && (key == f.key + ".x" || key == f.key + ".z")) {
      f.target[key.back() == 'x' ? 0 : 1] = value;
      if (f.articulated) s.has_articulated = true;
      return;
    }
    if (f.count == 2 && key == f.key)
      throw InputError("key '" + key + "' is an [x, z] pair: name one component, " + key + ".x or " + key + ".z");
  }
  throw InputError(unknownKeyMessage("", key, fields));
}

Scenario parseScenario(const std::string& toml_text, const std::string& origin,
                       const std::vector<std::string>& overrides) {
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(toml_text), std::string_view(origin));
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " +
                     std::string(e.description()));
  }

  Scenario s{};
  const std::vector<Field> fields = bindFields(s);
  std::map<std::string, const Field*> by_key;
  for (const Field& f : fields) by_key[f.key] = &f;
  std::set<std::string> assigned;
  const std::string where = origin + ": ";

  for (auto&& [section, node] : doc) {
    const std::string sec(section.str());
    const toml::table* t = node.as_table();
    if (t == nullptr) throw InputError(unknownKeyMessage(where, sec, fields));
    if (sec == "uncertainty") {
      std::map<std::string, std::string> spelled;
      collectUncertainty(s, *t, "", where, spelled);
      continue;
    }
    for (auto&& [name, value] : *t) {
      const std::string key = sec + "." + std::string(name.str());
      auto it = by_key.find(key);
      if (it == by_key.end()) throw InputError(unknownKeyMessage(where, key, fields));
      assign(*it->second, value, where);
      assigned.insert(key);
    }
  }

  // Overrides come from a front end's flag: the errors name the quantity, the front end the flag.
  for (const std::string& o : overrides) {
    try {
      const std::size_t eq = o.find('=');
      const std::string key = eq == std::string::npos ? "" : o.substr(0, eq);
      if (eq == std::string::npos || key.empty() || eq + 1 == o.size())
        throw InputError("override '" + o + "': malformed, expected KEY=VALUE (e.g. object.mass=6)");
      // One line, one value: a newline would let the value smuggle in TOML of its own.
      if (std::any_of(o.begin(), o.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
        throw InputError("override '" +
                         o.substr(0, std::find_if(o.begin(), o.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }) - o.begin()) +
                         "...': KEY=VALUE must be one line (no newline, tab or other control character)");
      const std::string unc = "uncertainty.";
      if (key.compare(0, unc.size(), unc) == 0 && key.size() > unc.size()) {
        toml::table v;
        try {
          v = toml::parse(std::string_view("v = " + o.substr(eq + 1)), std::string_view("override"));
        } catch (const toml::parse_error& e) {
          throw InputError("override '" + o + "': malformed value, expected a TOML string such as \"normal 10%\" (" +
                           std::string(e.description()) + ")");
        }
        if (v.size() != 1 || !v.contains("v") || !v.get("v")->is_string())
          throw InputError("override: invalid scenario: " + key + " = " + (v.contains("v") ? typeName(*v.get("v")) : o.substr(eq + 1)) +
                           ": " + uncertaintyRules()[kRuleText].rule);
        putUncertainty(s, parseUncertainty(key.substr(unc.size()), *v.get("v")->value<std::string>(), "override: "));
        continue;
      }
      auto it = by_key.find(key);
      if (it == by_key.end()) throw InputError(unknownKeyMessage("override: ", key, fields));
      toml::table v;
      try {
        v = toml::parse(std::string_view("v = " + o.substr(eq + 1)), std::string_view("override"));
      } catch (const toml::parse_error& e) {
        throw InputError("override '" + o + "': malformed value, expected a TOML number or [x, z] (" +
                         std::string(e.description()) + ")");
      }
      if (v.size() != 1 || !v.contains("v"))
        throw InputError("override '" + o + "': malformed value, expected a TOML number or [x, z]");
      assign(*it->second, *v.get("v"), "override: ");
      assigned.insert(key);
    } catch (const InputError& e) {
      throw InputError(e.what(), kOverrideQuantity);
    }
  }


  // The articulated sections come as a whole: any of their keys asks for all of them.
  for (const Field& f : fields)
    if (f.articulated && assigned.count(f.key)) s.has_articulated = true;
  for (const Field& f : fields)
    if (f.required && !assigned.count(f.key) && (!f.articulated || s.has_articulated))
      throw InputError(where + "missing key " + f.key +
                       (f.articulated ? ": the articulated robot ([legs], [torso], [arms]) needs it"
                                      : ": every scenario must give it"));
  if (!s.has_articulated) {
    int c = 0;
    for (const Uncertainty& u : s.uncertainty)
      if (const Field* f = findScalar(fields, u.key, c); f != nullptr && f->articulated)
        fail("uncertainty." + u.key, "\"" + u.text() + "\"", uncertaintyRules()[kRuleKey].rule);
  }
  if (!assigned.count("object.inertia")) s.object.inertia = 0.0;
  if (!assigned.count("object.handle"))
    s.object.handle = Vec2(s.object.com_from_edge, s.object.grasp.y());

  validateScenario(s);
  return s;
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (path.empty()) return parseScenario(defaultScenarioToml(), "built-in default", overrides);
  return parseScenario(readTextFile(path, kMaxScenarioBytes, "scenario file"), path, overrides);
}

void validateScenario(const Scenario& s) {
  Scenario copy = s;
  const std::vector<Field> fields = bindFields(copy);
  for (const Field& f : fields)
    for (int i = 0; i < f.count && (!f.articulated || s.has_articulated); ++i)
      if (!std::isfinite(f.target[i])) fail(f.key, fmtField(f), "must be finite (no nan or inf)");
  for (const Field& f : fields)
    for (int i = 0; i < f.count && (!f.articulated || s.has_articulated); ++i)
      if (!inRange(f.target[i], f.range)) fail(f.key, fmtField(f), ruleText(f));

  if (!(s.robot.heel < s.robot.toe))
    fail("robot.heel", fmt(s.robot.heel),
         "the heel must be behind the toe (robot.heel < robot.toe = " + fmt(s.robot.toe) + ")");
  if (!(s.robot.heel < 0 && s.robot.toe > 0))
    fail(s.robot.heel < 0 ? "robot.toe" : "robot.heel",
         fmt(s.robot.heel < 0 ? s.robot.toe : s.robot.heel),
         "B, the origin, is the foot centre: heel < 0 < toe");
  if (!(s.object.grasp.y() > 0))
    fail("object.grasp", fmt(s.object.grasp), "the grasp point must be above the floor (z > 0)");
  if (!(s.object.com_from_edge > 0 && s.object.com_from_edge < s.object.base_length))
    fail("object.com_from_edge", fmt(s.object.com_from_edge),
         "the CoM must lie over the base, 0 < x_obj < base_length = " +
             fmt(s.object.base_length));
  if (!(s.objectNearEdgeX() > s.robot.toe))
    fail("object.grasp", fmt(s.object.grasp),
         "the object's near edge x_c − x_obj = " + fmt(s.objectNearEdgeX()) +
             " must be ahead of the toe (" + fmt(s.robot.toe) + ")");
  // The closed form grasps at the object's CoM (paper §II-A), so the handle is C seen from edge 1.
  const Vec2 handle_expected(s.object.com_from_edge, s.object.grasp.y());
  if ((s.object.handle - handle_expected).lpNorm<Eigen::Infinity>() > 1e-12)
    fail("object.handle", fmt(s.object.handle),
         "must be the grasp point in the object frame, [com_from_edge, grasp z] = " +
             fmt(handle_expected) + " (the model grasps at the object's CoM)");
  if (!(s.impact.torso_com.y() > 0))
    fail("impact.torso_com", fmt(s.impact.torso_com), "the torso CoM must be above the floor (z > 0)");

  if (s.has_articulated) validateArticulated(s);
  validateForward(s);
  checkUncertainty(s, false);

  // φ_A > 0: the whole-system CoM A must be ahead of B, otherwise there is nothing to lift.
  const double m_all = s.robot.mass + s.object.mass;
  const Vec2 A = (s.robot.mass * s.impact.torso_com + s.object.mass * s.object.grasp) / m_all;
  if (!(A.x() > 0))
    fail("impact.torso_com", fmt(s.impact.torso_com),
         "the whole-system CoM A = " + fmt(A) +
             " is not ahead of B (phi_A <= 0): nothing to lift, the pendulum has no way up");

  // A box inertia far below the whole system's makes W = G M^-1 G^T of the impact numerically
  // rank-deficient (its rotation row carries 1/I_obj). Simbody's factorization gives up near
  // 1e-10 I_allB (measured on the default scenario at several robot and box masses); 1e-7
  // keeps a factor 1000. A box that small is a point mass: I_obj = 0.
  const double I_all = s.robot.inertia + s.object.inertia + s.robot.mass * (A - s.impact.torso_com).squaredNorm() +
                       s.object.mass * (A - s.object.grasp).squaredNorm();
  const double I_allB = I_all + m_all * A.squaredNorm();
  if (s.object.inertia != 0 && !(s.object.inertia >= kMinObjectInertiaRatio * I_allB))
    fail("object.inertia", fmt(s.object.inertia),
         "must be 0 (a point mass) or >= " + fmt(kMinObjectInertiaRatio) + " I_allB = " +
             fmt(kMinObjectInertiaRatio * I_allB) +
             " kg m^2: a box inertia further below the whole system's makes the impact's G M^-1 G^T "
             "numerically rank-deficient");
  if (!(s.robot.inertia >= kMinObjectInertiaRatio * I_allB))
    fail("robot.inertia", fmt(s.robot.inertia),
         "must be >= " + fmt(kMinObjectInertiaRatio) + " I_allB = " + fmt(kMinObjectInertiaRatio * I_allB) +
             " kg m^2: a torso inertia further below the whole system's makes the impact ill-conditioned");
}

}  // namespace dynlift
