// `dynlift figures`: every file is there and valid (SVG parsed by expat, PNG decoded by
// libpng), every CSV has its columns, and the data is the program's own numbers.
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/cam_curve.h"
#include "model/constraints.h"
#include "model/support_sharing.h"
#include "tests/image_checks.h"
#include "tests/run_command.h"
#include "verify/report/figures.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::runDynlift;
using testing::tempDir;


struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double num(std::size_t row, const std::string& name) const { return std::stod(rows[row][col(name)]); }
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// A header may be a gnuplot comment ("# a,b,c"), where the data holds several blocks.
Table readCsv(const std::string& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) t.columns = splitCsv(line.rfind("# ", 0) == 0 ? line.substr(2) : line);
  while (std::getline(in, line)) t.rows.push_back(splitCsv(line));
  return t;
}

// The fewest rows a figure's CSV can plausibly have (every series present), and the most.
const std::map<std::string, std::pair<int, int>> kRows = {
    {"fig04_ssra_free", {100, 20000}},     {"fig05_ssra_loaded", {60, 20000}},
    {"fig10_lifting_height", {150, 400}},  {"fig11_impact_geometry", {15, 40}},
    {"fig12_torso_path", {70, 120}},       {"fig13_cam_curve", {401, 401}},
    {"fig14_hand_force", {400, 2000}},     {"fig15_zmp", {1000, 5000}},
    {"fig16_snapshots", {70, 200}},        {"copn_vs_lift_angle", {80, 100}},
    {"pendulum_phase", {600, 3000}},       {"finish_time", {300, 320}},
    {"static_vs_dynamic_zmp", {2000, 6000}}, {"feasibility_map", {1000, 2000}},
    {"feasibility_map_articulated", {81, 81}},
    {"forward_zmp", {4000, 8000}},         {"forward_foot_contact", {2000, 3000}},
    {"forward_box", {2000, 3000}},         {"forward_snapshots", {100, 120}}};

// The figures of `dynlift figures` and `dynlift report`, in registry order.
std::vector<std::string> studyFigureNames() {
  std::vector<std::string> names;
  for (const FigureEntry& e : figureRegistry())
    if (e.source == FigureSource::study) names.push_back(e.name);
  return names;
}

class FiguresCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(tempDir("figures") + "/out");
    // On a terminal, so that any gnuplot warning (a progress-stream line) is shown.
    result_ = new testing::CommandResult(testing::runDynliftOnTty("figures --out " + *dir_));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(fs::path(*dir_).parent_path(), ec);
    delete dir_;
    delete result_;
  }
  static std::string* dir_;
  static testing::CommandResult* result_;
  // The checks, each on the one run of the command (ctest runs every test case in its own
  // process, which would repeat the run per TEST_F).
  void WritesEveryFileValid();
  void CamCurveAtTheImpact();
  void CopnCrossesZeroAtTheExactDesignsAngle();
};
std::string* FiguresCommand::dir_ = nullptr;
testing::CommandResult* FiguresCommand::result_ = nullptr;

