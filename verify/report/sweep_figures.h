#pragma once
/// @file
/// The figures of a sweep: its heat map or line plot, the files `dynlift sweep` writes, and the
/// report's feasibility map.

#include <string>

#include "model/scenario.h"
#include "verify/report/figures.h"
#include "verify/studies/sweep.h"

namespace dynlift {


/// @param r a sweep. @return its heat map (paper-figures/sweep_heatmap.gp).
FigureData makeSweepHeatmapFigure(const SweepResult& r);

/// The line plot of a sweep along one axis (paper-figures/sweep_line.gp): each point's class
/// and its smallest margin of (15)-(20).
/// @param r a sweep; when `x` has one value and `y` several, the line runs along `y`.
/// @return the figure "sweep_line", its data being sweep.csv.
FigureData makeSweepLineFigure(const SweepResult& r);

/// The sweep's figure: the heat map for a grid, the line plot when only one axis has more than
/// one value (a one-pixel image has no range to draw).
/// @param r a sweep.
/// @return makeSweepHeatmapFigure(r) when both axes have more than one value, else
///         makeSweepLineFigure(r).
FigureData makeSweepFigure(const SweepResult& r);

/// `dynlift sweep --out DIR`: sweep.csv, sweep_summary.json and the figure's CSV, script, SVG
/// and PNG, moved into DIR all together or not at all (other files in DIR are kept).
/// @param r the sweep to write.
/// @param summary_json the text of sweep_summary.json, already formatted by the caller.
/// @param out_dir DIR, created with its missing parents when absent.
/// @throws InputError when DIR is not a folder, ToolError (gnuplot, the file system).
void writeSweepOutputs(const SweepResult& r, const std::string& summary_json, const std::string& out_dir);

/// @param r the feasibility map's sweep.
/// @param base its scenario (the paper's own box is marked).
/// @return the figure.
FigureData makeFeasibilityMapFigure(const SweepResult& r, const Scenario& base);

}  // namespace dynlift
