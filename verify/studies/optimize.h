#pragma once
/// @file
/// `dynlift optimize`: the posture search the paper leaves as future work (§VI: "A future work
/// is to develop the algorithm to decide a suitable posture of the robot for impact lifting").
///
/// In the exact design (conventions §6; φ and t_f follow from the posture), the search chooses
/// the impact posture — torso CoM D = `impact.torso_com` and torso lean `impact.torso_pitch_deg`
/// — and the preliminary path length |r_D0D| = `preliminary.path_length` (paper §III-C, Fig. 12),
/// to maximise the worst-case margin of the whole articulated motion (solver/motion/whole_motion.h):
/// \f[ \max_{x \in [x_{lo}, x_{hi}]} \ \min_k \ \min_{t} \ m_k(x, t), \f]
/// every margin \f$m_k\f$ dimensionless, positive when its constraint holds (see PostureMargins).
///
/// Why not the sharing policy's own margins: while the box is on the floor the motion fixes the
/// whole-system reaction but not how it splits between foot and box, and the simulation's
/// policy (model/support_sharing.h) takes the smallest hand force, which by construction sits
/// on a constraint boundary (for the default design (17) is 0 through the first 0.34 s of
/// the 0.59 s preliminary motion). Its margins would tie every design at 0. The search therefore scores
/// each instant by the best split: the largest uniform margin t any hand force achieves over
/// (15)–(20) and the foot's own CoP, a 3-variable linear programme solved exactly. t ≥ 0 iff
/// the policy is feasible at that instant, so the policy's feasibility flags are implied; they
/// and the policy's margins are reported beside it.
///
/// The task is kept: the box must end at least as high as the starting design lifts it
/// (OptimizeOptions::min_box_height), else the widest margins belong to postures that hardly
/// lift at all.
///
/// Search (NLopt, deterministic): LN_COBYLA on the epigraph form, max t s.t. t ≤ m_k(x) for
/// every margin and the height as a constraint, from the given design, the centre of the box
/// and Halton points; then a leximin stage that holds the binding margins and maximises the
/// rest (the path length does not move the impact margins, so stage 1 leaves it undetermined).
/// The epigraph form is what makes the nonsmooth max-min tractable for a local method: the
/// methods that take the bare minimum (`sbplx`, `bobyqa`, `neldermead`) are kept for
/// comparison only. The search runs at a coarse sample spacing; the optimum and the start are
/// then re-scored at the fine one, and the optimum verified in exact mode.

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/motion/whole_motion.h"
#include "verify/verification.h"