void FiguresCommand::WritesEveryFileValid() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  EXPECT_EQ(result_->err.find("warning"), std::string::npos) << "gnuplot warned:\n" << result_->err;
  // Progress (on the terminal's stderr) ends with "done:"; stdout carries the result only.
  EXPECT_NE(result_->err.find("done:"), std::string::npos) << result_->err;
  EXPECT_EQ(result_->out.rfind("dynlift figures: wrote ", 0), 0u) << result_->out;
  ASSERT_EQ(studyFigureNames().size(), kRows.size());
  for (const std::string& name : studyFigureNames()) {
    SCOPED_TRACE(name);
    const std::string base = *dir_ + "/" + name;
    for (const char* ext : {".csv", ".gp", ".svg", ".png"})
      EXPECT_TRUE(fs::is_regular_file(base + ext)) << base + ext << " is missing";

    const std::string svg = readFile(base + ".svg");
    const testing::XmlCheck x = testing::parseXml(svg);
    EXPECT_TRUE(x.well_formed) << x.error;
    EXPECT_EQ(x.root, "svg");
    for (const std::string& h : x.hrefs)  // gnuplot's point symbols and inline images only
      EXPECT_TRUE(h.rfind("#", 0) == 0 || h.rfind("data:", 0) == 0) << "external reference " << h;
    EXPECT_GT(svg.size(), 5000u);

    const testing::Image png = testing::decodePng(base + ".png");
    ASSERT_TRUE(png.ok) << png.error;
    EXPECT_GE(png.width, 600);
    EXPECT_GE(png.height, 400);
    EXPECT_GT(png.distinctColours(), 8) << "the PNG is (nearly) uniform";
    EXPECT_GT(png.colouredFraction(), 0.0003) << "nothing coloured is drawn";

    const Table t = readCsv(base + ".csv");
    EXPECT_EQ(t.columns, figureEntry(name).columns);
    const auto [lo, hi] = kRows.at(name);
    EXPECT_GE(static_cast<int>(t.rows.size()), lo);
    EXPECT_LE(static_cast<int>(t.rows.size()), hi);
    for (const auto& r : t.rows) {  // the feasibility map's blocks are two blank lines apart
      if (name == "feasibility_map" && r.empty()) continue;
      ASSERT_EQ(r.size(), t.columns.size());
    }
  }
}

void FiguresCommand::CamCurveAtTheImpact() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const Table t = readCsv(*dir_ + "/fig13_cam_curve.csv");
  bool found = false;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.num(i, "T") != 0.5) continue;
    found = true;
    EXPECT_NEAR(t.num(i, "S_c"), 0.5, 1e-9);
    EXPECT_NEAR(t.num(i, "V_c"), camVm(), 1e-9);
    EXPECT_NEAR(t.num(i, "V_c"), 8 * M_PI / (5 * M_PI + 4), 1e-9);
    EXPECT_NEAR(t.num(i, "A_c"), 0.0, 1e-9);
  }
  EXPECT_TRUE(found) << "no row at T = 1/2";
  EXPECT_NEAR(t.num(0, "S_c"), 0.0, 1e-12);
  EXPECT_NEAR(t.num(t.rows.size() - 1, "S_c"), 1.0, 1e-12);
}

// The foot velocity across l1 changes sign, and foot velocity and impulse vanish, at the φ*
// of `dynlift design --mode exact`: the CoPn is at B only there.
void FiguresCommand::CopnCrossesZeroAtTheExactDesignsAngle() {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const testing::CommandResult design = runDynlift("design --mode exact --json");
  ASSERT_EQ(design.exit_code, 0) << design.err;
  const double phi_star = nlohmann::json::parse(design.out)["lift_angle_deg"].get<double>();
  const Table t = readCsv(*dir_ + "/copn_vs_lift_angle.csv");
  int crossings = 0;
  for (std::size_t i = 0; i + 1 < t.rows.size(); ++i) {
    const double a = t.num(i, "v_B_across"), b = t.num(i + 1, "v_B_across");
    if (!(a > 0 && b <= 0) && !(a >= 0 && b < 0)) continue;
    ++crossings;
    const double pa = t.num(i, "phi_deg"), pb = t.num(i + 1, "phi_deg");
    const double cross = a == b ? pa : pa + (pb - pa) * a / (a - b);
    EXPECT_NEAR(cross, phi_star, 1e-6);
  }
  EXPECT_EQ(crossings, 1);
  double min_v = 1e300, min_J = 1e300, at_v = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.num(i, "v_B") < min_v) {
      min_v = t.num(i, "v_B");
      at_v = t.num(i, "phi_deg");
    }
    min_J = std::min(min_J, t.num(i, "J_B"));
    EXPECT_NEAR(t.num(i, "phi_star_deg"), phi_star, 1e-8);
  }
  EXPECT_NEAR(at_v, phi_star, 1e-8);
  EXPECT_LT(min_v, 1e-9);
  EXPECT_LT(min_J, 1e-9);
}

