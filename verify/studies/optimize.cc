#include "verify/studies/optimize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>

#include <nlopt.hpp>

#include "model/support_sharing.h"
#include "verify/output/design_report.h"
#include "verify/output/json_output.h"
#include "verify/io/staging_folder.h"
#include "verify/output/simulate_report.h"
#include "verify/output/verify_report.h"
#include "verify/distribute/byte_codec.h"
#include "verify/distribute/work_distribution.h"

namespace dynlift {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kVars = 4;  // D.x, D.z, lean, |r_D0D|
// Paper §III-C: the arms are "nearly stretched" at impact. This search reads "nearly" as 95 %.
constexpr double kStretchFloor = 0.95;
constexpr double kStretchScale = 1.0 - kStretchFloor;
// The box may end this much (over L_foot, ≈ 2 µm) below the required height: rounding.
constexpr double kHeightTolerance = 1e-5;
// Stage 1 (the max-min) takes this share of the evaluation budget, the leximin stage the rest.
constexpr double kStage1Fraction = 0.7;
// The leximin stage holds the margins within kLeximinGap of the stage-1 worst, at that worst
// less kLeximinSlack (for a ZMP margin, 1e-4 of the foot length: 22 µm, nothing measurable).
constexpr double kLeximinGap = 0.01;
constexpr double kLeximinSlack = 1e-4;
// Identifiers of the margins, in the order they are reported and handed to the optimiser.
const char* const kMarginIds[] = {"15", "16", "17", "18", "19", "20", "foot_cop",
                                  "zmp_support", "zmp_foot", "arm_stretch", "lift"};
constexpr int kMargins = sizeof kMarginIds / sizeof kMarginIds[0];
enum MarginIndex { k15, k16, k17, k18, k19, k20, kFootCop, kZmpSupport, kZmpFoot, kArmStretch, kLift };

std::string fmt(double v, const char* f = "%.6g") {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Shortest text that reads back as the same double, so a written scenario round-trips exactly
// and stays readable ("0.15", not "0.14999999999999999").
std::string exactNumber(double v) {
  for (int precision = 15; precision <= 17; ++precision) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", precision, v);
    if (std::strtod(b, nullptr) == v) {
      std::string s = b;
      // "58" would be a TOML integer; the schema takes it, but a float reads as what it is.
      if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
      return s;
    }
  }
  return fmt(v, "%.17g");
}

std::string exactPair(const Vec2& v) { return "[" + exactNumber(v.x()) + ", " + exactNumber(v.y()) + "]"; }

struct Tracker {
  double value = kInf, raw = kNaN, time = kNaN;
  void add(double v, double r, double t) {
    if (v < value) value = v, raw = r, time = t;
  }
};

const char* marginWhat(int i) {
  switch (i) {
    case k15: return "(15) box does not slip, |f_hx| < mu_obj (m_obj g - f_hz), over m_obj g";
    case k16: return "(16) box does not tip back about edge 1, -tau_edg1, over m_obj g d_obj";
    case k17: return "(17) box does not tip forward about edge 2, tau_edg2, over m_obj g d_obj";
    case k18: return "(18) box stays on the floor, m_obj g - f_hz, over m_obj g";
    case k19: return "(19) foot does not slip, mu_foot f_foot,z - |f_foot,x| (floor on foot), over m_all g";
    case k20: return "(20) foot stays on the floor, f_foot,z (floor on foot), over m_all g";
    case kFootCop: return "foot's own CoP inside [S_h, S_t] (box on the floor), moment over m_all g L_foot";
    case kZmpSupport: return "ZMP inside [S_h, S_b] before the impact, distance over L_foot";
    case kZmpFoot: return "ZMP inside [S_h, S_t] after the impact, distance over L_foot";
    case kArmStretch: return "arm nearly stretched at impact, min(1, (stretch - 0.95)/0.05)";
    case kLift: return "lift ends with the upper-body CoM over the foot, distance to the nearest edge over L_foot";
  }
  return "?";
}

const char* marginUnit(int i) {
  switch (i) {
    case k16: case k17: case kFootCop: return "N m";
    case k15: case k18: case k19: case k20: return "N";
    case kArmStretch: return "ratio";
    default: return "m";
  }
}

// ---- The search --------------------------------------------------------------------------------

using Point = std::array<double, kVars>;

PostureVariables fromUnit(const PostureBounds& b, const double* u) {
  auto lerp = [](double lo, double hi, double t) { return lo + t * (hi - lo); };
  PostureVariables x;
  x.torso_com = Vec2(lerp(b.lower.torso_com.x(), b.upper.torso_com.x(), u[0]),
                     lerp(b.lower.torso_com.y(), b.upper.torso_com.y(), u[1]));
  x.torso_pitch_deg = lerp(b.lower.torso_pitch_deg, b.upper.torso_pitch_deg, u[2]);
  x.path_length = lerp(b.lower.path_length, b.upper.path_length, u[3]);
  return x;
}

Point toUnit(const PostureBounds& b, const PostureVariables& x) {
  auto inv = [](double lo, double hi, double v) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); };
  return {inv(b.lower.torso_com.x(), b.upper.torso_com.x(), x.torso_com.x()),
          inv(b.lower.torso_com.y(), b.upper.torso_com.y(), x.torso_com.y()),
          inv(b.lower.torso_pitch_deg, b.upper.torso_pitch_deg, x.torso_pitch_deg),
          inv(b.lower.path_length, b.upper.path_length, x.path_length)};
}