namespace dynlift {

/// The searched variables.
struct PostureVariables {
  Vec2 torso_com{0, 0};        ///< D at impact [m]
  double torso_pitch_deg = 0;  ///< forward lean of the torso at impact [deg]
  double path_length = 0;      ///< |r_D0D| [m]
};

/// The box the search stays in: around the starting design. For the default HRP-2 scenario
/// its top (D.z + 0.06 m) is about where the legs straighten (hip 0.6 m above the ankle) and
/// its bottom a deep squat; poses out of reach inside the box (legs: ankle → hip beyond
/// shank + thigh; arm: shoulder → grasp beyond its reach) are scored as infeasible, not thrown.
struct PostureBounds {
  PostureVariables lower;  ///< lower corner
  PostureVariables upper;  ///< upper corner
};

/// Default bounds around `start`, each containing it: D.x − 0.08 … + 0.08 m but keeping the
/// whole-system CoM A at least 1 cm ahead of B (φ_A > 0), D.z − 0.12 … + 0.06 m, lean
/// − 20° … + 25° within ±80°, path length 0.05 … 0.35 m.
/// @param start the starting scenario.
/// @return the bounds.
PostureBounds defaultPostureBounds(const Scenario& start);

/// One margin, its worst over the motion.
struct NamedMargin {
  std::string id;     ///< "15" … "20", "foot_cop", "zmp_support", "zmp_foot", "arm_stretch", "lift"
  std::string what;   ///< in words, with its normalisation
  double value;       ///< dimensionless
  double raw;         ///< in its unit (N, N m, m, or the stretch ratio)
  std::string unit;   ///< unit of `raw`
  double time;        ///< where the worst occurs [s] (NaN when not a time series)
};

/// How a design scores.
///
/// Normalisation (each margin is 1 roughly when the constraint is as far from its limit as the
/// full load it bounds): (15), (18) by the box weight \f$m_{obj} g\f$; (16), (17) (N m) by
/// \f$m_{obj} g\, d_{obj}\f$; (19), (20) by the whole weight \f$m_{all} g\f$ (robot + box);
/// the foot's own CoP (N m about the heel/toe line) by \f$m_{all} g\, L_{foot}\f$; the ZMP by
/// the foot length \f$L_{foot} = S_t - S_h\f$: its distance to the nearest support line,
/// [S_h, S_b] before the impact and [S_h, S_t] after (conventions §7); the arm stretch at
/// impact as \f$\min(1, (s - 0.95)/0.05)\f$ (paper §III-C: "the arms are nearly stretched when
/// impact occurs"; 0.95 is this search's reading of "nearly", capped at 1 so a fully locked
/// arm earns nothing more); the lift as the final upper-body CoM's distance to the nearest
/// foot edge over \f$L_{foot}\f$ (negative exactly when the simulation says fell_back).
/// Before the impact (15)–(20) and the foot CoP are taken at the max-min split of each instant.
struct PostureMargins {
  bool simulated = false;  ///< false: the design or a pose was rejected (see failure)
  std::string failure;     ///< the InputError of the rejected design
  double worst = 0;        ///< min over `margins`
  std::string binding;     ///< id of the smallest margin
  double binding_time = 0;  ///< when the smallest margin occurs [s]
  std::vector<NamedMargin> margins;  ///< every margin, its worst over the motion
  /// The simulation's own policy: min over samples of (15)–(20), normalised as above (NaN when
  /// a constraint never applies), and how many samples it flags infeasible.
  std::array<double, 6> policy_min{};
  int policy_infeasible_samples = 0;  ///< samples where the policy meets not every constraint
  /// Instants where the best split has t < 0 (must equal policy_infeasible_samples).
  int split_infeasible_samples = 0;
  LiftOutcome outcome = LiftOutcome::fell_back;  ///< how the simulated lift ends
  double arm_stretch = 0;      ///< |shoulder → grasp| / reach at the impact
  double final_angle_deg = 0;  ///< θ_A of the upper body at the end [deg]
  double lift_angle_deg = 0;   ///< φ* chosen by the exact design [deg]
  double finish_time = 0;      ///< t_f chosen by the exact design [s]
  double design_z_lift = 0;   ///< height of C_s the closed form promises (Fig. 10) [m]
  double box_height_end = 0;  ///< height of the grasp point where the simulated lift ends [m]
  bool static_lift_possible = false;           ///< the paper's premise (Fig. 1(b)) is lost
  LiftVerdict verdict;  ///< the one criterion on the simulated motion (calcLiftVerdict())
};

/// @param s a scenario.
/// @param x the searched variables.
/// @return `s` with the searched variables set to `x`.
Scenario withPosture(const Scenario& s, const PostureVariables& x);
/// @param s a scenario. @return its searched variables.
PostureVariables postureOf(const Scenario& s);

/// Scores a scenario's whole motion, in the exact design unless told otherwise (the search
/// always uses exact). Never throws for a design or pose the model rejects: that is a result
/// (simulated = false, worst = kInfeasibleMargin, verdict invalid).
/// @param s the scenario.
/// @param dt sample spacing [s].
/// @param w the simulated motion, filled when non-null and simulated.
/// @param mode the design mode.
/// @return the margins.
PostureMargins evaluatePosture(const Scenario& s, double dt, WholeMotion* w = nullptr,
                               DesignMode mode = DesignMode::exact);

/// What an infeasible design scores (the search adds the distance from the start, so that it
/// is led back).
constexpr double kInfeasibleMargin = -10.0;

/// Settings of the posture search (the `optimize` flags).
struct OptimizeOptions {
  int max_evaluations = 400;   ///< budget of whole-motion simulations in the search
  double search_dt = 0.005;    ///< sample spacing during the search [s]
  double final_dt = 0.001;     ///< the optimum and the start are re-scored at this spacing [s]
  int starts = 3;              ///< local searches: from the start, then from fixed points of the box
  /// Each start an independent search with an equal share of stage 1 (no evaluations shared
  /// between starts), run in parallel: TBB threads, and MPI ranks under mpirun, with the same
  /// result for any number of either. Off: the starts run one after the other, sharing what
  /// they simulated and handing the unused budget on.
  bool independent_starts = false;
  int threads = 0;             ///< threads for independent starts (per rank), 0 = every core
  /// "cobyla" (default): LN_COBYLA on the epigraph form from every start. For comparison:
  /// "sbplx", "bobyqa", "neldermead" on the bare minimum with a penalty for the height, and
  /// "crs2", "direct", "isres": a global stage (half the budget) then COBYLA from its best.
  std::string algorithm = "cobyla";
  unsigned seed = 20070410;    ///< NLopt's random seed (the stochastic global stages)
  /// The task (paper Fig. 10: the hand ends at C_s, z_lift): the box must end at least this high
  /// [m], in [0, 5]. Unset: as high as the starting design's simulated lift takes it. Without it
  /// the widest margins belong to postures that hardly lift at all (A barely ahead of B, φ_A → 0).
  std::optional<double> min_box_height;
};

/// What the posture search found.
struct OptimizeResult {
  Scenario start;    ///< the given scenario
  Scenario optimum;  ///< a complete scenario (φ, t_f set to the exact design's)
  PostureVariables start_x;    ///< the given posture
  PostureVariables optimum_x;  ///< the best posture
  PostureBounds bounds;        ///< the box searched
  PostureMargins start_margins;    ///< at final_dt
  PostureMargins optimum_margins;  ///< at final_dt
  WholeMotion start_motion;        ///< at final_dt
  WholeMotion optimum_motion;      ///< at final_dt
  Verification verification;                      ///< calcVerification(optimum, exact)
  OptimizeOptions options;  ///< as given
  std::string algorithm;    ///< the NLopt algorithms used, in words
  int evaluations = 0;     ///< simulations in the search (cache hits not counted)
  double search_worst = 0;   ///< the best worst margin of stage 1, at search_dt
  double leximin_value = std::numeric_limits<double>::quiet_NaN();  ///< stage 2: smallest free margin
  std::vector<std::string> leximin_held;  ///< stage 2: the margins held at the stage-1 worst
  double required_box_height = 0;  ///< min_box_height as used [m]
  bool box_height_met = false;     ///< the optimum ends at least that high (at final_dt)
  double wall_time = 0;     ///< [s], search and re-scoring
  /// False on MPI ranks other than 0 after independent starts: they hold no result and write
  /// nothing (always true without MPI).
  bool writer = true;
};

/// The posture search.
/// @param s the starting scenario, with the articulated sections.
/// @param options see OptimizeOptions.
/// @return the optimum, the start, both scored and simulated, and the optimum's verification.
/// @throws InputError when the options are out of range (InputError::quantity() names the
///         option: "evaluation budget", "sample spacing dt", "search sample spacing dt",
///         "number of starts", "minimum box height", "search algorithm"), the scenario has no articulated
///         robot, or the starting design itself cannot be simulated.
OptimizeResult optimizePosture(const Scenario& s, const OptimizeOptions& options = {});

/// A complete scenario file: every key of the schema, each value to its full precision, after
/// `header` (comment lines, each prefixed with "# ").
/// @param s the scenario.
/// @param header the comment, one or more lines.
/// @return the TOML text.
std::string formatScenarioToml(const Scenario& s, const std::string& header);

/// @param m a design's margins. @return them as JSON (optimize.json's `default.margins`, `optimum.margins`).
nlohmann::json toJson(const PostureMargins& m);
/// @param r a search result. @return optimize.json.
nlohmann::json toJson(const OptimizeResult& r);
/// @param r a search result. @return the human table.
std::string formatOptimizeTable(const OptimizeResult& r);

/// Writes optimized.toml, optimize.json, and default/ and optimum/ each with motion.csv and
/// summary.json (as `dynlift simulate`): all of them or none (writeResultFiles).
/// @throws InputError when `dir` is not a folder, ToolError when the file system refuses.
/// @param r a search result.
/// @param dir the output folder.
void writeOptimizeOutputs(const OptimizeResult& r, const std::string& dir);

}  // namespace dynlift