// The data is what `verify` and `simulate` compute, not a copy of their closed forms.
TEST(FigureData, MatchesTheProgramsNumbers) {
  const Scenario s = loadScenario("");
  const Study st = runStudy(s, DesignMode::paper);
  const SweepResult map = runFeasibilityMap(s, 3, 3, 1);
  const std::vector<FigureData> figs = calcFigures(FigureSource::study, {&st, &map});
  ASSERT_EQ(figs.size(), studyFigureNames().size());
  std::map<std::string, const FigureData*> by;
  for (const FigureData& f : figs) {
    by[f.name] = &f;
    EXPECT_GT(f.caption.size(), 200u) << f.name;
    // Captions cite only what the report holds: no source file, no section of another document.
    for (const char* cite : {"conventions §", "model/", "solver/", "verify/", ".h)", ".h,", ".h ", ".cc"})
      EXPECT_EQ(f.caption.find(cite), std::string::npos) << f.name << " cites " << cite << ": " << f.caption;
    // Every caption says what rests on assumed values.
    if (f.name != "fig13_cam_curve") {
      EXPECT_TRUE(f.caption.find("ssum") != std::string::npos || f.caption.find("stimate") != std::string::npos)
          << f.name << ": " << f.caption;
    }
  }
  EXPECT_NE(by["fig13_cam_curve"]->caption.find("no scenario value"), std::string::npos);

  // Fig. 14: every vertex of the region satisfies (15)-(18) as the model computes them, and
  // some vertex is on each boundary it clips.
  std::stringstream r(by["fig14_hand_force"]->csv);
  std::string line;
  std::getline(r, line);
  int vertices = 0;
  std::vector<Vec2> max_margin, min_force;
  while (std::getline(r, line)) {
    const auto c = splitCsv(line);
    const Vec2 f(std::stod(c[2]), std::stod(c[3]));
    if (c[0] == "region") {
      ++vertices;
      const ConstraintMargins m = calcConstraintMargins(s, f, 0, Vec2(0, -500));
      EXPECT_GE(std::min({m.m15, m.m16, m.m17, m.m18}), -1e-7) << line;  // 15 printed digits
    }
    if (c[0] == "max_margin") max_margin.push_back(f);
    if (c[0] == "min_force") min_force.push_back(f);
  }
  EXPECT_GE(vertices, 4);
  std::vector<const MotionSample*> pre;
  for (const MotionSample& m : st.motion().samples)
    if (m.phase == MotionPhase::preliminary) pre.push_back(&m);
  ASSERT_EQ(max_margin.size(), pre.size());
  ASSERT_EQ(min_force.size(), pre.size());
  // Fig. 14's max-margin curve is inside the region of (15)-(20) and the foot's CoP at every
  // sample, by the model's own margin functions: the hand force f_h of the CSV, the foot's
  // force on the floor -(F_rob + f_h) and its CoP (M_rob + C x f_h)/R_z, each margin over its
  // natural size. The minimum-force curve rides a boundary, so the same measure finds it at 0:
  // the check tells the two apart.
  const Vec2 C = st.motion().design.C;
  const double W = s.object.mass * s.world.gravity, Wall = (s.robot.mass + s.object.mass) * s.world.gravity;
  const double Wd = W * s.object.base_length, L = s.robot.toe - s.robot.heel;
  auto smallestMargin = [&](const MotionSample& m, const Vec2& f_h) {
    const RobotLoad load = calcRobotLoad(m, C);
    const Vec2 R = load.F_rob + f_h;
    const ConstraintMargins c = calcConstraintMargins(s, f_h, 0, R);  // the floor's force on the robot
    const double cop = (load.M_rob + (C.x() * f_h.y() - C.y() * f_h.x())) / R.y();
    return std::min({c.m15 / W, c.m16 / Wd, c.m17 / Wd, c.m18 / W, c.m19 / Wall, c.m20 / Wall,
                     (cop - s.robot.heel) * R.y() / (Wall * L), (s.robot.toe - cop) * R.y() / (Wall * L)});
  };
  int interior = 0;
  double min_force_smallest = 1e300;
  for (std::size_t i = 0; i < pre.size(); ++i) {
    min_force_smallest = std::min(min_force_smallest, smallestMargin(*pre[i], min_force[i]));
    // Where the region has an interior: some hand force, the policy's own included, meets every constraint.
    if (calcMaxMarginSupport(calcSupportHalfPlanes(s, calcRobotLoad(*pre[i], C), C)).t <= 0) continue;
    ++interior;
    EXPECT_GT(smallestMargin(*pre[i], max_margin[i]), 1e-6) << "t = " << pre[i]->t;
  }
  EXPECT_EQ(interior, static_cast<int>(pre.size())) << "the default scenario's region has an interior throughout";
  EXPECT_LT(min_force_smallest, 1e-9) << "the minimum-force split no longer touches a boundary";

  // Fig. 15 is the motion's ZMP, sample by sample.
  const Table z = [&] {
    const std::string p = "/tmp/dynlift_fig15_" + std::to_string(getpid()) + ".csv";
    std::ofstream(p) << by["fig15_zmp"]->csv;
    Table t = readCsv(p);
    std::remove(p.c_str());
    return t;
  }();
  ASSERT_EQ(z.rows.size(), st.motion().samples.size());
  for (std::size_t i = 0; i < z.rows.size(); i += 97)
    EXPECT_NEAR(z.num(i, "zmp_x"), st.motion().samples[i].zmp_x, 1e-9 * (1 + std::abs(st.motion().samples[i].zmp_x)));
  EXPECT_DOUBLE_EQ(z.num(0, "t_impact"), st.verification().design.finish_time / 2);

  // Fig. 15's caption names the hold's ZMP step, the swing before the impact and the stretch on
  // the toe, measured here on the samples.
  {
    const std::vector<MotionSample>& ms = st.motion().samples;
    const double t_imp = st.motion().design.finish_time / 2, toe = st.motion().toe;
    auto g3 = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.3g", v);
      return std::string(b);
    };
    const std::string& cap = by["fig15_zmp"]->caption;
    double lo = 1e300, hi = -1e300, on_toe = -1;
    bool still_on_toe = true;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      if (ms[i].phase == MotionPhase::preliminary && t_imp - ms[i].t <= 0.02 + 1e-9) {  // the last 20 ms
        lo = std::min(lo, ms[i].zmp_x);
        hi = std::max(hi, ms[i].zmp_x);
      }
      still_on_toe = still_on_toe && std::abs(ms[i].foot_cop_x - toe) < 1e-12;  // m: clamped there, to round-off
      if (still_on_toe) on_toe = ms[i].t;
      if (i > 0 && ms[i].phase == MotionPhase::hold && ms[i - 1].phase == MotionPhase::pendulum) {
        EXPECT_NE(cap.find("steps by " + g3(100 * (ms[i].zmp_x - ms[i - 1].zmp_x)) + " cm"), std::string::npos) << cap;
      }
    }
    EXPECT_GT(hi - lo, 0.05) << "the swing before the impact is gone: rewrite the caption";
    EXPECT_NE(cap.find("swings back by " + g3(100 * (hi - lo)) + " cm"), std::string::npos) << cap;
    EXPECT_GT(on_toe, 0.1);
    EXPECT_NE(cap.find("to t = " + g3(on_toe) + " s"), std::string::npos) << cap;
  }

  // The articulated map: every point has one of its classes, and the arm's reach (0.62 m from
  // the shoulder, which the grasp at x_c = 0.6 m already exceeds in the impact posture) bounds it
  // where the reduced model's map does not.
  {
    std::stringstream q(by["feasibility_map_articulated"]->csv);
    std::getline(q, line);
    const std::set<std::string> classes = {"lifts", "held_short", "hops", "fails", "out_of_reach", "no_design"};
    int grid = 0, reachable = 0, scenario = 0;
    while (std::getline(q, line)) {
      const auto c = splitCsv(line);
      if (c[2] == "scenario") {
        ++scenario;
        EXPECT_DOUBLE_EQ(std::stod(c[0]), s.object.grasp.x());
        continue;
      }
      ++grid;
      EXPECT_TRUE(classes.count(c[2])) << line;
      if (std::stod(c[0]) >= 0.6) {
        EXPECT_EQ(c[2], "out_of_reach") << line;
      }
      reachable += c[2] != "out_of_reach";
    }
    EXPECT_EQ(scenario, 1);
    EXPECT_EQ(grid, 80);
    EXPECT_GT(reachable, 10);
  }

  // Fig. 16: no two frames alike (segment by segment), and the last is the final static state.
  {
    std::stringstream q(by["fig16_snapshots"]->csv);
    std::getline(q, line);
    std::map<int, std::vector<double>> frames;
    std::map<int, double> frame_t;
    while (std::getline(q, line)) {
      const auto c = splitCsv(line);
      const int k = std::stoi(c[0]);
      frame_t[k] = std::stod(c[1]);
      for (int i = 4; i < 8; ++i) frames[k].push_back(std::stod(c[i]));
    }
    ASSERT_GE(frames.size(), 5u);
    for (auto a = frames.begin(); a != frames.end(); ++a)
      for (auto b = std::next(a); b != frames.end(); ++b) {
        ASSERT_EQ(a->second.size(), b->second.size());
        double diff = 0;
        for (std::size_t i = 0; i < a->second.size(); ++i) diff = std::max(diff, std::abs(a->second[i] - b->second[i]));
        EXPECT_GT(diff, 1e-6) << "frames " << a->first << " and " << b->first << " are the same";
      }
    const MotionSample& end = st.motion().samples.back();
    const MotionSample* at_last = &st.motion().samples.front();  // the sample the last frame was drawn from
    for (const MotionSample& m : st.motion().samples)
      if (std::abs(m.t - frame_t.rbegin()->second) < std::abs(at_last->t - frame_t.rbegin()->second)) at_last = &m;
    EXPECT_EQ(at_last->torso, end.torso);
    EXPECT_EQ(at_last->torso_pitch, end.torso_pitch);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(at_last->q[i], end.q[i]) << "J" << i + 1;
    EXPECT_LT(at_last->t, end.t) << "the final state is shown where it begins, not at the end of the hold";
  }

  // The sweep's row at the scenario's own φ and t_f is what `verify` measured.
  std::stringstream c(by["copn_vs_lift_angle"]->csv);
  std::getline(c, line);
  bool at_scenario = false;
  while (std::getline(c, line)) {
    const auto r = splitCsv(line);
    if (std::stod(r[0]) != s.impact.lift_angle_deg) continue;
    at_scenario = true;
    EXPECT_NEAR(std::stod(r[4]), st.verification().free_impact.v_B.norm(), 1e-12);
    EXPECT_NEAR(std::stod(r[5]), st.verification().pinned_impact.foot_impulse.norm(), 1e-11);
  }
  EXPECT_TRUE(at_scenario);
}

