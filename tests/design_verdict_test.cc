// The design's verdict (verify/studies/design_judge.h): forward dynamics judges, with both
// contact models, on the shipped scenarios; the same sentence in every output; one plan for
// `simulate` and `simulate --forward`.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/run_command.h"
#include "verify/studies/design_judge.h"

namespace dynlift {
namespace {

const std::string kData = std::string(DYNLIFT_SOURCE_DIR) + "/data/";

// The fix, falsified on the default scenario: every forward run there stops 8-9° short of
// upright (far beyond the 2 % of φ_A tolerance) though it does what its plan does, so the old
// `lifted` event is present, and none may be called a success.
TEST(DesignVerdict, ForwardRunsShortOfUprightFailOnTheDefaultScenario) {
  const Scenario s = loadScenario("");
  for (DesignMode mode : {DesignMode::paper, DesignMode::exact}) {
    const DesignJudgement j = judgeDesign(s, mode, {}, "hrp2_box");
    for (const std::optional<ForwardResult>* r : {&j.compliant, &j.rigid}) {
      ASSERT_TRUE(r->has_value()) << j.compliant_error << j.rigid_error;
      const ForwardResult& f = **r;
      ASSERT_GT(f.final_angle, kReachedFraction * f.plan_phi_A) << toString(mode);
      EXPECT_EQ(f.verdict.verdict, LiftVerdictClass::held_short) << toString(mode) << " " << toString(f.contact);
      EXPECT_FALSE(f.verdict.success);
    }
    EXPECT_EQ(j.verdict.verdict, LiftVerdictClass::held_short) << j.verdict.sentence;
    const std::string head = designLabel(mode, "hrp2_box") + ": fails (held_short) — it stops ";
    EXPECT_EQ(j.verdict.sentence.rfind(head, 0), 0u) << j.verdict.sentence;
  }
}

// Physics may also say yes: with light limbs the exact design reaches upright in both contact
// models, and the paper's design, whose closed form asks the floor to pull, does not.
TEST(DesignVerdict, LightLimbsExactDesignSucceedsAndThePapersFails) {
  const Scenario s = loadScenario(kData + "hrp2_box_light_limbs.toml");
  const DesignJudgement exact = judgeDesign(s, DesignMode::exact, {}, "hrp2_box_light_limbs");
  EXPECT_EQ(exact.verdict.verdict, LiftVerdictClass::succeeds) << exact.verdict.sentence;
  const DesignJudgement paper = judgeDesign(s, DesignMode::paper, {}, "hrp2_box_light_limbs");
  EXPECT_NE(paper.verdict.verdict, LiftVerdictClass::succeeds) << paper.verdict.sentence;
  EXPECT_NE(paper.verdict.why.find("the closed form asks the floor to pull"), std::string::npos) << paper.verdict.why;
}

// One plan: the forward run tracks exactly the plan that `simulate` writes. Every plan quantity
// the forward run records is bit-for-bit the motion's.
TEST(DesignVerdict, ForwardTracksSimulatesOwnPlan) {
  const Scenario s = loadScenario("");
  for (DesignMode mode : {DesignMode::paper, DesignMode::exact}) {
    const WholeMotion w = simulateWholeMotion(s, mode, 1e-3);
    ForwardOptions o;
    o.t_stop = 0.05;  // the plan is made before the run: a short run carries it whole
    const ForwardResult f = simulateForward(s, mode, o);
    EXPECT_EQ(f.t_impact, w.design.finish_time / 2) << toString(mode);
    EXPECT_EQ(f.plan_final_angle, w.final_angle) << toString(mode);
    EXPECT_EQ(f.plan_box_rise, w.samples.back().object.y() - w.samples.front().object.y()) << toString(mode);
    EXPECT_EQ(f.plan_foot_impulse_z, w.impact.plan_impulse.y()) << toString(mode);
  }
}

// The same sentence opens `simulate`'s text, is summary.json's verdict, and forward_summary.json's.
TEST(DesignVerdict, OneSentenceInEveryOutput) {
  const std::string out = ::testing::TempDir() + "design_verdict_";
  const testing::CommandResult text = testing::runDynlift("simulate --mode exact --out " + out + "text");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  const std::string first_line = text.out.substr(0, text.out.find('\n'));
  const testing::CommandResult sim = testing::runDynlift("simulate --json --mode exact --out " + out + "sim");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const nlohmann::json summary = nlohmann::json::parse(sim.out);
  const testing::CommandResult fwd =
      testing::runDynlift("simulate --forward --contact rigid --json --mode exact --out " + out + "fwd");
  ASSERT_EQ(fwd.exit_code, 0) << fwd.err;
  const nlohmann::json forward = nlohmann::json::parse(fwd.out);
  const std::string sentence = summary.at("verdict").at("sentence").get<std::string>();
  EXPECT_EQ(first_line, sentence);
  EXPECT_EQ(forward.at("verdict").at("sentence").get<std::string>(), sentence);
  EXPECT_EQ(forward.at("run_verdict").at("class").get<std::string>(),
            summary.at("models").at("forward_rigid").at("class").get<std::string>());
  for (const nlohmann::json& f : summary.at("verdict").at("shortfalls")) {
    for (const char* k : {"quantity", "value", "limit", "unit", "class"}) EXPECT_TRUE(f.contains(k)) << k;
    LiftVerdictClass c;
    EXPECT_TRUE(parseLiftVerdictClass(f.at("class").get<std::string>(), &c));
  }
}

}  // namespace
}  // namespace dynlift