// Every simulated point, and the best one for the current stage of the search.
//
// Stage 1 maximises the worst margin. Its optimum is degenerate: the binding margins there are
// those of the impact and after (arm stretch, ZMP over the foot, where the lift ends), which
// do not depend on |r_D0D| at all (the impact state of the exact design is fixed by the
// posture alone), so the path length is left wherever the search happened to stop. Stage 2
// is the next step of a leximin order: it keeps every margin at least the stage-1 worst (less
// kLeximinSlack) and maximises the smallest of the margins that were not binding.
class Search {
 public:
  Search(const Scenario& s, const PostureBounds& b, const OptimizeOptions& o, const Point& u0,
         double required_height)
      : s_(s), b_(b), o_(o), u0_(u0), required_height_(required_height) {
    free_.fill(true);
  }

  // The margins at a point, each simulated once.
  const PostureMargins& at(const double* u) {
    Point p;
    std::copy(u, u + kVars, p.begin());
    auto it = cache_.find(p);
    if (it != cache_.end()) return it->second;
    ++evaluations_;
    const PostureMargins& m =
        cache_.emplace(p, evaluatePosture(withPosture(s_, fromUnit(b_, u)), o_.search_dt)).first->second;
    consider(p, m);
    return m;
  }

  // The worst margin; an infeasible design also pays its distance from the start, so that a
  // local method that stepped out of reach is led back.
  double score(const Point& u, const PostureMargins& m) const {
    if (m.simulated) return m.worst;
    double d2 = 0;
    for (int i = 0; i < kVars; ++i) d2 += (u[i] - u0_[i]) * (u[i] - u0_[i]);
    return kInfeasibleMargin - std::sqrt(d2);
  }

  // How far the lift falls short of the task, over L_foot (≤ 0 when met); an infeasible design
  // falls short by 1 plus its distance from the start.
  double heightShortfall(const Point& u, const PostureMargins& m) const {
    if (!m.simulated) return 1 + (kInfeasibleMargin - score(u, m));
    return (required_height_ - m.box_height_end) / (s_.robot.toe - s_.robot.heel);
  }
  double heightShortfall(const double* u) {
    Point p;
    std::copy(u, u + kVars, p.begin());
    return heightShortfall(p, at(u));
  }

  double margin(const double* u, int i) {
    const PostureMargins& m = at(u);
    Point p;
    std::copy(u, u + kVars, p.begin());
    return m.simulated ? m.margins[i].value : score(p, m);
  }

  // Constraint k of the epigraph form, ≤ 0 when met: t ≤ m_k for a free margin, floor ≤ m_k
  // for one the stage holds.
  double constraint(const double* y, int k) {
    const double m = margin(y, k);
    return free_[k] ? y[kVars] - m : floor_ - m;
  }

  // The stage's objective at a point: the smallest free margin, −∞ when a held margin is below
  // its floor or the lift falls short of the height.
  double stageScore(const Point& p, const PostureMargins& m) const {
    if (heightShortfall(p, m) > kHeightTolerance) return -kInf;
    if (!m.simulated) return score(p, m);
    double s = kInf;
    for (int k = 0; k < kMargins; ++k) {
      const double v = m.margins[k].value;
      if (free_[k]) s = std::min(s, v);
      else if (v < floor_) return -kInf;
    }
    return s;
  }
  double stageScore(const Point& p) { return stageScore(p, at(p.data())); }

  // Stage 2 from the best point so far: hold the margins within `gap` of its worst at that
  // worst less `slack`, free the others.
  void beginLeximin(double gap, double slack) {
    const PostureMargins& m = at(best_.data());
    if (!m.simulated) return;
    floor_ = m.worst - slack;
    for (int k = 0; k < kMargins; ++k) free_[k] = m.margins[k].value > m.worst + gap;
    stage_best_ = -kInf;
    for (const auto& [p, pm] : cache_) consider(p, pm);
  }

  bool exhausted() const { return evaluations_ >= o_.max_evaluations; }
  int evaluations() const { return evaluations_; }
  // Simulations another search ran on this one's behalf (an independent start).
  void addEvaluations(int n) { evaluations_ += n; }
  /// The best point of the stage that meets the height; when none does, the one closest to it.
  const Point& best() const { return std::isinf(stage_best_) ? highest_ : best_; }
  double stageBest() const { return stage_best_; }
  bool anyHeld() const { return std::count(free_.begin(), free_.end(), false) > 0; }
  bool held(int k) const { return !free_[k]; }

 private:
  void consider(const Point& p, const PostureMargins& m) {
    const double sc = stageScore(p, m);
    if (sc > stage_best_) stage_best_ = sc, best_ = p;
    const double short_by = heightShortfall(p, m);
    if (short_by < least_short_) least_short_ = short_by, highest_ = p;
  }

