// Simbody's CPodes and SUNDIALS' CVODE in one process.
//
// Simbody's libSimTKmath exports an old copy of SUNDIALS' N_V* and dense-matrix symbols. If
// dynlift_cvode let its own (6.4.1, statically linked) SUNDIALS bind to those, or leaked its
// copies over Simbody's, one of the two integrators would break: CVODE with
// "CVodeSetLinearSolver: LS must be non-NULL", or CPodes with an abort or garbage. Here both
// integrate the same pendulum in one binary, in both orders, and must agree with each other
// and with energy conservation. ctest runs each TEST in its own process, so each order is one
// TEST body.

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/models/pin_pendulum_model.h"
#include "solver/cvode/pendulum_cvode.h"

namespace dynlift {
namespace {

constexpr PendulumParams kDefault{35.127012499999990, 62.5, 9.80665, 0.70894789540557910};
constexpr double kPhiA = 0.12058372427710427;

double eq1() {
  const PendulumParams& p = kDefault;
  return std::sqrt(2.0 * p.I_allB * p.m_all * p.g * p.r_AB * (1.0 - std::cos(kPhiA)));
}

double energy(double theta, double thetadot) {
  const PendulumParams& p = kDefault;
  return 0.5 * p.I_allB * thetadot * thetadot + p.m_all * p.g * p.r_AB * std::cos(theta);
}

// Both integrators run at ~1e-12 local accuracy over ≤ 7/λ; energy drifts ≪ 1e-9 of m g r and
// the trajectories differ by ~1e-10 rad (measured), so 1e-9 and 1e-8 rad are real checks.
constexpr double kEnergyTol = 1e-9;
constexpr double kAngleTol = 1e-8;

const std::vector<double>& times() {
  static const std::vector<double> t = [] {
    std::vector<double> v;
    for (int i = 0; i <= 80; ++i) v.push_back(0.025 * i);
    return v;
  }();
  return t;
}

double thetadot0() { return -1.1 * eq1() / kDefault.I_allB; }

void expectConservesEnergy(const std::vector<std::array<double, 2>>& states) {
  const double E0 = energy(kPhiA, thetadot0());
  const double scale = kDefault.m_all * kDefault.g * kDefault.r_AB;
  for (const auto& s : states) EXPECT_LE(std::fabs(energy(s[0], s[1]) - E0), kEnergyTol * scale);
}

// A CVODE leg exercises every SUNDIALS piece dynlift_cvode uses: dense matrix and linear
// solver (Newton), fixed-point solver, root finding, CVodeReInit.
std::vector<std::array<double, 2>> cvodeLeg() {
  const auto states = integratePendulum(kDefault, kPhiA, thetadot0(), times());
  EXPECT_EQ(states.size(), times().size());
  expectConservesEnergy(states);

  PendulumOptions fixed_point;
  fixed_point.method = PendulumMethod::adams_fixed_point;
  const auto states_fp = integratePendulum(kDefault, kPhiA, thetadot0(), times(), fixed_point);
  for (std::size_t i = 0; i < states.size(); ++i)
    EXPECT_NEAR(states_fp[i][0], states[i][0], kAngleTol);

  EXPECT_EQ(runPendulum(kDefault, kPhiA, thetadot0()).outcome, PendulumOutcome::crosses_upright);
  const CriticalSearch c = findCriticalL_B(kDefault, kPhiA, PendulumOptions{}, 1e-9);
  EXPECT_LE(std::fabs(c.critical_L_B / eq1() - 1.0), 1e-8);
  return states;
}

std::vector<std::array<double, 2>> cpodesLeg() {
  const PendulumParams& p = kDefault;
  const auto samples = simulatePinPendulumSimbody(p.I_allB, p.m_all, p.g, p.r_AB, kPhiA,
                                                  thetadot0(), times(), 1e-12, /*use_cpodes=*/true);
  std::vector<std::array<double, 2>> states;
  for (const auto& s : samples) states.push_back({s.theta, s.thetadot});
  EXPECT_EQ(states.size(), times().size());
  expectConservesEnergy(states);
  return states;
}

void expectSameTrajectory(const std::vector<std::array<double, 2>>& a,
                          const std::vector<std::array<double, 2>>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i][0], b[i][0], kAngleTol) << "t " << times()[i];
    EXPECT_NEAR(a[i][1], b[i][1], kAngleTol) << "t " << times()[i];
  }
}

TEST(TwoIntegrators, CvodeThenCpodesThenCvode) {
  const auto first = cvodeLeg();
  const auto simbody = cpodesLeg();
  const auto again = cvodeLeg();
  expectSameTrajectory(first, simbody);
  // The same CVODE computation, before and after CPodes ran: bit-identical unless something
  // process-wide (a symbol, a global) changed underneath it.
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i], again[i]);
}

TEST(TwoIntegrators, CpodesThenCvode) {
  const auto simbody = cpodesLeg();
  const auto cvode = cvodeLeg();
  expectSameTrajectory(cvode, simbody);
}

// The isolation itself: dynlift_cvode exports its API and no SUNDIALS symbol. dlsym on the
// library's handle searches it and its own dependencies only, never libSimTKmath.
TEST(TwoIntegrators, SundialsSymbolsStayInsideDynliftCvode) {
  void* self = dlopen("libdynlift_cvode.so", RTLD_LAZY | RTLD_NOLOAD);
  ASSERT_NE(self, nullptr) << dlerror();
  EXPECT_NE(dlsym(self, "_ZN7dynlift8toStringENS_15PendulumOutcomeE"), nullptr);
  for (const char* name :
       {"CVodeCreate", "CVode", "N_VNew_Serial", "N_VLinearSum", "SUNContext_Create",
        "SUNDenseMatrix", "SUNLinSol_Dense", "SUNDlsMat_denseGETRF"}) {
    EXPECT_EQ(dlsym(self, name), nullptr) << name << " leaks out of libdynlift_cvode.so";
  }
  dlclose(self);
  // Nor does it drag a shared SUNDIALS into the process (Debian's CMake targets try to: see
  // solver/CMakeLists.txt); those libraries export the same names as libSimTKmath.
  for (const char* lib : {"libsundials_sunmatrixdense.so.4", "libsundials_cvode.so.6",
                          "libsundials_nvecserial.so.6", "libsundials_generic.so.6"}) {
    void* handle = dlopen(lib, RTLD_LAZY | RTLD_NOLOAD);
    EXPECT_EQ(handle, nullptr) << lib << " is loaded";
    if (handle != nullptr) dlclose(handle);
  }
}

}  // namespace
}  // namespace dynlift
