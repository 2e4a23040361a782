#pragma once
/// @file
/// Monte-Carlo robustness of a dynamic lift: each sample draws a *true* world from the
/// scenario's [uncertainty] table, and the robot, keeping its nominal design, plan and model,
/// lifts in it (simulateForward(nominal, world, ...)). The study reports the success
/// probability with its Wilson interval, per outcome class, the logistic-regression effect of
/// each uncertain key and its one-at-a-time failure boundaries.
///
/// Determinism: sample i draws from SampleStream(seed, i) (model/statistics.h) and nothing
/// else, so the samples, and every output written from them in index order, depend on the
/// seed and N only: not on threads, ranks or the order in which samples finish.
///
/// Checkpoint (`robustness.checkpoint` in the output folder): an append-only text file. Its
/// first line binds it to one study (a hash of the nominal scenario with its uncertainty, the
/// mode, contact, sample spacing, hold, seed and N); each further line is one finished sample
/// carrying the hash of that header (`study=`) and its own checksum, appended (and synced) as
/// the sample finishes. It is read as the scenario is (readTextFile(): a regular file only,
/// never a FIFO or a device, and at most a size that N records can take). Reading it back:
/// - a last line without its newline is a write cut short by a kill: it is dropped, the valid
///   prefix kept (and the file cut back to it before appending);
/// - a complete line whose checksum, fields or index do not check is corruption, a header or a
///   record of another study is foreign, and a record that is not physical
///   (sampleInconsistency()) or whose values are not drawSample(seed, i) is inconsistent: all
///   are refused (InputError), never merged.
/// A study that ends by an error before its first record removes the checkpoint it created
/// (and the folders made for it); the nominal lift runs before anything is created, so an
/// input the lift refuses leaves nothing behind.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "model/statistics.h"
#include "solver/forward/forward_simulation.h"

