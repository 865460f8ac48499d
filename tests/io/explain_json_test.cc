// The Explain structs as JSON: keys (with units) in a fixed order, infinite times as null.
#include "imbbop/io/explain_json.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "imbbop/io/report_text.h"

namespace imbbop::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> Keys(const Json& j) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  return keys;
}

model::ShotExplain Explain(double T, double t) {
  model::ShotExplain e;
  e.target = {52.5, -6.31};
  e.goalie = {50.0, 1.0};
  e.blocking_point = {49.0, -1.5};
  e.path_distance = 2.75;
  e.ball_to_goalie_cycles = T;
  e.goalie_to_ball_cycles = t;
  e.reaches_target = true;
  return e;
}

TEST(ExplainJsonTest, PointsAndCycles) {
  EXPECT_EQ(PointJson({1.5, -2.0}).dump(), "[1.5,-2.0]");
  EXPECT_EQ(CyclesJson(7.0).dump(), "7.0");
  EXPECT_EQ(CyclesJson(-0.0).dump(), "0.0");
  EXPECT_TRUE(CyclesJson(kInf).is_null());
  EXPECT_TRUE(CyclesJson(-kInf).is_null());
}

TEST(ExplainJsonTest, ShotExplainHasEveryValueWithUnits) {
  const Json j = ShotExplainJson(Explain(8.0, 1.0));
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"target", "goalie_best_case", "path_distance_m",
                                               "blocking_point", "T_cycles", "t_cycles",
                                               "shot_margin_cycles", "reaches_target"}));
  EXPECT_EQ(j["target"], PointJson({52.5, -6.31}));
  EXPECT_EQ(j["goalie_best_case"], PointJson({50.0, 1.0}));
  EXPECT_EQ(j["blocking_point"], PointJson({49.0, -1.5}));
  EXPECT_EQ(j["path_distance_m"], 2.75);
  EXPECT_EQ(j["T_cycles"], 8.0);
  EXPECT_EQ(j["t_cycles"], 1.0);
  EXPECT_EQ(j["shot_margin_cycles"], 7.0);
  EXPECT_EQ(j["reaches_target"], true);
  // a goalie that never gets there: t and the margin are null
  const Json never = ShotExplainJson(Explain(8.0, kInf));
  EXPECT_TRUE(never["t_cycles"].is_null());
  EXPECT_TRUE(never["shot_margin_cycles"].is_null());
}

TEST(ExplainJsonTest, ShotEvalMarksTheChosenCandidate) {
  model::ShotEval e;
  e.candidates = {Explain(8.0, 1.0), Explain(5.0, 9.0)};
  e.candidates[1].target = {52.5, 6.31};
  e.chosen = 1;
  const Json j = ShotEvalJson(e);
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"candidates", "chosen", "shot_target",
                                               "shot_margin_cycles", "unstoppable"}));
  ASSERT_EQ(j["candidates"].size(), 2u);
  EXPECT_EQ(j["candidates"][0]["chosen"], false);
  EXPECT_EQ(j["candidates"][1]["chosen"], true);
  EXPECT_EQ(Keys(j["candidates"][1]).back(), "chosen");
  EXPECT_EQ(j["chosen"], 1);
  EXPECT_EQ(j["shot_target"], PointJson({52.5, 6.31}));
  EXPECT_EQ(j["shot_margin_cycles"], -4.0);
  EXPECT_EQ(j["unstoppable"], true);
}

TEST(ExplainJsonTest, BetterShotNamesTheTeammate) {
  model::BetterShotExplain b;
  b.teammate.candidates = {Explain(3.0, 4.0), Explain(6.0, 6.0)};
  b.holder_advantage = -7.0;
  b.teammate_advantage = 1.0;
  b.teammate_beats_goalie = true;
  b.exceeds_threshold = true;
  const Json j = BetterShotJson(b, 2, {44.0, -9.0});
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"teammate", "position", "teammate_shot",
                                               "holder_advantage_cycles",
                                               "teammate_advantage_cycles", "teammate_beats_goalie",
                                               "exceeds_threshold", "better_shot"}));
  EXPECT_EQ(j["teammate"], 2);
  EXPECT_EQ(j["position"], PointJson({44.0, -9.0}));
  EXPECT_EQ(j["teammate_shot"], ShotEvalJson(b.teammate));
  EXPECT_EQ(j["holder_advantage_cycles"], -7.0);
  EXPECT_EQ(j["teammate_advantage_cycles"], 1.0);
  EXPECT_EQ(j["better_shot"], true);
  b.exceeds_threshold = false;
  EXPECT_EQ(BetterShotJson(b, 2, {44.0, -9.0})["better_shot"], false);
}

TEST(ExplainJsonTest, StealNamesTheOpponent) {
  model::StealExplain st;
  st.opponent = {48.0, 2.0};
  st.steal_point = {40.5, 0.25};
  st.distance = 7.5;
  st.run_cycles = 8.0;
  st.cycles_to_steal = 11.0;
  st.kick_away_cycles = 3.0;
  st.can_dribble = true;
  const Json j = StealJson(st);
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"opponent_best_case", "steal_point", "distance_m",
                                               "holder_in_way", "run_cycles", "t_cycles",
                                               "T_cycles", "margin_cycles", "can_dribble"}));
  EXPECT_EQ(j["opponent_best_case"], PointJson({48.0, 2.0}));
  EXPECT_EQ(j["distance_m"], 7.5);
  EXPECT_EQ(j["t_cycles"], 11.0);
  EXPECT_EQ(j["T_cycles"], 3.0);
  EXPECT_EQ(j["margin_cycles"], -8.0);
  EXPECT_EQ(j["can_dribble"], true);
  EXPECT_EQ(Keys(StealJson(st, "goalie")).front(), "goalie_best_case");
}

TEST(ExplainJsonTest, BreakawayWithItsCone) {
  const Params p = Params::Rcss19();
  const model::BreakawayCone cone = model::MakeCone(p, {40.0, 0.0}, Side::kLeft);
  model::BreakawayExplain br;
  br.controlling_teammate = 0;
  br.opponents_in_cone = 1;
  const Json j = BreakawayJson(br, cone, "goalie");
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"controlling_teammate", "goalie_controls",
                                               "opponents_in_cone", "our_breakaway", "cone_vertex",
                                               "cone_half_angle_deg"}));
  EXPECT_EQ(j["controlling_teammate"], 0);
  EXPECT_EQ(j["goalie_controls"], false);
  EXPECT_EQ(j["our_breakaway"], true);
  EXPECT_EQ(j["cone_vertex"], PointJson({40.0, 0.0}));
  EXPECT_DOUBLE_EQ(j["cone_half_angle_deg"].get<double>(), Rad2Deg(cone.half_angle()));
  br.controlling_teammate = -1;
  br.controlling_opponent = 0;
  const Json k = BreakawayJson(br, cone);
  EXPECT_TRUE(k["controlling_teammate"].is_null());
  EXPECT_EQ(k["opponent_controls"], true);
  EXPECT_EQ(k["our_breakaway"], false);
}

TEST(ReportTextTest, CyclesAndPositions) {
  EXPECT_EQ(CyclesText(7.0), "7");
  EXPECT_EQ(CyclesText(-0.0), "0");
  EXPECT_EQ(CyclesText(7.25), "7.25");
  EXPECT_EQ(CyclesText(kInf), "never");
  EXPECT_EQ(PositionText({52.5, -0.004}), "(52.50, 0.00)");
  EXPECT_EQ(PositionText({-1.234, 6.3149}), "(-1.23, 6.31)");
}

}  // namespace
}  // namespace imbbop::io
