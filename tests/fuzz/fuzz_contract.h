#pragma once
/// @file
/// The contract that the fuzz targets (tests/fuzz/fuzz_scenario.cc, fuzz_verify.cc) check on
/// every input, written once and shared with their replay in the ordinary test suite
/// (tests/fuzz_regression_test.cc), so that a regression input fails there exactly as it did
/// under the fuzzer.
///
/// The contract is the house rule for bad input, applied to the library:
/// - an input is either rejected with dynlift::InputError, whose message is one non-empty line
///   (the command line prints it as the single stderr line of exit status 2),
/// - or accepted, and then every number the computation returns is finite;
/// - anything else is a violation: another exception type (a solver's std::runtime_error or
///   std::invalid_argument on validated input included), a non-finite number, a scenario that
///   parseScenario() returns but validateScenario() rejects, or output on stdout (which carries
///   the JSON of the command line).
/// Sanitizer reports, time and memory limits are the fuzzer's (scripts/fuzz.sh).

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cxxabi.h>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "verify/verification.h"

namespace dynlift::fuzz {

/// What one input did.
struct Verdict {
  enum class Kind { accepted, rejected, violation };
  Kind kind = Kind::accepted;
  std::string detail;  ///< the last InputError message, or what broke the contract
  bool violated() const { return kind == Kind::violation; }
};

inline std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string exceptionTypeName(const std::exception& e) {
  int status = 0;
  const char* mangled = typeid(e).name();
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(mangled, nullptr, nullptr, &status),
                                              std::free);
  return status == 0 && name ? name.get() : mangled;
}

/// Collects the first non-finite number it is shown.
class FiniteCheck {
 public:
  void operator()(std::string_view name, double v) {
    if (bad_.empty() && !std::isfinite(v)) bad_ = std::string(name) + " = " + formatNumber(v);
  }
  template <typename Derived>
  void operator()(std::string_view name, const Eigen::MatrixBase<Derived>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (bad_.empty() && !std::isfinite(v(i)))
        bad_ = std::string(name) + "[" + std::to_string(i) + "] = " + formatNumber(v(i));
  }
  bool ok() const { return bad_.empty(); }
  const std::string& firstNonFinite() const { return bad_; }

 private:
  std::string bad_;
};

/// Shows `visit` every number of a design (each field of model/closed_form.h's Design).
template <typename Visit>
void forEachNumber(const Design& d, Visit&& visit) {
  visit("g", d.g), visit("m_rob", d.m_rob), visit("I_rob", d.I_rob), visit("m_obj", d.m_obj);
  visit("I_obj", d.I_obj), visit("C", d.C), visit("D", d.D), visit("path_length", d.path_length);
  visit("lift_angle", d.lift_angle), visit("lift_angle_deg", d.lift_angle_deg);
  visit("finish_time", d.finish_time), visit("e_l", d.e_l), visit("x_star", d.x_star);
  visit("m_all", d.m_all), visit("A", d.A), visit("r_AB", d.r_AB), visit("phi_A", d.phi_A);
  visit("I_all", d.I_all), visit("I_allB", d.I_allB), visit("L_B", d.L_B);
  visit("r_BE", d.r_BE), visit("r_AC", d.r_AC), visit("r_ACx", d.r_ACx), visit("r_BF", d.r_BF);
  visit("r_BF_printed", d.r_BF_printed), visit("r_BF_exact", d.r_BF_exact);
  visit("omega_all_post", d.omega_all_post), visit("v_allz_post", d.v_allz_post);
  visit("v_robz_pre", d.v_robz_pre), visit("omega_rob_pre", d.omega_rob_pre);
  visit("V_rob_pre", d.V_rob_pre), visit("L_B_pre", d.L_B_pre), visit("phi_star", d.phi_star);
  visit("S_c_half", d.S_c_half), visit("V_c_half", d.V_c_half), visit("alpha", d.alpha);
  visit("beta", d.beta), visit("D0", d.D0), visit("torso_pitch_impact", d.torso_pitch_impact);
  visit("finish_time_consistent", d.finish_time_consistent), visit("C_s", d.C_s);
  visit("z_lift", d.z_lift);
}

