#include "verify/studies/robustness.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "model/text_file.h"
#include "verify/distribute/work_distribution.h"
#include "verify/io/atomic_file.h"
#include "verify/io/tool_error.h"

namespace dynlift {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kHeaderTag = "dynlift-robustness-checkpoint";
constexpr int kFormatVersion = 2;
// A normal draw beyond this many sigma is redrawn: the support the [uncertainty] rules check.
constexpr double kTruncationSigma = 3;
// The longest class list of one record [bytes]: a dozen class names of ~20 characters.
constexpr std::size_t kMaxClassesBytes = 1024;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string hex(std::uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t p = 0;
  while (true) {
    const std::size_t q = s.find(sep, p);
    out.push_back(s.substr(p, q == std::string::npos ? std::string::npos : q - p));
    if (q == std::string::npos) return out;
    p = q + 1;
  }
}

bool parseDouble(const std::string& t, double& v) {
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(t.c_str(), &end);
  return end != nullptr && *end == '\0';
}

bool parseIndex(const std::string& t, std::uint64_t& v) {
  if (t.empty() || t.size() > 20 || t.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  v = std::strtoull(t.c_str(), nullptr, 10);
  return errno == 0;
}

// The limb masses whose link keeps its shape: the inertia scales with the mass.
struct LimbMass {
  const char* mass;
  const char* inertia;  // nullptr: the foot, whose inertia follows from its mass (forward_model.h)
};
constexpr LimbMass kLimbMasses[] = {{"legs.foot_mass", nullptr},
                                    {"legs.shank_mass", "legs.shank_inertia"},
                                    {"legs.thigh_mass", "legs.thigh_inertia"},
                                    {"arms.upper_arm_mass", "arms.upper_arm_inertia"},
                                    {"arms.forearm_mass", "arms.forearm_inertia"}};

// A checkpoint record back into a sample; false when any field does not check.
bool decodeSample(const std::string& payload, std::size_t keys, std::size_t measures, std::uint64_t samples,
                  RobustnessSample& out) {
  const std::vector<std::string> t = split(payload, ' ');
  if (t.size() != 3 + keys + measures) return false;
  if (!parseIndex(t[0], out.index) || out.index >= samples) return false;
  if (t[1] != "0" && t[1] != "1") return false;
  out.outcome.success = t[1] == "1";
  out.outcome.classes.clear();
  if (t[2] != "-")
    for (const std::string& c : split(t[2], ',')) {
      if (c.empty()) return false;
      out.outcome.classes.push_back(c);
    }
  out.values.assign(keys, 0);
  out.outcome.measures.assign(measures, 0);
  for (std::size_t j = 0; j < keys; ++j)
    if (!parseDouble(t[3 + j], out.values[j])) return false;
  for (std::size_t j = 0; j < measures; ++j)
    if (!parseDouble(t[3 + keys + j], out.outcome.measures[j])) return false;
  return true;
}

std::string withCheck(const std::string& payload) { return payload + " check=" + hex(fnv1a64(payload)) + "\n"; }

// A record's study field: " study=HEX", the hash of the header line it was written under.
std::string studyField(const std::string& header) { return " study=" + hex(fnv1a64(header)); }

// The largest checkpoint a study of N samples can write [bytes]: the header and N records, each
// of its index, flag, classes and K + M numbers in %.17g (at most 24 characters each), with
// room to spare; a larger file is not this study's and is refused unread.
std::size_t checkpointCap(std::uint64_t samples, std::size_t numbers) {
  const std::size_t record = 256 + kMaxClassesBytes + 26 * numbers;
  return 4096 + static_cast<std::size_t>(samples) * record;
}

// Splits "PAYLOAD check=HEX" and verifies the checksum.
bool checkedPayload(const std::string& line, std::string& payload) {
  const std::size_t p = line.rfind(" check=");
  if (p == std::string::npos || line.size() - p != 7 + 16) return false;
  payload = line.substr(0, p);
  return line.substr(p + 7) == hex(fnv1a64(payload));
}

void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ToolError("cannot write " + path + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd) != 0 && errno != EINVAL) throw ToolError("cannot write " + path + ": " + std::strerror(errno));
}

