// The `dynlift` command line (spec/cli.md). Exit status: 0 success, 1 a verification identity
// failed (`verify`), 2 bad input, with one line on stderr naming the key, value and rule.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "verify/design_report.h"
#include "verify/simulate_report.h"
#include "verify/verify_report.h"

namespace {

struct CommonOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;
  std::string mode = "paper";
  bool json = false;
};

void addCommonOptions(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("--scenario", o.scenario_path, "scenario TOML file (default: built-in HRP-2 box)");
  cmd->add_option("--set", o.overrides, "override one value, KEY=VALUE (dotted key), repeatable")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--mode", o.mode, "paper | printed | exact");
  cmd->add_flag("--json", o.json, "print one JSON object instead of the table");
}

int runDesign(const CommonOptions& o) {
  const dynlift::DesignMode mode = dynlift::parseDesignMode(o.mode);
  const dynlift::Scenario s = dynlift::loadScenario(o.scenario_path, o.overrides);
  const dynlift::Design d = dynlift::calcDesign(s, mode);
  if (o.json)
    std::cout << dynlift::toJson(d).dump(2) << "\n";
  else
    std::cout << dynlift::formatDesignTable(d);
  return 0;
}

// `--test-perturb ID=REL` (hidden, for tests): shifts one simulated value so that the exit-1
// path of a failing identity can be exercised.
dynlift::CheckPerturbations parsePerturbations(const std::vector<std::string>& specs) {
  dynlift::CheckPerturbations out;
  for (const std::string& spec : specs) {
    const std::size_t eq = spec.find('=');
    try {
      if (eq == std::string::npos) throw std::invalid_argument("no =");
      out[spec.substr(0, eq)] = std::stod(spec.substr(eq + 1));
    } catch (const std::exception&) {
      throw dynlift::InputError("--test-perturb '" + spec + "': malformed, expected ID=REL");
    }
  }
  return out;
}

int runVerify(const CommonOptions& o, const std::vector<std::string>& perturb) {
  const dynlift::DesignMode mode = dynlift::parseDesignMode(o.mode);
  const dynlift::CheckPerturbations perturbations = parsePerturbations(perturb);
  const dynlift::Scenario s = dynlift::loadScenario(o.scenario_path, o.overrides);
  const dynlift::Verification v = dynlift::calcVerification(s, mode, perturbations);
  if (o.json)
    std::cout << dynlift::toJson(v).dump(2) << "\n";
  else
    std::cout << dynlift::formatVerifyTable(v);
  return v.allIdentitiesHold() ? 0 : 1;
}

struct SimulateOptions {
  std::string out_dir = "out/simulate";
  double dt = 1e-3;
  bool static_lift = false;
};

int runSimulate(const CommonOptions& o, const SimulateOptions& so) {
  const dynlift::DesignMode mode = dynlift::parseDesignMode(o.mode);
  const dynlift::Scenario s = dynlift::loadScenario(o.scenario_path, o.overrides);
  if (!(so.dt > 0) || so.dt > 0.1)
    throw dynlift::InputError("--dt = " + std::to_string(so.dt) + ": must be in (0, 0.1] s");
  // Everything is computed before anything is written: a rejected input leaves no file.
  if (so.static_lift) {
    const dynlift::StaticLift st = dynlift::simulateStaticLift(s, mode, so.dt);
    const nlohmann::json summary = dynlift::summarize(st, s);
    const std::string csv = dynlift::formatMotionCsv(st.samples);
    dynlift::writeFileAtomically(so.out_dir, "static_lift.csv", csv);
    dynlift::writeFileAtomically(so.out_dir, "static_summary.json", summary.dump(2) + "\n");
    if (o.json)
      std::cout << summary.dump(2) << "\n";
    else
      std::cout << "dynlift simulate --static: the foot's CoP "
                << (st.zmp_left_foot ? "leaves the foot over the toe at t = " + std::to_string(st.leave_time) +
                                           " s, when the hand force is " + std::to_string(st.leave_hand_force) +
                                           " N (box weight " + std::to_string(s.object.mass * s.world.gravity) +
                                           " N): a static lift is impossible"
                                     : "stays in the foot: a static lift is possible")
                << " (whole-system ZMP with the box lifted: " << st.zmp_final << " m, toe at " << s.robot.toe
                << " m)\nwrote " << so.out_dir << "/static_lift.csv, static_summary.json\n";
    return 0;
  }
  const dynlift::WholeMotion w = dynlift::simulateWholeMotion(s, mode, so.dt);
  const nlohmann::json summary = dynlift::summarize(w);
  const std::string csv = dynlift::formatMotionCsv(w.samples);
  dynlift::writeFileAtomically(so.out_dir, "motion.csv", csv);
  dynlift::writeFileAtomically(so.out_dir, "summary.json", summary.dump(2) + "\n");
  if (o.json)
    std::cout << summary.dump(2) << "\n";
  else
    std::cout << dynlift::formatSimulateSummary(w, s) << "wrote " << so.out_dir << "/motion.csv, summary.json\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dynlift: verification of Arisumi et al., Dynamic Lifting Motion of Humanoid Robots (ICRA 2007)"};
  app.require_subcommand(1);
  CommonOptions design_opts;
  CLI::App* design = app.add_subcommand("design", "the closed-form design, eqs. (1)-(14)");
  addCommonOptions(design, design_opts);
  CommonOptions verify_opts;
  std::vector<std::string> perturb;
  CLI::App* verify = app.add_subcommand("verify", "the design measured: Simbody impact, CVODE pendulum");
  addCommonOptions(verify, verify_opts);
  verify->add_option("--test-perturb", perturb)->group("");  // hidden: tests only
  CommonOptions simulate_opts;
  SimulateOptions sim;
  CLI::App* simulate = app.add_subcommand("simulate", "the whole lift on the articulated Simbody model");
  addCommonOptions(simulate, simulate_opts);
  simulate->add_option("--out", sim.out_dir, "output folder (default out/simulate)");
  simulate->add_option("--dt", sim.dt, "sample spacing [s] (default 0.001)");
  simulate->add_flag("--static", sim.static_lift, "the static lift of Fig. 1(b) instead");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dynlift: error: " << e.what() << " (see dynlift --help)\n";
    return 2;
  }

  try {
    if (design->parsed()) return runDesign(design_opts);
    if (verify->parsed()) return runVerify(verify_opts, perturb);
    if (simulate->parsed()) return runSimulate(simulate_opts, sim);
  } catch (const dynlift::InputError& e) {
    std::cerr << "dynlift: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