// The compiled-in scripts are the source tree's (CMake regenerates them when one changes), and
// DYNLIFT_FIGURES_DIR replaces them.
TEST(FigureData, ScriptsAreTheSourceTrees) {
  for (const FigureEntry& e : figureRegistry()) {
    const std::string& name = e.name;
    const std::string src = readFile(std::string(DYNLIFT_SOURCE_DIR) + "/paper-figures/" + name + ".gp");
    ASSERT_FALSE(src.empty()) << name;
    EXPECT_EQ(figureScript(name), src) << name << ": rebuild (cmake) to pick up the edited script";
    EXPECT_NE(src.find("# canvas: "), std::string::npos) << name;
  }
}

// A figure is one registry entry and one script: the two lists are the same, name for name.
TEST(FigureRegistry, EveryEntryHasItsScriptAndEveryScriptItsEntry) {
  std::set<std::string> entries, scripts;
  for (const FigureEntry& e : figureRegistry()) {
    EXPECT_TRUE(entries.insert(e.name).second) << "two entries named " << e.name;
    EXPECT_FALSE(e.title.empty()) << e.name;
    EXPECT_FALSE(e.columns.empty()) << e.name;
    EXPECT_NE(e.build, nullptr) << e.name;
    EXPECT_EQ(&figureEntry(e.name), &e);
  }
  for (const auto& f : fs::directory_iterator(std::string(DYNLIFT_SOURCE_DIR) + "/paper-figures"))
    if (f.path().extension() == ".gp") scripts.insert(f.path().stem().string());
  EXPECT_EQ(entries, scripts) << "an entry without paper-figures/NAME.gp, or a script without an entry";
  EXPECT_THROW(figureEntry("no_such_figure"), std::logic_error);
}

