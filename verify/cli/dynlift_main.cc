// The `dynlift` command line (docs/cli.md). Exit status: 0 success, 1 a verification identity
// failed (`verify`, `optimize`), 2 bad input, 3 an external tool, the file system or memory
// failed, 4 a numerical method failed on validated input (verify/cli/exit_code.h). Every failure is
// one line on stderr (verify/cli/error_line.h) and nothing on stdout. Only this file names flags:
// the library names quantities (InputError::quantity()), mapped to flags here.
#include <charconv>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "model/text_file.h"
#include "solver/forward/forward_simulation.h"
#include "solver/forward/stdout_silencer.h"
#include "verify/studies/design_judge.h"
#include "verify/output/design_report.h"
#include "verify/output/forward_report.h"
#include "verify/cli/exit_code.h"
#include "verify/distribute/mpi_session.h"
#include "verify/distribute/work_distribution.h"
#include "verify/report/figures.h"
#include "verify/io/staging_folder.h"
#include "verify/output/json_output.h"
#include "verify/studies/optimize.h"
#include "verify/report/report.h"
#include "verify/output/simulate_report.h"
#include "verify/output/keys_report.h"
#include "verify/output/robustness_report.h"
#include "verify/studies/robustness.h"
#include "verify/report/sweep_figures.h"
#include "verify/studies/sweep.h"
#include "verify/output/verify_report.h"
#include "verify/serve/http_server.h"
#include "verify/serve/serve_api.h"

namespace {

// Progress lines go to stderr, and only when it is a terminal: on failure stderr must hold
// exactly one line, and stdout carries results only.
std::ostream& progressStream() {
  static std::ostream discard(nullptr);
  return isatty(2) ? std::cerr : discard;
}

// Every write of stdout is checked once, at the end of a command: its buffer flushed, then the
// stream's state (a full disk, /dev/full, a closed stdout). A failure is an I/O failure, exit 3.
void checkStdout() {
  errno = 0;
  std::cout.flush();
  const bool cpp_failed = !std::cout.good();
  const bool c_failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (cpp_failed || c_failed)
    throw dynlift::ToolError(std::string("cannot write the standard output") +
                             (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
}

// Runs `body`; an InputError about a quantity that came from a flag is re-raised naming the flag.
template <typename Body>
auto withFlags(const std::map<std::string, std::string>& flag_of, Body body) -> decltype(body()) {
  try {
    return body();
  } catch (const dynlift::InputError& e) {
    const auto it = flag_of.find(e.quantity());
    if (e.quantity().empty() || it == flag_of.end()) throw;
    throw dynlift::InputError(it->second + ": " + e.what());
  }
}

struct CommonOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;
  std::string mode = "paper";
  bool json = false;
};

// The scenario of a command: the library names an override's quantity, this names its flag.
dynlift::Scenario loadScenarioFor(const CommonOptions& o) {
  // One key, one --set: with two, which one the user meant is unknown (the later one would win).
  std::map<std::string, std::string> first;
  for (const std::string& kv : o.overrides) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) continue;  // malformed: the parser says so
    const auto [it, fresh] = first.emplace(kv.substr(0, eq), kv);
    if (!fresh)
      throw dynlift::InputError("--set " + kv + ": the key " + it->first + " is already set (--set " + it->second +
                                "): give each key once");
  }
  return withFlags({{dynlift::kOverrideQuantity, "--set"}},
                   [&] { return dynlift::loadScenario(o.scenario_path, o.overrides); });
}

// CLI11 turns an integer beyond its variable's range into the nearest bound (a seed of -1 or
// 1e23 became 18446744073709551615): the text itself must be a decimal whole number that fits.
template <class T>
CLI::Validator wholeNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        T v{};
        const char* end = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), end, v);
        if (ec == std::errc() && p == end) return "";
        const std::string shown = text.substr(0, 40);
        if (std::is_unsigned_v<T> && !text.empty() && text[0] == '-') return shown + " is negative: must be a whole number >= 0";
        if (ec == std::errc::result_out_of_range)
          return shown + " is out of range: must be a whole number in [" + std::to_string(std::numeric_limits<T>::min()) +
                 ", " + std::to_string(std::numeric_limits<T>::max()) + "]";
        return shown + " is not a whole number (decimal digits only)";
      },
      "INT");
}

// A path flag: an empty value names nothing. It is bad input (exit 2), not a file-system failure.
CLI::Validator nonEmptyPath(const std::string& what, const std::string& hint) {
  return CLI::Validator(
      [what, hint](std::string& text) -> std::string {
        return text.empty() ? "'' is an empty path: it names no " + what + "; " + hint : "";
      },
      "PATH");
}
CLI::Validator outFolder() { return nonEmptyPath("folder", "give a folder, e.g. out/run1"); }

