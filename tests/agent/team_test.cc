// The team spec: ParseTeam's grammar and errors, the round trip through ToString, labels, the
// parameters TeamParams lists and the options ConfigOf resolves them to.
#include "imbbop/agent/team.h"

#include <gtest/gtest.h>

#include <string>

#include "../../src/agent/team_internal.h"

namespace imbbop::agent {
namespace {

// the StrategyError ParseTeam(text) throws ("no error" if none)
std::string ErrorOf(const std::string& text) {
  try {
    ParseTeam(text);
  } catch (const StrategyError& e) {
    return e.what();
  }
  return "no error";
}

// whether the error of text mentions every one of words
void ExpectError(const std::string& text, std::initializer_list<std::string> words) {
  const std::string e = ErrorOf(text);
  ASSERT_NE(e, "no error") << text;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;  // one line
  for (const std::string& w : words) EXPECT_NE(e.find(w), std::string::npos) << text << ": " << e;
}

TEST(TeamSpecTest, DefaultsOfBothKinds) {
  const TeamSpec a = ParseTeam("cmu99");
  EXPECT_EQ(a.kind, TeamKind::kCmu99);
  EXPECT_EQ(a.breakaway.ToString(), ParseStrategy("s1", Role::kStriker).ToString());
  EXPECT_EQ(a.breakaway.ToString(), "imbbop(margin=1,steal=6)");
  EXPECT_EQ(a.ToString(), "cmu99");
  EXPECT_EQ(a.Label(), "cmu99");
  for (const ParamSpec& p : TeamParams(TeamKind::kCmu99))
    EXPECT_EQ(a.params.at(p.name), p.default_value);
  EXPECT_EQ(a.params.at("better_shot_diff"), 5.0);  // CP_better_shot_cyc_diff
  EXPECT_EQ(a.params.at("kick_away"), 3.0);         // the paper's T = 3

  const TeamSpec b = ParseTeam("cmu98");
  EXPECT_EQ(b.kind, TeamKind::kCmu98);
  EXPECT_EQ(b.breakaway.ToString(), "distance(d=17)");  // the paper: CMUnited-98 used s4
  EXPECT_EQ(b.params.at("push_up"), 15.0);
  EXPECT_EQ(b.ToString(), "cmu98");
  EXPECT_EQ(b.params.at("shot_distance"), 17.0);
  EXPECT_EQ(b.params.size(), TeamParams(TeamKind::kCmu98).size());
  EXPECT_EQ(TeamKindName(TeamKind::kCmu99), "cmu99");
  EXPECT_EQ(TeamKindName(TeamKind::kCmu98), "cmu98");
}

TEST(TeamSpecTest, NestedBreakawayAndParameters) {
  const TeamSpec s = ParseTeam("cmu99(breakaway=imbbop(margin=1,steal=6),better_shot_diff=4)");
  EXPECT_EQ(s.breakaway.name, "imbbop");
  EXPECT_EQ(s.breakaway.params.at("margin"), 1.0);
  EXPECT_EQ(s.breakaway.params.at("steal"), 6.0);
  EXPECT_EQ(s.params.at("better_shot_diff"), 4.0);
  EXPECT_EQ(s.params.at("shoot_margin"), 1.0);           // the rest at their defaults
  EXPECT_EQ(s.ToString(), "cmu99(better_shot_diff=4)");  // the default breakaway left out
  EXPECT_EQ(s.Label(), "cmu99(better_shot_diff=4)");

  const TeamSpec t = ParseTeam(" cmu99( breakaway = s2 ) ");
  EXPECT_EQ(t.breakaway.ToString(), ParseStrategy("s2", Role::kStriker).ToString());
  EXPECT_EQ(t.Label(), "cmu99(s2)");
  EXPECT_EQ(t.ToString(), "cmu99(breakaway=" + t.breakaway.ToString() + ")");

  const TeamSpec u = ParseTeam("cmu99(breakaway=imbbop(margin=2,steal=6))");
  EXPECT_EQ(u.ToString(), "cmu99(breakaway=imbbop(margin=2,steal=6))");
  EXPECT_EQ(u.Label(), u.ToString());  // no alias for it

  const TeamSpec v = ParseTeam("cmu99(breakaway=distance(d=17))");
  EXPECT_EQ(v.Label(), "cmu99(s4)");  // the alias found from the full spelling

  const TeamSpec w = ParseTeam("cmu98(breakaway=s1,max_between=2,dribble_clear=7.5)");
  EXPECT_EQ(w.params.at("max_between"), 2.0);
  EXPECT_EQ(w.params.at("dribble_clear"), 7.5);
  EXPECT_EQ(w.ToString(),
            "cmu98(breakaway=imbbop(margin=1,steal=6),max_between=2,dribble_clear=7.5)");
}

TEST(TeamSpecTest, RoundTripThroughToString) {
  for (const char* text :
       {"cmu99", "cmu98", "cmu99(breakaway=s2)", "cmu99(breakaway=s3,shoot_margin=0.5)",
        "cmu99(better_shot_diff=4,shot_range=25,kick_away=4,dribble_threshold=0,pass_threshold=1)",
        "cmu99(push_up=0)", "cmu98(push_up=22.5)", "cmu99(breakaway=distance(d=25))",
        "cmu98(breakaway=s5,far_shot_distance=28)",
        "cmu98(shot_distance=20,max_between=0,shot_range=32)",
        "cmu99(breakaway=imbbop(margin=0.25,steal=5,noise_z=0))"}) {
    const TeamSpec s = ParseTeam(text);
    const TeamSpec r = ParseTeam(s.ToString());
    EXPECT_EQ(r.ToString(), s.ToString()) << text;
    EXPECT_EQ(r.kind, s.kind) << text;
    EXPECT_EQ(r.params, s.params) << text;
    EXPECT_EQ(r.breakaway.ToString(), s.breakaway.ToString()) << text;
    EXPECT_EQ(r.breakaway.params, s.breakaway.params) << text;
  }
}

TEST(TeamSpecTest, EveryErrorIsOneLineNamingTheProblem) {
  ExpectError("cmu97", {"unknown team", "cmu97"});
  ExpectError("", {"unknown team"});
  ExpectError("cmu99(foo=1)", {"unknown parameter", "foo"});
  ExpectError("cmu98(better_shot_diff=4)", {"unknown parameter", "better_shot_diff"});  // cmu99's
  ExpectError("cmu99(shot_distance=17)", {"unknown parameter", "shot_distance"});       // cmu98's
  ExpectError("cmu99(shot_range=500)", {"shot_range", "out of range"});
  ExpectError("cmu98(push_up=-1)", {"push_up", "out of range"});
  ExpectError("cmu99(better_shot_diff=-1)", {"better_shot_diff", "out of range"});
  ExpectError("cmu98(max_between=1.5)", {"max_between", "integer"});
  ExpectError("cmu99(shoot_margin=abc)", {"shoot_margin", "not a number"});
  ExpectError("cmu99(shoot_margin=nan)", {"shoot_margin", "not a number"});
  ExpectError("cmu99(shoot_margin=)", {"shoot_margin", "not a number"});
  ExpectError("cmu99(shoot_margin=1,shoot_margin=2)", {"shoot_margin", "twice"});
  ExpectError("cmu99(breakaway=s1,breakaway=s2)", {"breakaway", "twice"});
  ExpectError("cmu99(breakaway=g1)", {"breakaway"});  // a goalie strategy
  ExpectError("cmu99(breakaway=runout(at=24))", {"breakaway", "runout"});
  ExpectError("cmu99(breakaway=nosuch)", {"breakaway", "nosuch"});
  ExpectError("cmu99(breakaway=imbbop(margin=99))", {"breakaway", "margin"});
  ExpectError("cmu99(breakaway=)", {"breakaway"});
  ExpectError("cmu99(", {"')'"});
  ExpectError("cmu99(shoot_margin=1", {"')'"});
  ExpectError("cmu99()", {"empty"});
  ExpectError("cmu99(shoot_margin)", {"shoot_margin", "'='"});
  ExpectError("cmu99(shoot_margin=1,)", {"empty parameter"});
  ExpectError("cmu99(breakaway=imbbop(margin=1)", {"unbalanced"});
  ExpectError("cmu99(breakaway=imbbop(margin=1)))", {"unbalanced"});
  ExpectError("cmu99(shoot_margin=1)x", {"')'"});
}

TEST(TeamSpecTest, ParamsHaveSaneRangesAndConfigUsesThem) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (const ParamSpec& p : TeamParams(kind)) {
      EXPECT_LE(p.min, p.default_value) << p.name;
      EXPECT_GE(p.max, p.default_value) << p.name;
      EXPECT_FALSE(p.doc.empty()) << p.name;
      EXPECT_NE(p.name, "breakaway");
    }
  }
  const detail::TeamConfig a = detail::ConfigOf(ParseTeam(
      "cmu99(better_shot_diff=4,shoot_margin=2,shot_range=25,kick_away=4,dribble_threshold=0.5,"
      "pass_threshold=1.5)"));
  EXPECT_EQ(a.kind, TeamKind::kCmu99);
  EXPECT_EQ(a.better_shot_diff, 4.0);
  EXPECT_EQ(a.shoot_margin, 2.0);
  EXPECT_EQ(a.shot_range, 25.0);
  EXPECT_EQ(a.kick_away, 4.0);
  EXPECT_EQ(a.dribble_threshold, 0.5);
  EXPECT_EQ(a.pass_threshold, 1.5);
  EXPECT_EQ(a.breakaway.name, "imbbop");
  const detail::TeamConfig b = detail::ConfigOf(ParseTeam(
      "cmu98(shot_distance=15,far_shot_distance=25,max_between=2,dribble_clear=6,shot_range=28)"));
  EXPECT_EQ(b.kind, TeamKind::kCmu98);
  EXPECT_EQ(b.shot_distance, 15.0);
  EXPECT_EQ(b.far_shot_distance, 25.0);
  EXPECT_EQ(b.max_between, 2);
  EXPECT_EQ(b.dribble_clear, 6.0);
  EXPECT_EQ(b.shot_range, 28.0);
  EXPECT_EQ(b.breakaway.ToString(), "distance(d=17)");
  EXPECT_EQ(b.push_up, 15.0);  // the default
  EXPECT_EQ(detail::ConfigOf(ParseTeam("cmu98(push_up=4)")).push_up, 4.0);
  EXPECT_EQ(detail::ConfigOf(ParseTeam("cmu99(push_up=0)")).push_up, 0.0);
  EXPECT_EQ(
      b.spec,
      "cmu98(shot_distance=15,far_shot_distance=25,max_between=2,dribble_clear=6,shot_range=28)");
}

