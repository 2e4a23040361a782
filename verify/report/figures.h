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
#include "solver/motion/whole_motion.h"
#include "verify/io/staging_folder.h"
#include "verify/io/tool_error.h"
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
  };
  Scenario scenario;             ///< the scenario studied
  DesignMode mode;               ///< the design that the paper's own figures show
  std::vector<ModeRun> modes;    ///< paper, printed, exact, in that order
  std::optional<StaticLift> static_lift;  ///< simulateStaticLift in `mode`
  double dt = 1e-3;              ///< sample spacing of the motions [s]

  /// @param m a design mode. @return its run.
  const ModeRun& run(DesignMode m) const;
  /// @return the verification of `mode` (never empty: runStudy() throws first).
  const Verification& verification() const { return *run(mode).verification; }
  /// @return the motion of `mode` (never empty: runStudy() throws first).
  const WholeMotion& motion() const { return *run(mode).motion; }
};

/// Runs design + verify and simulate in every mode, and the static attempt.
/// @param scenario a validated scenario with the articulated sections.
/// @param mode the design the paper's own figures show.
/// @param progress called with a stage name after each stage (may be empty).
/// @return the study.
/// @throws InputError when `mode` itself is infeasible (design or motion), or the scenario
///         has no articulated robot: the figures need both.
Study runStudy(const Scenario& scenario, DesignMode mode,
               const std::function<void(const std::string&)>& progress = {});

/// One figure: its CSV and what the report says about it.
struct FigureData {
  std::string name;     ///< file stem, and the script paper-figures/NAME.gp
  std::string title;    ///< one line, e.g. "Fig. 13: the cam curve"
  std::string caption;  ///< what it shows, what is exact, what rests on assumed values
  std::string csv;      ///< header line + rows; "nan" where a value does not apply
  bool from_paper;      ///< a figure of the paper (true) or one beyond it
};

/// @return the figure names, in report order.
const std::vector<std::string>& figureNames();

/// @param name a figure name.
/// @return its CSV columns, in order (the first line of FigureData::csv).
const std::vector<std::string>& figureColumns(const std::string& name);

/// Computes every figure's data from a study.
/// @param study the study.
/// @return one FigureData per figure, in report order.
std::vector<FigureData> calcFigureData(const Study& study);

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
