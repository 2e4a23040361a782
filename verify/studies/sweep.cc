#include "verify/studies/sweep.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <tbb/enumerable_thread_specific.h>

#include "model/constraints.h"
#include "model/static_balance.h"
#include "model/support_sharing.h"
#include "model/torso_trajectory.h"
#include "model/upright_braking.h"
#include "model/zmp.h"
#include "solver/impact/impact.h"
#include "solver/motion/whole_motion.h"
#include "solver/cvode/pendulum_cvode.h"
#include "verify/distribute/byte_codec.h"
#include "verify/distribute/mpi_session.h"
#include "verify/distribute/work_distribution.h"
#include "verify/verification.h"

namespace dynlift {

struct SweepWorkspace {
  // Scenarios change at every point, so the solver's per-scenario cache only costs memory.
  ImpactSolver solver{ImpactSolverOptions{false, false, 1}};
  // Sampled once per geometry: most sweeps vary masses and positions, not link lengths.
  std::unique_ptr<StaticPostures> postures;
};

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kPreliminarySamples = 64;
// Identities of the pinned impact, as in `verify`.
constexpr double kTolIdentity = 1e-12;

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Every point ends here: the one criterion names it (model/lift_verdict.h).
SweepPoint finish(SweepPoint p, const LiftEvidence& e) {
  const LiftVerdict v = calcLiftVerdict(e);
  p.verdict = v.verdict;
  p.dynamic_ok = v.success;
  p.reason.clear();
  for (const std::string& r : v.reasons) p.reason += (p.reason.empty() ? "" : "; ") + r;
  p.cls = p.static_ok ? PointClass::static_lift : v.success ? PointClass::dynamic_lift : PointClass::infeasible;
  return p;
}

SweepPoint failed(SweepPoint p, const std::string& why) {
  LiftEvidence e;
  e.ran = false;
  e.failure = why;
  return finish(p, e);
}

SweepPoint leftFloor(SweepPoint p, double t) {
  LiftEvidence e;
  e.left_floor = true;
  e.left_floor_time = t;
  return finish(p, e);
}

// The articulated model of `simulate` at this point, at its default sample spacing.
SweepPoint evaluateArticulated(SweepPoint p, const Scenario& s, DesignMode mode) {
  WholeMotion w;
  try {
    w = simulateWholeMotion(s, mode, 1e-3);
  } catch (const std::exception& e) {  // InputError (out of reach), NumericalError
    return failed(p, std::string("invalid: ") + e.what());
  }
  p.pendulum = toString(w.outcome);
  if (w.impact_reached) {
    p.foot_impulse_x = w.impact.foot_impulse.x();
    p.foot_impulse_z = w.impact.foot_impulse.y();
  }
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (const MotionSample& m : w.samples)
    if (m.phase == MotionPhase::preliminary) zmin = std::min(zmin, m.zmp_x), zmax = std::max(zmax, m.zmp_x);
  if (zmin <= zmax) p.zmp_min = zmin, p.zmp_max = zmax;
  p.final_angle = w.outcome == LiftOutcome::left_floor ? kNaN : w.final_angle;
  return finish(p, calcLiftEvidence(w));
}

}  // namespace

const char* toString(SweepModel m) { return m == SweepModel::reduced ? "reduced" : "articulated"; }

const char* toString(PointClass c) {
  switch (c) {
    case PointClass::dynamic_lift: return "dynamic_lift";
    case PointClass::static_lift: return "static_lift";
    case PointClass::infeasible: return "infeasible";
  }
  return "?";
}