// An integer option, held to wholeNumber().
template <class T>
CLI::Option* addWholeOption(CLI::App* cmd, const std::string& name, T& value, const std::string& description) {
  return cmd->add_option(name, value, description)->check(wholeNumber<T>());
}

void addCommonOptions(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("--scenario", o.scenario_path, "scenario TOML file (default: built-in HRP-2 box)")
      ->check(nonEmptyPath("file", "give a scenario file, or leave --scenario out for the built-in one"));
  cmd->add_option("--set", o.overrides, "override one value, KEY=VALUE (dotted key), repeatable; `dynlift keys` lists every key")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--mode", o.mode, "paper | printed | exact");
  cmd->add_flag("--json", o.json, "print one JSON object instead of the table");
}

dynlift::DesignMode designMode(const CommonOptions& o) {
  try {
    return dynlift::parseDesignMode(o.mode);
  } catch (const dynlift::InputError&) {
    throw dynlift::InputError("--mode = '" + o.mode + "': must be one of paper, printed, exact");
  }
}

int runDesign(const CommonOptions& o) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  const dynlift::Design d = dynlift::calcDesign(s, mode);
  // The JSON is checked in both forms: a number the table would print is a number of the JSON.
  const std::string json = dynlift::checkedJson(dynlift::toJson(d), "design");
  std::cout << (o.json ? json : dynlift::formatDesignTable(d));
  return 0;
}

int runVerify(const CommonOptions& o) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  const dynlift::Verification v = dynlift::calcVerification(s, mode);
  const std::string json = dynlift::checkedJson(dynlift::toJson(v), "verify");
  std::cout << (o.json ? json : dynlift::formatVerifyTable(v));
  return v.allIdentitiesHold() ? 0 : 1;
}

struct SimulateOptions {
  std::string out_dir = "out/simulate";
  double dt = 1e-3;
  bool static_lift = false;
  bool forward = false;
  std::string contact = "compliant";
  double compute_limit = dynlift::kForwardComputeLimit;  // --forward: wall-clock seconds per run
  long max_steps = dynlift::kForwardMaxSteps;            // --forward: integrator steps per run
};

int runSimulate(const CommonOptions& o, const SimulateOptions& so) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  return withFlags({{"sample spacing dt", "--dt"}, {"compute limit", "--compute-limit"}, {"step limit", "--max-steps"}}, [&] {
    dynlift::StagingFolder::checkTarget(so.out_dir, dynlift::StagingFolder::Commit::merge);
    // Everything is computed and checked before anything is written: a rejected input leaves no file.
    if (so.forward) {
      dynlift::ForwardOptions fo;
      fo.contact = so.contact == "rigid" ? dynlift::ContactModel::rigid : dynlift::ContactModel::compliant;
      fo.dt = so.dt;
      fo.compute_limit = so.compute_limit;
      fo.max_steps = so.max_steps;
      // The run asked for, first: a bad input fails here, before the other contact model runs.
      const dynlift::ForwardResult r = dynlift::simulateForward(s, mode, fo);
      const dynlift::DesignJudgement jd = dynlift::judgeDesign(s, mode, fo, dynlift::scenarioName(o.scenario_path), &r);
      const std::string summary = dynlift::checkedJson(dynlift::summarize(r, &jd.verdict), "forward_summary.json");
      dynlift::writeResultFiles(so.out_dir, {{"forward.csv", dynlift::formatForwardCsv(r)}, {"forward_summary.json", summary}});
      if (o.json)
        std::cout << summary;
      else
        std::cout << dynlift::formatForwardSummary(r, &jd.verdict) << "wrote " << so.out_dir << "/forward.csv, forward_summary.json\n";
      return 0;
    }
    if (so.static_lift) {
      const dynlift::StaticLift st = dynlift::simulateStaticLift(s, mode, so.dt);
      const std::string summary = dynlift::checkedJson(dynlift::summarize(st, s), "static_summary.json");
      const std::string csv = dynlift::formatMotionCsv(st.samples);
      dynlift::writeResultFiles(so.out_dir, {{"static_lift.csv", csv}, {"static_summary.json", summary}});
      if (o.json) {
        std::cout << summary;
        return 0;
      }
      std::cout << "dynlift simulate --static: ";
      if (st.left_floor)
        std::cout << "infeasible: the robot leaves the floor at t = " << st.left_floor_time
                  << " s (its foot would have to pull on the floor)";
      else
        std::cout << "the foot's CoP "
                  << (st.zmp_left_foot ? "leaves the foot over the toe at t = " + std::to_string(st.leave_time) +
                                             " s, when the hand force is " + std::to_string(st.leave_hand_force) +
                                             " N (box weight " + std::to_string(s.object.mass * s.world.gravity) +
                                             " N): a static lift is impossible"
                                       : "stays in the foot: a static lift is possible");
      std::cout << " (whole-system ZMP with the box lifted: " << st.zmp_final << " m, toe at " << s.robot.toe
                << " m)\nwrote " << so.out_dir << "/static_lift.csv, static_summary.json\n";
      return 0;
    }
    const dynlift::WholeMotion w = dynlift::simulateWholeMotion(s, mode, so.dt);
    // Forward dynamics judges the design; it samples at most every 10 ms.
    dynlift::ForwardOptions fo;
    fo.dt = std::min(so.dt, 0.01);
    fo.compute_limit = so.compute_limit;
    fo.max_steps = so.max_steps;
    const dynlift::DesignJudgement jd = dynlift::judgeDesign(s, mode, fo, dynlift::scenarioName(o.scenario_path));
    nlohmann::json summary_json = dynlift::summarize(w);
    dynlift::addDesignVerdict(summary_json, jd.verdict);
    const std::string summary = dynlift::checkedJson(summary_json, "summary.json");
    const std::string csv = dynlift::formatMotionCsv(w.samples);
    dynlift::writeResultFiles(so.out_dir, {{"motion.csv", csv}, {"summary.json", summary}});
    if (o.json)
      std::cout << summary;
    else
      std::cout << dynlift::formatSimulateSummary(w, s, &jd.verdict) << "wrote " << so.out_dir << "/motion.csv, summary.json\n";
    return 0;
  });
}

