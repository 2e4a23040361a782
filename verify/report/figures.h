#pragma once
/// @file
/// `dynlift figures`: the data behind every figure of the paper that the model can reproduce,
/// plus the figures the paper should have had, drawn by gnuplot.
///
/// The split is strict: this C++ side computes numbers and writes one CSV per figure; each
/// figure's look (axes, labels, colours) lives in its gnuplot script `paper-figures/<name>.gp`.
/// The scripts are compiled into the executable (so a built `dynlift` draws figures from any
/// working directory, moved or installed), and the environment variable `DYNLIFT_FIGURES_DIR`
/// names a folder whose scripts replace the compiled-in ones, for editing a figure without a
/// rebuild. The script is written beside its CSV, so `gnuplot NAME.gp` in the output folder
/// redraws a figure (it reads `NAME.csv` unless `datafile` is set).
///
/// Every figure carries a caption that says what in it is exact (follows from the paper's
/// equations and given values) and what depends on values the paper does not give
/// (conventions §8: I_rob, D, φ, |r_D0D|, t_f, μ_foot, the torso pitch, all limb masses).

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "model/static_balance.h"
#include "solver/forward/forward_simulation.h"
#include "solver/motion/whole_motion.h"
#include "verify/io/staging_folder.h"
#include "verify/io/tool_error.h"
#include "verify/studies/robustness.h"
#include "verify/studies/sweep.h"
#include "verify/verification.h"

namespace dynlift {

/// Everything the figures and the report are computed from, computed once.
struct Study {
  /// One design mode, measured. A mode whose design or motion is infeasible for this scenario
  /// keeps the InputError's message instead (e.g. `printed` when its |r_BF| ≤ 0).
  struct ModeRun {
    DesignMode mode;                           ///< the design mode
    std::optional<Verification> verification;  ///< empty when the design is infeasible
    std::string error;                         ///< why, when it is
    std::optional<WholeMotion> motion;         ///< simulateWholeMotion; empty when infeasible
    std::string motion_error;                  ///< why, when it is
    /// The reduced model's verdict (pinned impact, CVODE pendulum, (15)–(20) along the reduced
    /// preliminary motion): a one-point sweep at the scenario's own values.
    std::optional<SweepPoint> reduced;
  };
  /// One design mode in forward dynamics with one contact model (simulateForward).
  struct ForwardRun {
    DesignMode mode;                      ///< the design mode of the plan
    ContactModel contact;                 ///< the floor contact model
    std::optional<ForwardResult> result;  ///< empty when the mode has no plan or the run failed
    std::string error;                    ///< why, when it is
  };
  Scenario scenario;             ///< the scenario studied
  std::string scenario_name = "hrp2_box";  ///< its name in the verdict's sentence (scenarioName())
  DesignMode mode;               ///< the design that the paper's own figures show
  std::vector<ModeRun> modes;    ///< paper, printed, exact, in that order
  StaticReachableAreas ssra;    ///< the static reachable areas (Figs. 4 and 5)
  std::optional<StaticLift> static_lift;  ///< simulateStaticLift in `mode`
  std::vector<ForwardRun> forward;  ///< every mode with every contact model of forwardContactModels()
  double dt = 1e-3;              ///< sample spacing of the motions [s]

