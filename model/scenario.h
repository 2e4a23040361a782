#pragma once
/// @file
/// A lifting scenario: every input of the paper's design, in SI units in the frame Σ
/// (conventions §1, §8). Scenarios are TOML files (schema in spec/cli.md); the built-in
/// default is data/hrp2_box.toml, compiled into the library.

#include <array>
#include <string>
#include <vector>

#include "model/input_error.h"
#include "model/planar.h"

namespace dynlift {

/// The inputs of the design. Field names follow the TOML keys; comments give the paper's symbol.
struct Scenario {
  struct World {
    double gravity;  ///< g [m/s²]
  } world;
  struct Robot {
    double mass;     ///< m_rob [kg] (all robot mass on the torso, paper §II-A)
    double inertia;  ///< I_rob [kg m²], torso about its CoM D
    double heel;     ///< x of S_h [m]
    double toe;      ///< x of S_t [m]
    double mu_foot;  ///< μ_foot, foot–floor static friction
  } robot;
  struct Object {
    double mass;           ///< m_obj [kg]
    double inertia;        ///< I_obj [kg m²] about C (0: point mass, the paper's assumption)
    Vec2 grasp;            ///< C = [x_c, z_c] in Σ: the object CoM and grasp point [m]
    double base_length;    ///< d_obj [m]
    double com_from_edge;  ///< x_obj: CoM from the near edge (edge 1) [m]
    Vec2 handle;           ///< [x_h, z_h]: grasp point in the object frame [m]
    double mu;             ///< μ_obj, object–floor static friction
  } object;
  struct Impact {
    Vec2 torso_com;          ///< D in Σ [m]
    double torso_pitch_deg;  ///< forward lean of the torso axis at impact [deg]
    double lift_angle_deg;   ///< φ, direction of l1 from +x, counter-clockwise [deg]
  } impact;
  struct Preliminary {
    double path_length;  ///< |r_D0D| [m]
    double finish_time;  ///< t_f, finish time of the cam curve [s]
  } preliminary;

  /// The articulated sagittal robot of the paper's Fig. 3 (both legs lumped into one, both arms
  /// into one). Optional as a whole: `design` and `verify` need only the reduced model above.
  struct Legs {
    double ankle_height;   ///< J1 above B [m]
    double shank_length;   ///< ankle J1 to knee J2 [m]
    double thigh_length;   ///< knee J2 to hip J3 [m]
    double foot_mass;      ///< both feet [kg] (static on the floor)
    double shank_mass, shank_inertia, shank_com;  ///< [kg], [kg m²] about CoM, CoM from J1 as a fraction
    double thigh_mass, thigh_inertia, thigh_com;  ///< CoM from J2 as a fraction
  } legs;
  struct Torso {
    double inertia;          ///< torso (waist + chest + head) about its CoM D [kg m²]
    Vec2 hip;                ///< J3 from D in the torso frame (z along the torso axis) [m]
    Vec2 shoulder;           ///< J5 from D in the torso frame [m]
    double chest_angle_deg;  ///< J4, held constant (paper §III-C)
  } torso;
  struct Arms {
    double upper_arm_length;  ///< shoulder J5 to elbow J6 [m]
    double forearm_length;    ///< elbow J6 to wrist J7 [m]
    double hand_length;       ///< wrist J7 to the grasp point [m]
    double wrist_angle_deg;   ///< J7, held constant (paper §III-C)
    double upper_arm_mass, upper_arm_inertia, upper_arm_com;  ///< CoM from J5 as a fraction
    double forearm_mass, forearm_inertia, forearm_com;        ///< forearm + hand (rigid, J7 fixed), CoM on J6→J7 as a fraction of the forearm
  } arms;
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
  } control;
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
  } contact;

  /// Torso mass: what the limbs leave of m_rob.
  double torsoMass() const {
    return robot.mass - legs.foot_mass - legs.shank_mass - legs.thigh_mass - arms.upper_arm_mass -
           arms.forearm_mass;
  }

  /// x of the object's near edge (edge 1) in Σ: x_c − x_obj.
  double objectNearEdgeX() const { return object.grasp.x() - object.com_from_edge; }
  /// x of S_b, the object's far edge (edge 2) in Σ: the far end of the support area.
  double objectFarEdgeX() const { return objectNearEdgeX() + object.base_length; }
};

/// The text of data/hrp2_box.toml, compiled in.
const std::string& defaultScenarioToml();

/// Parses and validates a scenario from TOML text, then applies `--set` overrides.
/// @param toml_text the scenario document.
/// @param origin name used in messages (a file path, or "built-in default").
/// @param overrides "KEY=VALUE" strings, KEY dotted (`object.mass`), VALUE a TOML value.
/// @throws InputError on a syntax error, an unknown or missing key, a wrong type, a
///         non-finite value or a broken range rule; nothing is returned then.
Scenario parseScenario(const std::string& toml_text, const std::string& origin,
                       const std::vector<std::string>& overrides = {});

/// Reads a scenario file, or the built-in default when `path` is empty.
/// @throws InputError when the file cannot be read, and as parseScenario().
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Checks every range rule of the schema (as parseScenario() does).
/// @throws InputError naming the first key that breaks its rule.
void validateScenario(const Scenario& scenario);

/// Sets one number of a scenario by its dotted key; a component of an [x, z] key is addressed
/// as `KEY.x` or `KEY.z` (e.g. `object.grasp.x`). Does not validate (see validateScenario()).
/// @throws InputError for an unknown key, or an [x, z] key given without its component.
void setScenarioValue(Scenario& scenario, const std::string& key, double value);

/// One key of the schema: its dotted name and how many numbers it holds (1, or 2 for [x, z]).
struct ScenarioKey {
  std::string key;
  int count;
};
/// Every scenario key, in schema order (for documentation and tests).
std::vector<ScenarioKey> scenarioSchema();

/// One key of the schema with its value in a scenario.
struct ScenarioValue {
  std::string key;
  int count;                  ///< 1, or 2 for [x, z]
  bool articulated;           ///< belongs to the optional [legs], [torso], [arms] sections
  std::array<double, 2> value;  ///< value[1] is used only when count == 2
};
/// Every key of `scenario` with its value, in schema order (for writing a scenario back out).
std::vector<ScenarioValue> scenarioValues(const Scenario& scenario);

}  // namespace dynlift
