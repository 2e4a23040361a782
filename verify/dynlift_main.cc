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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dynlift: verification of Arisumi et al., Dynamic Lifting Motion of Humanoid Robots (ICRA 2007)"};
  app.require_subcommand(1);
  CommonOptions design_opts;
  CLI::App* design = app.add_subcommand("design", "the closed-form design, eqs. (1)-(14)");
  addCommonOptions(design, design_opts);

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
  } catch (const dynlift::InputError& e) {
    std::cerr << "dynlift: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