// The checkpoint's file descriptor, closed on every path.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// A checkpoint this run created: removed again, with the folders made for it, when the study
// ends by an error before its first record, so that a study that could not run leaves nothing.
class FreshCheckpoint {
 public:
  void arm(const std::string& dir, const std::string& path) {
    path_ = path;
    // The folders that do not exist yet, innermost first.
    for (std::string d = dir; !d.empty() && d != "/" && d != "."; d = parentOf(d)) {
      struct stat st;
      if (::stat(d.c_str(), &st) == 0 || errno != ENOENT) break;
      made_.push_back(d);
    }
    armed_ = true;
  }
  void disarm() { armed_ = false; }
  ~FreshCheckpoint() {
    if (!armed_) return;
    ::unlink(path_.c_str());
    for (const std::string& d : made_) ::rmdir(d.c_str());  // only if empty
  }

 private:
  static std::string parentOf(const std::string& d) {
    std::string t = d;
    while (t.size() > 1 && t.back() == '/') t.pop_back();
    const std::size_t p = t.rfind('/');
    return p == std::string::npos ? "" : p == 0 ? "/" : t.substr(0, p);
  }
  std::string path_;
  std::vector<std::string> made_;
  bool armed_ = false;
};

}  // namespace

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

bool successOf(const std::vector<std::string>& classes) {
  return !classes.empty() && classes[0] == toString(LiftVerdictClass::succeeds);
}

std::string sampleInconsistency(const RobustnessSample& s, const SuccessRule& success_of) {
  const SampleOutcome& o = s.outcome;
  for (std::size_t j = 0; j < s.values.size(); ++j)
    if (!std::isfinite(s.values[j])) return "uncertain value " + std::to_string(j + 1) + " = " + num(s.values[j]) + " is not finite";
  for (std::size_t j = 0; j < o.measures.size(); ++j)
    if (std::isinf(o.measures[j]))
      return "measure " + std::to_string(j + 1) + " = " + num(o.measures[j]) + ": a measure is finite, or NaN where the run gave none";
  if (o.classes.empty()) return "no outcome class";
  std::size_t bytes = 0;
  for (const std::string& c : o.classes) {
    bytes += c.size() + 1;
    if (c.empty() || c.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      return "outcome class '" + c.substr(0, 40) + "' is not a class name (a-z, 0-9 and _)";
  }
  if (bytes > kMaxClassesBytes) return "the outcome classes are longer than " + std::to_string(kMaxClassesBytes) + " bytes";
  // A world that was not run, or a run that failed, is no success, whatever the study's rule.
  for (const char* c : {kInvalidWorldClass, kSimulationFailedClass})
    if (o.success && std::find(o.classes.begin(), o.classes.end(), c) != o.classes.end())
      return std::string("success = 1 next to the class ") + c;
  if (success_of && o.success != success_of(o.classes))
    return std::string("success = ") + (o.success ? "1" : "0") + " next to the classes " + [&] {
      std::string t;
      for (const std::string& c : o.classes) t += (t.empty() ? "" : ",") + c;
      return t;
    }() + " (the study's success rule says " + (o.success ? "0" : "1") + ")";
  if (o.success)
    for (std::size_t j = 0; j < o.measures.size(); ++j)
      if (std::isnan(o.measures[j])) return "a success without measure " + std::to_string(j + 1);
  return "";
}

std::string encodeSample(const RobustnessSample& s) {
  std::string out = std::to_string(s.index) + (s.outcome.success ? " 1 " : " 0 ");
  std::string classes;
  for (const std::string& c : s.outcome.classes) classes += (classes.empty() ? "" : ",") + c;
  out += classes.empty() ? "-" : classes;
  for (double v : s.values) out += " " + num(v);
  for (double v : s.outcome.measures) out += " " + num(v);
  return out;
}

SampleRunner serialRunner() {
  return [](const std::vector<std::size_t>& todo, const std::function<std::string(std::size_t)>& work,
            const std::function<void(std::size_t, const std::string&)>& on_result) {
    for (std::size_t i : todo) on_result(i, work(i));
    return true;
  };
}

SampleRunner threadRunner(int threads) {
  return [threads](const std::vector<std::size_t>& todo, const std::function<std::string(std::size_t)>& work,
                   const std::function<void(std::size_t, const std::string&)>& on_result) {
    std::unique_ptr<tbb::global_control> limit;
    // Clamped as runDistributed() clamps (workThreads()): TBB warns on a larger request.
    if (threads > 0)
      limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    workThreads(WorkOptions{threads}));
    std::mutex m;
    tbb::parallel_for(std::size_t{0}, todo.size(), std::size_t{1}, [&](std::size_t k) {
      const std::string r = work(todo[k]);
      const std::lock_guard<std::mutex> lock(m);
      on_result(todo[k], r);
    });
    return true;
  };
}