namespace dynlift {

/// The class of a sample whose perturbed world breaks a cross-key rule of the scenario (no run).
inline constexpr const char* kInvalidWorldClass = "invalid";
/// The class of a sample whose forward run failed numerically (the verdict's `invalid` too).
inline constexpr const char* kSimulationFailedClass = "invalid";
/// The file name of the checkpoint inside the output folder.
inline constexpr const char* kCheckpointName = "robustness.checkpoint";

/// What one sample's lift gave.
struct SampleOutcome {
  std::vector<std::string> classes;  ///< outcome classes (classifyForward(), or one of the k*Class names)
  bool success = false;              ///< the lift succeeded (see successRule())
  std::vector<double> measures;      ///< one per measure name; NaN where the run gave none
};

/// One finished sample.
struct RobustnessSample {
  std::uint64_t index = 0;     ///< its index i, the key of its random stream
  std::vector<double> values;  ///< the true world's value of each uncertain key, in table order
  SampleOutcome outcome;       ///< what the lift gave
};

/// The lift of one world: the perturbed values (in [uncertainty] order) → the outcome. Must be
/// deterministic and thread-safe.
using OutcomeFunction = std::function<SampleOutcome(const std::vector<double>& values)>;

/// Runs work items somewhere (runDistributed() of verify/distribute, or a plain loop): work(i)
/// for each i of todo, each result handed to on_result(i, bytes), one call at a time, on the
/// writing process only. Returns true on the writing process.
using SampleRunner = std::function<bool(const std::vector<std::size_t>& todo,
                                        const std::function<std::string(std::size_t)>& work,
                                        const std::function<void(std::size_t, const std::string&)>& on_result)>;

/// @return a runner that evaluates the items one after the other in this thread (tests).
SampleRunner serialRunner();
/// @param threads TBB worker threads (0: every core).
/// @return a runner on TBB threads in this process; on_result runs under a lock.
SampleRunner threadRunner(int threads);
/// @param threads TBB threads per rank (0: the node's cores shared among its ranks).
/// @return runDistributed() of verify/distribute: MPI ranks under a launcher, else TBB threads.
SampleRunner distributedRunner(int threads);

/// One one-at-a-time failure boundary: the key alone moved from its nominal value, the others nominal.
struct KeyBoundary {
  std::string key;    ///< the uncertain key
  int direction = 0;  ///< −1: below the nominal value, +1: above
  double edge = 0;    ///< the far end of the search: nominal ∓ reach (3σ or the half-width)
  Boundary bracket{}; ///< where success turns to failure
};

/// What a study is run with.
struct RobustnessSpec {
  std::uint64_t samples = 0;  ///< N
  std::uint64_t seed = 0;     ///< S
  int boundary_steps = 5;     ///< halvings per boundary (0: no boundaries)
  std::string binding_text;   ///< everything else the outcome depends on (scenario, mode, contact...), hashed into the checkpoint
  std::vector<std::string> measure_names;  ///< the names of SampleOutcome::measures
  /// The success rule every record is held to (successOf for forwardOutcome()); empty: none
  /// beyond sampleInconsistency()'s own.
  std::function<bool(const std::vector<std::string>&)> success_of;
  std::string out_dir;        ///< the output folder holding the checkpoint; "" for none (tests)
  bool resume = false;        ///< continue the checkpoint in out_dir
  bool writer = true;         ///< this process reads and writes the checkpoint and the outputs (rank 0)
  /// Runs the checkpoint's loading (a function that may throw) on the writing process and
  /// shares its failure with every process (checkOnRoot() of verify/distribute); empty: calls it.
  std::function<void(const std::function<void()>&)> on_root;
  /// Called on the writer after each finished sample with (done, N); may throw to stop the study
  /// (the tests' "kill").
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

/// A finished study.
struct RobustnessStudy {
  std::vector<Uncertainty> uncertainty;  ///< the table, in its order
  std::vector<double> nominal;           ///< each key's nominal value
  std::vector<std::string> measure_names;  ///< the names of the measures
  std::uint64_t seed = 0;                ///< S
  std::vector<RobustnessSample> samples; ///< every sample, by index
  std::uint64_t resumed = 0;             ///< samples taken from the checkpoint
  SampleOutcome nominal_outcome;         ///< the lift in the nominal world
  std::vector<KeyBoundary> boundaries;   ///< two per key (below, above), when boundary_steps > 0
};

/// The true world's values of one sample.
/// @param s the nominal scenario with its [uncertainty] table.
/// @param seed the study's seed.
/// @param index the sample's index.
/// @return one value per [uncertainty] entry: normal draws are truncated at ±3σ by redrawing.
std::vector<double> drawSample(const Scenario& s, std::uint64_t seed, std::uint64_t index);

/// The true world of a sample: the nominal scenario with the perturbed values set. A limb mass
/// (legs.*_mass, arms.*_mass) keeps the torso's mass (robot.mass moves with it) and scales its
/// link's inertia with it (the same link, heavier); impact.time_offset goes to `lock_time_offset`.
/// @param s the nominal scenario.
/// @param values one per [uncertainty] entry.
/// @param lock_time_offset receives the impact.time_offset value (0 when absent) [s].
/// @return the world (not validated).
Scenario perturbedWorld(const Scenario& s, const std::vector<double>& values, double& lock_time_offset);

/// @return the names of forwardOutcome()'s measures (forward_summary.json's), in order.
const std::vector<std::string>& forwardMeasureNames();
/// @return what counts as success, in words (the summary states it).
inline const char* successRule() {
  return "the forward run's verdict is succeeds (the one criterion, docs/cli.md \"The verdict\"): upright, the box at "
         "its designed rise, and no hop, slip, tumble, box slide or tip, fall or tracking loss (the paper's 'without "
         "any slip, tumble and hop')";
}

/// A study's success rule on a sample's outcome classes (RobustnessSpec::success_of).
using SuccessRule = std::function<bool(const std::vector<std::string>& classes)>;

/// The success rule of forwardOutcome() (successRule()), on its classes: the verdict's class
/// comes first, and success is the verdict `succeeds`.
/// @param classes the outcome classes.
/// @return true when the first class is "succeeds".
bool successOf(const std::vector<std::string>& classes);

/// Whether a sample is a physical record: the one consistency rule for a checkpoint record
/// (on resume) and for a sample as it is written. Every uncertain value finite; no measure
/// infinite (NaN: the run gave none); at least one class, each a name of a-z, 0-9 and _;
/// no success next to kInvalidWorldClass or kSimulationFailedClass;
/// the success flag equal to success_of(classes) when a rule is given; a success with every
/// measure.
/// @param sample the sample.
/// @param success_of the study's success rule (successOf for forwardOutcome()); empty: the flag
///        is held to the rules above only.
/// @return "" when it is consistent, else why not (one phrase, for the error line).
std::string sampleInconsistency(const RobustnessSample& sample, const SuccessRule& success_of);

/// The forward lift as an OutcomeFunction: a world that breaks a cross-key rule is
/// kInvalidWorldClass, a run that throws NumericalError or std::runtime_error is
/// kSimulationFailedClass; success is the run's verdict `succeeds` (successRule()): no slip, hop,
/// tumble or other failure class (the paper's claim).
/// @param nominal the scenario the robot was designed for (with [uncertainty]).
/// @param mode the design mode.
/// @param options the forward options (contact, dt, hold).
/// @return the function.
OutcomeFunction forwardOutcome(const Scenario& nominal, DesignMode mode, const ForwardOptions& options);

/// Runs (or resumes) a study.
/// @param nominal the nominal scenario; its [uncertainty] table must not be empty.
/// @param spec samples, seed, checkpoint folder, resume.
/// @param outcome the lift of one world.
/// @param runner where the samples and the boundary searches run.
/// @return the study (complete on the writer; on other processes only what they were given).
/// @throws InputError for N = 0 or above kMaxRobustnessSamples, an empty [uncertainty] table, a
///         checkpoint that exists without resume, a foreign or corrupted checkpoint; ToolError
///         when the checkpoint cannot be written.
RobustnessStudy runRobustness(const Scenario& nominal, const RobustnessSpec& spec, const OutcomeFunction& outcome,
                              const SampleRunner& runner);

/// The largest N of a study (memory ~0.5 kB per sample).
constexpr std::uint64_t kMaxRobustnessSamples = 10000000;

/// FNV-1a 64 of a text: the checkpoint's checksum and binding hash.
/// @param text the bytes.
/// @return the hash.
std::uint64_t fnv1a64(const std::string& text);

/// One sample as a checkpoint record (without its checksum): index, success, classes and the
/// numbers in %.17g, separated by single spaces.
/// @param sample the sample.
/// @return the record's payload.
std::string encodeSample(const RobustnessSample& sample);

}  // namespace dynlift