  const Scenario& s_;
  const PostureBounds& b_;
  const OptimizeOptions& o_;
  Point u0_;
  double required_height_;
  std::map<Point, PostureMargins> cache_;
  int evaluations_ = 0;
  Point best_{}, highest_{};
  double stage_best_ = -kInf, least_short_ = kInf;
  std::array<bool, kMargins> free_;
  double floor_ = -kInf;
};

// COBYLA on the epigraph form: max t over (u, t) subject to t ≤ m_k(u) for every margin k. The
// minimum of the margins has a kink wherever the binding constraint changes, and the optimum
// of a max-min sits on such a kink, where two or more margins tie; COBYLA's linear models of
// each margin see those ties, a method fed the bare minimum sees a nonsmooth function.
struct EpigraphData {
  Search* search;
};

double epigraphObjective(unsigned n, const double* y, double* grad, void*) {
  if (grad) std::fill(grad, grad + n, 0.0);
  return y[kVars];  // t
}

void epigraphConstraints(unsigned m, double* result, unsigned n, const double* y, double* grad, void* data) {
  Search& s = *static_cast<EpigraphData*>(data)->search;
  if (grad) std::fill(grad, grad + m * n, 0.0);
  if (s.exhausted()) throw nlopt::forced_stop();
  for (unsigned k = 0; k + 1 < m; ++k) result[k] = s.constraint(y, static_cast<int>(k));
  result[m - 1] = s.heightShortfall(y);
}