/// Shows `visit` every number of a verification (verify/verification.h), the design's included.
template <typename Visit>
void forEachNumber(const Verification& v, Visit&& visit) {
  forEachNumber(v.design, visit);
  const ImpactInput& in = v.impact_input;
  visit("impact_input.m_rob", in.m_rob), visit("impact_input.I_rob", in.I_rob);
  visit("impact_input.m_obj", in.m_obj), visit("impact_input.I_obj", in.I_obj);
  visit("impact_input.D", in.D), visit("impact_input.C", in.C), visit("impact_input.v_D", in.v_D);
  visit("impact_input.omega_rob", in.omega_rob), visit("impact_input.torso_pitch", in.torso_pitch);
  visit("mass.m_all", v.mass.m_all), visit("mass.A", v.mass.A), visit("mass.I_all", v.mass.I_all);
  visit("mass.I_allB", v.mass.I_allB);
  const FreeImpact& f = v.free_impact;
  visit("free.v_A", f.v_A), visit("free.omega", f.omega), visit("free.v_B", f.v_B);
  visit("free.linear_momentum_pre", f.linear_momentum_pre);
  visit("free.linear_momentum_post", f.linear_momentum_post);
  visit("free.angular_momentum_A_pre", f.angular_momentum_A_pre);
  visit("free.angular_momentum_A_post", f.angular_momentum_A_post);
  visit("free.L_B_pre", f.L_B_pre), visit("free.L_B_post", f.L_B_post);
  visit("free.hand_impulse", f.hand_impulse);
  visit("free.kinetic_energy_pre", f.kinetic_energy_pre);
  visit("free.kinetic_energy_post", f.kinetic_energy_post);
  visit("free.constraint_error_post", f.constraint_error_post);
  visit("free.kkt_max_difference", f.kkt_max_difference);
  const PinnedImpact& p = v.pinned_impact;
  visit("pinned.omega", p.omega), visit("pinned.L_B_pre", p.L_B_pre);
  visit("pinned.L_B_post", p.L_B_post), visit("pinned.linear_momentum_pre", p.linear_momentum_pre);
  visit("pinned.linear_momentum_post", p.linear_momentum_post);
  visit("pinned.foot_impulse", p.foot_impulse), visit("pinned.hand_impulse", p.hand_impulse);
  visit("pinned.kinetic_energy_pre", p.kinetic_energy_pre);
  visit("pinned.kinetic_energy_post", p.kinetic_energy_post);
  visit("pinned.v_B_post", p.v_B_post), visit("pinned.v_A", p.v_A);
  visit("pinned.constraint_error_post", p.constraint_error_post);
  visit("pinned.kkt_max_difference", p.kkt_max_difference);
  visit("pendulum_params.I_allB", v.pendulum_params.I_allB);
  visit("pendulum_params.m_all", v.pendulum_params.m_all);
  visit("pendulum_params.g", v.pendulum_params.g);
  visit("pendulum_params.r_AB", v.pendulum_params.r_AB);
  visit("theta0", v.theta0), visit("thetadot0", v.thetadot0);
  visit("pendulum.event_time", v.pendulum.event_time);
  visit("pendulum.extreme_angle", v.pendulum.extreme_angle);
  visit("pendulum.rate_at_upright", v.pendulum.rate_at_upright);
  visit("pendulum.theta_end", v.pendulum.theta_end);
  visit("pendulum.thetadot_end", v.pendulum.thetadot_end);
  visit("critical.critical_L_B", v.critical.critical_L_B);
  visit("critical.bracket_lo", v.critical.bracket_lo);
  visit("critical.bracket_hi", v.critical.bracket_hi);
  visit("cross_check_time", v.cross_check_time);
  visit("cross_check_theta_cvode", v.cross_check_theta_cvode);
  visit("cross_check_theta_simbody", v.cross_check_theta_simbody);
  for (const Check& c : v.checks) {
    visit("check " + c.id + " closed_form", c.closed_form);
    visit("check " + c.id + " simulated", c.simulated);
    visit("check " + c.id + " residual", c.residual);
    visit("check " + c.id + " tolerance", c.tolerance);
  }
}

/// Runs `step` and sorts what it threw: InputError is a rejection (its message must be one
/// non-empty line), any other exception a violation. `stage` names the step in the verdict.
/// @return false when `step` threw.
template <typename Step>
bool runStage(const std::string& stage, Verdict& verdict, Step&& step) {
  try {
    step();
    return true;
  } catch (const InputError& e) {
    const std::string_view what = e.what();
    if (what.empty() || what.find_first_of("\n\r") != std::string_view::npos) {
      verdict = {Verdict::Kind::violation,
                 stage + ": InputError whose message is not one non-empty line: \"" +
                     std::string(what) + "\""};
    } else if (!verdict.violated()) {
      verdict = {Verdict::Kind::rejected, std::string(what)};
    }
  } catch (const std::exception& e) {
    verdict = {Verdict::Kind::violation,
               stage + ": " + exceptionTypeName(e) + " (not InputError): " + e.what()};
  } catch (...) {
    verdict = {Verdict::Kind::violation, stage + ": an exception not derived from std::exception"};
  }
  return false;
}

