#include "solver/impact/plastic_impact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "model/input_error.h"

namespace dynlift {
namespace {

Eigen::MatrixXd toEigen(const SimTK::Matrix& m) {
  Eigen::MatrixXd e(m.nrow(), m.ncol());
  for (int i = 0; i < m.nrow(); ++i)
    for (int j = 0; j < m.ncol(); ++j) e(i, j) = m(i, j);
  return e;
}

Eigen::VectorXd toEigen(const SimTK::Vector& v) {
  Eigen::VectorXd e(v.size());
  for (int i = 0; i < v.size(); ++i) e[i] = v[i];
  return e;
}

}  // namespace

double maxAbs(const SimTK::Vector& v) {
  double m = 0;
  for (int i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

double calcDenseKktDifference(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                              const SimTK::Vector& u_pre, const SimTK::Vector& u_post) {
  SimTK::Matrix M_s, G_s;
  matter.calcM(s, M_s);
  matter.calcG(s, G_s);
  const Eigen::MatrixXd M = toEigen(M_s), G = toEigen(G_s);
  const Eigen::Index n = M.rows(), m = G.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = M;
  K.topRightCorner(n, m) = G.transpose();
  K.bottomLeftCorner(m, n) = G;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
  rhs.head(n) = M * toEigen(u_pre);
  const Eigen::VectorXd x = K.completeOrthogonalDecomposition().solve(rhs);
  return (x.head(n) - toEigen(u_post)).cwiseAbs().maxCoeff();
}

SimTK::Vector calcPostImpactU(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                              const SimTK::Vector& u_pre, const SimTK::Vector& lambda) {
  SimTK::Vector f, minv_f;
  matter.multiplyByGTranspose(s, lambda, f);
  matter.multiplyByMInv(s, f, minv_f);
  return u_pre - minv_f;
}

PlasticImpactSolve completePlasticImpact(const SimTK::MultibodySystem& system, SimTK::State& s,
                                         const SimTK::Vector& u_pre, const SimTK::Vector& verr,
                                         SimTK::Vector lambda, bool cross_check_kkt) {
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  PlasticImpactSolve out;
  out.lambda = std::move(lambda);
  const SimTK::Vector u_post = calcPostImpactU(matter, s, u_pre, out.lambda);
  out.kkt_max_difference = std::numeric_limits<double>::quiet_NaN();
  if (cross_check_kkt) out.kkt_max_difference = calcDenseKktDifference(matter, s, u_pre, u_post);
  s.updU() = u_post;
  system.realize(s, SimTK::Stage::Velocity);
  out.constraint_error_post = maxAbs(matter.getUErr(s));
  if (!(out.constraint_error_post <= kImpactResidualFailure * maxAbs(verr))) {
    throw NumericalError(
        "impact: the impulse solve did not satisfy the constraints (residual " +
        std::to_string(out.constraint_error_post) + " of a pre-impact violation " +
        std::to_string(maxAbs(verr)) +
        "): Simbody judged G M^-1 G^T rank-deficient, as an inertia many orders of magnitude "
        "below the others does (scenario key object.inertia: use 0 for a point mass)");
  }
  return out;
}

PlasticImpactSolve applyPlasticImpact(const SimTK::MultibodySystem& system, SimTK::State& s,
                                      bool cross_check_kkt) {
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  // Scleronomic constraints: the velocity error is G u⁻ exactly (no bias term).
  const SimTK::Vector verr = matter.getUErr(s);
  const SimTK::Vector u_pre = s.getU();
  SimTK::Vector lambda;
  matter.solveForConstraintImpulses(s, verr, lambda);
  return completePlasticImpact(system, s, u_pre, verr, std::move(lambda), cross_check_kkt);
}

}  // namespace dynlift