struct OutputOptions {
  std::string out_dir;
  int jobs = 0;  // 0: one gnuplot per core
  std::uint64_t robustness_samples = 0;  // report: a robustness study of this many samples
};

int checkedJobs(const OutputOptions& oo) {
  if (oo.jobs < 0 || oo.jobs > 64)
    throw dynlift::InputError("--jobs = " + std::to_string(oo.jobs) + ": must be in [1, 64]");
  return oo.jobs > 0 ? oo.jobs : dynlift::defaultJobs();
}

int runFigures(const CommonOptions& o, const OutputOptions& oo) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  const int jobs = checkedJobs(oo);
  const std::vector<std::string> names = dynlift::writeFigures(s, mode, oo.out_dir, jobs, progressStream());
  if (o.json)
    std::cout << dynlift::checkedJson({{"out", oo.out_dir}, {"figures", names}}, "figures");
  else
    std::cout << "dynlift figures: wrote " << names.size() << " figures to " << oo.out_dir << "\n";
  return 0;
}

int runReport(const CommonOptions& o, const OutputOptions& oo) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  const int jobs = checkedJobs(oo);
  dynlift::RunDescription run;
  if (!o.scenario_path.empty()) run.scenario_origin = o.scenario_path;
  run.overrides = o.overrides;
  run.robustness_samples = oo.robustness_samples;
  dynlift::writeReport(s, mode, run, oo.out_dir, jobs, progressStream());
  const std::string page = (std::filesystem::path(oo.out_dir) / "report.html").string();
  if (o.json)
    std::cout << dynlift::checkedJson({{"out", oo.out_dir}, {"report", page}}, "report");
  else
    std::cout << "dynlift report: wrote " << page << "\n";
  return 0;
}

struct SweepOptions {
  std::string x, y, out_dir = "out/sweep", model = "reduced";
  int threads = 0;
};

int runKeys(bool json) {
  if (json)
    std::cout << dynlift::checkedJson(dynlift::keysJson(), "keys");
  else
    std::cout << dynlift::formatKeysTable();
  return 0;
}

