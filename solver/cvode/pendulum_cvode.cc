#include "solver/cvode/pendulum_cvode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

// SUNDIALS 6.4.1, linked statically into this shared library and hidden (see the header).
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace dynlift {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The automatic horizon in units of 1/λ; see PendulumOptions::t_max.
constexpr double kAutoHorizon = 40.0;

// Guards against a runaway integration (CVODE's default of 500 is far too few for
// rtol = 1e-12 over 40/λ; a normal run takes a few hundred steps).
constexpr long kMaxSteps = 200000;

void requirePositiveFinite(double value, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(std::string("dynlift pendulum: ") + name +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

void requireFinite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("dynlift pendulum: ") + name + " must be finite, got " +
                                std::to_string(value));
  }
}

void validate(const PendulumParams& p) {
  requirePositiveFinite(p.I_allB, "I_allB");
  requirePositiveFinite(p.m_all, "m_all");
  requirePositiveFinite(p.g, "g");
  requirePositiveFinite(p.r_AB, "r_AB");
}

void validate(const PendulumOptions& o) {
  requirePositiveFinite(o.rtol, "options.rtol");
  requirePositiveFinite(o.atol, "options.atol");
  if (!std::isfinite(o.t_max) || o.t_max < 0.0) {
    throw std::invalid_argument(
        "dynlift pendulum: options.t_max must be finite and >= 0 (0 = automatic), got " +
        std::to_string(o.t_max));
  }
  if (o.method != PendulumMethod::adams_newton && o.method != PendulumMethod::adams_fixed_point &&
      o.method != PendulumMethod::bdf_newton) {
    throw std::invalid_argument("dynlift pendulum: options.method is not a PendulumMethod");
  }
}

// Outside (0, π) the body is not rising towards upright from in front of B, and the two
// events would not mean "crossed upright" and "turned back".
void validateImpactAngle(double theta0) {
  if (!std::isfinite(theta0) || !(theta0 > 0.0) || !(theta0 < kPi)) {
    throw std::invalid_argument("dynlift pendulum: theta0 must be in (0, pi) (A ahead of B), got " +
                                std::to_string(theta0));
  }
}

double growthRate(const PendulumParams& p) { return std::sqrt(p.m_all * p.g * p.r_AB / p.I_allB); }

double horizon(const PendulumParams& p, const PendulumOptions& o) {
  return o.t_max > 0.0 ? o.t_max : kAutoHorizon / growthRate(p);
}

// The only coefficient the right-hand side needs: λ² = m g r / I.
struct RhsData {
  double lambda2;
};

int pendulumRhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  const double lambda2 = static_cast<const RhsData*>(user_data)->lambda2;
  const sunrealtype* s = N_VGetArrayPointer(y);
  sunrealtype* d = N_VGetArrayPointer(ydot);
  d[0] = s[1];
  d[1] = lambda2 * std::sin(s[0]);
  return 0;
}

int pendulumJac(sunrealtype /*t*/, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user_data,
                N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  const double lambda2 = static_cast<const RhsData*>(user_data)->lambda2;
  const sunrealtype* s = N_VGetArrayPointer(y);
  SM_ELEMENT_D(J, 0, 0) = 0.0;
  SM_ELEMENT_D(J, 0, 1) = 1.0;
  SM_ELEMENT_D(J, 1, 0) = lambda2 * std::cos(s[0]);
  SM_ELEMENT_D(J, 1, 1) = 0.0;
  return 0;
}

// g0 = θ (upright crossing), g1 = θ̇ (turn-back); the directions are set at RootInit.
int pendulumRoots(sunrealtype /*t*/, N_Vector y, sunrealtype* gout, void* /*user_data*/) {
  const sunrealtype* s = N_VGetArrayPointer(y);
  gout[0] = s[0];
  gout[1] = s[1];
  return 0;
}

