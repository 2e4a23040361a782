#pragma once
/// @file
/// A lifting scenario: every input of the paper's design, in SI units in the frame Σ
/// (conventions §1, §8). Scenarios are TOML files (schema in docs/scenario.md); the built-in
/// default is data/hrp2_box.toml, compiled into the library.

#include <array>
#include <string>
#include <vector>

#include "model/input_error.h"
#include "model/planar.h"

namespace dynlift {

/// The pseudo-key of the [uncertainty] table for the impact instant: the world's arm lock
/// engages this much after the plan's t_f/2 [s] (nominal 0; absolute spreads only).
inline constexpr const char* kImpactTimeOffsetKey = "impact.time_offset";

/// The range of a preliminary motion's duration t_f [s]: of preliminary.finish_time, and of the
/// t_f that the exact design derives from eq. (13). Below 50 ms no servo follows the cam; beyond
/// 30 s the motion is quasi-static and builds no momentum.
inline constexpr double kMinFinishTime = 0.05;
inline constexpr double kMaxFinishTime = 30;

/// One uncertain quantity of a robustness study: one entry of the [uncertainty] table, e.g.
/// `object.mass = "normal 10%"` (docs/scenario.md). Each sample draws the *true* world's value;
/// the robot keeps the nominal one.
struct Uncertainty {
  /// How the true value scatters about the nominal one.
  enum class Shape {
    normal,  ///< nominal + σ N(0, 1), truncated at ±3σ (redrawn beyond)
    uniform  ///< nominal + a U(−1, 1)
  };
  std::string key;      ///< a scalar key, a component (`object.grasp.x`) or kImpactTimeOffsetKey
  Shape shape = Shape::normal;  ///< the distribution
  bool percent = false; ///< spread is a percentage of the nominal value
  double spread = 0;    ///< σ (normal) or the half-width a (uniform), in the key's unit or per cent
  /// @param nominal the nominal value of the key.
  /// @return σ or a in the key's unit.
  double absoluteSpread(double nominal) const;
  /// @param nominal the nominal value of the key.
  /// @return the largest deviation a draw can take: 3σ (normal) or a (uniform), in the key's unit.
  double reach(double nominal) const;
  /// @return the entry as the TOML writes it, e.g. "normal 10%" (%.17g).
  std::string text() const;
};

/// The inputs of the design. Field names follow the TOML keys; comments give the paper's symbol.
struct Scenario {
  /// [world]
  struct World {
    double gravity;  ///< g [m/s²]
  } world;  ///< [world]
  /// [robot]: the reduced model's robot, all of its mass on the torso.
  struct Robot {
    double mass;     ///< m_rob [kg] (all robot mass on the torso, paper §II-A)
    double inertia;  ///< I_rob [kg m²], torso about its CoM D
    double heel;     ///< x of S_h [m]
    double toe;      ///< x of S_t [m]
    double mu_foot;  ///< μ_foot, foot–floor static friction
  } robot;  ///< [robot]
  /// [object]: the box.
  struct Object {
    double mass;           ///< m_obj [kg]
    double inertia;        ///< I_obj [kg m²] about C (0: point mass, the paper's assumption)
    Vec2 grasp;            ///< C = [x_c, z_c] in Σ: the object CoM and grasp point [m]
    double base_length;    ///< d_obj [m]
    double com_from_edge;  ///< x_obj: CoM from the near edge (edge 1) [m]
    Vec2 handle;           ///< [x_h, z_h]: grasp point in the object frame [m]
    double mu;             ///< μ_obj, object–floor static friction
  } object;  ///< [object]
  /// [impact]: the posture at the impact instant.
  struct Impact {
    Vec2 torso_com;          ///< D in Σ [m]
    double torso_pitch_deg;  ///< forward lean of the torso axis at impact [deg]
    double lift_angle_deg;   ///< φ, direction of l1 from +x, counter-clockwise [deg]
  } impact;  ///< [impact]
  /// [preliminary]: the preliminary motion.
  struct Preliminary {
    double path_length;  ///< |r_D0D| [m]
    double finish_time;  ///< t_f, finish time of the cam curve [s]
  } preliminary;  ///< [preliminary]