SweepAxis parseSweepAxis(const std::string& spec, const Scenario& base) {
  const std::size_t eq = spec.find('=');
  const std::size_t c1 = spec.find(':', eq == std::string::npos ? 0 : eq);
  const std::size_t c2 = c1 == std::string::npos ? c1 : spec.find(':', c1 + 1);
  if (eq == std::string::npos || c1 == std::string::npos || c2 == std::string::npos || eq == 0)
    throw InputError("sweep axis '" + spec + "': malformed, expected KEY=FROM:TO:N (e.g. object.mass=1:10:10)");
  SweepAxis a;
  a.key = spec.substr(0, eq);
  try {
    std::size_t used = 0;
    const std::string f = spec.substr(eq + 1, c1 - eq - 1), t = spec.substr(c1 + 1, c2 - c1 - 1),
                      n = spec.substr(c2 + 1);
    a.from = std::stod(f, &used);
    if (used != f.size()) throw std::invalid_argument(f);
    a.to = std::stod(t, &used);
    if (used != t.size()) throw std::invalid_argument(t);
    const long nl = std::stol(n, &used);
    if (used != n.size()) throw std::invalid_argument(n);
    if (nl < 1) throw InputError("sweep axis '" + spec + "': N = " + n + ": must be >= 1");
    if (nl > static_cast<long>(kMaxSweepPoints))
      throw InputError("sweep axis '" + spec + "': N = " + n + ": must be <= " + std::to_string(kMaxSweepPoints));
    a.n = static_cast<int>(nl);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    throw InputError("sweep axis '" + spec + "': FROM, TO must be numbers and N an integer (KEY=FROM:TO:N)");
  }
  if (!std::isfinite(a.from) || !std::isfinite(a.to))
    throw InputError("sweep axis '" + spec + "': FROM and TO must be finite");
  if (a.n > 1 && !(a.from < a.to))
    throw InputError("sweep axis '" + spec + "': FROM = " + fmt(a.from) + " > TO = " + fmt(a.to) +
                     ": must be FROM < TO when N > 1");
  // The grid's values are FROM + (TO - FROM) i / (N - 1) (SweepAxis::value()): the span and its
  // product with N - 1 must be finite doubles, or a value is inf or NaN.
  if (a.n > 1 && !std::isfinite((a.to - a.from) * (a.n - 1)))
    throw InputError("sweep axis '" + spec + "': (TO - FROM) x (N - 1) = (" + fmt(a.to) + " - " + fmt(a.from) + ") x " +
                     std::to_string(a.n - 1) + " overflows: the span times N - 1 must be a finite number (at most " +
                     fmt(std::numeric_limits<double>::max()) + ")");
  Scenario probe = base;
  setScenarioValue(probe, a.key, a.from);  // throws for an unknown key
  return a;
}