/* z = a x + b y for the two-state vectors of this pendulum, with N_VLinearSum_Serial's own case
 analysis so that every case does the same floating-point operations and the results are the
 same to the bit (PendulumOptions::sundials_linear_sum selects SUNDIALS' own, and a test
 compares the two). Why: CVODE's Adams predictor alone makes q(q+1)/2 of these calls per step,
 and for two elements the serial version's dispatch to its per-case loop helpers costs more
 than the arithmetic. Each element reads x[i] and y[i] before writing z[i], so any aliasing
 among x, y, z is safe. */
void linearSumTwo(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* yd = NV_DATA_S(y);
  sunrealtype* zd = NV_DATA_S(z);
  for (int i = 0; i < 2; ++i) {
    if (b == 1.0 && z == y) {  // axpy y <- a x + y
      zd[i] = a == 1.0 ? yd[i] + xd[i] : a == -1.0 ? yd[i] - xd[i] : yd[i] + a * xd[i];
    } else if (a == 1.0 && z == x) {  // axpy x <- b y + x
      zd[i] = b == 1.0 ? xd[i] + yd[i] : b == -1.0 ? xd[i] - yd[i] : xd[i] + b * yd[i];
    } else if (a == 1.0 && b == 1.0) {
      zd[i] = xd[i] + yd[i];
    } else if (a == 1.0 && b == -1.0) {
      zd[i] = xd[i] - yd[i];
    } else if (a == -1.0 && b == 1.0) {
      zd[i] = yd[i] - xd[i];
    } else if (a == 1.0) {
      zd[i] = b * yd[i] + xd[i];
    } else if (b == 1.0) {
      zd[i] = a * xd[i] + yd[i];
    } else if (a == -1.0) {
      zd[i] = b * yd[i] - xd[i];
    } else if (b == -1.0) {
      zd[i] = a * xd[i] - yd[i];
    } else if (a == b) {
      zd[i] = a * (xd[i] + yd[i]);
    } else if (a == -b) {
      zd[i] = a * (xd[i] - yd[i]);
    } else {
      zd[i] = a * xd[i] + b * yd[i];
    }
  }
}

// CVODE would print to stderr; keep the last message so the exception can carry it.
void captureCvodeMessage(int error_code, const char* module, const char* function, char* msg,
                         void* eh_data) {
  auto* sink = static_cast<std::string*>(eh_data);
  *sink = std::string(module ? module : "CVODE") + "::" + (function ? function : "?") + " (" +
          std::to_string(error_code) + "): " + (msg ? msg : "");
}

/* One CVODE integrator for this pendulum, reusable across runs through CVodeReInit so that a
 search pays for the allocations once. Owns every SUNDIALS object it creates. */
class CvodeSession {
 public:
  CvodeSession(const PendulumParams& p, const PendulumOptions& o, bool with_events)
      : data_{p.m_all * p.g * p.r_AB / p.I_allB} {
    try {
      setUp(o, with_events);
    } catch (...) {
      release();
      throw;
    }
  }
  ~CvodeSession() { release(); }
  CvodeSession(const CvodeSession&) = delete;
  CvodeSession& operator=(const CvodeSession&) = delete;

  // Restarts at t = 0. A finite t_stop keeps CVODE from stepping past the horizon.
  void restart(double theta0, double thetadot0, double t_stop) {
    error_.clear();
    sunrealtype* s = N_VGetArrayPointer(y_);
    s[0] = theta0;
    s[1] = thetadot0;
    check(CVodeReInit(mem_, 0.0, y_), "CVodeReInit");
    if (std::isfinite(t_stop)) check(CVodeSetStopTime(mem_, t_stop), "CVodeSetStopTime");
  }

  // Advances to tout or to the first event before it; returns CVODE's (non-negative) flag.
  int advance(double tout, double* t_reached) {
    sunrealtype t = 0.0;
    const int flag = CVode(mem_, tout, y_, &t, CV_NORMAL);
    check(flag, "CVode");
    *t_reached = t;
    return flag;
  }

  double theta() const { return N_VGetArrayPointer(y_)[0]; }
  double thetadot() const { return N_VGetArrayPointer(y_)[1]; }

  long steps() {
    long n = 0;
    check(CVodeGetNumSteps(mem_, &n), "CVodeGetNumSteps");
    return n;
  }