SampleRunner distributedRunner(int threads) {
  return [threads](const std::vector<std::size_t>& todo, const std::function<std::string(std::size_t)>& work,
                   const std::function<void(std::size_t, const std::string&)>& on_result) {
    return runDistributed(todo, work, on_result, WorkOptions{threads});
  };
}

std::vector<double> drawSample(const Scenario& s, std::uint64_t seed, std::uint64_t index) {
  SampleStream stream(seed, index);
  std::vector<double> values;
  for (const Uncertainty& u : s.uncertainty) {
    const double nominal = getScenarioValue(s, u.key), spread = u.absoluteSpread(nominal);
    double x;
    if (u.shape == Uncertainty::Shape::uniform) {
      x = 2 * stream.uniform() - 1;
    } else {
      do x = stream.normal();
      while (std::abs(x) > kTruncationSigma);
    }
    values.push_back(nominal + spread * x);
  }
  return values;
}

Scenario perturbedWorld(const Scenario& s, const std::vector<double>& values, double& lock_time_offset) {
  Scenario w = s;
  lock_time_offset = 0;
  for (std::size_t j = 0; j < s.uncertainty.size() && j < values.size(); ++j) {
    const std::string& key = s.uncertainty[j].key;
    const double v = values[j];
    if (key == kImpactTimeOffsetKey) {
      lock_time_offset = v;
      continue;
    }
    for (const LimbMass& l : kLimbMasses)
      if (key == l.mass) {
        const double m0 = getScenarioValue(s, key);
        // The torso keeps its mass: robot.mass is the sum of the parts.
        w.robot.mass += v - m0;
        if (l.inertia != nullptr) setScenarioValue(w, l.inertia, getScenarioValue(s, l.inertia) * v / m0);
      }
    setScenarioValue(w, key, v);
  }
  // The hand holds the box at its CoM (the handle is C in the box frame): it follows a moved grasp.
  w.object.handle = Vec2(w.object.com_from_edge, w.object.grasp.y());
  return w;
}

const std::vector<std::string>& forwardMeasureNames() {
  static const std::vector<std::string> names = {
      "foot_lift_max",  "foot_slip_max",  "foot_rotation_max", "foot_airborne_time", "box_slide_max",
      "box_corner_lift_max", "box_liftoff_time", "box_rise", "box_final_height", "upper_com_x",
      "system_com_x",   "final_angle",    "max_tracking_error", "max_torque"};
  return names;
}


OutcomeFunction forwardOutcome(const Scenario& nominal, DesignMode mode, const ForwardOptions& options) {
  return [nominal, mode, options](const std::vector<double>& values) {
    SampleOutcome o;
    o.measures.assign(forwardMeasureNames().size(), kNaN);
    ForwardOptions fo = options;
    const Scenario world = perturbedWorld(nominal, values, fo.lock_time_offset);
    try {
      validateScenario(world);
    } catch (const InputError&) {
      o.classes = {kInvalidWorldClass};
      return o;
    }
    ForwardResult r;
    try {
      r = simulateForward(nominal, world, mode, fo);
    } catch (const InputError&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception&) {
      // A numerical failure in one world is that sample's result, not the study's end.
      o.classes = {kSimulationFailedClass};
      return o;
    }
    // The one criterion: the verdict's class first, then every other class that falls short.
    o.classes = {toString(r.verdict.verdict)};
    for (const LiftCheck& c : r.verdict.shortfalls)
      if (std::find(o.classes.begin(), o.classes.end(), toString(c.cls)) == o.classes.end())
        o.classes.push_back(toString(c.cls));
    o.success = r.verdict.success;
    o.measures = {r.foot_lift_max,   r.foot_slip_max,    r.foot_rotation_max, r.foot_airborne_time, r.box_slide_max,
                  r.box_corner_lift_max, r.box_liftoff_time, r.box_rise,     r.box_final_height,   r.upper_com_x,
                  r.system_com_x,    r.final_angle,      r.max_tracking_error, r.max_torque};
    return o;
  };
}