SweepPoint evaluateSweepPoint(const Scenario& s, DesignMode mode, SweepWorkspace& ws, SweepModel model) {
  SweepPoint p{};
  p.x = p.y = kNaN;
  p.L_B = p.L_B_pre_ratio = p.foot_impulse_x = p.foot_impulse_z = p.min_margin = kNaN;
  p.zmp_min = p.zmp_max = p.static_com_x = p.final_angle = p.lift_angle_deg = p.finish_time = kNaN;
  p.static_ok = p.static_any_posture = false;
  Design d;
  try {
    validateScenario(s);
    d = calcDesign(s, mode);
  } catch (const std::runtime_error& e) {  // InputError, NumericalError
    // The static check needs only D0; without a design there is no D0, hence no static lift.
    return failed(p, std::string("invalid: ") + e.what());
  }
  p.L_B = d.L_B;
  p.lift_angle_deg = d.lift_angle_deg;
  p.finish_time = d.finish_time;
  const double g = d.g;
  p.static_com_x = (d.m_rob * d.D0.x() + d.m_obj * d.C.x()) / d.m_all;
  // The paper's comparison (Fig. 1(b), `simulate --static`): a continuous-force lift from the
  // posture the dynamic lift starts from. Whether any other posture could, with the foot where
  // it is and no joint limits, is reported beside it.
  p.static_ok = p.static_com_x >= s.robot.heel && p.static_com_x <= s.robot.toe;
  if (!ws.postures || !ws.postures->sameGeometry(s)) ws.postures = std::make_unique<StaticPostures>(s);
  p.static_any_posture = ws.postures->canLiftStatically(d.C, d.m_obj);
  if (model == SweepModel::articulated) return evaluateArticulated(p, s, mode);

  // Preliminary motion: the reduced model's loads and the support policy.
  double min_margin = std::numeric_limits<double>::infinity();
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  bool sharing_ok = true;
  const double Wn = d.m_obj * g, Wm = d.m_obj * g * s.object.base_length, Wa = d.m_all * g;
  for (int k = 0; k < kPreliminarySamples; ++k) {
    const double t = k * (d.finish_time / 2) / kPreliminarySamples;
    const TorsoState ts = calcTorsoState(d, t);
    const RobotLoad L{d.m_rob * (ts.acceleration + Vec2(0, g)),
                      d.I_rob * ts.alpha_dot + d.m_rob * cross(ts.position, ts.acceleration) +
                          d.m_rob * g * ts.position.x()};
    const SupportSharing sh = calcSupportSharing(s, L, d.C);
    sharing_ok = sharing_ok && sh.feasible;
    const std::vector<BodyMotion> bodies = {{d.m_rob, d.I_rob, ts.position, ts.acceleration, ts.alpha_dot},
                                            {d.m_obj, d.I_obj, d.C, Vec2(0, 0), 0}};
    // The floor cannot pull: a motion that asks it to is infeasible, and that is a result.
    if (!(calcFloorReactionZ(bodies, g) > 0)) return leftFloor(p, t);
    const double z = calcZmpX(bodies, g);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
    const Vec2 f_foot = sh.f_foot;
    const double m[] = {calcMargin15(s, sh.f_hand) / Wn, calcMargin16(s, sh.f_hand) / Wm,
                        calcMargin17(s, sh.f_hand) / Wm, calcMargin18(s, sh.f_hand) / Wn,
                        calcMargin19(s, f_foot) / Wa,    calcMargin20(f_foot) / Wa};
    for (double v : m) min_margin = std::min(min_margin, v);
  }
  p.min_margin = min_margin;
  p.zmp_min = zmin;
  p.zmp_max = zmax;

  // The impact, measured by Simbody, and its identities.
  PinnedImpact pin;
  try {
    pin = ws.solver.calcPinnedImpact(makeImpactInput(d));
  } catch (const std::exception& e) {
    return failed(p, std::string("invalid: the impact solve failed: ") + e.what());
  }
  // Right after the impact the whole system turns about B with ω and α = −m_all g A_x / I_allB;
  // the floor must push it up with m_all (g + α A_x − ω² A_z). Both terms shrink in magnitude as
  // the pendulum rises towards upright, so this instant is where it would first leave the floor.
  {
    const double omega = pin.omega, alpha = -d.m_all * g * d.A.x() / d.I_allB;
    const double f_z = d.m_all * (g + alpha * d.A.x() - omega * omega * d.A.y());
    if (!(f_z > 0)) return leftFloor(p, d.finish_time / 2);
  }
  p.foot_impulse_x = pin.foot_impulse.x();
  p.foot_impulse_z = pin.foot_impulse.y();
  p.L_B_pre_ratio = pin.L_B_pre / d.L_B;
  const double p_pre = pin.linear_momentum_pre.norm();
  if (!(std::abs(pin.L_B_post - pin.L_B_pre) <= kTolIdentity * std::abs(pin.L_B_pre) + 1e-300 &&
        pin.v_B_post.norm() <= kTolIdentity * std::max(pin.v_A.norm(), 1e-300)))
    return failed(p, "invalid: an impact identity failed");

  // The pendulum from the pinned post-impact state.
  const double r = d.r_AB;
  const PendulumParams pp{d.I_allB, d.m_all, g, r};
  PendulumRun run;
  try {
    // The classification needs the outcome and the end state, not 1e-12 energy: near the
    // separatrix rounding picks the side anyway. 15/λ still resolves a 1e-6 shortfall.
    PendulumOptions opts;
    opts.rtol = 1e-10;
    opts.atol = 1e-12;
    opts.t_max = 15 / std::sqrt(d.m_all * g * r / d.I_allB);
    run = runPendulum(pp, d.phi_A, -pin.omega, opts);
  } catch (const std::exception& e) {
    return failed(p, std::string("invalid: the pendulum failed: ") + e.what());
  }
  p.pendulum = toString(run.outcome);

  LiftEvidence e;
  e.foot_impulse = pin.foot_impulse;
  e.impulse_scale = p_pre;
  e.constraints_hold = sharing_ok;
  e.zmp_inside_support = zmin >= s.robot.heel && zmax <= s.objectFarEdgeX();
  e.phi_A = d.phi_A;
  switch (run.outcome) {
    case PendulumOutcome::approaches_upright: e.final_angle = 0; break;
    case PendulumOutcome::crosses_upright: {
      // The same brake as the whole lift's: the one that keeps the ZMP nearest B. A brake
      // whose ZMP passes behind the heel leaves the support.
      const UprightBraking b = calcUprightBraking(run.rate_at_upright, d.m_all, d.I_allB, r, g);
      if (b.zmp_peak_behind_B > -s.robot.heel) e.zmp_inside_support = false;
      e.final_angle = -b.angle_past_upright;
      break;
    }
    case PendulumOutcome::falls_back:
      e.fell_back = r * std::sin(run.extreme_angle) > s.robot.toe;
      e.final_angle = run.extreme_angle;
      break;
  }
  p.final_angle = e.fell_back ? kNaN : e.final_angle;
  e.box_rise = calcGraspRise(d.C, d.phi_A, e.final_angle);
  e.design_rise = d.z_lift - d.C.y();
  return finish(p, e);
}