int runSweepCommand(const CommonOptions& o, const SweepOptions& so) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  const unsigned cores = std::thread::hardware_concurrency();
  const int max_threads = cores > 0 ? static_cast<int>(cores) : 1;
  if (so.threads < 0 || so.threads > max_threads)
    throw dynlift::InputError("--threads = " + std::to_string(so.threads) + ": must be in [0, " + std::to_string(max_threads) +
                              "], the cores of this machine (0: every core)");
  const auto axis = [&](const std::string& flag, const std::string& spec) {
    try {
      return dynlift::parseSweepAxis(spec, s);
    } catch (const dynlift::InputError& e) {
      throw dynlift::InputError(flag + ": " + e.what());
    }
  };
  const dynlift::SweepAxis x = axis("--x", so.x);
  std::optional<dynlift::SweepAxis> y;
  if (!so.y.empty()) y = axis("--y", so.y);
  if (y && y->key == x.key) throw dynlift::InputError("--y " + so.y + ": the same key as --x");
  dynlift::checkSweepGrid(x, y);
  // Only rank 0 looks at the output folder; a refusal there ends every rank.
  dynlift::checkOnRoot([&] { dynlift::StagingFolder::checkTarget(so.out_dir, dynlift::StagingFolder::Commit::merge); });
  const bool tty = isatty(2);
  const auto progress = [tty](std::size_t done, std::size_t total) {
    if (!tty) return;
    const int width = 40, filled = static_cast<int>(width * done / total);
    std::fprintf(stderr, "\r[%s%s] %3d%% (%zu/%zu)", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), static_cast<int>(100 * done / total), done, total);
    if (done == total) std::fprintf(stderr, "\n");
  };
  const dynlift::SweepModel model =
      so.model == "articulated" ? dynlift::SweepModel::articulated : dynlift::SweepModel::reduced;
  const dynlift::SweepResult r = dynlift::runSweep(s, mode, x, y, so.threads, progress, model);
  if (!r.writer) return 0;  // an MPI rank other than 0: rank 0 writes everything
  std::size_t counts[3] = {0, 0, 0};
  for (const dynlift::SweepPoint& p : r.points) ++counts[static_cast<int>(p.cls)];
  nlohmann::json j = {{"points", r.points.size()},
                      {"threads", r.threads},
                      {"seconds", r.seconds},
                      {"seconds_per_point", r.seconds / r.points.size()},
                      {"dynamic_lift", counts[0]},
                      {"static_lift", counts[1]},
                      {"infeasible", counts[2]},
                      {"mode", dynlift::toString(mode)},
                      {"model", dynlift::toString(model)},
                      {"x", x.key},
                      {"y", y ? y->key : ""}};
  // Per x: whether some y lifts dynamically, and the largest such y (left out when none does).
  nlohmann::json largest = nlohmann::json::array();
  for (const auto& [xv, yv] : dynlift::largestDynamicY(r)) {
    nlohmann::json one = {{"x", xv}, {"dynamic_lift", !std::isnan(yv)}};
    if (!std::isnan(yv)) one["largest_y"] = yv;
    largest.push_back(one);
  }
  if (y) j["largest_dynamic_y"] = largest;
  const std::string summary = dynlift::checkedJson(j, "sweep_summary.json");
  dynlift::writeSweepOutputs(r, summary, so.out_dir);
  if (o.json)
    std::cout << summary;
  else
    std::printf("dynlift sweep: %zu points in %.3f s on %s%d threads (%.1f us/point): %zu dynamic lift, %zu static lift, %zu infeasible\nwrote %s/sweep.csv, sweep_summary.json\n",
                r.points.size(), r.seconds, r.ranks > 1 ? (std::to_string(r.ranks) + " MPI ranks x ").c_str() : "",
                r.threads, 1e6 * r.seconds / r.points.size(), counts[0], counts[1], counts[2], so.out_dir.c_str());
  return 0;
}

struct OptimizeCliOptions {
  std::string out_dir;  // empty: write nothing
  dynlift::OptimizeOptions search;
};

// The posture search (paper §VI, future work): exact design only, since φ and t_f must follow
// from the posture for the CoPn to stay at B. Exit 1 when the optimum fails a `verify` identity.
int runOptimize(const CommonOptions& o, const OptimizeCliOptions& oo) {
  if (designMode(o) != dynlift::DesignMode::exact)
    throw dynlift::InputError("--mode " + o.mode + ": optimize searches the exact design only (phi and t_f follow from the posture)");
  const dynlift::Scenario s = loadScenarioFor(o);
  return withFlags({{"evaluation budget", "--max-evals"},
                    {"sample spacing dt", "--dt"},
                    {"search sample spacing dt", "--search-dt"},
                    {"number of starts", "--starts"},
                    {"threads", "--threads"},
                    {"minimum box height", "--min-box-height"},
                    {"search algorithm", "--algorithm"}},
                   [&] {
                     if (!oo.out_dir.empty())
                       dynlift::checkOnRoot([&] {
                         dynlift::StagingFolder::checkTarget(oo.out_dir, dynlift::StagingFolder::Commit::merge);
                       });
                     const dynlift::OptimizeResult r = dynlift::optimizePosture(s, oo.search);
                     if (!r.writer) return 0;  // an MPI rank other than 0: rank 0 writes everything
                     const std::string json = dynlift::checkedJson(dynlift::toJson(r), "optimize");
                     if (!oo.out_dir.empty()) dynlift::writeOptimizeOutputs(r, oo.out_dir);
                     if (o.json)
                       std::cout << json;
                     else
                       std::cout << dynlift::formatOptimizeTable(r)
                                 << (oo.out_dir.empty() ? "" : "wrote " + oo.out_dir + "/optimized.toml, optimize.json, {default,optimum}/{motion.csv,summary.json}\n");
                     return r.verification.allIdentitiesHold() ? 0 : 1;
                   });
}

// How long `serve` waits, after SIGINT or SIGTERM, for the computations still running.
constexpr std::chrono::milliseconds kServeStopGrace{1500};

struct ServeCliOptions {
  std::string host = "127.0.0.1";
  int port = 8000;
};

