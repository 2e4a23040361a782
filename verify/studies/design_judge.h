#pragma once
/// @file
/// The verdict of a design: forward dynamics judges, with both contact models, the one model in
/// which nothing is prescribed; the closed form and the articulated inverse dynamics explain.
/// Every output that states whether a design lifts (`simulate`, `simulate --forward`, the
/// report and the page) states calcDesignVerdict()'s class and sentence.

#include <optional>
#include <string>

#include "model/lift_verdict.h"
#include "solver/forward/forward_simulation.h"
#include "solver/motion/whole_motion.h"
#include "verify/studies/sweep.h"

namespace dynlift {

/// What judgeDesign() ran, and its verdict.
struct DesignJudgement {
  DesignMode mode = DesignMode::paper;    ///< the design mode
  std::optional<SweepPoint> reduced;      ///< the closed-form model (a one-point sweep)
  std::optional<WholeMotion> plan;        ///< the articulated model: `simulate`'s plan
  std::string plan_error;                 ///< why there is no plan
  std::optional<ForwardResult> compliant;  ///< forward dynamics, compliant contact
  std::string compliant_error;            ///< why that run failed
  std::optional<ForwardResult> rigid;     ///< forward dynamics, rigid contact
  std::string rigid_error;                ///< why that run failed
  DesignVerdict verdict;                  ///< the design's verdict
};

/// @param mode a design mode.
/// @param scenario_name the scenario's name, e.g. "hrp2_box" ("" for none).
/// @return the sentence's subject, e.g. "Paper design on hrp2_box".
std::string designLabel(DesignMode mode, const std::string& scenario_name);

/// The name of a scenario for designLabel(): its file's stem, "hrp2_box" for the built-in default.
/// @param path the scenario file ("" for the built-in default).
/// @return the name.
std::string scenarioName(const std::string& path);

/// The verdict of a design from runs already made (the report's study has them).
/// @param label designLabel().
/// @param reduced the closed-form model's point (null: not run).
/// @param plan the articulated model's motion (null: not run).
/// @param compliant the compliant forward run (null: it failed, `compliant_error` says why).
/// @param compliant_error why it failed.
/// @param rigid the rigid forward run (null: it failed, `rigid_error` says why).
/// @param rigid_error why it failed.
/// @return the verdict: forward's two runs merged (calcDesignVerdict(label, judges, ...)).
DesignVerdict calcDesignVerdict(const std::string& label, const SweepPoint* reduced, const WholeMotion* plan,
                                const ForwardResult* compliant, const std::string& compliant_error,
                                const ForwardResult* rigid, const std::string& rigid_error);

/// Runs every model of a design and judges it.
/// @param s the scenario; it must have the articulated robot.
/// @param mode the design mode.
/// @param options the forward runs' options (`contact` is ignored: both models run).
/// @param scenario_name for the label (scenarioName()).
/// @param done a forward run already made of `s` and `mode` with `options` (null: none); its
///        contact model is not run again.
/// @return the runs and the verdict. A model that fails is recorded, never thrown.
/// @throws InputError when the scenario has no articulated robot.
DesignJudgement judgeDesign(const Scenario& s, DesignMode mode, const ForwardOptions& options,
                            const std::string& scenario_name, const ForwardResult* done = nullptr);

}  // namespace dynlift