void checkSweepGrid(const SweepAxis& x, const std::optional<SweepAxis>& y) {
  const double total = static_cast<double>(x.n) * (y ? y->n : 1);
  if (total > static_cast<double>(kMaxSweepPoints))
    throw InputError("sweep grid " + x.key + " (" + std::to_string(x.n) + ")" +
                     (y ? " x " + y->key + " (" + std::to_string(y->n) + ")" : std::string()) + " = " + fmt(total) +
                     " points: must be at most " + std::to_string(kMaxSweepPoints) +
                     " points (about 0.5 kB and 0.3 ms of one core each)");
}

namespace {

// A point as bytes, every double bit for bit: a point computed on another rank is the point
// this process would have computed.
std::string encodePoint(const SweepPoint& p) {
  ByteWriter w;
  w.put(p.x).put(p.y).put(p.cls).put(p.dynamic_ok).put(p.static_ok).put(p.static_any_posture).put(p.verdict);
  w.putString(p.reason);
  for (double v : {p.L_B, p.L_B_pre_ratio, p.foot_impulse_x, p.foot_impulse_z, p.min_margin, p.zmp_min, p.zmp_max,
                   p.static_com_x})
    w.put(v);
  w.putString(p.pendulum);
  w.put(p.final_angle).put(p.lift_angle_deg).put(p.finish_time);
  return w.take();
}

SweepPoint decodePoint(const std::string& bytes) {
  ByteReader r(bytes);
  SweepPoint p{};
  p.x = r.get<double>();
  p.y = r.get<double>();
  p.cls = r.get<PointClass>();
  p.dynamic_ok = r.get<bool>();
  p.static_ok = r.get<bool>();
  p.static_any_posture = r.get<bool>();
  p.verdict = r.get<LiftVerdictClass>();
  p.reason = r.getString();
  for (double* v : {&p.L_B, &p.L_B_pre_ratio, &p.foot_impulse_x, &p.foot_impulse_z, &p.min_margin, &p.zmp_min,
                    &p.zmp_max, &p.static_com_x})
    *v = r.get<double>();
  p.pendulum = r.getString();
  p.final_angle = r.get<double>();
  p.lift_angle_deg = r.get<double>();
  p.finish_time = r.get<double>();
  if (!r.atEnd()) throw std::runtime_error("sweep point: trailing bytes");
  return p;
}

}  // namespace