template <typename T>
void requireFinite(const std::string& stage, const T& result, Verdict& verdict) {
  FiniteCheck finite;
  forEachNumber(result, finite);
  if (!finite.ok()) verdict = {Verdict::Kind::violation, stage + ": non-finite " + finite.firstNonFinite()};
}

constexpr DesignMode kModes[] = {DesignMode::paper, DesignMode::printed, DesignMode::exact};

// ---- fuzz_scenario ----------------------------------------------------------------------

/// A fuzz_scenario input: TOML text, optionally followed by a line `--set` and then one
/// `--set` override (KEY=VALUE) per line. A line `--set` is never valid TOML, so the split is
/// unambiguous.
struct ScenarioInput {
  std::string toml;
  std::vector<std::string> overrides;
};

inline ScenarioInput splitScenarioInput(std::string_view bytes) {
  ScenarioInput in;
  std::size_t line = 0;
  for (;;) {
    const std::size_t end = bytes.find('\n', line);
    const std::string_view text = bytes.substr(line, end == std::string_view::npos ? end : end - line);
    if (text == "--set") {
      in.toml = std::string(bytes.substr(0, line));
      std::size_t o = end == std::string_view::npos ? bytes.size() : end + 1;
      while (o < bytes.size()) {
        const std::size_t e = bytes.find('\n', o);
        in.overrides.emplace_back(bytes.substr(o, e == std::string_view::npos ? e : e - o));
        o = e == std::string_view::npos ? bytes.size() : e + 1;
      }
      return in;
    }
    if (end == std::string_view::npos) break;
    line = end + 1;
  }
  in.toml = std::string(bytes);
  return in;
}

/// parseScenario → validateScenario → calcDesign in each mode.
inline Verdict checkScenarioInput(const ScenarioInput& in) {
  Verdict verdict;
  Scenario s{};
  if (!runStage("parseScenario", verdict, [&] { s = parseScenario(in.toml, "fuzz", in.overrides); }))
    return verdict;
  if (!runStage("validateScenario", verdict, [&] { validateScenario(s); })) {
    if (!verdict.violated())
      verdict = {Verdict::Kind::violation,
                 "parseScenario returned a scenario that validateScenario rejects: " + verdict.detail};
    return verdict;
  }
  for (DesignMode mode : kModes) {
    const std::string stage = std::string("calcDesign(") + toString(mode) + ")";
    Design d;
    if (runStage(stage, verdict, [&] { d = calcDesign(s, mode); })) requireFinite(stage, d, verdict);
    if (verdict.violated()) return verdict;
  }
  return verdict;
}

inline Verdict checkScenarioBytes(const std::uint8_t* data, std::size_t size) {
  return checkScenarioInput(splitScenarioInput({reinterpret_cast<const char*>(data), size}));
}

// ---- fuzz_verify ------------------------------------------------------------------------

/// The numbers of the reduced model (what `verify` reads), as setScenarioValue() keys.
inline const std::vector<std::string>& verifyKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const ScenarioKey& key : scenarioSchema()) {
      if (key.key.rfind("legs.", 0) == 0 || key.key.rfind("torso.", 0) == 0 ||
          key.key.rfind("arms.", 0) == 0)
        continue;
      if (key.count == 1) k.push_back(key.key);
      else k.push_back(key.key + ".x"), k.push_back(key.key + ".z");
    }
    return k;
  }();
  return keys;
}

/// One record's change of a value v, by its operation (0..7) and 16-bit argument s.
inline double applyVerifyOp(double v, int op, std::int16_t s) {
  static const double special[] = {0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300,
                                   std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::min(),
                                   std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(), 1.0, -1.0, 1e-12, 1e12};
  switch (op) {
    case 0: case 1: case 2: return v * std::exp2(s / 2048.0);  // ±16 octaves: mostly in range
    case 3: return -v * std::exp2(s / 2048.0);                  // across zero
    case 4: return v + s / 32768.0 * std::max(std::abs(v), 1.0);
    case 5: return std::pow(10.0, s / 2048.0);                  // 1e-16 .. 1e16, from zero too
    case 6: return s / 1024.0;                                  // −32 .. 32
    default: return special[static_cast<std::uint16_t>(s) % (sizeof special / sizeof *special)];
  }
}

/// At most this many records are read: inputs stay cheap (one verification is milliseconds).
constexpr std::size_t kMaxVerifyRecords = 32;

/// A fuzz_verify input decoded into a scenario near the default: byte 0 picks the design mode
/// (mod 3: paper, printed, exact); each following 4-byte record [key, op, s_lo, s_hi] changes
/// one number of the reduced model: key mod the verifyKeys() count, op mod 8 (applyVerifyOp),
/// s a little-endian int16. object.handle follows the grasp, [com_from_edge, grasp z], as
/// parseScenario() defaults it, unless a record sets it.
struct VerifyInput {
  Scenario scenario;
  DesignMode mode = DesignMode::paper;
};