void runCobyla(Search& search, const Point& from, int budget) {
  if (budget < 1 || search.exhausted()) return;
  nlopt::opt opt(nlopt::LN_COBYLA, kVars + 1);
  std::vector<double> lo(kVars + 1, 0.0), hi(kVars + 1, 1.0);
  lo[kVars] = kInfeasibleMargin - 10;
  hi[kVars] = 10;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  EpigraphData data{&search};
  opt.set_max_objective(epigraphObjective, nullptr);
  opt.add_inequality_mconstraint(epigraphConstraints, &data, std::vector<double>(kMargins + 1, 1e-6));
  opt.set_maxeval(budget);
  opt.set_xtol_abs(1e-4);
  std::vector<double> step(kVars + 1, 0.08);
  step[kVars] = 0.05;
  opt.set_initial_step(step);
  std::vector<double> y(from.begin(), from.end());
  const double t0 = search.stageScore(from);
  y.push_back(std::isinf(t0) ? search.score(from, search.at(from.data())) : t0);
  double f = 0;
  try {
    opt.optimize(y, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::runtime_error&) {
    // NLopt gives up on its own terms (e.g. a degenerate simplex); the best point seen stands.
  }
}

// The bare worst margin, with the height requirement as a penalty: for the methods that take
// no constraints, for comparison with the epigraph form.
double penalizedObjective(unsigned n, const double* u, double* grad, void* data) {
  Search& s = *static_cast<EpigraphData*>(data)->search;
  if (grad) std::fill(grad, grad + n, 0.0);
  if (s.exhausted()) throw nlopt::forced_stop();
  Point p;
  std::copy(u, u + kVars, p.begin());
  const PostureMargins& m = s.at(u);
  return s.score(p, m) - 10 * std::max(0.0, s.heightShortfall(p, m));
}

void runPenalized(Search& search, nlopt::algorithm alg, const Point& from, int budget) {
  nlopt::opt opt(alg, kVars);
  opt.set_lower_bounds(std::vector<double>(kVars, 0.0));
  opt.set_upper_bounds(std::vector<double>(kVars, 1.0));
  EpigraphData data{&search};
  opt.set_max_objective(penalizedObjective, &data);
  opt.set_maxeval(budget);
  opt.set_xtol_abs(1e-4);
  if (alg == nlopt::GN_CRS2_LM || alg == nlopt::GN_ISRES) opt.set_population(20);
  if (alg != nlopt::GN_DIRECT_L && alg != nlopt::GN_CRS2_LM && alg != nlopt::GN_ISRES)
    opt.set_initial_step(std::vector<double>(kVars, 0.08));
  std::vector<double> u(from.begin(), from.end());
  double f = 0;
  try {
    opt.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::runtime_error&) {
  }
}

// Fixed start points of the multi-start beyond the starting design: the centre of the box and
// two points of a Halton sequence (bases 2, 3, 5, 7), so the search is deterministic.
std::vector<Point> extraStarts(int count) {
  std::vector<Point> out;
  if (count <= 0) return out;
  out.push_back({0.5, 0.5, 0.5, 0.5});
  const int bases[kVars] = {2, 3, 5, 7};
  for (int i = 1; static_cast<int>(out.size()) < count; ++i) {
    Point p;
    for (int d = 0; d < kVars; ++d) {
      double f = 1, r = 0;
      for (int k = i; k > 0; k /= bases[d]) f /= bases[d], r += f * (k % bases[d]);
      p[d] = 0.15 + 0.7 * r;  // away from the faces, where the reach runs out
    }
    out.push_back(p);
  }
  return out;
}

// The multi-start with independent starts: each start is its own search (its own cache) with
// an equal share of stage 1, so that its result depends on nothing but its start point, and the
// starts run in parallel (runDistributed(): threads, and MPI ranks under mpirun). Each start
// returns its best point and its simulations; `search` then scores those points itself, in the
// order of the starts, so that stage 2 starts from the same state for any ranks and threads.
// @return false on MPI ranks other than 0, which hold no results.
bool runIndependentStarts(Search& search, const Scenario& s, const OptimizeResult& r, const OptimizeOptions& o,
                          const Point& u0, const std::vector<Point>& starts, int stage1,
                          const std::map<std::string, nlopt::algorithm>& local) {
  const int share = std::max(1, (stage1 - search.evaluations()) / static_cast<int>(starts.size()));
  std::vector<std::size_t> todo(starts.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  std::vector<std::pair<Point, int>> found(starts.size());
  const auto work = [&](std::size_t i) {
    Search own(s, r.bounds, o, u0, r.required_box_height);
    if (o.algorithm == "cobyla")
      runCobyla(own, starts[i], share);
    else
      runPenalized(own, local.at(o.algorithm), starts[i], share);
    ByteWriter w;
    for (double v : own.best()) w.put(v);
    w.put<std::int32_t>(own.evaluations());
    return w.take();
  };
  const auto deliver = [&](std::size_t i, const std::string& bytes) {
    ByteReader in(bytes);
    for (double& v : found[i].first) v = in.get<double>();
    found[i].second = in.get<std::int32_t>();
  };
  if (!runDistributed(todo, work, deliver, WorkOptions{o.threads})) return false;
  for (const auto& [best, evaluations] : found) {
    search.addEvaluations(evaluations);
    search.at(best.data());
  }
  return true;
}

}  // namespace

PostureBounds defaultPostureBounds(const Scenario& start) {
  const PostureVariables x = postureOf(start);
  PostureBounds b;
  // A must stay ahead of B (φ_A > 0): m_rob D_x + m_obj C_x > 0, with 1 cm to spare.
  const double dx_min = -start.object.mass * start.object.grasp.x() / start.robot.mass + 0.01;
  b.lower.torso_com = Vec2(std::min(x.torso_com.x(), std::max(x.torso_com.x() - 0.08, dx_min)), x.torso_com.y() - 0.12);
  b.upper.torso_com = Vec2(x.torso_com.x() + 0.08, x.torso_com.y() + 0.06);
  // Every bound contains the start, so the search begins where it is asked to.
  b.lower.torso_pitch_deg = std::min(x.torso_pitch_deg, std::max(x.torso_pitch_deg - 20, -80.0));
  b.upper.torso_pitch_deg = std::max(x.torso_pitch_deg, std::min(x.torso_pitch_deg + 25, 80.0));
  b.lower.path_length = std::min(x.path_length, 0.05);
  b.upper.path_length = std::max(x.path_length, 0.35);
  return b;
}

Scenario withPosture(const Scenario& s, const PostureVariables& x) {
  Scenario o = s;
  o.impact.torso_com = x.torso_com;
  o.impact.torso_pitch_deg = x.torso_pitch_deg;
  o.preliminary.path_length = x.path_length;
  return o;
}

PostureVariables postureOf(const Scenario& s) {
  return {s.impact.torso_com, s.impact.torso_pitch_deg, s.preliminary.path_length};
}

PostureMargins evaluatePosture(const Scenario& s, double dt, WholeMotion* w_out, DesignMode mode) {
  PostureMargins out;
  WholeMotion w;
  try {
    validateScenario(s);
    w = simulateWholeMotion(s, mode, dt);
  } catch (const InputError& e) {
    out.simulated = false;
    out.failure = e.what();
    LiftEvidence none;
    none.ran = false;
    none.failure = std::string("invalid: ") + e.what();
    out.verdict = calcLiftVerdict(none);
    out.worst = kInfeasibleMargin;
    out.binding = "infeasible";
    out.binding_time = kNaN;
    out.policy_min.fill(kNaN);
    out.box_height_end = kNaN;
    return out;
  }
  out.simulated = true;
  const double g = s.world.gravity, W = s.object.mass * g, Wall = (s.robot.mass + s.object.mass) * g;
  const double L_foot = s.robot.toe - s.robot.heel, Wd = W * s.object.base_length;
  const double policy_norm[6] = {W, Wd, Wd, W, Wall, Wall};

  Tracker tr[kMargins];
  std::array<double, 6> policy;
  policy.fill(kInf);
  for (const MotionSample& m : w.samples) {
    const double pm[6] = {m.margins.m15, m.margins.m16, m.margins.m17, m.margins.m18, m.margins.m19, m.margins.m20};
    for (int i = 0; i < 6; ++i)
      if (!std::isnan(pm[i])) policy[i] = std::min(policy[i], pm[i] / policy_norm[i]);
    out.policy_infeasible_samples += !m.support_feasible;
    if (m.phase == MotionPhase::preliminary) {
      const MaxMarginSupport sp =
          calcMaxMarginSupport(calcSupportHalfPlanes(s, calcRobotLoad(m, w.design.C), w.design.C));
      out.split_infeasible_samples += sp.t < 0;
      for (int i = 0; i <= kFootCop; ++i) tr[i].add(sp.margin[i], sp.raw[i], m.t);
      const double zmp = std::min(m.zmp_x - w.heel, w.support_front - m.zmp_x);
      tr[kZmpSupport].add(zmp / L_foot, zmp, m.t);
    } else {
      tr[k19].add(m.margins.m19 / Wall, m.margins.m19, m.t);
      tr[k20].add(m.margins.m20 / Wall, m.margins.m20, m.t);
      const double zmp = std::min(m.zmp_x - w.heel, w.toe - m.zmp_x);
      tr[kZmpFoot].add(zmp / L_foot, zmp, m.t);
    }
  }
  for (int i = 0; i < 6; ++i)
    if (std::isinf(policy[i])) policy[i] = kNaN;
  out.policy_min = policy;
  const double stretch = w.impact.arm_stretch;
  tr[kArmStretch].add(std::min(1.0, (stretch - kStretchFloor) / kStretchScale), stretch, w.design.finish_time / 2);
  // The same test as the simulation's fell_back: the upper body's CoM where it ends.
  const double x_end = w.impact.A_upper.norm() * std::sin(w.final_angle);
  const double lift = std::min(x_end - w.heel, w.toe - x_end);
  tr[kLift].add(lift / L_foot, lift, kNaN);

  out.worst = kInf;
  for (int i = 0; i < kMargins; ++i) {
    NamedMargin nm{kMarginIds[i], marginWhat(i), tr[i].value, tr[i].raw, marginUnit(i), tr[i].time};
    if (std::isinf(nm.value)) nm.value = kNaN;  // never applied (cannot happen for a whole motion)
    if (nm.value < out.worst) out.worst = nm.value, out.binding = nm.id, out.binding_time = nm.time;
    out.margins.push_back(nm);
  }
  out.outcome = w.outcome;
  out.arm_stretch = stretch;
  out.final_angle_deg = radToDeg(w.final_angle);
  out.lift_angle_deg = w.design.lift_angle_deg;
  out.finish_time = w.design.finish_time;
  out.design_z_lift = w.design.z_lift;
  out.box_height_end = w.samples.back().object.y();
  out.verdict = calcLiftVerdict(w);
  if (w_out != nullptr) *w_out = std::move(w);
  return out;
}

OptimizeResult optimizePosture(const Scenario& s, const OptimizeOptions& o) {
  if (o.max_evaluations < 1 || o.max_evaluations > 100000)
    throw InputError("evaluation budget = " + std::to_string(o.max_evaluations) + ": must be in [1, 100000] simulations",
                     "evaluation budget");
  checkSampleSpacing(o.search_dt, 0, "search sample spacing dt");
  checkSampleSpacing(o.final_dt, 0, "sample spacing dt");
  if (o.starts < 1 || o.starts > 16)
    throw InputError("number of starts = " + std::to_string(o.starts) + ": must be in [1, 16]", "number of starts");
  if (o.threads < 0 || o.threads > 1024)
    throw InputError("threads = " + std::to_string(o.threads) + ": must be in [0, 1024] (0: every core)", "threads");
  if (o.min_box_height && !(std::isfinite(*o.min_box_height) && *o.min_box_height >= 0 && *o.min_box_height <= 5))
    throw InputError("minimum box height = " + fmt(*o.min_box_height) +
                         " m: must be a finite height in [0, 5] m (the box ends above the floor, within the workspace)",
                     "minimum box height");
  if (!s.has_articulated)
    throw InputError("optimize: the scenario has no articulated robot: add the [legs], [torso] and [arms] sections (see data/hrp2_box.toml)");
  const auto t0 = std::chrono::steady_clock::now();

  OptimizeResult r;
  r.options = o;
  r.start = s;
  r.start_x = postureOf(s);
  r.start_margins = evaluatePosture(s, o.final_dt, &r.start_motion);
  if (!r.start_margins.simulated)
    throw InputError("optimize: the starting design cannot be simulated, so there is nothing to search around: " +
                     r.start_margins.failure);
  // The search samples its motions at search_dt: held to the same row cap as dt, on the start's
  // motion, so that a spacing no motion could be sampled at is bad input, not a failed search.
  checkSampleSpacing(o.search_dt, r.start_motion.samples.back().t - r.start_motion.samples.front().t,
                     "search sample spacing dt");
  r.bounds = defaultPostureBounds(s);
  const Point u0 = toUnit(r.bounds, r.start_x);

  const std::map<std::string, nlopt::algorithm> local = {
      {"sbplx", nlopt::LN_SBPLX}, {"bobyqa", nlopt::LN_BOBYQA}, {"neldermead", nlopt::LN_NELDERMEAD}};
  const std::map<std::string, nlopt::algorithm> global = {
      {"crs2", nlopt::GN_CRS2_LM}, {"direct", nlopt::GN_DIRECT_L}, {"isres", nlopt::GN_ISRES}};
  if (o.algorithm != "cobyla" && !local.count(o.algorithm) && !global.count(o.algorithm))
    throw InputError("search algorithm = '" + o.algorithm + "': must be cobyla, sbplx, bobyqa, neldermead, crs2, direct or isres",
                     "search algorithm");
  r.required_box_height = o.min_box_height ? *o.min_box_height : r.start_margins.box_height_end;
  Search search(s, r.bounds, o, u0, r.required_box_height);
  search.at(u0.data());
  nlopt::srand(o.seed);
  std::vector<Point> starts = {u0};
  // Stage 1 gets most of the budget: COBYLA converges from each start in well under 100.
  const int stage1 = std::max(1, static_cast<int>(o.max_evaluations * kStage1Fraction));
  if (global.count(o.algorithm)) {
    runPenalized(search, global.at(o.algorithm), u0, stage1 / 2);
    const Point global_best = search.best();
    runCobyla(search, global_best, stage1 - search.evaluations());
    r.algorithm = "NLopt " + o.algorithm + " (global, half of stage 1), then LN_COBYLA on the epigraph form from its best";
  } else {
    for (const Point& p : extraStarts(o.starts - 1)) starts.push_back(p);
    if (o.independent_starts) {
      if (!runIndependentStarts(search, s, r, o, u0, starts, stage1, local)) {
        r.writer = false;  // an MPI rank other than 0: rank 0 finishes the search
        return r;
      }
    }
    // The budget is split evenly; a start the previous ones already beat still gets its share,
    // in case the landscape has separate basins (which margin binds changes across the box).
    for (std::size_t i = 0; i < starts.size() && search.evaluations() < stage1 && !o.independent_starts; ++i) {
      const int share = std::max(1, (stage1 - search.evaluations()) / static_cast<int>(starts.size() - i));
      if (o.algorithm == "cobyla")
        runCobyla(search, starts[i], share);
      else
        runPenalized(search, local.at(o.algorithm), starts[i], share);
    }
    r.algorithm = "NLopt " + std::string(o.algorithm == "cobyla" ? "LN_COBYLA on the epigraph form (max t s.t. t <= m_k)"
                                                                 : o.algorithm + " on the penalised worst margin") +
                  ", " + std::to_string(starts.size()) + " deterministic start(s) (the given design, the box centre, Halton points)";
    if (o.independent_starts) r.algorithm += ", each an independent search with an equal share of stage 1";
  }
  r.search_worst = search.stageBest();
  // Stage 2, the leximin tie-break, with what is left.
  if (std::isfinite(search.stageBest()) && o.max_evaluations - search.evaluations() >= kVars + 2) {
    search.beginLeximin(kLeximinGap, kLeximinSlack);
    if (search.anyHeld()) {
      const Point from = search.best();
      runCobyla(search, from, o.max_evaluations - search.evaluations());
      r.leximin_value = search.stageBest();
      for (int k = 0; k < kMargins; ++k)
        if (search.held(k)) r.leximin_held.push_back(kMarginIds[k]);
      r.algorithm += "; then a leximin stage (LN_COBYLA): the binding margins held, the smallest of the others maximised";
    }
  }
  r.evaluations = search.evaluations();

  r.optimum_x = fromUnit(r.bounds, search.best().data());
  r.optimum_margins = evaluatePosture(withPosture(s, r.optimum_x), o.final_dt, &r.optimum_motion);
  // The search's spacing is coarser than the final one; should the optimum not survive the
  // finer sampling, say so through the numbers rather than hide it: the start is kept.
  if (!r.optimum_margins.simulated) {
    r.optimum_x = r.start_x;
    r.optimum_margins = r.start_margins;
    r.optimum_motion = r.start_motion;
  }
  r.box_height_met = r.optimum_margins.box_height_end >=
                     r.required_box_height - kHeightTolerance * (s.robot.toe - s.robot.heel);
  r.optimum = withPosture(s, r.optimum_x);
  // In the exact design φ and t_f are outputs; writing them makes the file's paper-mode design
  // the same motion.
  r.optimum.impact.lift_angle_deg = r.optimum_margins.lift_angle_deg;
  r.optimum.preliminary.finish_time = r.optimum_margins.finish_time;
  r.start_margins.static_lift_possible = !simulateStaticLift(s, DesignMode::exact, o.final_dt).zmp_left_foot;
  r.optimum_margins.static_lift_possible = !simulateStaticLift(r.optimum, DesignMode::exact, o.final_dt).zmp_left_foot;
  r.verification = calcVerification(r.optimum, DesignMode::exact);
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string formatScenarioToml(const Scenario& s, const std::string& header) {
  std::string out;
  std::size_t pos = 0;
  while (pos <= header.size() && !header.empty()) {
    const std::size_t nl = header.find('\n', pos);
    const std::string line = header.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    out += line.empty() ? "#\n" : "# " + line + "\n";
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  // The schema's order is the sections' order; the articulated sections come last.
  std::string section;
  for (const ScenarioValue& v : scenarioValues(s)) {
    if (v.articulated && !s.has_articulated) continue;
    const std::size_t dot = v.key.find('.');
    if (v.key.substr(0, dot) != section) {
      section = v.key.substr(0, dot);
      out += "\n[" + section + "]\n";
    }
    out += v.key.substr(dot + 1) + " = " +
           (v.count == 1 ? exactNumber(v.value[0]) : exactPair(Vec2(v.value[0], v.value[1]))) + "\n";
  }
  // The table's entries on the articulated robot go with it.
  std::string table;
  for (const Uncertainty& u : s.uncertainty) {
    bool articulated = false;
    for (const ScenarioKey& k : scenarioSchema())
      if (u.key == k.key || u.key.rfind(k.key + ".", 0) == 0) articulated = k.articulated;
    if (!articulated || s.has_articulated) table += u.key + " = \"" + u.text() + "\"\n";
  }
  if (!table.empty()) out += "\n[uncertainty]\n" + table;
  return out;
}

namespace {

// A value that does not apply (NaN: a margin without a time, a constraint that never applied)
// is left out of its object, never written as null.
void setIfFinite(nlohmann::json& j, const std::string& key, double v) {
  if (std::isfinite(v)) j[key] = v;
}

nlohmann::json variablesJson(const PostureVariables& x) {
  return {{"torso_com", toJson(x.torso_com)}, {"torso_pitch_deg", x.torso_pitch_deg}, {"path_length", x.path_length}};
}

}  // namespace

nlohmann::json toJson(const PostureMargins& m) {
  nlohmann::json j;
  j["simulated"] = m.simulated;
  if (!m.simulated) {
    j["failure"] = m.failure;
    j["worst"] = m.worst;
    return j;
  }
  j["worst"] = m.worst;
  j["binding"] = m.binding;
  setIfFinite(j, "binding_time", m.binding_time);
  nlohmann::json margins = nlohmann::json::object();
  for (const NamedMargin& nm : m.margins) {
    nlohmann::json one = {{"unit", nm.unit}, {"what", nm.what}};
    setIfFinite(one, "value", nm.value);
    setIfFinite(one, "raw", nm.raw);
    setIfFinite(one, "time", nm.time);
    margins[nm.id] = one;
  }
  j["margins"] = margins;
  nlohmann::json policy = nlohmann::json::object();
  for (int i = 0; i < 6; ++i) setIfFinite(policy, std::to_string(15 + i), m.policy_min[i]);
  j["policy_min_margins"] = policy;
  j["policy_infeasible_samples"] = m.policy_infeasible_samples;
  j["split_infeasible_samples"] = m.split_infeasible_samples;
  j["outcome"] = toString(m.outcome);
  j["verdict"] = toJson(m.verdict, "Articulated model (prescribed motion)");
  j["arm_stretch"] = m.arm_stretch;
  j["final_angle_deg"] = m.final_angle_deg;
  j["lift_angle_deg"] = m.lift_angle_deg;
  j["finish_time"] = m.finish_time;
  j["design_z_lift"] = m.design_z_lift;
  j["box_height_end"] = m.box_height_end;
  j["static_lift_possible"] = m.static_lift_possible;
  return j;
}

nlohmann::json toJson(const OptimizeResult& r) {
  nlohmann::json j;
  j["mode"] = "exact";
  j["algorithm"] = r.algorithm;
  j["evaluations"] = r.evaluations;
  j["max_evaluations"] = r.options.max_evaluations;
  j["starts"] = r.options.starts;
  j["search_dt"] = r.options.search_dt;
  j["dt"] = r.options.final_dt;
  j["search_worst"] = r.search_worst;
  j["leximin_held"] = r.leximin_held;
  setIfFinite(j, "leximin_value", r.leximin_value);
  j["required_box_height"] = r.required_box_height;
  j["box_height_met"] = r.box_height_met;
  j["wall_time"] = r.wall_time;
  j["bounds"] = {{"lower", variablesJson(r.bounds.lower)}, {"upper", variablesJson(r.bounds.upper)}};
  j["default"] = {{"variables", variablesJson(r.start_x)}, {"margins", toJson(r.start_margins)}};
  j["optimum"] = {{"variables", variablesJson(r.optimum_x)}, {"margins", toJson(r.optimum_margins)}};
  j["improvement"] = r.optimum_margins.worst - r.start_margins.worst;
  const IdentityTally tally = tallyIdentities(r.verification.checks);
  j["verification"] = {{"mode", "exact"}, {"identities", tally.identities}, {"failed", tally.failed},
                       {"all_identities_hold", r.verification.allIdentitiesHold()}};
  return j;
}

std::string formatOptimizeTable(const OptimizeResult& r) {
  const PostureMargins &a = r.start_margins, &b = r.optimum_margins;
  std::string out = "dynlift optimize (mode exact): the impact posture with the largest worst-case margin\n";
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %s\n  %d simulations at dt = %g s, %.2f s wall time\n\n", r.algorithm.c_str(),
                r.evaluations, r.options.search_dt, r.wall_time);
  out += buf;
  std::snprintf(buf, sizeof buf, "  %-26s %14s %14s   %s\n", "", "default", "optimum", "bounds");
  out += buf;
  auto var = [&](const char* name, double x0, double x1, double lo, double hi, const char* unit) {
    if (std::isnan(lo))
      std::snprintf(buf, sizeof buf, "  %-26s %14.4f %14.4f   %s, set by the exact design\n", name, x0, x1, unit);
    else
      std::snprintf(buf, sizeof buf, "  %-26s %14.4f %14.4f   [%.4g, %.4g] %s\n", name, x0, x1, lo, hi, unit);
    out += buf;
  };
  var("D.x (impact.torso_com)", r.start_x.torso_com.x(), r.optimum_x.torso_com.x(), r.bounds.lower.torso_com.x(),
      r.bounds.upper.torso_com.x(), "m");
  var("D.z", r.start_x.torso_com.y(), r.optimum_x.torso_com.y(), r.bounds.lower.torso_com.y(),
      r.bounds.upper.torso_com.y(), "m");
  var("torso_pitch_deg", r.start_x.torso_pitch_deg, r.optimum_x.torso_pitch_deg, r.bounds.lower.torso_pitch_deg,
      r.bounds.upper.torso_pitch_deg, "deg");
  var("path_length", r.start_x.path_length, r.optimum_x.path_length, r.bounds.lower.path_length,
      r.bounds.upper.path_length, "m");
  var("lift angle phi*", a.lift_angle_deg, b.lift_angle_deg, kNaN, kNaN, "deg");
  var("finish time t_f", a.finish_time, b.finish_time, kNaN, kNaN, "s");
  var("z_lift (designed)", a.design_z_lift, b.design_z_lift, kNaN, kNaN, "m");
  std::snprintf(buf, sizeof buf, "  %-26s %14.4f %14.4f   required >= %.4f m%s\n", "box height at the end", a.box_height_end,
                b.box_height_end, r.required_box_height, r.box_height_met ? "" : "  -- NOT MET");
  out += buf;
  out += "\n  margins (dimensionless, worst over the motion; before the impact at the best support split)\n";
  for (std::size_t i = 0; i < a.margins.size() && i < b.margins.size(); ++i) {
    std::snprintf(buf, sizeof buf, "  %-26s %14.4f %14.4f   %s\n", a.margins[i].id.c_str(), a.margins[i].value,
                  b.margins[i].value, b.margins[i].what.c_str());
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "  %-26s %14.4f %14.4f   binding: %s (default), %s (optimum)\n", "WORST", a.worst,
                b.worst, a.binding.c_str(), b.binding.c_str());
  out += buf;
  out += "\n  the simulation's min-norm sharing policy (normalised the same way)\n";
  for (int i = 0; i < 6; ++i) {
    std::snprintf(buf, sizeof buf, "  policy (%d)%16s %14.4g %14.4g\n", 15 + i, "", a.policy_min[i], b.policy_min[i]);
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "  %-26s %14d %14d\n  %-26s %14s %14s\n  %-26s %14.4f %14.4f\n  %-26s %14.3f %14.3f\n  %-26s %14s %14s\n",
                "policy infeasible samples", a.policy_infeasible_samples, b.policy_infeasible_samples, "outcome",
                toString(a.outcome), toString(b.outcome), "arm stretch at impact", a.arm_stretch, b.arm_stretch,
                "final angle [deg]", a.final_angle_deg, b.final_angle_deg, "static lift possible",
                a.static_lift_possible ? "yes" : "no", b.static_lift_possible ? "yes" : "no");
  out += buf;
  std::snprintf(buf, sizeof buf, "  %-26s %14s %14s\n", "verdict", toString(a.verdict.verdict), toString(b.verdict.verdict));
  out += buf;
  const IdentityTally tally = tallyIdentities(r.verification.checks);
  const int identities = tally.identities, failed = static_cast<int>(tally.failed.size());
  std::snprintf(buf, sizeof buf, "\n  verify --mode exact on the optimum: %d of %d identities hold%s\n",
                identities - failed, identities, failed ? "  -- FAILED" : "");
  out += buf;
  return out;
}

void writeOptimizeOutputs(const OptimizeResult& r, const std::string& dir) {
  char head[1024];
  std::snprintf(head, sizeof head,
                "Generated by `dynlift optimize` (the posture search, paper §VI future work): do not edit by hand.\n"
                "Impact posture and path length chosen for the largest worst-case margin of the whole motion in\n"
                "the exact design: worst margin %.6g (binding: %s), against %.6g for the design searched from.\n"
                "impact.lift_angle_deg and preliminary.finish_time are the exact design's outputs (phi*, t_f),\n"
                "so that --mode paper reproduces the same motion. Every other value is the input scenario's.\n"
                "Check it with: dynlift verify --mode exact --scenario optimized.toml",
                r.optimum_margins.worst, r.optimum_margins.binding.c_str(), r.start_margins.worst);
  // Every document is checked before the first file is written.
  writeResultFiles(dir, {{"optimized.toml", formatScenarioToml(r.optimum, head)},
                         {"optimize.json", checkedJson(toJson(r), "optimize.json")},
                         {"default/motion.csv", formatMotionCsv(r.start_motion.samples)},
                         {"default/summary.json", checkedJson(summarize(r.start_motion), "default/summary.json")},
                         {"optimum/motion.csv", formatMotionCsv(r.optimum_motion.samples)},
                         {"optimum/summary.json", checkedJson(summarize(r.optimum_motion), "optimum/summary.json")}});
}

}  // namespace dynlift