// `dynlift serve`: prints the URL, serves until SIGINT or SIGTERM, exits 0. Both signals are
// blocked in every thread (before the first one starts) and taken here by sigwait(), so the
// shutdown runs as ordinary code, not in a signal handler.
int runServe(const CommonOptions& o, const ServeCliOptions& so) {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  designMode(o);
  loadScenarioFor(o);  // the command line's own messages for a bad --scenario or --set
  dynlift::ServeBase base;
  if (!o.scenario_path.empty()) {
    base.toml_text = dynlift::readTextFile(o.scenario_path, dynlift::kMaxScenarioBytes, "scenario file");
    base.origin = o.scenario_path;
  }
  base.overrides = o.overrides;
  base.mode = o.mode;
  const dynlift::ServeApi api(base);
  dynlift::ServeOptions options;
  options.host = so.host;
  options.port = so.port;
  dynlift::HttpServer server(api, options);
  const int port = server.bind();
  // Decided by the address bound: --host 127.1 is loopback, --host 0.0.0.0 is not.
  if (!server.boundToLoopback())
    std::cerr << "dynlift: warning: --host " << so.host
              << (so.host == server.boundAddress() ? "" : " (" + server.boundAddress() + ")")
              << " is not a loopback address: anyone who can reach it can use this server\n"
              << std::flush;
  const std::string& bound = server.boundAddress();
  const bool v6 = bound.find(':') != std::string::npos;
  std::cout << "http://" << (v6 ? "[" + bound + "]" : bound) << ":" << port << "/" << std::endl;
  checkStdout();  // the URL is all a user gets: a stdout that cannot take it ends the server (exit 3)
  std::mutex done_mutex;
  std::condition_variable done_cond;
  bool done = false;
  const pthread_t main_thread = pthread_self();
  std::thread serving([&] {
    server.run();
    {
      std::lock_guard<std::mutex> lock(done_mutex);
      done = true;
    }
    done_cond.notify_all();
    // If the listener ended by itself, this lets the main thread return. Sent to the main thread
    // alone: a signal to the process could reach a library's thread that does not block it.
    pthread_kill(main_thread, SIGTERM);
  });
  int signal = 0;
  sigwait(&signals, &signal);
  server.stop();  // requests being read end at once
  // A computation cannot be interrupted (a forward run may take up to its 10 s limit): past the
  // grace the process ends anyway, and its client sees the connection close.
  std::unique_lock<std::mutex> lock(done_mutex);
  if (!done_cond.wait_for(lock, kServeStopGrace, [&] { return done; })) {
    std::cout << std::flush;
    std::_Exit(0);
  }
  lock.unlock();
  serving.join();
  return 0;
}

struct RobustnessCliOptions {
  std::string out_dir = "out/robustness";
  std::string contact = "compliant";
  long long samples = 0;
  unsigned long long seed = 0;
  int jobs = 0;
  int boundary_steps = 5;
  bool resume = false;
};

