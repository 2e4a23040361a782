#include "model/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <Eigen/Dense>

namespace dynlift {
namespace {

constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;  // SplitMix64's increment, 2^64 / golden ratio
constexpr double kTwoPi = 6.283185307179586476925286766559;
// Newton's method on the penalized log-likelihood: it is strictly concave, so the iteration
// converges quadratically near the optimum; 1e-12 on the largest step is rounding of β.
constexpr int kNewtonIterations = 100;
constexpr double kNewtonTol = 1e-12;

}  // namespace

std::uint64_t mixSplitMix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t index)
    : state_(mixSplitMix64(seed ^ mixSplitMix64(index + kGamma))) {}

std::uint64_t SampleStream::nextWord() {
  state_ += kGamma;
  return mixSplitMix64(state_);
}

double SampleStream::uniform() { return (static_cast<double>(nextWord() >> 11) + 0.5) * 0x1.0p-53; }

double SampleStream::normal() {
  const double u1 = uniform(), u2 = uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(kTwoPi * u2);
}

Interval wilsonInterval(std::uint64_t k, std::uint64_t n, double z) {
  if (n == 0 || k > n) throw std::invalid_argument("wilsonInterval: needs 0 <= successes <= trials, trials > 0");
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  // At k = 0 (k = n) the lower (upper) end is 0 (1) exactly; rounding must not leave [0, 1].
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

std::vector<LogisticEffect> logisticEffects(const std::vector<std::vector<double>>& inputs,
                                            const std::vector<bool>& success) {
  if (inputs.size() != success.size()) throw std::invalid_argument("logisticEffects: inputs and outcomes differ in size");
  const std::size_t n = inputs.size(), k = n ? inputs[0].size() : 0;
  for (const auto& row : inputs)
    if (row.size() != k) throw std::invalid_argument("logisticEffects: rows of different lengths");
  std::vector<LogisticEffect> out(k, LogisticEffect{0, {0, 0}});
  // With one outcome only there is nothing to explain: every effect is 0 (the penalized fit
  // would return rounding noise, and a ranking of noise).
  if (n == 0 || std::all_of(success.begin(), success.end(), [&](bool b) { return b == success[0]; })) return out;
  // Standardize; inputs that do not vary stay out of the fit.
  std::vector<std::size_t> used;
  std::vector<double> mean(k, 0), sd(k, 0);
  for (std::size_t j = 0; j < k; ++j) {
    for (std::size_t i = 0; i < n; ++i) mean[j] += inputs[i][j];
    mean[j] /= n;
    for (std::size_t i = 0; i < n; ++i) sd[j] += (inputs[i][j] - mean[j]) * (inputs[i][j] - mean[j]);
    sd[j] = std::sqrt(sd[j] / n);
    if (sd[j] > 0 && std::isfinite(sd[j])) used.push_back(j);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(used.size()) + 1;
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), m);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    X(i, 0) = 1;
    for (std::size_t c = 0; c < used.size(); ++c) X(i, c + 1) = (inputs[i][used[c]] - mean[used[c]]) / sd[used[c]];
    y(i) = success[i] ? 1 : 0;
  }
  Eigen::VectorXd ridge = Eigen::VectorXd::Constant(m, kLogisticRidge);
  ridge(0) = kLogisticRidge * 1e-6;  // the intercept is all but free; a trace keeps all-success fits finite
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(m);
  Eigen::MatrixXd H(m, m);
  for (int it = 0; it < kNewtonIterations; ++it) {
    const Eigen::VectorXd eta = X * beta;
    Eigen::VectorXd p(eta.size()), w(eta.size());
    for (Eigen::Index i = 0; i < eta.size(); ++i) {
      p(i) = 1 / (1 + std::exp(-eta(i)));
      w(i) = p(i) * (1 - p(i));
    }
    const Eigen::VectorXd grad = X.transpose() * (y - p) - ridge.cwiseProduct(beta);
    H = X.transpose() * w.asDiagonal() * X;
    H.diagonal() += ridge;
    const Eigen::VectorXd step = H.ldlt().solve(grad);
    beta += step;
    if (step.lpNorm<Eigen::Infinity>() < kNewtonTol) break;
  }
  {  // the information at the final β
    const Eigen::VectorXd eta = X * beta;
    Eigen::VectorXd w(eta.size());
    for (Eigen::Index i = 0; i < eta.size(); ++i) {
      const double p = 1 / (1 + std::exp(-eta(i)));
      w(i) = p * (1 - p);
    }
    H = X.transpose() * w.asDiagonal() * X;
    H.diagonal() += ridge;
  }
  const Eigen::MatrixXd cov = H.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
  for (std::size_t c = 0; c < used.size(); ++c) {
    const double b = beta(c + 1), se = std::sqrt(std::max(0.0, cov(c + 1, c + 1)));
    out[used[c]] = {b, {b - kZ95 * se, b + kZ95 * se}};
  }
  return out;
}

std::vector<std::size_t> rankByInfluence(const std::vector<LogisticEffect>& effects) {
  std::vector<std::size_t> order(effects.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(effects[a].effect) > std::abs(effects[b].effect);
  });
  return order;
}

Boundary bisectBoundary(const std::function<bool(double)>& succeeds, double nominal, bool nominal_succeeds, double edge,
                        int steps) {
  Boundary b{nominal_succeeds, false, nominal, edge};
  if (!nominal_succeeds) return b;
  if (succeeds(edge)) {
    b.last_success = edge;
    return b;
  }
  b.found = true;
  for (int i = 0; i < steps; ++i) {
    const double mid = 0.5 * (b.last_success + b.first_failure);
    (succeeds(mid) ? b.last_success : b.first_failure) = mid;
  }
  return b;
}

}  // namespace dynlift