  /// The articulated sagittal robot of the paper's Fig. 3 (both legs lumped into one, both arms
  /// into one). Optional as a whole: `design` and `verify` need only the reduced model above.
  /// [legs]: ankle J1, knee J2, both legs as one.
  struct Legs {
    double ankle_height;   ///< J1 above B [m]
    double shank_length;   ///< ankle J1 to knee J2 [m]
    double thigh_length;   ///< knee J2 to hip J3 [m]
    double foot_mass;      ///< both feet [kg] (static on the floor)
    double shank_mass;     ///< both shanks [kg]
    double shank_inertia;  ///< about the shank CoM [kg m²]
    double shank_com;      ///< CoM from J1 towards J2, as a fraction of the shank
    double thigh_mass;     ///< both thighs [kg]
    double thigh_inertia;  ///< about the thigh CoM [kg m²]
    double thigh_com;      ///< CoM from J2 towards J3, as a fraction of the thigh
  } legs;  ///< [legs]
  /// [torso]: waist, chest and head as one rigid body.
  struct Torso {
    double inertia;          ///< torso (waist + chest + head) about its CoM D [kg m²]
    Vec2 hip;                ///< J3 from D in the torso frame (z along the torso axis) [m]
    Vec2 shoulder;           ///< J5 from D in the torso frame [m]
    double chest_angle_deg;  ///< J4, held constant (paper §III-C)
  } torso;  ///< [torso]
  /// [arms]: shoulder J5, elbow J6, wrist J7, both arms as one.
  struct Arms {
    double upper_arm_length;  ///< shoulder J5 to elbow J6 [m]
    double forearm_length;    ///< elbow J6 to wrist J7 [m]
    double hand_length;       ///< wrist J7 to the grasp point [m]
    double wrist_angle_deg;   ///< J7, held constant (paper §III-C)
    double upper_arm_mass;     ///< both upper arms [kg]
    double upper_arm_inertia;  ///< about the upper-arm CoM [kg m²]
    double upper_arm_com;      ///< CoM from J5 towards J6, as a fraction of the upper arm
    double forearm_mass;       ///< both forearms with the hands (rigid, J7 fixed) [kg]
    double forearm_inertia;    ///< about the forearm CoM [kg m²]
    double forearm_com;        ///< CoM on J6→J7, as a fraction of the forearm
  } arms;  ///< [arms]
  bool has_articulated = false;  ///< true when [legs], [torso] and [arms] are given

  /// Forward dynamics (`simulate --forward`): the joint controller. Optional as a whole; every
  /// default is *assumed* (the paper gives no controller).
  struct Control {
    double kp = 900;            ///< position gain ω_c² of the computed-torque law [1/s²] (ω_c = 30 rad/s)
    double kd = 60;             ///< velocity gain 2 ζ ω_c [1/s] (ζ = 1, critically damped)
    double torque_limit = 1000; ///< |τ| bound at every actuated joint [N m] (far above the lift's need)
    /// The foot's CoP the controller aims for before the impact [m] (B). A *deviation* from the
    /// plan's force split (model/support_sharing.h), whose smallest hand force puts the foot's
    /// CoP exactly on the toe: a free foot tips there. The controller's hand pushes the box
    /// down by what moves the CoP to this point (tracking_controller.h); the box's normal force
    /// and friction capacity only grow. Set it just inside the toe to follow the plan's split.
    double foot_cop_target = 0;
  } control;  ///< [control]
  /// Forward dynamics: the floor contact and the arm lock. Optional as a whole; defaults *assumed*.
  struct Contact {
    /// Hunt–Crossley plane-strain modulus of the contact spheres [Pa]. With radius 5 mm and the
    /// robot's ~300 N per contact the tangent stiffness 1.5 N/δ is ≈ 1e6 N/m per contact
    /// (0.35 mm penetration): a rubber sole on a hard floor.
    double stiffness = 1e9;
    double dissipation = 1.0;           ///< Hunt–Crossley dissipation c [s/m]
    double transition_velocity = 1e-3;  ///< Stribeck stick–slip transition velocity [m/s]
    double radius = 0.005;              ///< radius of the contact spheres at heel, toe and box corners [m]
    double lock_stiffness = 1e5;        ///< the compliant arm lock engaged at t_f/2 [N m/rad]
    double lock_damping = 800;          ///< its damping [N m s/rad]
    double accuracy = 1e-5;             ///< relative accuracy of the error-controlled integrator
  } contact;  ///< [contact]
  /// [uncertainty]: the distributions of a robustness study, in the order of their keys
  /// (TOML tables are unordered: sorted by key), then the overrides' new keys in their order;
  /// empty when the table is absent. Other commands ignore it.
  std::vector<Uncertainty> uncertainty;

  /// @return the torso mass: what the limbs leave of m_rob [kg].
  double torsoMass() const {
    return robot.mass - legs.foot_mass - legs.shank_mass - legs.thigh_mass - arms.upper_arm_mass -
           arms.forearm_mass;
  }

