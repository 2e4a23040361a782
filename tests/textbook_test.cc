// The report as a chapter to learn from: every symbol it writes is in its glossary, every "§N"
// names one of its sections, no text cites a source file, the residual tables fold away, and
// every exercise's answer is dynlift's own computation and its command runs.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/closed_form.h"
#include "model/planar.h"
#include "tests/run_command.h"
#include "verify/report/exercises.h"
#include "verify/report/glossary.h"
#include "verify/report/report.h"
#include "verify/report/sweep_figures.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;

// One study and report for the whole suite (the study is the expensive part).
struct Built {
  Scenario scenario;
  Study study;
  ReportDocuments docs;
};
const Built& built() {
  static const Built* b = [] {
    const Scenario s = loadScenario("");
    Study st = runStudy(s, DesignMode::paper);
    const SweepResult map = runFeasibilityMap(s, 3, 3, 1);
    const std::vector<FigureData> figs = calcFigures(FigureSource::study, {&st, &map});
    const std::vector<std::string> svgs(figs.size(), "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
    ReportDocuments d = formatReport(st, figs, svgs, RunDescription{});
    return new Built{s, std::move(st), std::move(d)};
  }();
  return *b;
}

// The report's text outside the figure captions (those are the figure registry's).
std::string ownText(const std::string& html) {
  std::string out;
  std::size_t p = 0;
  for (;;) {
    const std::size_t b = html.find("<figcaption>", p);
    out += html.substr(p, b == std::string::npos ? std::string::npos : b - p);
    if (b == std::string::npos) break;
    const std::size_t e = html.find("</figcaption>", b);
    if (e == std::string::npos) break;
    p = e + std::strlen("</figcaption>");
  }
  return out;
}

std::vector<std::string> figureCaptions(const std::string& html) {
  std::vector<std::string> out;
  for (std::size_t b = html.find("<figcaption>"); b != std::string::npos; b = html.find("<figcaption>", b + 1))
    out.push_back(html.substr(b, html.find("</figcaption>", b) - b));
  return out;
}

// The numbers N of the report's "N. Title" section headings.
std::set<int> sectionNumbers(const std::string& md) {
  std::set<int> out;
  for (std::size_t p = md.find("\n## "); p != std::string::npos; p = md.find("\n## ", p + 1)) {
    int n = 0;
    if (std::sscanf(md.c_str() + p + 4, "%d.", &n) == 1) out.insert(n);
  }
  return out;
}

// Every "§N" of a text (N a number; the paper's sections are written "Sec. IV").
std::vector<int> citations(const std::string& text) {
  std::vector<int> out;
  const std::string mark = "§";
  for (std::size_t p = text.find(mark); p != std::string::npos; p = text.find(mark, p + 1)) {
    int n = 0;
    if (std::sscanf(text.c_str() + p + mark.size(), "%d", &n) == 1) out.push_back(n);
  }
  return out;
}

// Source-file paths, citations of documents the report does not contain, and the paper's
// sections written with the report's own section sign (they are "Sec. IV").
std::vector<std::string> foreignReferences(const std::string& text) {
  std::vector<std::string> out;
  for (const char* s : {"conventions §", "conventions.md", "model/", "solver/", "verify/verification", ".h)", ".h ",
                        ".cc", "§I", "§V", "§X"})
    if (text.find(s) != std::string::npos) out.push_back(s);
  return out;
}

TEST(Glossary, ScannerFindsSubscriptedSymbols) {
  const std::set<std::string> got = collectSymbols("L_{B} = √(2 I_{allB} m_{all}) −x_{c} *ω_{all} |r_{AB}|^{2} 3_{x} τ_{edg1}");
  EXPECT_EQ(got, (std::set<std::string>{"L_{B}", "I_{allB}", "m_{all}", "x_{c}", "ω_{all}", "r_{AB}", "τ_{edg1}"}));
}

TEST(Glossary, EveryEntryHasMeaningAndNoSymbolTwice) {
  std::set<std::string> seen;
  for (const GlossaryEntry& g : glossary()) {
    EXPECT_FALSE(g.meaning.empty()) << g.symbol;
    EXPECT_FALSE(g.paper.empty()) << g.symbol;
    EXPECT_TRUE(seen.insert(g.symbol).second) << g.symbol << " twice";
    for (const std::string& a : g.aliases) EXPECT_TRUE(seen.insert(a).second) << a << " twice";
  }
  // The paper's own inconsistencies are named.
  const auto find = [](const std::string& sym) -> const GlossaryEntry* {
    for (const GlossaryEntry& g : glossary())
      if (g.symbol == sym) return &g;
    return nullptr;
  };
  ASSERT_NE(find("S_{t}"), nullptr);
  for (const char* n : {"S_{f}", "S_{i}"}) EXPECT_NE(find("S_{t}")->paper.find(n), std::string::npos) << n;
  ASSERT_NE(find("C_{s}"), nullptr);
  EXPECT_NE(find("C_{s}")->meaning.find("C_{e}"), std::string::npos);
}

TEST(Glossary, HoldsEverySymbolTheReportWrites) {
  const Built& b = built();
  const std::set<std::string> known = glossarySymbols();
  ASSERT_GT(b.docs.symbols.size(), 30u) << "the report records its symbols";
  for (const std::string& s : b.docs.symbols) EXPECT_TRUE(known.count(s)) << s << " is used but not in the glossary";
  // The falsifier: a symbol the glossary lacks is caught.
  EXPECT_FALSE(known.count("q_{zz}"));
  // The glossary is in the report.
  EXPECT_NE(b.docs.html.find("id=\"glossary\""), std::string::npos);
}

TEST(Textbook, KeyIdeasComeFirstAndDefineTheirTerms) {
  const std::string& html = built().docs.html;
  const std::size_t ideas = html.find("id=\"keyideas\""), glance = html.find("id=\"glance\"");
  ASSERT_NE(ideas, std::string::npos);
  ASSERT_LT(ideas, glance);
  const std::string head = html.substr(0, glance);
  for (const char* term : {"zero-moment point (ZMP)", "centre of percussion (CoPn)", "<b>separatrix</b>",
                           "L<sub>B</sub>(pre) is", "|J<sub>B</sub>| the impulse", "|v<sub>B</sub>| is"})
    EXPECT_NE(head.find(term), std::string::npos) << term;
  // τ_h and τ_edg are defined where (16)-(17) appear, and τ_h = 0 is said.
  EXPECT_NE(html.find("<b>τ<sub>h</sub> = 0</b>"), std::string::npos);
  EXPECT_LT(html.find("τ<sub>edg1</sub>, τ<sub>edg2</sub> the torques"), html.find("(16) τ<sub>edg1</sub>"));
}

TEST(Textbook, CitesOnlyItsOwnSections) {
  const Built& b = built();
  const std::set<int> sections = sectionNumbers(b.docs.md);
  ASSERT_GE(sections.size(), 11u);
  const std::string text = ownText(b.docs.html);
  const std::vector<int> cited = citations(text);
  EXPECT_GE(cited.size(), 4u);
  for (int n : cited) EXPECT_TRUE(sections.count(n)) << "§" << n << " is not a section of the report";
  for (const std::string& r : foreignReferences(text)) ADD_FAILURE() << "the report's text cites " << r;
  // The falsifiers: the checks see a bad citation and a file path.
  EXPECT_FALSE(sections.count(citations("see §42")[0]));
  EXPECT_FALSE(foreignReferences("policy (model/support_sharing.h)").empty());
}

// The figure captions are built with the figure registry; the report must not cite what it does
// not hold there either.
TEST(Textbook, FigureCaptionsCiteOnlyTheReport) {
  const Built& b = built();
  const std::set<int> sections = sectionNumbers(b.docs.md);
  for (const std::string& c : figureCaptions(b.docs.html)) {
    for (int n : citations(c)) EXPECT_TRUE(sections.count(n)) << "§" << n << " in " << c.substr(0, 80);
    for (const std::string& r : foreignReferences(c)) ADD_FAILURE() << r << " in " << c.substr(0, 120);
  }
}

TEST(Textbook, ResidualTablesFoldAwayBehindOneLinePerEquation) {
  const Built& b = built();
  const std::string& html = b.docs.html;
  int details = 0;
  for (std::size_t p = html.find("<details>"); p != std::string::npos; p = html.find("<details>", p + 1)) ++details;
  EXPECT_GE(details, 14) << "each equation's checks and each solution fold";
  // Every check table sits inside a <details>.
  for (std::size_t p = html.find("<table class=\"checks\">"); p != std::string::npos;
       p = html.find("<table class=\"checks\">", p + 1)) {
    const std::size_t open = html.rfind("<details>", p), close = html.rfind("</details>", p);
    if (html.rfind("id=\"claims\"", p) != std::string::npos) break;  // the claims table stays open
    EXPECT_TRUE(open != std::string::npos && (close == std::string::npos || close < open)) << p;
  }
  int summaries = 0;
  for (std::size_t p = html.find("<b>Checked:</b>"); p != std::string::npos; p = html.find("<b>Checked:</b>", p + 1))
    ++summaries;
  EXPECT_GE(summaries, 12);
  // Relative errors name their base.
  EXPECT_EQ(html.find("(relative)"), std::string::npos);
  EXPECT_NE(html.find("relative to |closed form| ="), std::string::npos);
  // Markdown keeps the tables.
  EXPECT_NE(b.docs.md.find("| verification | paper | printed | exact |"), std::string::npos);
}

TEST(Textbook, PrintsOnA4AndLetter) {
  const std::string& html = built().docs.html;
  for (const char* s : {"@media print", "@page", "break-inside:avoid", "max-width:100%"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
}

TEST(Textbook, Eq8ShowsTheHeldFootsOmega) {
  const Built& b = built();
  const Verification& v = b.study.verification();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v.pinned_impact.omega);
  const std::string eq8 = b.docs.md.substr(b.docs.md.find("### Eq. (8)"));
  EXPECT_NE(eq8.substr(0, eq8.find("### Eq. (9)")).find(std::string("| paper | ") ), std::string::npos);
  EXPECT_NE(eq8.substr(0, eq8.find("### Eq. (9)")).find(buf), std::string::npos) << buf;
  // Held foot: L_B is kept about B, so ω_pin I_allB = L_B(pre) (Simbody's numbers, not the closed form's).
  EXPECT_NEAR(v.pinned_impact.omega * v.design.I_allB, v.pinned_impact.L_B_pre, 1e-9 * v.pinned_impact.L_B_pre);
  // And it is not the design's ω_all in mode paper (simplification 3).
  EXPECT_GT(std::abs(v.pinned_impact.omega - v.design.omega_all_post), 0.1);
}

// The exercises' answers, each computed here from the library directly.
std::map<std::string, double> expectedAnswers(const Scenario& s) {
  const Design d = calcDesign(s, DesignMode::paper);
  auto with = [&](const char* key, double v) {
    Scenario t = s;
    setScenarioValue(t, key, v);
    return calcDesign(t, DesignMode::paper);
  };
  const Design heavier = with("object.mass", s.object.mass + 1);
  const double one_minus_cos = 1 - std::cos(d.phi_A);
  return {
      {"The lever arm |r_{BF}| by hand", with("impact.lift_angle_deg", std::round(d.lift_angle_deg) + 5).r_BF},
      {"The lifting direction that spares the foot", radToDeg(std::atan2(d.A.y(), d.A.x())) + 90},
      {"The finish time that linear momentum fixes", d.finish_time_consistent},
      {"A heavier box", heavier.finish_time_consistent},
      {"What if the foot is held", d.L_B_pre / d.I_allB},
      {"The energy threshold of eq. (1)", d.m_all * d.g * d.r_AB * one_minus_cos},
      {"How high the box goes", heavier.z_lift},
  };
}

TEST(Exercises, AnswersAreTheLibrarysAndPrinted) {
  const Built& b = built();
  const std::vector<Exercise> ex = calcExercises(b.scenario, "");
  ASSERT_GE(ex.size(), 6u);
  const auto expected = expectedAnswers(b.scenario);
  const std::string section = b.docs.md.substr(b.docs.md.find("## 10. Exercises"));
  for (const Exercise& x : ex) {
    SCOPED_TRACE(x.title);
    if (x.title == "The heaviest box that reaches upright") {
      // A root: L_B(pre) = L_B there, above it the impact falls short, below it it does not.
      auto gap = [&](double m) {
        Scenario t = b.scenario;
        setScenarioValue(t, "object.mass", m);
        const Design e = calcDesign(t, DesignMode::paper);
        return e.L_B_pre - e.L_B;
      };
      EXPECT_NEAR(gap(x.answer), 0, 1e-12 * calcDesign(b.scenario, DesignMode::paper).L_B);
      EXPECT_GT(gap(x.answer * (1 - 1e-6)), 0);
      EXPECT_LT(gap(x.answer * (1 + 1e-6)), 0);
      EXPECT_EQ(x.answer_text, formatExerciseNumber(x.answer));
      EXPECT_NE(section.find("**Answer: " + x.answer_text + " " + x.unit + ".**"), std::string::npos);
      continue;
    }
    ASSERT_TRUE(expected.count(x.title));
    EXPECT_NEAR(x.answer, expected.at(x.title), 1e-9 * std::abs(expected.at(x.title)));
    EXPECT_EQ(x.answer_text, formatExerciseNumber(expected.at(x.title)));
    EXPECT_NE(section.find("**Answer: " + x.answer_text + " " + x.unit + ".**"), std::string::npos);
    EXPECT_NE(section.find("`" + x.command + "`"), std::string::npos);
    EXPECT_GE(x.steps.size(), 2u);
  }
  // Second methods: the energy threshold is L_B^2 / (2 I_allB); the held foot's ω is Simbody's.
  const Design d = calcDesign(b.scenario, DesignMode::paper);
  EXPECT_NEAR(expected.at("The energy threshold of eq. (1)"), d.L_B * d.L_B / (2 * d.I_allB), 1e-12 * d.L_B * d.L_B);
  EXPECT_NEAR(expected.at("What if the foot is held"), b.study.verification().pinned_impact.omega, 1e-9);
}

TEST(Exercises, CommandsRun) {
  const Built& b = built();
  const std::string work = testing::tempDir("exercises");
  for (const Exercise& x : calcExercises(b.scenario, "")) {
    SCOPED_TRACE(x.command);
    ASSERT_EQ(x.command.rfind("dynlift ", 0), 0u);
    const testing::CommandResult r = testing::runDynliftTimed(x.command.substr(8), 300, "", work);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(r.out.empty());
    // A second method: just below the closed form's heaviest box, Simbody's impact and CVODE's
    // pendulum reach upright.
    if (x.title == "The heaviest box that reaches upright") {
      EXPECT_NE(r.out.find("pendulum: crosses_upright"), std::string::npos) << r.out.substr(0, 400);
    }
  }
  // The overrides an exercise names are the ones its command passes.
  for (const Exercise& x : calcExercises(b.scenario, ""))
    for (const std::string& o : x.overrides) EXPECT_NE(x.command.find("--set " + o), std::string::npos) << o;
  std::error_code ec;
  fs::remove_all(work, ec);
}

}  // namespace
}  // namespace dynlift