  bool crossedUpright() {
    int found[2] = {0, 0};
    check(CVodeGetRootInfo(mem_, found), "CVodeGetRootInfo");
    return found[0] != 0;
  }

 private:
  void setUp(const PendulumOptions& o, bool with_events) {
    if (SUNContext_Create(nullptr, &ctx_) != 0 || ctx_ == nullptr) fail("SUNContext_Create");
    y_ = N_VNew_Serial(2, ctx_);
    if (y_ == nullptr) fail("N_VNew_Serial");
    N_VConst(0.0, y_);
    // With two states a step costs vector-op dispatches, not arithmetic; fused operations
    // fold the Nordsieck-array updates into fewer of them.
    if (N_VEnableFusedOps_Serial(y_, SUNTRUE) != 0) fail("N_VEnableFusedOps_Serial");
    // Before CVodeInit: CVODE's work vectors are clones of y_ and inherit its operations.
    if (!o.sundials_linear_sum) y_->ops->nvlinearsum = linearSumTwo;
    const bool bdf = o.method == PendulumMethod::bdf_newton;
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_);
    if (mem_ == nullptr) fail("CVodeCreate");
    check(CVodeSetErrHandlerFn(mem_, captureCvodeMessage, &error_), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem_, pendulumRhs, 0.0, y_), "CVodeInit");
    check(CVodeSStolerances(mem_, o.rtol, o.atol), "CVodeSStolerances");
    check(CVodeSetUserData(mem_, &data_), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(mem_, kMaxSteps), "CVodeSetMaxNumSteps");
    if (o.method == PendulumMethod::adams_fixed_point) {
      nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      if (nls_ == nullptr) fail("SUNNonlinSol_FixedPoint");
      check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    } else {
      J_ = SUNDenseMatrix(2, 2, ctx_);
      if (J_ == nullptr) fail("SUNDenseMatrix");
      ls_ = SUNLinSol_Dense(y_, J_, ctx_);
      if (ls_ == nullptr) fail("SUNLinSol_Dense");
      check(CVodeSetLinearSolver(mem_, ls_, J_), "CVodeSetLinearSolver");
      check(CVodeSetJacFn(mem_, pendulumJac), "CVodeSetJacFn");
    }
    if (with_events) {
      check(CVodeRootInit(mem_, 2, pendulumRoots), "CVodeRootInit");
      // Only θ decreasing through 0 (crossing upright from in front) and θ̇ increasing
      // through 0 (rising motion stops) are events; the reverse directions never occur
      // before one of these and must not end the run if rounding produces them.
      int directions[2] = {-1, +1};
      check(CVodeSetRootDirection(mem_, directions), "CVodeSetRootDirection");
      check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
    }
  }

  void release() {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (nls_ != nullptr) SUNNonlinSolFree(nls_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (J_ != nullptr) SUNMatDestroy(J_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
    mem_ = nullptr;
    nls_ = nullptr;
    ls_ = nullptr;
    J_ = nullptr;
    y_ = nullptr;
  }

  [[noreturn]] void fail(const char* what) {
    throw std::runtime_error(std::string("dynlift pendulum: ") + what + " failed" +
                             (error_.empty() ? std::string() : ": " + error_));
  }

  void check(int flag, const char* what) {
    if (flag < 0) {
      throw std::runtime_error(std::string("dynlift pendulum: ") + what + " returned " +
                               std::to_string(flag) +
                               (error_.empty() ? std::string() : ": " + error_));
    }
  }

  RhsData data_;
  std::string error_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix J_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  void* mem_ = nullptr;
};

PendulumRun alreadyFallingBack(double theta0, double thetadot0) {
  PendulumRun r{};
  r.outcome = PendulumOutcome::falls_back;
  r.event_time = 0.0;
  r.extreme_angle = theta0;
  r.rate_at_upright = 0.0;
  r.theta_end = theta0;
  r.thetadot_end = thetadot0;
  r.steps = 0;
  return r;
}

// One run on an existing session; the caller has validated everything and thetadot0 < 0.
PendulumRun runOn(CvodeSession& session, double theta0, double thetadot0, double t_max) {
  session.restart(theta0, thetadot0, t_max);
  double t = 0.0;
  const int flag = session.advance(t_max, &t);
  PendulumRun r{};
  r.event_time = t;
  r.theta_end = session.theta();
  r.thetadot_end = session.thetadot();
  r.steps = session.steps();
  r.extreme_angle = 0.0;
  r.rate_at_upright = 0.0;
  if (flag == CV_ROOT_RETURN) {
    if (session.crossedUpright()) {
      r.outcome = PendulumOutcome::crosses_upright;
      r.rate_at_upright = r.thetadot_end;
    } else {
      r.outcome = PendulumOutcome::falls_back;
      r.extreme_angle = r.theta_end;
    }
  } else {
    r.outcome = PendulumOutcome::approaches_upright;
  }
  return r;
}

}  // namespace

