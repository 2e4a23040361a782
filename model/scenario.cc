#include "model/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "default_scenario.h"

namespace dynlift {
namespace {

// One scenario value: its dotted key, where it lives in the struct, and how many numbers.
struct Field {
  std::string key;
  double* target;
  int count;  // 1: a number; 2: an array [x, z]
  bool required;
  bool articulated = false;  // required only when the articulated sections are present
};

std::vector<Field> bindFields(Scenario& s) {
  return {
      {"world.gravity", &s.world.gravity, 1, true},
      {"robot.mass", &s.robot.mass, 1, true},
      {"robot.inertia", &s.robot.inertia, 1, true},
      {"robot.heel", &s.robot.heel, 1, true},
      {"robot.toe", &s.robot.toe, 1, true},
      {"robot.mu_foot", &s.robot.mu_foot, 1, true},
      {"object.mass", &s.object.mass, 1, true},
      {"object.inertia", &s.object.inertia, 1, false},  // default 0 (point mass)
      {"object.grasp", s.object.grasp.data(), 2, true},
      {"object.base_length", &s.object.base_length, 1, true},
      {"object.com_from_edge", &s.object.com_from_edge, 1, true},
      {"object.handle", s.object.handle.data(), 2, false},  // default [x_obj, z_c]
      {"object.mu", &s.object.mu, 1, true},
      {"impact.torso_com", s.impact.torso_com.data(), 2, true},
      {"impact.torso_pitch_deg", &s.impact.torso_pitch_deg, 1, true},
      {"impact.lift_angle_deg", &s.impact.lift_angle_deg, 1, true},
      {"preliminary.path_length", &s.preliminary.path_length, 1, true},
      {"preliminary.finish_time", &s.preliminary.finish_time, 1, true},
      {"legs.ankle_height", &s.legs.ankle_height, 1, true, true},
      {"legs.shank_length", &s.legs.shank_length, 1, true, true},
      {"legs.thigh_length", &s.legs.thigh_length, 1, true, true},
      {"legs.foot_mass", &s.legs.foot_mass, 1, true, true},
      {"legs.shank_mass", &s.legs.shank_mass, 1, true, true},
      {"legs.shank_inertia", &s.legs.shank_inertia, 1, true, true},
      {"legs.shank_com", &s.legs.shank_com, 1, true, true},
      {"legs.thigh_mass", &s.legs.thigh_mass, 1, true, true},
      {"legs.thigh_inertia", &s.legs.thigh_inertia, 1, true, true},
      {"legs.thigh_com", &s.legs.thigh_com, 1, true, true},
      {"torso.inertia", &s.torso.inertia, 1, true, true},
      {"torso.hip", s.torso.hip.data(), 2, true, true},
      {"torso.shoulder", s.torso.shoulder.data(), 2, true, true},
      {"torso.chest_angle_deg", &s.torso.chest_angle_deg, 1, true, true},
      {"arms.upper_arm_length", &s.arms.upper_arm_length, 1, true, true},
      {"arms.forearm_length", &s.arms.forearm_length, 1, true, true},
      {"arms.hand_length", &s.arms.hand_length, 1, true, true},
      {"arms.wrist_angle_deg", &s.arms.wrist_angle_deg, 1, true, true},
      {"arms.upper_arm_mass", &s.arms.upper_arm_mass, 1, true, true},
      {"arms.upper_arm_inertia", &s.arms.upper_arm_inertia, 1, true, true},
      {"arms.upper_arm_com", &s.arms.upper_arm_com, 1, true, true},
      {"arms.forearm_mass", &s.arms.forearm_mass, 1, true, true},
      {"arms.forearm_inertia", &s.arms.forearm_inertia, 1, true, true},
      {"arms.forearm_com", &s.arms.forearm_com, 1, true, true},
      // Forward dynamics: optional, defaults in scenario.h (validateForward()).
      {"control.kp", &s.control.kp, 1, false},
      {"control.kd", &s.control.kd, 1, false},
      {"control.torque_limit", &s.control.torque_limit, 1, false},
      {"control.foot_cop_target", &s.control.foot_cop_target, 1, false},
      {"contact.stiffness", &s.contact.stiffness, 1, false},
      {"contact.dissipation", &s.contact.dissipation, 1, false},
      {"contact.transition_velocity", &s.contact.transition_velocity, 1, false},
      {"contact.radius", &s.contact.radius, 1, false},
      {"contact.lock_stiffness", &s.contact.lock_stiffness, 1, false},
      {"contact.lock_damping", &s.contact.lock_damping, 1, false},
      {"contact.accuracy", &s.contact.accuracy, 1, false},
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

// Reads one value into a field. `shown` is how the user wrote the key (for the message).
void assign(const Field& f, const toml::node& n, const std::string& where) {
  if (f.count == 1) {
    if (!n.is_number())
      throw InputError(where + f.key + " = " + typeName(n) + ": must be a number");
    *f.target = *n.value<double>();
    return;
  }
  const toml::array* a = n.as_array();
  if (a == nullptr || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    throw InputError(where + f.key + " = " + (a ? "an array of " + std::to_string(a->size()) +
                                                      " element(s)"
                                                : typeName(n)) +
                     ": must be an array of 2 numbers [x, z]");
  f.target[0] = *(*a)[0].value<double>();
  f.target[1] = *(*a)[1].value<double>();
}

void fail(const std::string& key, const std::string& value, const std::string& rule) {
  throw InputError("invalid scenario: " + key + " = " + value + ": " + rule);
}

void validateArticulated(const Scenario& s) {
  auto positive = [](const char* key, double v, const char* what) {
    if (!(v > 0)) fail(key, fmt(v), std::string("must be > 0 (") + what + ")");
  };
  auto fraction = [](const char* key, double v) {
    if (!(v >= 0 && v <= 1)) fail(key, fmt(v), "must be in [0, 1] (a fraction of the link from its proximal joint)");
  };
  positive("legs.ankle_height", s.legs.ankle_height, "a length");
  positive("legs.shank_length", s.legs.shank_length, "a link length");
  positive("legs.thigh_length", s.legs.thigh_length, "a link length");
  positive("arms.upper_arm_length", s.arms.upper_arm_length, "a link length");
  positive("arms.forearm_length", s.arms.forearm_length, "a link length");
  if (!(s.arms.hand_length >= 0)) fail("arms.hand_length", fmt(s.arms.hand_length), "must be >= 0 (a length)");
  positive("legs.foot_mass", s.legs.foot_mass, "a mass");
  positive("legs.shank_mass", s.legs.shank_mass, "a mass");
  positive("legs.thigh_mass", s.legs.thigh_mass, "a mass");
  positive("arms.upper_arm_mass", s.arms.upper_arm_mass, "a mass");
  positive("arms.forearm_mass", s.arms.forearm_mass, "a mass");
  positive("legs.shank_inertia", s.legs.shank_inertia, "an inertia about the CoM");
  positive("legs.thigh_inertia", s.legs.thigh_inertia, "an inertia about the CoM");
  positive("torso.inertia", s.torso.inertia, "an inertia about the CoM");
  positive("arms.upper_arm_inertia", s.arms.upper_arm_inertia, "an inertia about the CoM");
  positive("arms.forearm_inertia", s.arms.forearm_inertia, "an inertia about the CoM");
  fraction("legs.shank_com", s.legs.shank_com);
  fraction("legs.thigh_com", s.legs.thigh_com);
  fraction("arms.upper_arm_com", s.arms.upper_arm_com);
  fraction("arms.forearm_com", s.arms.forearm_com);
  if (!(s.torsoMass() > 0))
    fail("robot.mass", fmt(s.robot.mass),
         "must exceed the limb masses (" + fmt(s.robot.mass - s.torsoMass()) + " kg): the torso keeps the rest");
  if (!(s.torso.chest_angle_deg > -180 && s.torso.chest_angle_deg < 180))
    fail("torso.chest_angle_deg", fmt(s.torso.chest_angle_deg), "must be in (-180, 180)");
  if (!(s.arms.wrist_angle_deg > -180 && s.arms.wrist_angle_deg < 180))
    fail("arms.wrist_angle_deg", fmt(s.arms.wrist_angle_deg), "must be in (-180, 180)");
}

// The [control] and [contact] tables of the forward simulation.
void validateForward(const Scenario& s) {
  auto positive = [](const char* key, double v, const char* what) {
    if (!(v > 0)) fail(key, fmt(v), std::string("must be > 0 (") + what + ")");
  };
  auto nonNegative = [](const char* key, double v, const char* what) {
    if (!(v >= 0)) fail(key, fmt(v), std::string("must be >= 0 (") + what + ")");
  };
  nonNegative("control.kp", s.control.kp, "a position gain");
  nonNegative("control.kd", s.control.kd, "a velocity gain");
  positive("control.torque_limit", s.control.torque_limit, "a torque bound");
  if (!(s.control.foot_cop_target > s.robot.heel && s.control.foot_cop_target < s.robot.toe))
    fail("control.foot_cop_target", fmt(s.control.foot_cop_target), "must lie inside the foot, robot.heel < x < robot.toe");
  positive("contact.stiffness", s.contact.stiffness, "a contact modulus");
  nonNegative("contact.dissipation", s.contact.dissipation, "a Hunt-Crossley dissipation");
  positive("contact.transition_velocity", s.contact.transition_velocity, "a velocity");
  positive("contact.radius", s.contact.radius, "a sphere radius");
  positive("contact.lock_stiffness", s.contact.lock_stiffness, "a joint-stop stiffness");
  nonNegative("contact.lock_damping", s.contact.lock_damping, "a joint-stop damping");
  if (!(s.contact.accuracy > 0 && s.contact.accuracy <= 0.1))
    fail("contact.accuracy", fmt(s.contact.accuracy), "must be in (0, 0.1] (a relative integrator accuracy)");
}

}  // namespace

const std::string& defaultScenarioToml() {
  static const std::string text = generated::kDefaultScenarioToml;
  return text;
}

std::vector<ScenarioKey> scenarioSchema() {
  Scenario s{};
  std::vector<ScenarioKey> keys;
  for (const Field& f : bindFields(s)) keys.push_back({f.key, f.count});
  return keys;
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
    for (auto&& [name, value] : *t) {
      const std::string key = sec + "." + std::string(name.str());
      auto it = by_key.find(key);
      if (it == by_key.end()) throw InputError(unknownKeyMessage(where, key, fields));
      assign(*it->second, value, where);
      assigned.insert(key);
    }
  }

  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    const std::string key = eq == std::string::npos ? "" : o.substr(0, eq);
    if (eq == std::string::npos || key.empty() || eq + 1 == o.size())
      throw InputError("--set '" + o + "': malformed, expected KEY=VALUE (e.g. object.mass=6)");
    auto it = by_key.find(key);
    if (it == by_key.end()) throw InputError(unknownKeyMessage("--set: ", key, fields));
    toml::table v;
    try {
      v = toml::parse(std::string_view("v = " + o.substr(eq + 1)), std::string_view("--set"));
    } catch (const toml::parse_error& e) {
      throw InputError("--set '" + o + "': malformed value, expected a TOML number or [x, z] (" +
                       std::string(e.description()) + ")");
    }
    if (v.size() != 1 || !v.contains("v"))
      throw InputError("--set '" + o + "': malformed value, expected a TOML number or [x, z]");
    assign(*it->second, *v.get("v"), "--set: ");
    assigned.insert(key);
  }

  // The articulated sections come as a whole: any of their keys asks for all of them.
  for (const Field& f : fields)
    if (f.articulated && assigned.count(f.key)) s.has_articulated = true;
  for (const Field& f : fields)
    if (f.required && !assigned.count(f.key) && (!f.articulated || s.has_articulated))
      throw InputError(where + "missing key " + f.key +
                       (f.articulated ? ": the articulated robot ([legs], [torso], [arms]) needs it"
                                      : ": every scenario must give it"));
  if (!assigned.count("object.inertia")) s.object.inertia = 0.0;
  if (!assigned.count("object.handle"))
    s.object.handle = Vec2(s.object.com_from_edge, s.object.grasp.y());

  validateScenario(s);
  return s;
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (path.empty()) return parseScenario(defaultScenarioToml(), "built-in default", overrides);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--scenario " + path + ": cannot read the file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), path, overrides);
}

