#include "verify/report/sweep_figures.h"

#include <cstdio>
#include <string>
#include <utility>

#include "verify/io/staging_folder.h"

namespace dynlift {

FigureData makeSweepHeatmapFigure(const SweepResult& r) {
  std::string caption = "Each point of the grid runs the closed-form design, Simbody's pinned impact, the CVODE pendulum and (15)-(20) "
                        "along the reduced model's preliminary motion (mode " + std::string(toString(r.mode)) +
                        "). Green: a static lift is impossible and the dynamic lift succeeds; blue: a static lift is possible; "
                        "grey: neither (sweep.csv says why).";
  return {"sweep_heatmap", "dynlift sweep: " + r.x.key + (r.y ? " x " + r.y->key : ""), caption, formatSweepCsv(r), false};
}

FigureData makeSweepLineFigure(const SweepResult& r) {
  std::string caption = "Each point along " + r.x.key + " runs the closed-form design, Simbody's pinned impact, the CVODE "
                        "pendulum and (15)-(20) along the reduced model's preliminary motion (mode " +
                        std::string(toString(r.mode)) +
                        "). The steps give each point's class (sweep.csv says why a point is infeasible); the line is "
                        "the smallest normalised margin of (15)-(20) before the impact, where the design exists.";
  // A grid one value wide in x is a line along y: that axis goes first, where the script reads it.
  if (r.x.n == 1 && r.y && r.y->n > 1) {
    SweepResult along_y = r;
    std::swap(along_y.x, *along_y.y);
    for (SweepPoint& p : along_y.points) std::swap(p.x, p.y);
    return makeSweepLineFigure(along_y);
  }
  return {"sweep_line", "dynlift sweep: " + r.x.key, caption, formatSweepCsv(r), false};
}

FigureData makeSweepFigure(const SweepResult& r) {
  return r.y && r.y->n > 1 && r.x.n > 1 ? makeSweepHeatmapFigure(r) : makeSweepLineFigure(r);
}

void writeSweepOutputs(const SweepResult& r, const std::string& summary_json, const std::string& out_dir) {
  StagingFolder stage(out_dir, StagingFolder::Commit::merge);
  stage.writeFile("sweep.csv", formatSweepCsv(r));
  stage.writeFile("sweep_summary.json", summary_json);
  drawFigures({makeSweepFigure(r)}, stage, "", 1);
  stage.commit();
}

FigureData makeFeasibilityMapFigure(const SweepResult& r, const Scenario& base) {
  // Three gnuplot data blocks (two blank lines apart): the grid, the largest-mass line, the
  // paper's box. The image needs a block that is exactly the grid.
  std::string csv = "# x_c,m_obj,class\n";
  char buf[96];
  for (const SweepPoint& p : r.points) {
    std::snprintf(buf, sizeof buf, "%.6g,%.6g,%s\n", p.x, p.y, toString(p.cls));
    csv += buf;
  }
  csv += "\n\n";
  for (const auto& [xv, yv] : largestDynamicY(r)) {
    std::snprintf(buf, sizeof buf, "%.6g,%.6g,largest\n", xv, yv);
    csv += buf;
  }
  csv += "\n\n";
  std::snprintf(buf, sizeof buf, "%.6g,%.6g,paper\n", base.object.grasp.x(), base.object.mass);
  csv += buf;
  const std::string caption =
      "Object mass against object distance (grasp x), exact design, every other value from the scenario. Green: the "
      "paper's central claim, mapped: from the posture the lift starts in, the common CoM is ahead of the toe so a "
      "continuous-force lift tips the robot (Fig. 1(b)), yet the dynamic lift "
      "succeeds (design feasible, impact identities, no hop, (15)-(20) and the ZMP inside the support before the "
      "impact, the pendulum ends over the foot). The black line is the largest mass the dynamic lift handles at each "
      "distance. sweep.csv also says, per point, whether some other posture (foot fixed, no joint limits; "
      "model/static_balance.h) could hold the box statically: with HRP-2's lengths a deep crouch often could. "
      "Exact: the classification of each point by the reduced model. Assumed: I_rob, D, the torso pitch, "
      "|r_D0D|, mu_foot and the limb geometry (conventions §8).";
  return {"feasibility_map", "Feasibility map: object mass against distance", caption, csv, false};
}

}  // namespace dynlift