SweepResult runSweep(const Scenario& base, DesignMode mode, const SweepAxis& x,
                     const std::optional<SweepAxis>& y, int threads,
                     const std::function<void(std::size_t, std::size_t)>& progress, SweepModel model) {
  checkSweepGrid(x, y);
  SweepResult r{x, y, mode, {}, 0, 0, model};
  const int ny = y ? y->n : 1;
  const std::size_t total = static_cast<std::size_t>(x.n) * ny;
  const WorkOptions options{threads};
  r.threads = workThreads(options);
  r.ranks = distributedRanks();
  tbb::enumerable_thread_specific<SweepWorkspace> workspaces;
  std::vector<std::size_t> todo(total);
  for (std::size_t i = 0; i < total; ++i) todo[i] = i;
  std::vector<SweepPoint> points(total);
  std::size_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto work = [&](std::size_t i) {
    const int ix = static_cast<int>(i % x.n), iy = static_cast<int>(i / x.n);
    Scenario s = base;
    setScenarioValue(s, x.key, x.value(ix));
    if (y) setScenarioValue(s, y->key, y->value(iy));
    SweepPoint p = evaluateSweepPoint(s, mode, workspaces.local(), model);
    p.x = x.value(ix);
    p.y = y ? y->value(iy) : kNaN;
    return encodePoint(p);
  };
  // Results arrive in any order; each lands at its index, so the CSV is the same for any number
  // of ranks and threads.
  const auto deliver = [&](std::size_t i, const std::string& bytes) {
    points[i] = decodePoint(bytes);
    ++done;
    if (progress && (done % 16 == 0 || done == total)) progress(done, total);
  };
  r.writer = runDistributed(todo, work, deliver, options);
  if (r.writer) r.points = std::move(points);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

const std::vector<std::string>& sweepCsvQuantities() {
  static const std::vector<std::string> columns = {
      "class",          "verdict",        "dynamic_ok",     "static_ok", "static_any_posture", "L_B",
      "L_B_pre_ratio",  "foot_impulse_x", "foot_impulse_z", "min_margin",   "zmp_min",
      "zmp_max",        "static_com_x",   "pendulum",  "final_angle",        "lift_angle_deg",
      "finish_time",    "reason"};
  return columns;
}

std::string formatSweepCsv(const SweepResult& r) {
  std::string out = r.x.key + "," + (r.y ? r.y->key : std::string("y"));
  for (const std::string& c : sweepCsvQuantities()) out += "," + c;
  out += "\n";
  char buf[512];
  for (const SweepPoint& p : r.points) {
    std::string reason = p.reason;
    for (char& c : reason)
      if (c == ',' || c == '"' || c == '\n') c = ';';
    std::snprintf(buf, sizeof buf, "%.10g,%.10g,%s,%s,%d,%d,%d,%.10g,%.10g,%.10g,%.10g,%.6g,%.6g,%.6g,%.6g,%s,%.6g,%.8g,%.8g,",
                  p.x, p.y, toString(p.cls), toString(p.verdict), p.dynamic_ok, p.static_ok, p.static_any_posture, p.L_B, p.L_B_pre_ratio, p.foot_impulse_x,
                  p.foot_impulse_z, p.min_margin, p.zmp_min, p.zmp_max, p.static_com_x,
                  p.pendulum.empty() ? "none" : p.pendulum.c_str(), p.final_angle, p.lift_angle_deg, p.finish_time);
    out += buf;
    out += reason + "\n";
  }
  return out;
}

std::vector<std::pair<double, double>> largestDynamicY(const SweepResult& r) {
  std::vector<std::pair<double, double>> out;
  const int ny = r.y ? r.y->n : 1;
  for (int ix = 0; ix < r.x.n; ++ix) {
    double best = kNaN;
    for (int iy = 0; iy < ny; ++iy) {
      const SweepPoint& p = r.points[static_cast<std::size_t>(iy) * r.x.n + ix];
      if (p.dynamic_ok) best = std::isnan(best) ? p.y : std::max(best, p.y);
    }
    out.emplace_back(r.x.value(ix), best);
  }
  return out;
}

SweepResult runFeasibilityMap(const Scenario& base, int nx, int ny, int threads) {
  const SweepAxis x{"object.grasp.x", base.robot.toe + base.object.com_from_edge + 0.05, 0.9, nx};
  const SweepAxis y{"object.mass", 0.5, 30, ny};
  return runSweep(base, DesignMode::exact, x, y, threads);
}

}  // namespace dynlift