void validateScenario(const Scenario& s) {
  Scenario copy = s;
  for (const Field& f : bindFields(copy))
    for (int i = 0; i < f.count && (!f.articulated || s.has_articulated); ++i)
      if (!std::isfinite(f.target[i])) fail(f.key, fmtField(f), "must be finite (no nan or inf)");

  auto positive = [](const char* key, double v, const char* what) {
    if (!(v > 0)) fail(key, fmt(v), std::string("must be > 0 (") + what + ")");
  };
  positive("world.gravity", s.world.gravity, "gravity points down, −z");
  positive("robot.mass", s.robot.mass, "a mass");
  positive("robot.inertia", s.robot.inertia, "an inertia about the CoM");
  positive("robot.mu_foot", s.robot.mu_foot, "a friction coefficient");
  positive("object.mass", s.object.mass, "a mass");
  if (!(s.object.inertia >= 0))
    fail("object.inertia", fmt(s.object.inertia), "must be >= 0 (0 is a point mass)");
  positive("object.base_length", s.object.base_length, "a length");
  positive("object.mu", s.object.mu, "a friction coefficient");
  positive("preliminary.path_length", s.preliminary.path_length, "|r_D0D| is a length");
  positive("preliminary.finish_time", s.preliminary.finish_time, "t_f is a duration");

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
  if (!(s.impact.torso_pitch_deg > -90 && s.impact.torso_pitch_deg < 90))
    fail("impact.torso_pitch_deg", fmt(s.impact.torso_pitch_deg), "must be in (-90, 90)");
  if (!(s.impact.lift_angle_deg > 0 && s.impact.lift_angle_deg < 180))
    fail("impact.lift_angle_deg", fmt(s.impact.lift_angle_deg),
         "must be in (0, 180): the box is lifted upwards (90..180 is towards the robot)");

  if (s.has_articulated) validateArticulated(s);
  validateForward(s);

  // φ_A > 0: the whole-system CoM A must be ahead of B, otherwise there is nothing to lift.
  const double m_all = s.robot.mass + s.object.mass;
  const Vec2 A = (s.robot.mass * s.impact.torso_com + s.object.mass * s.object.grasp) / m_all;
  if (!(A.x() > 0))
    fail("impact.torso_com", fmt(s.impact.torso_com),
         "the whole-system CoM A = " + fmt(A) +
             " is not ahead of B (phi_A <= 0): nothing to lift, the pendulum has no way up");
}

}  // namespace dynlift
