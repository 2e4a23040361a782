#pragma once
/// @file
/// The one answer to "does the lift succeed?", for every model and every output (`simulate`,
/// `simulate --forward`, `sweep`, `optimize`, `robustness`, the report and the page). A model
/// measures a LiftEvidence; calcLiftVerdict() names it with one class of LiftVerdictClass.
///
/// The lift **succeeds** when the lifted body reaches upright (the final lean of the upper
/// body's CoM within kReachedFraction φ_A of the vertical through the foot centre B: the
/// design's upright, not a plan's), the box reaches its designed rise z_lift − C_z, the foot
/// neither hops nor slips nor tips, the box neither slides nor tips before the impact, the ZMP
/// stays inside the support and, in the prescribed models, a hand force meets (15)–(20) at every
/// instant. Each criterion is a LiftCheck: a measured quantity against its limit. The verdict
/// is the worst failed check; every other failed or near check is listed with it.
///
/// **Borderline.** A quantity within kBorderlineBand of its limit, on either side, does not
/// decide alone: its check is marked borderline, and a lift whose only shortfalls are borderline
/// is LiftVerdictClass::borderline. The band applies to the thresholds that are conventions
/// (hop, slip, tip, box disturbance, tracking, friction against μ_foot); the upright and rise
/// tolerances and the yes/no checks have none. Across models (calcDesignVerdict()), a check that
/// fails in one judging model and holds in another is borderline too. A judging model that
/// could not run leaves the verdict to the others; if none ran, the verdict is invalid.
///
/// The prescribed models (reduced, articulated) and forward dynamics fill the same evidence;
/// what a model cannot measure stays at its "not measured" default and is not checked.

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
/// A quantity within this fraction of its limit (either side) is borderline. The limits of
/// forward dynamics (1 mm of hop or slip, 5° of tip) are conventions, and the contact models'
/// parameters are assumed: within 5 % another equally defensible limit gives the other answer.
constexpr double kBorderlineBand = 0.05;
/// Forward dynamics: the heel or the toe higher than this above the floor is a hop [m].
constexpr double kHopLift = 1e-3;
/// Forward dynamics: the foot drifting farther than this is a slip [m].
constexpr double kSlipDrift = 1e-3;
/// Forward dynamics: the foot turning farther than this, toe or heel down, is a tumble [rad].
constexpr double kTumbleAngle = 5.0 * kPi / 180;
/// Forward dynamics: the box drifting, or a base corner rising, this far before the impact [m].
constexpr double kBoxDisturbance = 1e-3;
/// Forward dynamics: a joint farther than this from its planned angle has lost the plan [rad].
constexpr double kTrackingLimit = 0.1;

/// What a lift is called: the one vocabulary of every output. Declared worst first.
enum class LiftVerdictClass {
  invalid,        ///< no design, or the model could not be run (see LiftVerdict::reasons)
  hops,           ///< the foot leaves the floor: a pulling floor impulse or force, or a lift above kHopLift
  tumbles,        ///< the foot tips beyond kTumbleAngle, or the whole-system CoM ends beyond heel or toe
  falls_back,     ///< the upper body ends with its CoM off the foot (towards the box or behind the heel)
  zmp_outside,    ///< the whole-system ZMP leaves the support (or no brake keeps it in the foot)
  unsupported,    ///< at some instant no hand force meets (15)–(20) with the foot's CoP in the foot
  held_short,     ///< stopped short of upright by more than kReachedFraction φ_A
  partial,        ///< upright, but the box rose less than its designed z_lift − C_z
  slips,          ///< the foot slides: friction demand above μ_foot, or a drift above kSlipDrift
  box_disturbed,  ///< the box slid or tipped before the impact
  tracking_lost,  ///< a joint left its plan by more than kTrackingLimit
  borderline,     ///< every shortfall lies within kBorderlineBand of its limit, or the judges disagree
  succeeds        ///< every check holds, clear of its limit
};
/// Every class, worst first (the order of the enum).
const std::vector<LiftVerdictClass>& allLiftVerdictClasses();
/// @param c a verdict class.
/// @return its name in every output, e.g. "held_short".
const char* toString(LiftVerdictClass c);
/// @param name a name of toString().
/// @param out receives the class.
/// @return whether `name` is one.
bool parseLiftVerdictClass(const std::string& name, LiftVerdictClass* out);

/// What a model measured about a lift. Angles θ are the lifted body's CoM from the vertical
/// through B, forward positive; forces and impulses are the floor's on the robot (z up).
/// A quantity a model does not measure keeps its default and is not checked.
struct LiftEvidence {
  bool ran = true;             ///< the model ran; false: `failure` says why not
  std::string failure;         ///< why the model could not run ("" when it ran)
  Vec2 foot_impulse{0, 0};     ///< floor on robot at the impact [N s]
  double impulse_scale = 0;    ///< |p(pre)|, the scale of kHopFraction [kg m/s]; 0: no impulse measured
  bool left_floor = false;     ///< the continuous floor reaction on the robot was ≤ 0
  double left_floor_time = 0;  ///< when [s]
  bool fell_back = false;      ///< turned back with its CoM ahead of the toe (or behind the heel)
  bool zmp_inside_support = true;  ///< the ZMP never left the support
  bool constraints_hold = true;    ///< a hand force met (15)–(20) at every instant
  double phi_A = 0;        ///< θ at the impact [rad]
  double final_angle = 0;  ///< θ where it ends [rad] (≤ 0: upright or behind it)
  double box_rise = 0;     ///< how far the box (its CoM, the grasp point) rose [m]
  double design_rise = 0;  ///< how far the design raises it: z_lift − C_z [m]
  // Prescribed models: the floor's friction against μ_foot (0: not measured).
  double mu_foot = 0;          ///< μ_foot of the scenario; 0: friction not checked
  double friction_demand = 0;  ///< max |f_x| / f_z of the floor's impulse and forces on the foot
  // Forward dynamics (negative: not measured).
  double foot_lift = -1;          ///< the heel's or toe's greatest height above the floor [m]
  double foot_airborne_time = 0;  ///< time with no normal force on the foot [s]
  double foot_slip = -1;          ///< the foot's greatest horizontal drift [m]
  double foot_rotation = -1;      ///< |θ_foot| max [rad]
  bool com_beyond_foot = false;   ///< the whole-system CoM ends ahead of the toe or behind the heel
  double box_slide = -1;          ///< the box's drift before the impact [m]
  double box_corner_lift = -1;    ///< a base corner's greatest height before the impact [m]
  double tracking_error = -1;     ///< the largest |q_d − q| [rad]
};