// A Monte-Carlo study of model error (verify/studies/robustness.h): the checkpoint grows in
// --out as samples finish; robustness.csv and robustness_summary.json are written at the end.
int runRobustnessCommand(const CommonOptions& o, const RobustnessCliOptions& ro) {
  const dynlift::DesignMode mode = designMode(o);
  const dynlift::Scenario s = loadScenarioFor(o);
  const unsigned cores = std::thread::hardware_concurrency();
  const int max_threads = cores > 0 ? static_cast<int>(cores) : 1;
  if (ro.jobs < 0 || ro.jobs > max_threads)
    throw dynlift::InputError("--jobs = " + std::to_string(ro.jobs) + ": must be in [0, " + std::to_string(max_threads) +
                              "], the cores of this machine (0: every core)");
  if (ro.samples < 1 || static_cast<unsigned long long>(ro.samples) > dynlift::kMaxRobustnessSamples)
    throw dynlift::InputError("--samples = " + std::to_string(ro.samples) + ": must be in [1, " +
                              std::to_string(dynlift::kMaxRobustnessSamples) + "] (about 0.5 kB of memory per sample)");
  if (!s.has_articulated)
    throw dynlift::InputError("robustness: the scenario has no articulated robot: add the [legs], [torso] and [arms] sections (see data/hrp2_box.toml)");
  dynlift::ForwardOptions fo;
  fo.contact = ro.contact == "rigid" ? dynlift::ContactModel::rigid : dynlift::ContactModel::compliant;
  dynlift::RobustnessSpec spec;
  spec.samples = static_cast<std::uint64_t>(ro.samples);
  spec.seed = ro.seed;
  spec.boundary_steps = ro.boundary_steps;
  spec.measure_names = dynlift::forwardMeasureNames();
  spec.success_of = dynlift::successOf;  // what a resumed record's success flag is held to
  spec.out_dir = ro.out_dir;
  spec.resume = ro.resume;
  spec.writer = dynlift::isRootRank();
  spec.on_root = [](const std::function<void()>& f) { dynlift::checkOnRoot(f); };
  char opts[128];
  std::snprintf(opts, sizeof opts, "mode=%s\ncontact=%s\ndt=%.17g\nhold=%.17g\nrigid_step=%.17g\n", dynlift::toString(mode),
                dynlift::toString(fo.contact), fo.dt, fo.hold, fo.rigid_step);
  spec.binding_text = dynlift::formatScenarioToml(s, "") + opts;
  const bool tty = isatty(2);
  spec.progress = [tty](std::uint64_t done, std::uint64_t total) {
    if (!tty) return;
    // Lifts on other threads hold stderr silent (their integrator's diagnostics): past that.
    char line[96];
    std::snprintf(line, sizeof line, "\rdynlift robustness: %llu/%llu samples%s", static_cast<unsigned long long>(done),
                  static_cast<unsigned long long>(total), done == total ? "\n" : "");
    dynlift::writeStderr(line);
  };
  return withFlags({{"samples", "--samples"}, {"boundary steps", "--boundary-steps"}, {"checkpoint exists", "--resume"}}, [&] {
    dynlift::checkOnRoot([&] { dynlift::StagingFolder::checkTarget(ro.out_dir, dynlift::StagingFolder::Commit::merge); });
    const auto t0 = std::chrono::steady_clock::now();
    const dynlift::RobustnessStudy st =
        dynlift::runRobustness(s, spec, dynlift::forwardOutcome(s, mode, fo), dynlift::distributedRunner(ro.jobs));
    if (!spec.writer) return 0;  // an MPI rank other than 0: rank 0 writes everything
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json j = dynlift::robustnessSummary(st);
    const std::string summary = dynlift::checkedJson(j, "robustness_summary.json");
    dynlift::writeResultFiles(ro.out_dir, {{"robustness.csv", dynlift::formatRobustnessCsv(st)},
                                           {"robustness_summary.json", summary}});
    // The study is complete in its outputs: the checkpoint has served.
    std::remove((ro.out_dir + "/" + dynlift::kCheckpointName).c_str());
    if (o.json) {
      std::cout << summary;
    } else {
      const auto& sens = j["sensitivity"];
      std::printf("dynlift robustness: %llu samples (%llu resumed) in %.1f s: success %.4f, 95 %% CI [%.4f, %.4f]; most "
                  "sensitive: %s, %s\nwrote %s/robustness.csv, robustness_summary.json\n",
                  static_cast<unsigned long long>(st.samples.size()), static_cast<unsigned long long>(st.resumed), seconds,
                  j["success_probability"].get<double>(), j["ci95"][0].get<double>(), j["ci95"][1].get<double>(),
                  sens.empty() ? "-" : sens[0]["key"].get<std::string>().c_str(),
                  sens.size() < 2 ? "-" : sens[1]["key"].get<std::string>().c_str(), ro.out_dir.c_str());
    }
    return 0;
  });
}

// --help: printed on stdout, checked like any result.
int helpExit(CLI::App& app, const CLI::Error& e) {
  const int code = app.exit(e);
  try {
    checkStdout();
  } catch (const dynlift::ToolError& t) {
    std::cerr << dynlift::errorLine(t.what()) << std::flush;
    return dynlift::kExitToolOrSystem;
  }
  return code;
}

