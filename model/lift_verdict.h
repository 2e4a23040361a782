#pragma once
/// @file
/// The one answer to "does the lift succeed?", for every model and every output (`simulate`,
/// `sweep`, `optimize`, the report). A model measures a LiftEvidence; calcLiftVerdict() names it.
///
/// The lift **succeeds** when the box reaches its designed height (Fig. 10: the grasp point ends
/// at C_s, z_lift) with no hop (the floor never has to pull: its impulse on the robot at the
/// impact and its force on the robot throughout have z ≥ 0, conventions §1), the ZMP stays inside
/// the support and a hand force meets (15)–(20) at every instant. Anything less is named for
/// what it is, the worst first: hops, falls_back, zmp_outside, unsupported, held_short, partial.

#include <string>
#include <vector>

#include "model/planar.h"

namespace dynlift {

/// Within this fraction of φ_A of upright a lift counts as reaching upright, and within this
/// fraction of the designed rise the box counts as reaching its designed height: the articulated
/// upper body's CoM is not the design's A, so its upright is not exactly the design's.
constexpr double kReachedFraction = 0.02;
/// A foot impulse counts as a pull when its z is below −kHopFraction × |p(pre)|: the impact
/// identities hold to 1e-12 of |p(pre)|, so a pinned impact whose exact J_B,z is 0 (the CoPn at
/// B) stays clear of it, while any pull the foot would feel is far above it.
constexpr double kHopFraction = 1e-9;

/// What a lift is called.
enum class LiftVerdictClass {
  succeeds,     ///< designed height reached, no hop, ZMP inside, (15)–(20) met
  partial,      ///< upright, no hop, but the box rose less than the designed z_lift − C_z
  held_short,   ///< turned back short of upright (more than kReachedFraction φ_A) and held there
  unsupported,  ///< at some instant no hand force meets (15)–(20) with the foot's CoP in the foot
  zmp_outside,  ///< the whole-system ZMP leaves the support (or no brake keeps it in the foot)
  falls_back,   ///< turns back with its CoM ahead of the toe
  hops,         ///< the floor would have to pull the foot down: at the impact or after
  invalid       ///< no design, or the model could not be run (see LiftVerdict::reasons)
};
/// @param c a verdict class.
/// @return its name in summary.json, sweep.csv and optimize.json, e.g. "held_short".
const char* toString(LiftVerdictClass c);

/// What a model measured about a lift. Angles θ are the lifted body's CoM from the vertical
/// through B, forward positive; forces and impulses are the floor's on the robot (z up).
struct LiftEvidence {
  bool ran = true;             ///< the model ran; false: `failure` says why not
  std::string failure;         ///< why the model could not run ("" when it ran)
  Vec2 foot_impulse{0, 0};     ///< floor on robot at the impact [N s]
  double impulse_scale = 0;    ///< |p(pre)|, the scale of kHopFraction [kg m/s]
  bool left_floor = false;     ///< the continuous floor reaction on the robot was ≤ 0
  double left_floor_time = 0;  ///< when [s]
  bool fell_back = false;      ///< turned back with its CoM ahead of the toe
  bool zmp_inside_support = true;  ///< the ZMP never left the support
  bool constraints_hold = true;    ///< a hand force met (15)–(20) at every instant
  double phi_A = 0;        ///< θ at the impact [rad]
  double final_angle = 0;  ///< θ where it ends [rad] (≤ 0: upright or behind it)
  double box_rise = 0;     ///< how far the box (its CoM, the grasp point) rose [m]
  double design_rise = 0;  ///< how far the design raises it: z_lift − C_z [m]
};

/// The verdict and the measured quantities it rests on.
struct LiftVerdict {
  LiftVerdictClass verdict = LiftVerdictClass::invalid;  ///< the worst of what failed
  bool success = false;             ///< verdict == succeeds
  bool hops = false;                ///< the floor would have to pull (impact or after)
  bool zmp_inside_support = false;  ///< as LiftEvidence
  bool constraints_hold = false;    ///< as LiftEvidence
  bool reached_upright = false;     ///< final θ ≤ kReachedFraction φ_A
  double held_angle = 0;            ///< final θ [rad]: > 0 short of upright, < 0 behind it
  double box_rise = 0;              ///< [m]
  double design_rise = 0;           ///< [m]
  Vec2 foot_impulse{0, 0};          ///< floor on robot at the impact [N s]
  std::vector<std::string> reasons;  ///< every shortfall in words, worst first (empty on success)
};

/// The one criterion (see the file comment).
/// @param e what a model measured.
/// @return the verdict.
LiftVerdict calcLiftVerdict(const LiftEvidence& e);

/// The grasp point's rise when the lifted body turns rigidly about B from θ = φ_A to θ:
/// \f$\mathrm{Rot}(\phi_A - \theta)\,C\f$ minus C, in z (Rot as in Fig. 10's C_s = Rot(φ_A) C).
/// @param C the grasp point at the impact [m].
/// @param phi_A θ at the impact [rad].
/// @param theta θ at the end [rad].
/// @return the rise [m].
double calcGraspRise(const Vec2& C, double phi_A, double theta);

}  // namespace dynlift
