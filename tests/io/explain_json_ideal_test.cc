// The interception and pass models' Explain structs as JSON (explain_json.h): keys with units
// in a fixed order, the models' own values, "never" as null.
#include <gtest/gtest.h>

#include <array>
#include <initializer_list>

#include "imbbop/io/explain_json.h"
#include "imbbop/model/intercept.h"
#include "imbbop/model/pass.h"
#include "imbbop/sim/params.h"

namespace imbbop::io {
namespace {

// j's keys are exactly keys, in that order
void ExpectKeys(const Json& j, std::initializer_list<const char*> keys) {
  ASSERT_EQ(j.size(), keys.size()) << j.dump();
  auto it = j.begin();
  for (const char* k : keys) EXPECT_EQ((it++).key(), k);
}

TEST(ExplainJsonIdealTest, Intercept) {
  const Params p = Params::Rcss19();
  const model::InterceptPlayer me{model::AgentEstimate::Exact({0.0, 0.0}), 0.0, false};
  const model::InterceptExplain e = model::IdealIntercept(p, me, {{10.0, 0.0}, {}});
  const Json j = InterceptJson(e);
  ExpectKeys(j, {"t_cycles", "reachable", "interception_point", "ball_velocity", "player_best_case",
                 "reach_m", "distance_m", "player_cycles"});
  EXPECT_EQ(j["t_cycles"].get<double>(), e.cycles);
  EXPECT_EQ(j["interception_point"].dump(), "[10.0,0.0]");
  model::InterceptOptions o;
  o.horizon = 2;
  const Json never = InterceptJson(model::IdealIntercept(p, me, {{10.0, 0.0}, {}}, o));
  EXPECT_TRUE(never["t_cycles"].is_null());
  EXPECT_FALSE(never["reachable"].get<bool>());
}

TEST(ExplainJsonIdealTest, Pass) {
  const Params p = Params::Rcss19();
  const std::array<model::InterceptPlayer, 2> opps = {
      model::InterceptPlayer{model::AgentEstimate::Exact({10.0, 14.0}), 0.0, false},
      model::InterceptPlayer{model::AgentEstimate::Exact({12.0, 0.5}), 0.0, false}};
  model::PassInput in;
  in.ball = {0.0, 0.0};
  in.speed = 2.0;
  in.reception = {20.0, 0.0};
  in.receiver = {model::AgentEstimate::Exact({20.0, 0.0}), 0.0, false};
  in.opponents = opps;
  const model::PassExplain e = model::PassMargin(p, in);
  const Json j = PassJson(e);
  ExpectKeys(j, {"reception_point", "reaches_reception", "T_cycles", "receiver_best_case",
                 "receiver_cycles", "receiver_in_time", "opponents", "worst", "pass_margin_cycles",
                 "threshold_cycles", "safe"});
  ASSERT_EQ(j["opponents"].size(), 2u);
  ExpectKeys(j["opponents"][0], {"opponent_best_case", "blocking_point", "T_cycles", "t_cycles",
                                 "lead_cycles", "in_time"});
  EXPECT_EQ(j["worst"].get<int>(), 1);  // the one on the path, not the late one
  EXPECT_GT(j["opponents"][0]["lead_cycles"].get<double>(), 0.0);
  EXPECT_EQ(j["pass_margin_cycles"].get<double>(), e.pass_margin);
  EXPECT_EQ(j["opponents"][1]["lead_cycles"].get<double>(), e.opponents[1].lead());
  EXPECT_FALSE(j["safe"].get<bool>());
  in.opponents = {};
  const Json open = PassJson(model::PassMargin(p, in));
  EXPECT_TRUE(open["pass_margin_cycles"].is_null());
  EXPECT_TRUE(open["worst"].is_null());
  EXPECT_TRUE(open["safe"].get<bool>());
}

}  // namespace
}  // namespace imbbop::io