// The sweep's figures write sweep.csv: the registry's columns are its header, the swept keys
// standing in for `x` and `y`; a builder without its input refuses.
TEST(FigureRegistry, SweepFiguresHaveTheirColumns) {
  const Scenario s = loadScenario("");
  const SweepResult r = runSweep(s, DesignMode::exact, {"object.mass", 5, 15, 2}, SweepAxis{"object.grasp.x", 0.2, 0.3, 2}, 1);
  for (const char* name : {"sweep_heatmap", "sweep_line"}) {
    SCOPED_TRACE(name);
    const FigureEntry& e = figureEntry(name);
    EXPECT_EQ(e.source, FigureSource::sweep);
    const FigureData f = calcFigure(e, {nullptr, &r});
    std::vector<std::string> header = splitCsv(f.csv.substr(0, f.csv.find('\n')));
    ASSERT_EQ(header.size(), e.columns.size());
    EXPECT_EQ(header[0], "object.mass");
    EXPECT_EQ(header[1], "object.grasp.x");
    for (std::size_t i = 2; i < header.size(); ++i) EXPECT_EQ(header[i], e.columns[i]);
    EXPECT_THROW(calcFigure(e, {}), std::logic_error);
  }
  EXPECT_THROW(calcFigure(figureEntry("fig15_zmp"), {nullptr, &r}), std::logic_error);
}