  /// @return x of the object's near edge (edge 1) in Σ: x_c − x_obj [m].
  double objectNearEdgeX() const { return object.grasp.x() - object.com_from_edge; }
  /// @return x of S_b, the object's far edge (edge 2) in Σ: the far end of the support area [m].
  double objectFarEdgeX() const { return objectNearEdgeX() + object.base_length; }
};

/// @return the text of data/hrp2_box.toml, compiled in.
const std::string& defaultScenarioToml();

/// Parses and validates a scenario from TOML text, then applies `--set` overrides.
/// @param toml_text the scenario document.
/// @param origin name used in messages (a file path, or "built-in default").
/// @param overrides "KEY=VALUE" strings, KEY dotted (`object.mass`), VALUE a TOML value.
/// @throws InputError on a syntax error, an unknown or missing key, a wrong type, a
///         non-finite value or a broken range rule; nothing is returned then.
/// @return the validated scenario.
Scenario parseScenario(const std::string& toml_text, const std::string& origin,
                       const std::vector<std::string>& overrides = {});

/// The quantity (InputError::quantity()) of every error about an override: a front end names
/// its own flag for it (the command line's `--set`).
inline constexpr const char* kOverrideQuantity = "scenario override";

/// Reads a scenario file, or the built-in default when `path` is empty.
/// @param path a TOML file, or "" for the built-in default.
/// @param overrides "KEY=VALUE" strings, as for parseScenario().
/// @return the validated scenario.
/// @throws InputError when the file cannot be read, and as parseScenario().
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Checks every range rule of the schema (as parseScenario() does).
/// @param scenario the scenario to check.
/// @throws InputError naming the first key that breaks its rule.
void validateScenario(const Scenario& scenario);

/// Checks the [uncertainty] rules that depend on the nominal values (validateScenario() checks
/// each entry alone): a percentage needs a nonzero nominal, and every value an entry can draw
/// must lie in its key's range. A robustness study calls it; the other commands ignore the
/// table, so a key may be set to the end of its range without it.
/// @param scenario a validated scenario.
/// @throws InputError naming the first entry that breaks its rule.
void validateUncertaintyForStudy(const Scenario& scenario);

/// Sets one number of a scenario by its dotted key; a component of an [x, z] key is addressed
/// as `KEY.x` or `KEY.z` (e.g. `object.grasp.x`). Does not validate (see validateScenario()).
/// @param scenario the scenario to change.
/// @param key the dotted key.
/// @param value its new value.
/// @throws InputError for an unknown key, or an [x, z] key given without its component.
void setScenarioValue(Scenario& scenario, const std::string& key, double value);

/// Reads one number of a scenario by its dotted key (components as for setScenarioValue()).
/// @param scenario the scenario.
/// @param key the dotted key; kImpactTimeOffsetKey reads 0.
/// @return its value.
/// @throws InputError for an unknown key, or an [x, z] key without its component.
double getScenarioValue(const Scenario& scenario, const std::string& key);

/// One rule of the [uncertainty] table, for its documentation (docs/scenario.md's generated
/// table) and its messages.
struct UncertaintyRule {
  std::string what;  ///< what the rule is about, e.g. "key"
  std::string rule;  ///< the rule as a message says it
};
/// @return every rule an [uncertainty] entry is held to, in the order they are checked.
const std::vector<UncertaintyRule>& uncertaintyRules();

/// One key of the schema: its dotted name, how many numbers it holds (1, or 2 for [x, z]), its
/// unit and the range validateScenario() holds it to (each component of a pair alike). Cross-key
/// rules (heel < 0 < toe, the CoM over the base, link inertias <= m L^2, ...) come on top.
struct ScenarioKey {
  std::string key;  ///< dotted, e.g. `object.grasp`
  int count;        ///< 1, or 2 for [x, z]
  std::string unit;        ///< "" for a pure number (friction, a fraction)
  double min;              ///< the range's lower end
  double max;              ///< the range's upper end
  bool min_open;           ///< the lower end excludes its value
  bool max_open;           ///< the upper end excludes its value
  std::array<double, 2> default_value;  ///< the built-in scenario's value ([1] only for pairs)
  bool required;           ///< false: the key may be omitted (object.inertia, object.handle)
  bool articulated;        ///< belongs to the optional [legs], [torso], [arms] sections
  std::string rule;        ///< the range as a message says it, with its reason
};
/// @return every scenario key, in schema order (for documentation, tests and `keys` listings).
const std::vector<ScenarioKey>& scenarioSchema();

/// One key of the schema with its value in a scenario.
struct ScenarioValue {
  std::string key;            ///< dotted, e.g. `object.grasp`
  int count;                  ///< 1, or 2 for [x, z]
  bool articulated;           ///< belongs to the optional [legs], [torso], [arms] sections
  std::array<double, 2> value;  ///< value[1] is used only when count == 2
};
/// Every key of a scenario with its value, for writing a scenario back out.
/// @param scenario the scenario.
/// @return its keys and values, in schema order.
std::vector<ScenarioValue> scenarioValues(const Scenario& scenario);

}  // namespace dynlift
