#include "verify/report/sweep_figures.h"

#include <string>

#include "verify/io/staging_folder.h"

namespace dynlift {

FigureData makeSweepFigure(const SweepResult& r) {
  const bool grid = r.y && r.y->n > 1 && r.x.n > 1;
  return calcFigure(figureEntry(grid ? "sweep_heatmap" : "sweep_line"), {nullptr, &r});
}

void writeSweepOutputs(const SweepResult& r, const std::string& summary_json, const std::string& out_dir) {
  StagingFolder stage(out_dir, StagingFolder::Commit::merge);
  stage.writeFile("sweep.csv", formatSweepCsv(r));
  stage.writeFile("sweep_summary.json", summary_json);
  drawFigures({makeSweepFigure(r)}, stage, "", 1);
  stage.commit();
}

}  // namespace dynlift
