#include "verify/studies/design_judge.h"

#include <exception>
#include <filesystem>

namespace dynlift {

std::string designLabel(DesignMode mode, const std::string& scenario_name) {
  std::string m = toString(mode);
  if (!m.empty()) m[0] = static_cast<char>(m[0] - 'a' + 'A');
  return m + " design" + (scenario_name.empty() ? std::string() : " on " + scenario_name);
}

std::string scenarioName(const std::string& path) {
  // The built-in default is data/hrp2_box.toml; front ends call it "built-in default ...".
  if (path.empty() || path.rfind("built-in", 0) == 0) return "hrp2_box";
  return std::filesystem::path(path).stem().string();
}

DesignVerdict calcDesignVerdict(const std::string& label, const SweepPoint* reduced, const WholeMotion* plan,
                                const ForwardResult* compliant, const std::string& compliant_error,
                                const ForwardResult* rigid, const std::string& rigid_error) {
  const auto judge = [](const ForwardResult* r, const std::string& error) {
    if (r != nullptr) return r->verdict;
    LiftEvidence e;
    e.ran = false;
    e.failure = error.empty() ? std::string("not run") : error;
    return calcLiftVerdict(e);
  };
  const double pull = reduced != nullptr && reduced->verdict == LiftVerdictClass::hops && reduced->foot_impulse_z < 0
                          ? -reduced->foot_impulse_z
                          : 0;
  const LiftVerdict articulated = plan != nullptr ? calcLiftVerdict(*plan) : LiftVerdict{};
  return calcDesignVerdict(label, {"forward (compliant)", "forward (rigid)"},
                           {judge(compliant, compliant_error), judge(rigid, rigid_error)},
                           calcVerdictWhy(pull, plan != nullptr ? &articulated : nullptr));
}

DesignJudgement judgeDesign(const Scenario& s, DesignMode mode, const ForwardOptions& options,
                            const std::string& scenario_name, const ForwardResult* done) {
  if (!s.has_articulated)
    throw InputError("simulate: the scenario has no articulated robot: add the [legs], [torso] and [arms] sections (see data/hrp2_box.toml)");
  DesignJudgement j;
  j.mode = mode;
  try {
    const double m = s.object.mass;
    j.reduced = runSweep(s, mode, {"object.mass", m, m, 1}, std::nullopt, 1).points.front();
  } catch (const std::exception&) {
    j.reduced.reset();  // no reduced design: the why has nothing from it
  }
  try {
    j.plan = simulateWholeMotion(s, mode, options.dt);
  } catch (const std::exception& e) {
    j.plan_error = e.what();
  }
  for (ContactModel c : {ContactModel::compliant, ContactModel::rigid}) {
    ForwardOptions o = options;
    o.contact = c;
    std::optional<ForwardResult>& run = c == ContactModel::rigid ? j.rigid : j.compliant;
    std::string& error = c == ContactModel::rigid ? j.rigid_error : j.compliant_error;
    if (done != nullptr && done->contact == c) {
      run = *done;
      continue;
    }
    try {
      run = simulateForward(s, mode, o);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  j.verdict = calcDesignVerdict(designLabel(mode, scenario_name), j.reduced ? &*j.reduced : nullptr,
                                j.plan ? &*j.plan : nullptr, j.compliant ? &*j.compliant : nullptr, j.compliant_error,
                                j.rigid ? &*j.rigid : nullptr, j.rigid_error);
  return j;
}

}  // namespace dynlift
