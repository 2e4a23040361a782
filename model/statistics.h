#pragma once
/// @file
/// The statistics of a Monte-Carlo robustness study: a counter-based random stream per sample,
/// the Wilson score interval of a binomial proportion, logistic-regression effects with their
/// intervals, and the bisection of a one-at-a-time failure boundary. Pure mathematics: the
/// study (verify/studies/robustness.h) supplies the outcomes.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dynlift {

/// The two-sided 95 % standard normal quantile z_{0.975}.
constexpr double kZ95 = 1.959963984540054;

/// SplitMix64's finalizer (Steele, Lea, Flood 2014): a bijection of 64-bit words whose output
/// bits each depend on every input bit.
/// @param x the word to mix.
/// @return the mixed word.
std::uint64_t mixSplitMix64(std::uint64_t x);

/// The random numbers of one sample: a counter-based stream keyed by (seed, sample index), so
/// that a sample draws the same numbers whichever thread, rank or order computes it.
/// Word k is mix(mix(seed ⊕ mix(index)) + (k + 1) γ), γ = 0x9e3779b97f4a7c15 (SplitMix64's
/// increment): a stream is SplitMix64 started from a state that hashes (seed, index).
class SampleStream {
 public:
  /// @param seed the study's seed.
  /// @param index the sample's index.
  SampleStream(std::uint64_t seed, std::uint64_t index);
  /// @return the next 64-bit word of the stream.
  std::uint64_t nextWord();
  /// @return a uniform number in (0, 1): (w >> 11 + 0.5) 2^-53, never 0 or 1.
  double uniform();
  /// A standard normal number by Box–Muller from two uniforms (the cosine branch only, so that
  /// every draw takes exactly two words).
  /// @return N(0, 1).
  double normal();

 private:
  std::uint64_t state_;
};

/// A closed interval [low, high].
struct Interval {
  double low;   ///< lower end
  double high;  ///< upper end
};

/// The Wilson score interval of a binomial proportion (Wilson 1927):
/// \f$\frac{\hat p + z^2/2n \pm z\sqrt{\hat p(1-\hat p)/n + z^2/4n^2}}{1 + z^2/n}\f$,
/// \f$\hat p = k/n\f$. Unlike the normal approximation it stays inside [0, 1] and is not empty
/// at k = 0 or k = n.
/// @param successes k.
/// @param trials n.
/// @param z the normal quantile (kZ95 for 95 %).
/// @pre 0 ≤ k ≤ n, n > 0.
/// @return [low, high] ⊂ [0, 1].
/// @throws std::invalid_argument for n = 0 or k > n.
Interval wilsonInterval(std::uint64_t successes, std::uint64_t trials, double z = kZ95);

/// One regressor's effect in a logistic regression of success on standardized inputs.
struct LogisticEffect {
  double effect;  ///< β_j: the change of the log-odds of success per standard deviation of input j
  Interval ci95;  ///< β_j ± z_{0.975} SE_j, SE from the inverse of the penalized Fisher information
};

/// The ridge penalty λ of logisticEffects(): a N(0, 1/λ) prior on each standardized β. It keeps
/// the fit finite when the outcomes are separable (a parameter failing exactly above a
/// threshold), where the maximum-likelihood β is infinite, and is small against the
/// information of a few dozen samples.
constexpr double kLogisticRidge = 1e-2;

/// Fits P(success) = 1 / (1 + exp(−β_0 − Σ_j β_j z_j)) by Newton's method (iteratively
/// reweighted least squares) with the ridge kLogisticRidge on β_1..β_k, z_j the j-th input
/// standardized by its sample mean and standard deviation. An input that does not vary, and
/// every input when all samples share one outcome, gets effect 0 with the interval [0, 0].
/// @param inputs inputs[i][j]: sample i's value of input j.
/// @param success success[i]: sample i succeeded.
/// @pre inputs.size() == success.size(); every row of the same length.
/// @return one effect per input, in input order.
/// @throws std::invalid_argument when the sizes disagree.
std::vector<LogisticEffect> logisticEffects(const std::vector<std::vector<double>>& inputs,
                                            const std::vector<bool>& success);

/// The order of decreasing influence: indices sorted by |effect|, largest first; ties keep the
/// input order (a deterministic ranking).
/// @param effects the effects.
/// @return the permutation.
std::vector<std::size_t> rankByInfluence(const std::vector<LogisticEffect>& effects);

/// Where a one-at-a-time failure boundary lies along one direction from the nominal value.
struct Boundary {
  bool nominal_succeeds;  ///< the nominal value itself succeeds (else there is no boundary)
  bool found;             ///< some value up to the search edge fails
  double last_success;    ///< the farthest value known to succeed
  double first_failure;   ///< the nearest value known to fail (the search edge when !found)
};

/// Bisects the boundary between success at `nominal` and failure at `edge`: evaluates the edge,
/// and if it fails halves [last success, first failure] `steps` times. The boundary lies in
/// [last_success, first_failure] when the outcome changes once along the segment.
/// @param succeeds the outcome at a value.
/// @param nominal the value where the search starts.
/// @param nominal_succeeds the outcome at `nominal`, known to the caller (nothing is searched
///        when it fails).
/// @param edge the far end of the search.
/// @param steps the number of halvings (resolution |edge − nominal| / 2^steps).
/// @return the bracket; 1 + steps evaluations at most.
Boundary bisectBoundary(const std::function<bool(double)>& succeeds, double nominal, bool nominal_succeeds, double edge,
                        int steps);

}  // namespace dynlift