RobustnessStudy runRobustness(const Scenario& nominal, const RobustnessSpec& spec, const OutcomeFunction& outcome,
                              const SampleRunner& runner) {
  if (spec.samples == 0 || spec.samples > kMaxRobustnessSamples)
    throw InputError("samples = " + std::to_string(spec.samples) + ": must be in [1, " +
                         std::to_string(kMaxRobustnessSamples) + "] (about 0.5 kB of memory per sample)",
                     "samples");
  if (nominal.uncertainty.empty())
    throw InputError("the scenario has no [uncertainty] table: a robustness study needs at least one uncertain key "
                     "(see docs/scenario.md, e.g. object.mass = \"uniform 10%\")");
  validateUncertaintyForStudy(nominal);
  if (spec.boundary_steps < 0 || spec.boundary_steps > 30)
    throw InputError("boundary steps = " + std::to_string(spec.boundary_steps) + ": must be in [0, 30]", "boundary steps");
  const std::size_t K = nominal.uncertainty.size(), M = spec.measure_names.size();
  const std::uint64_t N = spec.samples;

  RobustnessStudy st;
  st.uncertainty = nominal.uncertainty;
  for (const Uncertainty& u : nominal.uncertainty) st.nominal.push_back(getScenarioValue(nominal, u.key));
  st.measure_names = spec.measure_names;
  st.seed = spec.seed;

  // The header binds the checkpoint to this study.
  std::string binding = std::string(kHeaderTag) + " " + std::to_string(kFormatVersion) + "\n" + spec.binding_text +
                        "\nseed=" + std::to_string(spec.seed) + "\nsamples=" + std::to_string(N) + "\nkeys=";
  for (const Uncertainty& u : nominal.uncertainty) binding += u.key + "=" + u.text() + ";";
  binding += "\nmeasures=";
  for (const std::string& m : spec.measure_names) binding += m + ";";
  const std::string header_payload = std::string(kHeaderTag) + " " + std::to_string(kFormatVersion) +
                                     " binding=" + hex(fnv1a64(binding)) + " samples=" + std::to_string(N) +
                                     " seed=" + std::to_string(spec.seed);
  const std::string header = withCheck(header_payload);

  std::vector<RobustnessSample> by_index(N);
  std::vector<char> done(N, 0);
  const std::string path = spec.out_dir.empty() ? "" : spec.out_dir + "/" + kCheckpointName;
  // Every record carries the hash of the header it was written under: a record of another
  // study (another seed, scenario, N...) is refused even under a matching header.
  const std::string study = studyField(header);
  Fd cp;
  FreshCheckpoint fresh;
  // Reads and checks an existing checkpoint: (whether it exists, the length of its valid prefix).
  const auto load = [&] {
    struct stat lst;
    const bool exists = ::lstat(path.c_str(), &lst) == 0 || errno != ENOENT;
    // Read as the scenario is: a regular file only (never a FIFO or a device), size-capped.
    const std::string text = exists ? readTextFile(path, checkpointCap(N, K + M), "robustness checkpoint") : "";
    if (exists && !spec.resume)
      throw InputError("output folder " + spec.out_dir + " holds the checkpoint of an unfinished study (" + kCheckpointName +
                           "): resume it, or remove the file to start anew",
                       "checkpoint exists");
    // The valid prefix: complete lines only; a last line without its newline was cut short.
    std::size_t valid = 0;
    const std::size_t first_nl = text.find('\n');
    if (first_nl != std::string::npos) {
      const std::string first = text.substr(0, first_nl + 1);
      std::string payload;
      if (!checkedPayload(first.substr(0, first.size() - 1), payload))
        throw InputError(path + ": corrupted checkpoint header (its checksum does not match): refused, not merged; "
                         "remove the file to start anew");
      if (first != header) {
        const std::size_t b = payload.find("binding=");
        throw InputError(path + ": the checkpoint belongs to another study (" +
                         (b == std::string::npos ? payload.substr(0, 80) : payload.substr(b)) +
                         "; this study: " + header_payload.substr(header_payload.find("binding=")) +
                         "): scenario, uncertainty, mode, contact, seed or samples differ; refused, not merged");
      }
      valid = first_nl + 1;
      std::size_t line_no = 1;
      while (true) {
        const std::size_t nl = text.find('\n', valid);
        if (nl == std::string::npos) break;
        ++line_no;
        const std::string at = path + ": checkpoint record at line " + std::to_string(line_no);
        std::string payload_r;
        if (!checkedPayload(text.substr(valid, nl - valid), payload_r))
          throw InputError(path + ": corrupted checkpoint record at line " + std::to_string(line_no) +
                           " (its checksum does not match): refused, not merged; remove the file to start anew");
        const std::size_t sp = payload_r.rfind(" study=");
        if (sp == std::string::npos || payload_r.compare(sp, std::string::npos, study) != 0)
          throw InputError(at + " belongs to another study (" +
                           (sp == std::string::npos ? std::string("no study field") : payload_r.substr(sp + 1)) +
                           "; this study: " + study.substr(1) + "): refused, not merged; remove the file to start anew");
        RobustnessSample s;
        if (!decodeSample(payload_r.substr(0, sp), K, M, N, s) || done[s.index])
          throw InputError(path + ": corrupted checkpoint record at line " + std::to_string(line_no) +
                           " (fields or a repeated index): refused, not merged; remove the file to start anew");
        const std::string why = sampleInconsistency(s, spec.success_of);
        if (!why.empty())
          throw InputError(at + " is not a physical record (" + why + "): refused, not merged; remove the file to start anew");
        // The values are sample i's draws of this study, a function of (seed, i) alone: any other
        // values are not this study's sample i, whatever the record's checksum says.
        if (s.values != drawSample(nominal, spec.seed, s.index))
          throw InputError(at + ": its uncertain values are not the draws of sample " + std::to_string(s.index) +
                           " of this study (seed " + std::to_string(spec.seed) +
                           "): refused, not merged; remove the file to start anew");
        done[s.index] = 1;
        ++st.resumed;
        by_index[s.index] = std::move(s);
        valid = nl + 1;
      }
    }
    return std::make_pair(exists, valid);
  };
  // Creates (or cuts back to its valid prefix) and opens the checkpoint for appending.
  const auto openForAppend = [&](bool exists, std::size_t valid) {
    if (!exists) fresh.arm(spec.out_dir, path);
    createFolders(spec.out_dir);
    // O_NONBLOCK and fstat: a FIFO put in its place meanwhile fails here instead of blocking.
    cp.fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_CLOEXEC, 0644);
    if (cp.fd < 0) throw ToolError("cannot write " + path + ": " + std::strerror(errno));
    struct stat wst;
    if (::fstat(cp.fd, &wst) != 0 || !S_ISREG(wst.st_mode))
      throw InputError("robustness checkpoint " + path + ": not a regular file: only a regular file is written");
    // Cut a record that a kill left half-written; the prefix stays.
    if (::ftruncate(cp.fd, static_cast<off_t>(valid)) != 0 || ::lseek(cp.fd, 0, SEEK_END) < 0)
      throw ToolError("cannot write " + path + ": " + std::strerror(errno));
    if (valid == 0) writeAll(cp.fd, header, path);
  };

  // The nominal world once per process, shared by the boundary searches of its threads.
  struct NominalCache {
    std::once_flag once;
    SampleOutcome outcome;
  };
  auto cache = std::make_shared<NominalCache>();
  const auto nominalOutcome = [&]() -> const SampleOutcome& {
    std::call_once(cache->once, [&] { cache->outcome = outcome(st.nominal); });
    return cache->outcome;
  };
  // Before anything is created: the checkpoint is read and checked, and the nominal lift (which
  // the study reports anyway) refuses an input that cannot start (a box beyond the arms'
  // reach...). Only the writer does either; on_root shares its failure with every process.
  const auto prepare = [&] {
    if (!spec.writer) return;
    const auto [exists, valid] = path.empty() ? std::make_pair(false, std::size_t{0}) : load();
    nominalOutcome();
    if (!path.empty()) openForAppend(exists, valid);
  };
  if (spec.on_root)
    spec.on_root(prepare);
  else
    prepare();

  std::vector<std::size_t> todo;
  for (std::uint64_t i = 0; i < N; ++i)
    if (!done[i]) todo.push_back(i);
  std::uint64_t finished = st.resumed;
  const auto work = [&](std::size_t i) {
    RobustnessSample s;
    s.index = i;
    s.values = drawSample(nominal, spec.seed, i);
    s.outcome = outcome(s.values);
    return encodeSample(s);
  };
  const auto on_result = [&](std::size_t i, const std::string& payload) {
    RobustnessSample s;
    if (!decodeSample(payload, K, M, N, s) || s.index != i || done[i])
      throw std::runtime_error("robustness: sample " + std::to_string(i) + " came back malformed");
    // The rule a resume holds the record to, held at writing too: what is written can be read back.
    const std::string why = sampleInconsistency(s, spec.success_of);
    if (!why.empty()) throw std::runtime_error("robustness: sample " + std::to_string(i) + " is not a physical record: " + why);
    if (cp.fd >= 0) writeAll(cp.fd, withCheck(payload + study), path);
    fresh.disarm();  // a record is in: the checkpoint is worth keeping
    done[i] = 1;
    by_index[i] = std::move(s);
    ++finished;
    if (spec.progress) spec.progress(finished, N);
  };
  const bool writes = runner(todo, work, on_result);

  // One-at-a-time boundaries: item 2j is key j below its nominal value, 2j + 1 above.
  std::vector<KeyBoundary> boundaries(spec.boundary_steps > 0 ? 2 * K : 0);
  if (spec.boundary_steps > 0) {
    std::vector<std::size_t> items(2 * K);
    for (std::size_t j = 0; j < items.size(); ++j) items[j] = j;
    const auto bwork = [&](std::size_t item) {
      const std::size_t j = item / 2;
      const int dir = item % 2 ? 1 : -1;
      const double x0 = st.nominal[j], edge = x0 + dir * st.uncertainty[j].reach(x0);
      const auto succeeds = [&](double x) {
        std::vector<double> v = st.nominal;
        v[j] = x;
        return outcome(v).success;
      };
      const Boundary b = bisectBoundary(succeeds, x0, nominalOutcome().success, edge, spec.boundary_steps);
      return std::string(b.nominal_succeeds ? "1" : "0") + (b.found ? " 1 " : " 0 ") + num(b.last_success) + " " +
             num(b.first_failure) + " " + num(edge);
    };
    const auto bresult = [&](std::size_t item, const std::string& text) {
      const std::vector<std::string> t = split(text, ' ');
      KeyBoundary& kb = boundaries[item];
      kb.key = st.uncertainty[item / 2].key;
      kb.direction = item % 2 ? 1 : -1;
      if (t.size() != 5 || !parseDouble(t[2], kb.bracket.last_success) || !parseDouble(t[3], kb.bracket.first_failure) ||
          !parseDouble(t[4], kb.edge))
        throw std::runtime_error("robustness: boundary " + std::to_string(item) + " came back malformed");
      kb.bracket.nominal_succeeds = t[0] == "1";
      kb.bracket.found = t[1] == "1";
    };
    runner(items, bwork, bresult);
  }
  if (!writes) return st;
  st.nominal_outcome = nominalOutcome();
  st.boundaries = std::move(boundaries);
  st.samples = std::move(by_index);
  return st;
}

}  // namespace dynlift