  /// @param m a design mode. @return its run.
  const ModeRun& run(DesignMode m) const;
  /// @param m a design mode. @param c a contact model of forwardContactModels().
  /// @return its forward run.
  const ForwardRun& forwardRun(DesignMode m, ContactModel c) const;
  /// @return the verification of `mode` (never empty: runStudy() throws first).
  const Verification& verification() const { return *run(mode).verification; }
  /// @return the motion of `mode` (never empty: runStudy() throws first).
  const WholeMotion& motion() const { return *run(mode).motion; }
};

/// @return the contact models the study runs the forward lift with.
const std::vector<ContactModel>& forwardContactModels();

/// How much of the study to run.
enum class StudyScope {
  whole,  ///< everything the report and the figures need
  /// design + verify, the reduced verdicts and simulate in every mode: what the report's
  /// walk-through, checks and verdict box need (no forward runs, no static reachable areas, no
  /// static attempt), ~0.1 s instead of ~3 s
  text
};

/// Runs design + verify, simulate and the forward lift in every mode, and the static attempt.
/// @param scenario a validated scenario with the articulated sections.
/// @param mode the design the paper's own figures show.
/// @param progress called with a stage name after each stage (may be empty).
/// @param scope StudyScope::text leaves out the forward runs and the static parts.
/// @return the study.
/// @throws InputError when `mode` itself is infeasible (design or motion), or the scenario
///         has no articulated robot: the figures need both.
Study runStudy(const Scenario& scenario, DesignMode mode,
               const std::function<void(const std::string&)>& progress = {},
               StudyScope scope = StudyScope::whole);

/// One figure: its CSV and what the report says about it.
struct FigureData {
  std::string name;     ///< file stem, and the script paper-figures/NAME.gp
  std::string title;    ///< one line, e.g. "Fig. 13: the cam curve"
  std::string caption;  ///< what it shows, what is exact, what rests on assumed values
  std::string csv;      ///< header line + rows; "nan" where a value does not apply
  bool from_paper;      ///< a figure of the paper (true) or one beyond it
};

/// What a figure is computed from.
enum class FigureSource {
  study,  ///< a Study (and the feasibility map's sweep): `dynlift figures` and `dynlift report`
  sweep,  ///< a sweep alone: `dynlift sweep`
  robustness,  ///< a robustness study: `dynlift report --robustness N`
};

/// The inputs a figure's builder reads; a builder throws std::logic_error when its input is
/// missing.
struct FigureInputs {
  const Study* study = nullptr;        ///< the study (FigureSource::study)
  const SweepResult* sweep = nullptr;  ///< the sweep: `dynlift sweep`'s, or the feasibility map's
  const RobustnessStudy* robustness = nullptr;  ///< the robustness study (FigureSource::robustness)
};

/// What a builder computes: the CSV and the caption.
struct FigureBody {
  std::string csv;      ///< header line (FigureEntry::columns) + rows
  std::string caption;  ///< what it shows, what is exact, what rests on assumed values
};

/// One figure of dynlift, the one place that defines it. Adding a figure means adding an entry
/// to figureRegistry() and its script paper-figures/NAME.gp (a test holds the two lists equal).
struct FigureEntry {
  std::string name;                  ///< file stem, and the script paper-figures/NAME.gp
  std::string title;                 ///< one line, e.g. "Fig. 13: the cam curve"
  std::vector<std::string> columns;  ///< the CSV's columns, in order
  FigureSource source;               ///< what it is computed from
  bool from_paper;                   ///< a figure of the paper (true) or one beyond it
  /// Computes the CSV and the caption.
  FigureBody (*build)(const FigureEntry& self, const FigureInputs& in);
};

/// @return every figure, in report order.
const std::vector<FigureEntry>& figureRegistry();

/// @param name a figure name. @return its entry. @throws std::logic_error for an unknown name.
const FigureEntry& figureEntry(const std::string& name);

/// @param entry a figure. @param in its inputs. @return its data.
FigureData calcFigure(const FigureEntry& entry, const FigureInputs& in);

/// @param source which figures. @param in their inputs.
/// @return the data of every registry entry of that source, in registry order.
/// @throws InputError when the study's initial posture is out of reach.
std::vector<FigureData> calcFigures(FigureSource source, const FigureInputs& in);

/// The gnuplot script of a figure: from `$DYNLIFT_FIGURES_DIR/NAME.gp` when that variable is
/// set, else the copy compiled in from paper-figures/.
/// @param name a figure name.
/// @return the script's text.
/// @throws ToolError when the variable is set and the file cannot be read.
std::string figureScript(const std::string& name);

/// Writes NAME.csv and NAME.gp of every figure into `subfolder` of a staging folder ("" for
/// its top) and runs gnuplot there, `jobs` processes at a time, to make NAME.svg and NAME.png.
/// @param figures the figures.
/// @param stage the staging folder of the run.
/// @param subfolder the folder inside it ("" for its top).
/// @param jobs gnuplot processes at a time, ≥ 1.
/// @throws ToolError when gnuplot is missing or fails (its message, one line), or a file
///         cannot be written.
/// @return gnuplot's warnings, one line each (empty when it gave none).
std::vector<std::string> drawFigures(const std::vector<FigureData>& figures, StagingFolder& stage,
                                     const std::string& subfolder, int jobs);

}  // namespace dynlift