/// One criterion: a measured quantity against its limit.
struct LiftCheck {
  LiftVerdictClass cls = LiftVerdictClass::invalid;  ///< the class it gives when it fails
  std::string quantity;  ///< its key in JSON, e.g. "foot_slip"
  double value = 0;      ///< measured (the smallest over the judges in a DesignVerdict) [unit]
  double value_max = 0;  ///< the largest over the judges (= value for one model) [unit]
  double limit = 0;      ///< the limit [unit]
  std::string unit;      ///< SI unit of value and limit ("" for a ratio or a yes/no check)
  double reference = 0;  ///< context for the words: box_rise's designed rise, left_floor's time [unit, s]
  bool upper = true;     ///< the value must stay at or below the limit (false: at or above)
  bool banded = true;    ///< kBorderlineBand applies (false: a yes/no check, value 1 = fails)
  bool fails = false;       ///< beyond the limit (in a DesignVerdict: in some judge)
  bool borderline = false;  ///< within the band, or the judges disagree
};

/// The verdict and the measured quantities it rests on.
struct LiftVerdict {
  LiftVerdictClass verdict = LiftVerdictClass::invalid;  ///< the worst of what failed
  bool success = false;             ///< verdict == succeeds
  bool hops = false;                ///< the floor would have to pull (impact or after), or the foot lifted
  bool zmp_inside_support = false;  ///< as LiftEvidence
  bool constraints_hold = false;    ///< as LiftEvidence
  bool reached_upright = false;     ///< final θ ≤ kReachedFraction φ_A
  double held_angle = 0;            ///< final θ [rad]: > 0 short of upright, < 0 behind it
  double box_rise = 0;              ///< [m]
  double design_rise = 0;           ///< [m]
  Vec2 foot_impulse{0, 0};          ///< floor on robot at the impact [N s]
  std::vector<LiftCheck> checks;      ///< every check the evidence allows, in class order
  std::vector<LiftCheck> shortfalls;  ///< the failed or borderline checks, worst first
  std::vector<std::string> reasons;   ///< each shortfall in words, worst first (empty on success)
  LiftEvidence evidence;              ///< what it rests on
};

/// The one criterion (see the file comment).
/// @param e what a model measured.
/// @return the verdict.
LiftVerdict calcLiftVerdict(const LiftEvidence& e);

/// @param c a check.
/// @return it in words, e.g. "foot slip 0.73-1.04 mm against 1 mm (borderline)".
std::string describeCheck(const LiftCheck& c);

/// The verdict of a design: the judging models' verdicts (forward dynamics with both contact
/// models) merged check by check, and one sentence that says it.
struct DesignVerdict {
  LiftVerdictClass verdict = LiftVerdictClass::invalid;  ///< the worst clear shortfall, or borderline
  bool success = false;                 ///< verdict == succeeds
  std::vector<LiftCheck> shortfalls;    ///< value..value_max over the judges, worst first
  std::vector<std::string> judges;      ///< the judging models' names, e.g. "forward (compliant)"
  std::vector<LiftVerdict> judge_verdicts;  ///< each judge's own verdict, in `judges` order
  std::string why;                      ///< what the prescribed models explain ("" if nothing)
  std::string sentence;                 ///< the one sentence (formatDesignSentence())
};

/// Merges the judges check by check (see the file comment) and writes the sentence.
/// @param label what is judged, e.g. "Paper design on hrp2_box".
/// @param judges the judging models' names.
/// @param verdicts their verdicts, in the same order.
/// @param why what the prescribed models explain (may be "").
/// @pre judges.size() == verdicts.size() and not empty.
/// @return the design's verdict.
DesignVerdict calcDesignVerdict(const std::string& label, const std::vector<std::string>& judges,
                                const std::vector<LiftVerdict>& verdicts, const std::string& why);

/// The why of a design: what the prescribed models ask of the floor, e.g. "the closed form asks
/// the floor to pull 13.5 N s at the impact".
/// @param reduced_pull how hard the closed form's pinned impact pulls the foot down, −J_B,z when
///        the reduced model hops on it [N s]; ≤ 0: it does not.
/// @param articulated the articulated model's verdict (null: not run).
/// @return the clause, "" when neither asks anything the floor cannot give.
std::string calcVerdictWhy(double reduced_pull, const LiftVerdict* articulated);

/// The grasp point's rise when the lifted body turns rigidly about B from θ = φ_A to θ:
/// \f$\mathrm{Rot}(\phi_A - \theta)\,C\f$ minus C, in z (Rot as in Fig. 10's C_s = Rot(φ_A) C).
/// @param C the grasp point at the impact [m].
/// @param phi_A θ at the impact [rad].
/// @param theta θ at the end [rad].
/// @return the rise [m].
double calcGraspRise(const Vec2& C, double phi_A, double theta);

}  // namespace dynlift