const char* toString(PendulumOutcome outcome) {
  switch (outcome) {
    case PendulumOutcome::crosses_upright:
      return "crosses_upright";
    case PendulumOutcome::falls_back:
      return "falls_back";
    case PendulumOutcome::approaches_upright:
      return "approaches_upright";
  }
  return "unknown";
}

PendulumRun runPendulum(const PendulumParams& params, double theta0, double thetadot0,
                        const PendulumOptions& options) {
  validate(params);
  validate(options);
  validateImpactAngle(theta0);
  requireFinite(thetadot0, "thetadot0");
  if (thetadot0 >= 0.0) return alreadyFallingBack(theta0, thetadot0);
  CvodeSession session(params, options, /*with_events=*/true);
  return runOn(session, theta0, thetadot0, horizon(params, options));
}

std::vector<std::array<double, 2>> integratePendulum(const PendulumParams& params, double theta0,
                                                     double thetadot0,
                                                     const std::vector<double>& times,
                                                     const PendulumOptions& options) {
  validate(params);
  validate(options);
  requireFinite(theta0, "theta0");
  requireFinite(thetadot0, "thetadot0");
  double previous = 0.0;
  for (double t : times) {
    if (!std::isfinite(t) || t < previous) {
      throw std::invalid_argument(
          "dynlift pendulum: times must be finite, >= 0 and non-decreasing, got " +
          std::to_string(t) + " after " + std::to_string(previous));
    }
    previous = t;
  }

  std::vector<std::array<double, 2>> out;
  out.reserve(times.size());
  std::array<double, 2> state{theta0, thetadot0};
  double t_state = 0.0;
  if (times.empty() || times.back() == 0.0) {
    out.assign(times.size(), state);
    return out;
  }
  CvodeSession session(params, options, /*with_events=*/false);
  session.restart(theta0, thetadot0, std::numeric_limits<double>::infinity());
  for (double tout : times) {
    // CVODE rejects tout == t0 ("too close"); a repeated time is the state already held.
    if (tout != t_state) {
      double reached = 0.0;
      session.advance(tout, &reached);
      state = {session.theta(), session.thetadot()};
      t_state = tout;
    }
    out.push_back(state);
  }
  return out;
}