// The command line on this process; under MPI only rank 0 prints (help, errors, results).
int runCommand(int argc, char** argv) {
  const bool root = dynlift::isRootRank();
  CLI::App app{"dynlift: verification of Arisumi et al., Dynamic Lifting Motion of Humanoid Robots (ICRA 2007)"};
  app.require_subcommand(1);
  CommonOptions design_opts;
  CLI::App* design = app.add_subcommand("design", "the closed-form design, eqs. (1)-(14)");
  addCommonOptions(design, design_opts);
  CommonOptions verify_opts;
  CLI::App* verify = app.add_subcommand("verify", "the design measured: Simbody impact, CVODE pendulum");
  addCommonOptions(verify, verify_opts);
  CommonOptions sweep_opts;
  SweepOptions sw;
  CLI::App* sweep = app.add_subcommand("sweep", "design + verification over a grid, classified");
  addCommonOptions(sweep, sweep_opts);
  sweep->add_option("--x", sw.x, "KEY=FROM:TO:N (KEY dotted; [x, z] keys by component, e.g. object.grasp.x)")->required();
  sweep->add_option("--y", sw.y, "a second axis, KEY=FROM:TO:N");
  sweep->add_option("--out", sw.out_dir, "output folder (default out/sweep)")
      ->check(outFolder());
  addWholeOption(sweep, "--threads", sw.threads, "worker threads (default 0: every core)");
  sweep->add_option("--model", sw.model, "reduced (default: the pinned impact and pendulum of verify) or articulated (simulate's whole motion, ~1000x slower)")
      ->check(CLI::IsMember({"reduced", "articulated"}));
  bool keys_json = false;
  CLI::App* keys = app.add_subcommand("keys", "every scenario key with its unit, range, default and rule (for --set)");
  keys->add_flag("--json", keys_json, "print one JSON array instead of the table");
  CommonOptions simulate_opts;
  SimulateOptions sim;
  CLI::App* simulate = app.add_subcommand("simulate", "the whole lift on the articulated Simbody model");
  addCommonOptions(simulate, simulate_opts);
  simulate->add_option("--out", sim.out_dir, "output folder (default out/simulate)")
      ->check(outFolder());
  simulate->add_option("--dt", sim.dt, "sample spacing [s] (default 0.001)");
  simulate->add_flag("--static", sim.static_lift, "the static lift of Fig. 1(b) instead");
  simulate->add_flag("--forward", sim.forward, "the lift in forward dynamics (free foot and box on the floor)");
  simulate->add_option("--contact", sim.contact, "forward contact model: compliant (default) or rigid")
      ->check(CLI::IsMember({"compliant", "rigid"}));
  simulate->add_option("--compute-limit", sim.compute_limit,
                       "wall-clock seconds a forward run may take, then it fails (default 300; 0: none)");
  simulate->add_option("--max-steps", sim.max_steps,
                       "integrator steps a forward run may take, then it fails (default 200000; 0: none)");
  CommonOptions figures_opts;
  OutputOptions figures_out{"out/figures"};
  CLI::App* figures = app.add_subcommand("figures", "every figure as SVG and PNG with its CSV, drawn by gnuplot");
  addCommonOptions(figures, figures_opts);
  figures->add_option("--out", figures_out.out_dir, "output folder (default out/figures); its other files are kept")
      ->check(outFolder());
  addWholeOption(figures, "--jobs", figures_out.jobs, "gnuplot processes at a time (default: one per core)");
  CommonOptions report_opts;
  OutputOptions report_out{"out/report"};
  CLI::App* report = app.add_subcommand("report", "design, verify, simulate in every mode and the figures, as report.html");
  addCommonOptions(report, report_opts);
  report->add_option("--out", report_out.out_dir, "output folder (default out/report), replaced as a whole at the end")
      ->check(outFolder());
  addWholeOption(report, "--jobs", report_out.jobs, "gnuplot processes at a time (default: one per core)");
  long long report_robustness = 0;
  addWholeOption(report, "--robustness", report_robustness,
                     "include a robustness study of N samples (seed 1, the scenario's [uncertainty] table)");

  CommonOptions optimize_opts;
  optimize_opts.mode = "exact";
  OptimizeCliOptions opt;
  CLI::App* optimize = app.add_subcommand("optimize", "posture search: the impact posture with the largest worst-case margin (NLopt)");
  addCommonOptions(optimize, optimize_opts);
  optimize->add_option("--out", opt.out_dir, "write optimized.toml, optimize.json and the motions of both designs here")
      ->check(outFolder());
  addWholeOption(optimize, "--max-evals", opt.search.max_evaluations, "simulations the search may run (default 400)");
  addWholeOption(optimize, "--starts", opt.search.starts, "local searches from fixed start points (default 3)");
  optimize->add_flag("--independent-starts", opt.search.independent_starts,
                     "each start its own search with an equal budget, run in parallel (threads, MPI ranks)");
  addWholeOption(optimize, "--threads", opt.search.threads, "threads for --independent-starts (default 0: every core)");
  optimize->add_option("--search-dt", opt.search.search_dt, "sample spacing during the search [s] (default 0.005)");
  optimize->add_option("--dt", opt.search.final_dt, "sample spacing of the final scoring [s] (default 0.001)");
  optimize->add_option("--algorithm", opt.search.algorithm, "cobyla (default) | sbplx | bobyqa | neldermead | crs2 | direct | isres");
  double min_box_height = 0;
  CLI::Option* min_box_height_flag = optimize->add_option(
      "--min-box-height", min_box_height, "the box must end at least this high [m] (default: as high as the given design lifts it)");

  CommonOptions serve_opts;
  ServeCliOptions srv;
  CLI::App* serve = app.add_subcommand("serve", "a local web server: the interactive page and its JSON API (docs/serve.md)");
  serve->add_option("--scenario", serve_opts.scenario_path, "the base scenario TOML file (default: built-in HRP-2 box)")
      ->check(nonEmptyPath("file", "give a scenario file, or leave --scenario out for the built-in one"));
  serve->add_option("--set", serve_opts.overrides, "override one value of the base, KEY=VALUE, repeatable")
      ->take_all()
      ->allow_extra_args(false);
  serve->add_option("--mode", serve_opts.mode, "the base design mode: paper | printed | exact");
  serve->add_option("--host", srv.host, "address to bind (default 127.0.0.1; any other prints a warning)");
  addWholeOption(serve, "--port", srv.port, "TCP port (default 8000; 0: any free port, printed in the URL)");
  CommonOptions robustness_opts;
  RobustnessCliOptions rob;
  CLI::App* robustness =
      app.add_subcommand("robustness", "Monte-Carlo study of model error: the nominal robot lifting in perturbed worlds");
  addCommonOptions(robustness, robustness_opts);
  addWholeOption(robustness, "--samples", rob.samples, "number of samples N")->required();
  addWholeOption(robustness, "--seed", rob.seed, "seed S: sample i draws from the stream (S, i)")->required();
  robustness->add_option("--out", rob.out_dir, "output folder (default out/robustness); holds the checkpoint while it runs")
      ->check(outFolder());
  robustness->add_option("--contact", rob.contact, "forward contact model: compliant (default) or rigid")
      ->check(CLI::IsMember({"compliant", "rigid"}));
  robustness->add_flag("--resume", rob.resume, "continue the checkpoint in --out");
  addWholeOption(robustness, "--jobs", rob.jobs, "worker threads (default 0: every core)");
  addWholeOption(robustness, "--boundary-steps", rob.boundary_steps,
                         "halvings per one-at-a-time failure boundary, 2 per key (default 5; 0: none)");

  // The one place where exceptions end: each maps to its exit status and one stderr line
  // (verify/cli/exit_code.h); nothing reaches std::terminate.
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return root ? helpExit(app, e) : 0;
    } catch (const CLI::CallForAllHelp& e) {
      return root ? helpExit(app, e) : 0;
    } catch (const CLI::ParseError& e) {
      if (root) std::cerr << dynlift::errorLine(std::string(e.what()) + " (see dynlift --help)");
      return dynlift::kExitBadInput;
    }
    if (min_box_height_flag->count() > 0) opt.search.min_box_height = min_box_height;

    // Under mpirun, sweep, robustness and optimize --independent-starts share their work among the ranks; every
    // other command runs on rank 0 alone while the other ranks wait for its exit status.
    if (!sweep->parsed() && !robustness->parsed() && !(optimize->parsed() && opt.search.independent_starts)) {
      dynlift::runOnRootAlone();
      if (!root) return 0;
    }
    const int code = [&] {
      if (keys->parsed()) return runKeys(keys_json);
      if (design->parsed()) return runDesign(design_opts);
      if (verify->parsed()) return runVerify(verify_opts);
      if (simulate->parsed()) return runSimulate(simulate_opts, sim);
      if (sweep->parsed()) return runSweepCommand(sweep_opts, sw);
      if (figures->parsed()) return runFigures(figures_opts, figures_out);
      if (report->parsed()) {
        if (report_robustness < 0 || static_cast<unsigned long long>(report_robustness) > dynlift::kMaxRobustnessSamples)
          throw dynlift::InputError("--robustness = " + std::to_string(report_robustness) + ": must be in [0, " +
                                    std::to_string(dynlift::kMaxRobustnessSamples) + "] (0: no robustness study)");
        report_out.robustness_samples = static_cast<std::uint64_t>(report_robustness);
        return runReport(report_opts, report_out);
      }
      if (optimize->parsed()) return runOptimize(optimize_opts, opt);
      if (serve->parsed()) return runServe(serve_opts, srv);
      if (robustness->parsed()) return runRobustnessCommand(robustness_opts, rob);
      return dynlift::kExitBadInput;
    }();
    checkStdout();
    return code;
  } catch (...) {
    std::string line;
    const int code = dynlift::exitCodeFor(std::current_exception(), line);
    std::cout.flush();
    if (root) std::cerr << line << std::flush;
    return code;
  }
  return dynlift::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // A closed stdin, stdout or stderr gets a stand-in, so that no file this run opens becomes
  // fd 1 and takes the results. The stand-in of stdout is read-only: writing it fails, and
  // checkStdout() reports that, as for any stdout that cannot be written.
  for (int fd = 0; fd <= 2; ++fd)
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) ::open("/dev/null", fd == 2 ? O_WRONLY : O_RDONLY);
  // A file-size limit (RLIMIT_FSIZE) then fails the write with EFBIG, reported as exit 3 with
  // everything staged removed, instead of killing the process mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  // MPI is initialised only under an MPI launcher (mpirun, srun); a plain run never touches it.
  std::optional<dynlift::MpiSession> mpi;
  try {
    mpi.emplace(&argc, &argv);
  } catch (const std::exception& e) {
    std::cerr << dynlift::errorLine(std::string("MPI: ") + e.what()) << std::flush;
    return dynlift::kExitToolOrSystem;
  }
  // A work item that fails on any rank is classified there, as this process would classify it.
  dynlift::setFailureClassifier(dynlift::exitCodeFor);
  int code = runCommand(argc, argv);
  std::string line;
  code = mpi->finish(code, line);  // every rank ends with the same status
  std::cerr << line << std::flush;
  return code;
}
