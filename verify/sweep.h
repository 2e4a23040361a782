#pragma once
/// @file
/// `dynlift sweep`: the design and its verification over a grid of scenario values, classified
/// as a dynamic lift that succeeds, a static lift that is possible, or infeasible (and why).
///
/// Each point runs, on the reduced model of `verify`: the closed-form design; Simbody's pinned
/// impact (the foot impulse, L_B(pre), and its identities: L_B conserved, the body point at B
/// still); the CVODE pendulum from the pinned post-impact state; and (15)–(20) with the
/// support-sharing policy along the preliminary motion (64 samples of the torso on its
/// cam-curve trajectory and the box at rest). The dynamic lift succeeds when the design
/// exists, the identities hold, the foot is not asked to be pulled down, the support policy
/// and the whole-system ZMP stay inside [S_h, S_b] before the impact, and the pendulum ends
/// upright, braked inside the foot, or turned back with its CoM over the foot. A static lift
/// is possible, as in the paper's Fig. 1(b) and `simulate --static`, when from the posture the
/// dynamic lift starts in (torso at D0, box at C) the common CoM is over the foot [S_h, S_t];
/// otherwise "the body leans forward around the toe". Whether some other posture could lift
/// it (foot fixed, no joint limits: model/static_balance.h) is reported beside it.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"

namespace dynlift {

/// One axis: KEY=FROM:TO:N, N ≥ 1 evenly spaced values (N = 1 gives FROM).
struct SweepAxis {
  std::string key;
  double from, to;
  int n;
  double value(int i) const { return n == 1 ? from : from + (to - from) * i / (n - 1); }
};

/// @throws InputError naming the spec and the rule (unknown key, N < 1, FROM > TO, not finite).
SweepAxis parseSweepAxis(const std::string& spec, const Scenario& base);

enum class PointClass { dynamic_lift, static_lift, infeasible };
const char* toString(PointClass c);

struct SweepPoint {
  double x, y;  ///< the axis values (y = NaN without a second axis)
  PointClass cls;
  bool dynamic_ok, static_ok;
  bool static_any_posture;  ///< some posture (foot fixed, no joint limits) holds it statically
  std::string reason;  ///< why the dynamic lift fails ("" when it succeeds)
  double L_B, L_B_pre_ratio;  ///< eq. (1) and what the impact delivers, relative
  double foot_impulse_x, foot_impulse_z;
  double min_margin;  ///< smallest normalised margin of (15)–(20) before the impact
  double zmp_min, zmp_max;  ///< whole-system ZMP range before the impact
  double static_com_x;      ///< common CoM at the start of the dynamic lift (robot at D0, box at C)
  std::string pendulum;     ///< pendulum outcome
  double final_angle;       ///< where the pendulum stops [rad] (NaN if it falls)
  double lift_angle_deg, finish_time;
};

/// Evaluates one scenario (no exceptions: invalid points are classified).
/// @param solver_cache opaque per-thread cache (pass the same object for a thread's points).
struct SweepWorkspace;
SweepPoint evaluateSweepPoint(const Scenario& s, DesignMode mode, SweepWorkspace& ws);

struct SweepResult {
  SweepAxis x;
  std::optional<SweepAxis> y;
  DesignMode mode;
  std::vector<SweepPoint> points;  ///< x fastest
  double seconds;
  int threads;
};

/// @param threads worker threads, 0 = every core.
/// @param progress called now and then with (done, total) from the calling thread's view.
SweepResult runSweep(const Scenario& base, DesignMode mode, const SweepAxis& x,
                     const std::optional<SweepAxis>& y, int threads = 0,
                     const std::function<void(std::size_t, std::size_t)>& progress = {});

/// sweep.csv: one row per point.
std::string formatSweepCsv(const SweepResult& r);

struct FigureData;

/// The heat map of a sweep (paper-figures/sweep_heatmap.gp).
FigureData makeSweepHeatmapFigure(const SweepResult& r);

/// The line plot of a sweep along one axis (paper-figures/sweep_line.gp): each point's class
/// and its smallest margin of (15)-(20).
FigureData makeSweepLineFigure(const SweepResult& r);

/// The sweep's figure: the heat map for a grid, the line plot when only one axis has more than
/// one value (a one-pixel image has no range to draw).
FigureData makeSweepFigure(const SweepResult& r);

/// `dynlift sweep --out DIR`: sweep.csv, sweep_summary.json and the figure's CSV, script, SVG
/// and PNG, moved into DIR all together or not at all (other files in DIR are kept).
/// @throws InputError when DIR is not a folder, ToolError (gnuplot, the file system).
void writeSweepOutputs(const SweepResult& r, const std::string& summary_json, const std::string& out_dir);

/// The feasibility map of the report: object mass against object distance in `exact` mode,
/// with the largest liftable mass per distance and the paper's own box marked.
/// @param nx, ny grid size (distance from the toe + 5 cm to 0.9 m, mass 0.5 to 30 kg).
SweepResult runFeasibilityMap(const Scenario& base, int nx = 36, int ny = 36, int threads = 0);
FigureData makeFeasibilityMapFigure(const SweepResult& r, const Scenario& base);

/// For each x, the largest y whose dynamic lift succeeds (NaN where none does): with x the
/// object distance and y its mass, the largest liftable mass against distance.
std::vector<std::pair<double, double>> largestDynamicY(const SweepResult& r);

}  // namespace dynlift