CriticalSearch findCriticalL_B(const PendulumParams& params, double theta0,
                               const PendulumOptions& options, double rel_tol) {
  validate(params);
  validate(options);
  validateImpactAngle(theta0);
  requirePositiveFinite(rel_tol, "rel_tol");

  const double t_max = horizon(params, options);
  const double lambda = growthRate(params);
  CvodeSession session(params, options, /*with_events=*/true);
  int runs = 0;

  // Each run yields its outcome (which is all the bracket trusts) and the signed indicator
  // G = 2 (E / (m g r) − 1) read off the event state: −4 sin²(θ_ext/2) when it turns back,
  // (θ̇_upright/λ)² when it crosses. Energy conservation makes both branches the same smooth
  // function of L, G = L²/(I m g r) − 2 (1 − cos θ0), which is why regula falsi on it in
  // u = L² (where it is linear) converges in a few runs. Only the event state enters G, so
  // a wrong energy law would cost runs, not accuracy: the outcomes alone prove the bracket.
  struct Trial {
    PendulumOutcome outcome;
    double indicator;
  };
  auto trialAt = [&](double L) {
    ++runs;
    const PendulumRun r = runOn(session, theta0, -L / params.I_allB, t_max);
    double indicator = 0.0;
    if (r.outcome == PendulumOutcome::crosses_upright) {
      const double rate = r.rate_at_upright / lambda;
      indicator = rate * rate;
    } else if (r.outcome == PendulumOutcome::falls_back) {
      const double half_sine = std::sin(0.5 * r.extreme_angle);
      indicator = -4.0 * half_sine * half_sine;
    }
    return Trial{r.outcome, indicator};
  };
  auto band = [&](double L) { return CriticalSearch{L, L, L, runs}; };

  // L = 0 falls back at t = 0 with θ_ext = θ0 (no CVODE run). The upper end starts at I λ,
  // the angular momentum of the body turning at its own time scale, so the bracket owes
  // nothing to eq. (1); doubling then finds a crossing value.
  const double half_sine0 = std::sin(0.5 * theta0);
  double lo = 0.0;
  double g_lo = -4.0 * half_sine0 * half_sine0;
  double hi = params.I_allB * lambda;
  double g_hi = 0.0;
  for (;;) {
    if (!std::isfinite(hi)) {
      throw std::runtime_error("dynlift pendulum: no crossing angular momentum found");
    }
    const Trial t = trialAt(hi);
    if (t.outcome == PendulumOutcome::crosses_upright) {
      g_hi = t.indicator;
      break;
    }
    if (t.outcome == PendulumOutcome::approaches_upright) return band(hi);
    lo = hi;
    g_lo = t.indicator;
    hi *= 2.0;
  }

  // Illinois: the end a trial replaces gets the trial's own G; when the same end is
  // replaced twice in a row the other end's G is halved, which pulls the next secant point
  // across the root instead of letting it creep up from one side. A trial stays a quarter
  // of the target width inside the bracket: once the estimate is that close to an end, the
  // run lands across the root and closes the bracket at once. Two trials in a row that fail
  // to halve the bracket (G noisy near the root, or far from linear in L²) buy a bisection
  // step, so the width at least halves every three runs whatever G does.
  int last_replaced = 0;  // −1: lo, +1: hi, 0: none since the last bisection
  int slow_steps = 0;
  while (hi - lo > rel_tol * hi) {
    const double width = hi - lo;
    double L = std::numeric_limits<double>::quiet_NaN();
    const bool bisect = slow_steps >= 2 || !(g_hi > g_lo);
    if (!bisect) {
      const double u_lo = lo * lo;
      const double u_hi = hi * hi;
      const double margin = 0.25 * rel_tol * hi;
      L = std::sqrt(u_hi - g_hi * (u_hi - u_lo) / (g_hi - g_lo));
      L = std::min(std::max(L, lo + margin), hi - margin);
    }
    if (bisect || !(L > lo && L < hi)) {
      L = lo + 0.5 * width;
      if (!(L > lo && L < hi)) break;  // rel_tol below rounding: the bracket is minimal
      last_replaced = 0;
      slow_steps = 0;
    }
    const Trial t = trialAt(L);
    switch (t.outcome) {
      case PendulumOutcome::crosses_upright:
        hi = L;
        g_hi = t.indicator;
        if (last_replaced > 0) g_lo *= 0.5;
        last_replaced = +1;
        break;
      case PendulumOutcome::falls_back:
        lo = L;
        g_lo = t.indicator;
        if (last_replaced < 0) g_hi *= 0.5;
        last_replaced = -1;
        break;
      case PendulumOutcome::approaches_upright:
        return band(L);
    }
    slow_steps = hi - lo > 0.5 * width ? slow_steps + 1 : 0;
  }
  return CriticalSearch{lo + 0.5 * (hi - lo), lo, hi, runs};
}

}  // namespace dynlift