inline VerifyInput decodeVerifyInput(const std::uint8_t* data, std::size_t size) {
  static const Scenario base = loadScenario("");
  VerifyInput in{base, DesignMode::paper};
  in.scenario.has_articulated = false;  // `verify` reads the reduced model only
  if (size == 0) return in;
  in.mode = kModes[data[0] % 3];
  const std::vector<std::string>& keys = verifyKeys();
  std::vector<double> value(keys.size());
  {
    std::vector<ScenarioValue> values = scenarioValues(in.scenario);
    std::size_t k = 0;
    for (const ScenarioValue& sv : values) {
      if (sv.articulated) continue;
      for (int i = 0; i < sv.count; ++i) value[k++] = sv.value[i];
    }
  }
  bool handle_set = false;
  for (std::size_t r = 0; r < kMaxVerifyRecords && 1 + 4 * r + 4 <= size; ++r) {
    const std::uint8_t* rec = data + 1 + 4 * r;
    const std::size_t key = rec[0] % keys.size();
    const auto s = static_cast<std::int16_t>(static_cast<std::uint16_t>(rec[2] | rec[3] << 8));
    value[key] = applyVerifyOp(value[key], rec[1] % 8, s);
    handle_set = handle_set || keys[key].rfind("object.handle", 0) == 0;
  }
  for (std::size_t k = 0; k < keys.size(); ++k) setScenarioValue(in.scenario, keys[k], value[k]);
  if (!handle_set)
    in.scenario.object.handle = Vec2(in.scenario.object.com_from_edge, in.scenario.object.grasp.y());
  return in;
}

/// validateScenario → calcVerification in the decoded mode.
/// @param result receives the verification when the input is accepted (may be null).
inline Verdict checkVerifyInput(const VerifyInput& in, Verification* result = nullptr) {
  Verdict verdict;
  if (!runStage("validateScenario", verdict, [&] { validateScenario(in.scenario); })) return verdict;
  const std::string stage = std::string("calcVerification(") + toString(in.mode) + ")";
  Verification v;
  if (runStage(stage, verdict, [&] { v = calcVerification(in.scenario, in.mode); })) {
    requireFinite(stage, v, verdict);
    if (result != nullptr) *result = v;
  }
  return verdict;
}

inline Verdict checkVerifyBytes(const std::uint8_t* data, std::size_t size) {
  return checkVerifyInput(decodeVerifyInput(data, size));
}

// ---- stdout ------------------------------------------------------------------------------

/// Sends stdout (file descriptor 1) to an anonymous temporary file while it lives, so that a
/// check can see whether anything wrote to it; restores it on destruction.
class StdoutWatch {
 public:
  StdoutWatch() {
    std::fflush(stdout);
    saved_ = ::dup(1);
    file_ = std::tmpfile();
    if (saved_ < 0 || file_ == nullptr || ::dup2(::fileno(file_), 1) < 0) {
      std::fprintf(stderr, "StdoutWatch: cannot redirect stdout\n");
      std::abort();
    }
  }
  ~StdoutWatch() {
    std::cout.flush();
    std::fflush(stdout);
    ::dup2(saved_, 1);
    ::close(saved_);
    std::fclose(file_);
  }
  StdoutWatch(const StdoutWatch&) = delete;
  StdoutWatch& operator=(const StdoutWatch&) = delete;

  /// What has been written to stdout so far (at most `limit` bytes of it); empty if nothing.
  std::string written(std::size_t limit = 200) const {
    std::cout.flush();
    std::fflush(stdout);
    struct stat st {};
    if (::fstat(1, &st) != 0 || st.st_size == 0) return {};
    std::string text(std::min<std::size_t>(limit, static_cast<std::size_t>(st.st_size)), '\0');
    const ssize_t n = ::pread(1, text.data(), text.size(), 0);
    text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return text;
  }

 private:
  int saved_ = -1;
  std::FILE* file_ = nullptr;
};

/// For the fuzz targets: a violation (or output on stdout) prints one line and aborts, which
/// libFuzzer reports as a crash and saves the input of.
inline void abortOnViolation(const char* target, const Verdict& verdict, const StdoutWatch& out) {
  if (verdict.violated()) {
    std::string line = verdict.detail;  // one line, for sorting the crashes of a run
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "%s: contract violated: %s\n", target, line.c_str());
    std::abort();
  }
  const std::string text = out.written();
  if (!text.empty()) {
    std::fprintf(stderr, "%s: contract violated: wrote to stdout: \"%s\"\n", target, text.c_str());
    std::abort();
  }
}

}  // namespace dynlift::fuzz
