#pragma once
/// @file
/// `dynlift sweep`: the design and its verification over a grid of scenario values, classified
/// as a dynamic lift that succeeds, a static lift that is possible, or infeasible (and why).
///
/// Each point runs, on the reduced model of `verify`: the closed-form design; Simbody's pinned
/// impact (the foot impulse, L_B(pre), and its identities: L_B conserved, the body point at B
/// still); the CVODE pendulum from the pinned post-impact state; and (15)–(20) with the
/// support-sharing policy along the preliminary motion (64 samples of the torso on its
/// cam-curve trajectory and the box at rest). Whether the dynamic lift succeeds is the one
/// criterion of model/lift_verdict.h on that evidence: no design or a failed identity is
/// `invalid`; a foot impulse that pulls down, or a floor reaction ≤ 0, `hops`; the pendulum
/// turning back with its CoM ahead of the toe `falls_back`; the ZMP outside [S_h, S_b] before
/// the impact, or a brake after an upright crossing that cannot keep it in the foot,
/// `zmp_outside`; the policy missing (15)–(20) `unsupported`; turning back short of upright
/// `held_short`; the grasp point (turned rigidly about B) below the design's z_lift `partial`.
/// With SweepModel::articulated each point runs `simulate`'s whole motion instead. A static lift
/// is possible, as in the paper's Fig. 1(b) and `simulate --static`, when from the posture the
/// dynamic lift starts in (torso at D0, box at C) the common CoM is over the foot [S_h, S_t];
/// otherwise "the body leans forward around the toe". Whether some other posture could lift
/// it (foot fixed, no joint limits: model/static_balance.h) is reported beside it.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/lift_verdict.h"
#include "model/scenario.h"