TEST(TeamSpecTest, ActionNames) {
  EXPECT_EQ(TeamActionName(TeamAction::kNone), "none");
  EXPECT_EQ(TeamActionName(TeamAction::kMove), "move");
  EXPECT_EQ(TeamActionName(TeamAction::kPosition), "position");
  EXPECT_EQ(TeamActionName(TeamAction::kIntercept), "intercept");
  EXPECT_EQ(TeamActionName(TeamAction::kDribble), "dribble");
  EXPECT_EQ(TeamActionName(TeamAction::kPass), "pass");
  EXPECT_EQ(TeamActionName(TeamAction::kShoot), "shoot");
  EXPECT_EQ(TeamActionName(TeamAction::kBreakaway), "breakaway");
  EXPECT_EQ(TeamActionName(TeamAction::kClear), "clear");
  EXPECT_EQ(TeamActionName(TeamAction::kHold), "hold");
  EXPECT_EQ(TeamActionName(TeamAction::kCatch), "catch");
  EXPECT_EQ(TeamActionName(TeamAction::kTackle), "tackle");
}

TEST(TeamSpecTest, MakeTeamBuildsElevenStartedMembers) {
  const Params params = Params::Rcss19();
  for (const char* text : {"cmu99", "cmu99(breakaway=s2)", "cmu98"}) {
    const TeamSpec spec = ParseTeam(text);
    const auto team = MakeTeam(spec, params);
    ASSERT_EQ(team.size(), 11u) << text;
    for (std::size_t i = 0; i < team.size(); ++i) {
      ASSERT_NE(team[i], nullptr);
      EXPECT_TRUE(team[i]->started());
      EXPECT_EQ(team[i]->Spec(), spec.ToString() + "#" + std::to_string(i + 1));
      const auto* m = dynamic_cast<const TeamMember*>(team[i].get());
      ASSERT_NE(m, nullptr) << text << " #" << i + 1;
      EXPECT_EQ(m->last_decision().time, -1);  // before its first Act
    }
  }
  // a breakaway that is no striker strategy is refused
  TeamSpec bad = ParseTeam("cmu99");
  bad.breakaway = ParseStrategy("g1", Role::kGoalie);
  EXPECT_THROW(MakeTeam(bad, params), StrategyError);
}

}  // namespace
}  // namespace imbbop::agent