TEST(FiguresCommandErrors, GnuplotErrorFailsWithItsMessage) {
  const std::string scripts = tempDir("scripts");
  // Every script replaces its compiled-in twin, the sweep's and the feasibility map's included.
  for (const auto& entry : fs::directory_iterator(std::string(DYNLIFT_SOURCE_DIR) + "/paper-figures")) {
    if (entry.path().extension() != ".gp") continue;
    const std::string name = entry.path().stem().string();
    std::string text = readFile(entry.path().string());
    if (name == "fig13_cam_curve") text += "\nplot datafile using 1:no_such_variable\n";
    std::ofstream(scripts + "/" + name + ".gp") << text;
  }
  const std::string parent = tempDir("figerr");
  setenv("DYNLIFT_FIGURES_DIR", scripts.c_str(), 1);  // inherited by the command
  const testing::CommandResult r = runDynlift("figures --out " + parent + "/out");
  unsetenv("DYNLIFT_FIGURES_DIR");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot failed on fig13_cam_curve"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no_such_variable"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(parent)) << "a failed run left files in " << parent;
  std::error_code ec;
  fs::remove_all(scripts, ec);
  fs::remove_all(parent, ec);
}

TEST(FiguresCommandErrors, BadInputWritesNothing) {
  const std::string parent = tempDir("figbad");
  const testing::CommandResult r = runDynlift("figures --set object.mass=-1 --out " + parent + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("object.mass"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(fs::is_empty(parent));
  std::error_code ec;
  fs::remove_all(parent, ec);
}

TEST_F(FiguresCommand, WritesEveryFigureFromTheProgramsNumbers) {
  {
    SCOPED_TRACE("WritesEveryFileValid");
    WritesEveryFileValid();
  }
  {
    SCOPED_TRACE("CamCurveAtTheImpact");
    CamCurveAtTheImpact();
  }
  {
    SCOPED_TRACE("CopnCrossesZeroAtTheExactDesignsAngle");
    CopnCrossesZeroAtTheExactDesignsAngle();
  }
}

}  // namespace
}  // namespace dynlift