namespace dynlift {

/// One axis: KEY=FROM:TO:N, N ≥ 1 evenly spaced values (N = 1 gives FROM).
struct SweepAxis {
  std::string key;  ///< dotted scenario key; an [x, z] key by component (`object.grasp.x`)
  double from;      ///< first value
  double to;        ///< last value
  int n;            ///< number of values, ≥ 1
  /// @param i index, 0 ≤ i < n. @return the i-th value.
  double value(int i) const { return n == 1 ? from : from + (to - from) * i / (n - 1); }
};

/// The most points a sweep may have. A point costs about 0.3 ms of one core (Simbody's impact
/// on a new scenario, the CVODE pendulum) and about 0.5 kB (the point and its CSV row), so 10^6
/// points stay below ~0.5 GB and ~3 min on 2 cores; 10^7 would not.
constexpr std::size_t kMaxSweepPoints = 1000000;

/// Parses one `--x` / `--y` axis.
/// @param spec KEY=FROM:TO:N.
/// @param base the scenario the key must exist in.
/// @return the axis.
/// @throws InputError naming the spec and the rule (unknown key, N < 1, N > kMaxSweepPoints,
///         FROM > TO, not finite, (TO − FROM)·(N − 1) not a finite double).
SweepAxis parseSweepAxis(const std::string& spec, const Scenario& base);

/// @param x the first axis.
/// @param y the second axis, if any.
/// @throws InputError when the grid has more than kMaxSweepPoints points (naming the cap).
void checkSweepGrid(const SweepAxis& x, const std::optional<SweepAxis>& y);

/// Which model a sweep evaluates.
enum class SweepModel {
  reduced,     ///< the reduced model of `verify` (fast: the default)
  articulated  ///< the articulated whole motion of `simulate` (simulateWholeMotion(), dt = 1 ms)
};
/// @param m a model. @return "reduced" or "articulated".
const char* toString(SweepModel m);

/// How a grid point is classified.
enum class PointClass {
  dynamic_lift,  ///< a static lift is impossible from the starting posture; the dynamic lift succeeds
  static_lift,   ///< a static lift is possible from the starting posture
  infeasible     ///< neither: `reason` says why the dynamic lift fails
};
/// @param c a class. @return "dynamic_lift", "static_lift" or "infeasible".
const char* toString(PointClass c);

/// One grid point: one row of sweep.csv.
struct SweepPoint {
  double x;        ///< the first axis value
  double y;        ///< the second axis value (NaN without a second axis)
  PointClass cls;  ///< the classification
  bool dynamic_ok;  ///< the dynamic lift succeeds
  bool static_ok;   ///< a static lift is possible from the starting posture (common CoM over the foot)
  bool static_any_posture;  ///< some posture (foot fixed, no joint limits) holds it statically
  LiftVerdictClass verdict;  ///< the one criterion (model/lift_verdict.h); dynamic_ok iff succeeds
  std::string reason;  ///< the verdict's reasons, "; "-separated ("" when it succeeds)
  double L_B;            ///< eq. (1) [kg m²/s]
  double L_B_pre_ratio;  ///< L_B(pre) of the pinned impact / L_B
  double foot_impulse_x;  ///< pinned impact's foot impulse, floor on robot [N s]
  double foot_impulse_z;  ///< [N s]
  double min_margin;  ///< smallest normalised margin of (15)–(20) before the impact
  double zmp_min;  ///< whole-system ZMP range before the impact: smallest x [m]
  double zmp_max;  ///< largest x [m]
  double static_com_x;      ///< common CoM at the start of the dynamic lift (robot at D0, box at C)
  std::string pendulum;     ///< pendulum outcome
  double final_angle;       ///< where the pendulum stops [rad] (NaN if it falls)
  double lift_angle_deg;  ///< φ used (the exact design's own in `exact`) [deg]
  double finish_time;     ///< t_f used [s]
};

struct SweepWorkspace;
/// Evaluates one scenario (no exceptions: invalid points are classified).
/// @param s the scenario of this point.
/// @param mode the design mode.
/// @param ws opaque per-thread workspace (pass the same object for a thread's points).
/// @param model the model evaluated (the articulated one fills foot_impulse, zmp, pendulum
///        (its LiftOutcome) and final_angle from the whole motion; min_margin, L_B_pre_ratio stay NaN).
/// @return the point, with x and y NaN (runSweep() sets them).
SweepPoint evaluateSweepPoint(const Scenario& s, DesignMode mode, SweepWorkspace& ws,
                              SweepModel model = SweepModel::reduced);

/// A whole sweep.
struct SweepResult {
  SweepAxis x;                     ///< the first axis
  std::optional<SweepAxis> y;      ///< the second axis, if any
  DesignMode mode;                 ///< the design mode
  std::vector<SweepPoint> points;  ///< x fastest
  double seconds;                  ///< wall time [s]
  int threads;                     ///< worker threads used (per rank under MPI)
  SweepModel model = SweepModel::reduced;  ///< the model evaluated
  int ranks = 1;                   ///< MPI ranks that shared the points (1 without MPI)
  /// True in the process that holds the points and writes the outputs: always without MPI,
  /// rank 0 under MPI. The other ranks get no points and write nothing.
  bool writer = true;
};

/// Runs every grid point in parallel (runDistributed(): TBB threads, and MPI ranks under
/// mpirun); the result does not depend on the number of threads or ranks.
/// @param base the scenario the axes change.
/// @param mode the design mode.
/// @param x the first axis.
/// @param y the second axis, if any.
/// @param threads worker threads (per rank), 0 = every core (shared among the node's ranks).
/// @param progress called now and then with (done, total), one call at a time (rank 0 only).
/// @param model the model evaluated at every point.
/// @return every point, x fastest; on MPI ranks other than 0 no points and `writer` false.
SweepResult runSweep(const Scenario& base, DesignMode mode, const SweepAxis& x,
                     const std::optional<SweepAxis>& y, int threads = 0,
                     const std::function<void(std::size_t, std::size_t)>& progress = {},
                     SweepModel model = SweepModel::reduced);

/// @return the columns of sweep.csv after its first two, which are named after the swept keys
///         (the second is `y` when there is one axis).
const std::vector<std::string>& sweepCsvQuantities();

/// @param r a sweep. @return sweep.csv: a header and one row per point.
std::string formatSweepCsv(const SweepResult& r);

/// The feasibility map of the report: object mass against object distance in `exact` mode,
/// with the largest liftable mass per distance and the paper's own box marked.
/// @param base the scenario.
/// @param nx grid size in distance (from the toe + 5 cm to 0.9 m).
/// @param ny grid size in mass (0.5 to 30 kg).
/// @param threads worker threads, 0 = every core.
/// @return the sweep.
SweepResult runFeasibilityMap(const Scenario& base, int nx = 36, int ny = 36, int threads = 0);
/// For each x, the largest y whose dynamic lift succeeds (NaN where none does): with x the
/// object distance and y its mass, the largest liftable mass against distance.
/// @param r a two-axis sweep.
/// @return one (x, largest y) pair per x.
std::vector<std::pair<double, double>> largestDynamicY(const SweepResult& r);

}  // namespace dynlift
