// The strategy registry, and that each strategy does what its name says.
#include "imbbop/agent/strategy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "imbbop/agent/belief.h"
#include "imbbop/agent/breakaway_report.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

TEST(StrategyRegistryTest, ThePapersStrategiesExist) {
  std::vector<std::string> names;
  for (const StrategyInfo& i : Strategies()) {
    names.push_back(i.name + "/" + std::string(RoleName(i.role)));
  }
  for (const char* n : {"imbbop/striker", "steal/striker", "margin/striker", "distance/striker",
                        "wait/goalie", "runout/goalie"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  EXPECT_EQ(ParseStrategy("s1", Role::kStriker).ToString(), "imbbop(margin=1,steal=6)");
  EXPECT_EQ(ParseStrategy("s2", Role::kStriker).ToString(), "steal(steal=6)");
  EXPECT_EQ(ParseStrategy("s3", Role::kStriker).ToString(), "margin(margin=1)");
  EXPECT_EQ(ParseStrategy("s4", Role::kStriker).ToString(), "distance(d=17)");
  EXPECT_EQ(ParseStrategy("s5", Role::kStriker).ToString(), "distance(d=25)");
  EXPECT_EQ(ParseStrategy("g1", Role::kGoalie).ToString(), "wait");
  EXPECT_EQ(ParseStrategy("g2", Role::kGoalie).ToString(), "runout(at=24)");
  EXPECT_EQ(ParseStrategy("g3", Role::kGoalie).ToString(), "runout(at=35)");
  EXPECT_EQ(ParseStrategy("s4", Role::kStriker).Label(), "s4");
  EXPECT_EQ(ParseStrategyList({"all"}, Role::kStriker).size(), 5u);
  EXPECT_EQ(ParseStrategyList({"all"}, Role::kGoalie).size(), 3u);
}

TEST(StrategyRegistryTest, ParametersAndDefaults) {
  const StrategySpec s = ParseStrategy(" imbbop( steal = 4 ) ", Role::kStriker);
  EXPECT_EQ(s.params.at("steal"), 4.0);
  EXPECT_EQ(s.params.at("margin"), 1.0);  // default kept
  EXPECT_EQ(ParseStrategy("runout(at=12.5)", Role::kGoalie).params.at("at"), 12.5);
  EXPECT_EQ(ParseStrategy("distance()", Role::kStriker).params.at("d"), 17.0);
}

TEST(StrategyRegistryTest, BadStrategiesAreClearErrors) {
  const auto message = [](const char* text, Role role) -> std::string {
    try {
      ParseStrategy(text, role);
    } catch (const StrategyError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message("nosuch", Role::kStriker).find("unknown striker strategy 'nosuch'"),
            std::string::npos);
  EXPECT_NE(message("wait", Role::kStriker).find("goalie strategy"), std::string::npos);
  EXPECT_NE(message("imbbop(foo=1)", Role::kStriker).find("unknown parameter 'foo'"),
            std::string::npos);
  EXPECT_NE(message("imbbop(steal=x)", Role::kStriker).find("not a number"), std::string::npos);
  EXPECT_NE(message("distance(d=-5)", Role::kStriker).find("out of range"), std::string::npos);
  EXPECT_NE(message("runout(at=24", Role::kGoalie).find("missing ')'"), std::string::npos);
  EXPECT_NE(message("imbbop(steal)", Role::kStriker).find("key=value"), std::string::npos);
  EXPECT_NE(message("wait(x=1)", Role::kGoalie).find("takes none"), std::string::npos);
}

// the ToString() of each spec ParseStrategyList gives for items
std::vector<std::string> Expanded(const std::vector<std::string>& items, Role role) {
  std::vector<std::string> out;
  for (const StrategySpec& s : ParseStrategyList(items, role)) out.push_back(s.ToString());
  return out;
}

// the StrategyError of ParseStrategyList(items, role), or "no error"
std::string ListError(const std::vector<std::string>& items, Role role) {
  try {
    ParseStrategyList(items, role);
  } catch (const StrategyError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StrategySweepTest, RangesExpandToEveryCombinationLastParameterFastest) {
  // registry order is margin, steal whatever order they are written in
  const std::vector<std::string> got =
      Expanded({"imbbop(steal=2:6:2,margin=-1:0:1)"}, Role::kStriker);
  EXPECT_EQ(got,
            (std::vector<std::string>{"imbbop(margin=-1,steal=2)", "imbbop(margin=-1,steal=4)",
                                      "imbbop(margin=-1,steal=6)", "imbbop(margin=0,steal=2)",
                                      "imbbop(margin=0,steal=4)", "imbbop(margin=0,steal=6)"}));
  // the example: 7 margins x 6 steals
  EXPECT_EQ(ParseStrategyList({"imbbop(margin=-3:3:1,steal=2:12:2)"}, Role::kStriker).size(), 42u);
  // a sweep next to plain specs keeps the list's order; defaults fill the rest
  EXPECT_EQ(Expanded({"s4", "distance(d=10:12:1)"}, Role::kStriker),
            (std::vector<std::string>{"distance(d=17)", "distance(d=10)", "distance(d=11)",
                                      "distance(d=12)"}));
  EXPECT_EQ(Expanded({"imbbop(steal=3:4:1)"}, Role::kStriker),
            (std::vector<std::string>{"imbbop(margin=1,steal=3)", "imbbop(margin=1,steal=4)"}));
  // HI off the grid is not included; LO == HI is one value
  EXPECT_EQ(Expanded({"runout(at=20:25:2)"}, Role::kGoalie),
            (std::vector<std::string>{"runout(at=20)", "runout(at=22)", "runout(at=24)"}));
  EXPECT_EQ(Expanded({"runout(at=20:20:1)"}, Role::kGoalie),
            (std::vector<std::string>{"runout(at=20)"}));
  // expanded specs carry no alias: their labels are their strings
  for (const StrategySpec& s : ParseStrategyList({"distance(d=10:11:1)"}, Role::kStriker)) {
    EXPECT_EQ(s.Label(), s.ToString());
  }
}

TEST(StrategySweepTest, DecimalStepsAreExact) {
  const std::vector<StrategySpec> specs =
      ParseStrategyList({"margin(margin=0:1:0.1)"}, Role::kStriker);
  ASSERT_EQ(specs.size(), 11u);  // 1 is on the grid despite 10 * 0.1 rounding
  EXPECT_EQ(specs[3].ToString(), "margin(margin=0.3)");  // not 0.30000000000000004
  EXPECT_EQ(specs[3].params.at("margin"), 0.3);
  EXPECT_EQ(specs[7].params.at("margin"), 0.7);
  EXPECT_EQ(specs[10].params.at("margin"), 1.0);
  const std::vector<std::string> neg = Expanded({"margin(margin=-0.3:0.3:0.15)"}, Role::kStriker);
  EXPECT_EQ(neg, (std::vector<std::string>{"margin(margin=-0.3)", "margin(margin=-0.15)",
                                           "margin(margin=0)", "margin(margin=0.15)",
                                           "margin(margin=0.3)"}));
}

TEST(StrategySweepTest, BadRangesAreClearErrors) {
  const auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:0)"}, Role::kStriker), "STEP must be > 0"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:-1)"}, Role::kStriker), "STEP must be > 0"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=3:0:1)"}, Role::kStriker), "LO must be <= HI"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=a:3:1)"}, Role::kStriker), "LO 'a' is not a number"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:x:1)"}, Role::kStriker), "HI 'x' is not a number"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:)"}, Role::kStriker), "STEP '' is not a number"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3)"}, Role::kStriker), "LO:HI:STEP"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:1:1)"}, Role::kStriker), "LO:HI:STEP"));
  // each value is checked against the parameter's range
  EXPECT_TRUE(
      has(ListError({"distance(d=-2:2:1)"}, Role::kStriker), "-2 is out of range [0, 120]"));
  // too many combinations, counted
  EXPECT_TRUE(has(ListError({"imbbop(margin=-50:50:1,steal=0:50:0.5)"}, Role::kStriker),
                  "expands to 10201 combinations"));
  EXPECT_TRUE(has(ListError({"distance(d=0:120:0.001)"}, Role::kStriker), "120001 values"));
  EXPECT_TRUE(has(ListError({"distance(d=0:100:1e-300)"}, Role::kStriker), "more than the 10000"));
  EXPECT_EQ(ParseStrategyList({"imbbop(margin=-49:50:1,steal=0:49.5:0.5)"}, Role::kStriker).size(),
            10000u);  // exactly the limit is fine
  // a single spec cannot stand for several strategies
  try {
    ParseStrategy("imbbop(margin=0:1:1)", Role::kStriker);
    ADD_FAILURE() << "no error";
  } catch (const StrategyError& e) {
    EXPECT_TRUE(has(e.what(), "has a range")) << e.what();
  }
}

TEST(StrategySweepTest, AParameterGivenTwiceIsAnError) {
  for (const char* text : {"imbbop(margin=1,margin=2)", "imbbop(margin=1, margin =1)",
                           "imbbop(margin=0:1:1,margin=2)"}) {
    const std::string m = ListError({text}, Role::kStriker);
    EXPECT_NE(m.find("parameter margin is given twice"), std::string::npos) << text << ": " << m;
  }
  EXPECT_THROW(ParseStrategy("runout(at=1,at=2)", Role::kGoalie), StrategyError);
}

TEST(StrategySweepTest, OneStrategyGivenTwiceIsAnError) {
  // an alias and its full string, or a sweep that covers an alias
  EXPECT_NE(ListError({"s1", "imbbop(margin=1,steal=6)"}, Role::kStriker)
                .find("'imbbop(margin=1,steal=6)' is given twice (as s1 and "
                      "imbbop(margin=1,steal=6))"),
            std::string::npos);
  EXPECT_NE(
      ListError({"g2", "runout(at=20:30:2)"}, Role::kGoalie).find("'runout(at=24)' is given twice"),
      std::string::npos);
  EXPECT_NE(ListError({"s1", "s1"}, Role::kStriker).find("is given twice"), std::string::npos);
  EXPECT_NE(ListError({"all", "s3"}, Role::kStriker).find("is given twice"), std::string::npos);
  EXPECT_NE(ListError({"margin", "margin(margin=1)"}, Role::kStriker).find("is given twice"),
            std::string::npos);
  EXPECT_EQ(ListError({"s1", "imbbop(margin=1,steal=5)"}, Role::kStriker), "no error");
}

TEST(StrategySweepTest, AllPicksTheAliasesOfTheRole) {
  std::vector<std::string> want_strikers, want_goalies;
  for (const auto& [alias, full] : Aliases()) {
    const std::string name = full.substr(0, full.find('('));
    for (const StrategyInfo& i : Strategies()) {
      if (i.name != name) continue;
      (i.role == Role::kStriker ? want_strikers : want_goalies).push_back(alias);
    }
  }
  std::vector<std::string> strikers, goalies;
  for (const StrategySpec& s : ParseStrategyList({"all"}, Role::kStriker)) {
    strikers.push_back(s.Label());
  }
  for (const StrategySpec& s : ParseStrategyList({"all"}, Role::kGoalie)) {
    goalies.push_back(s.Label());
  }
  EXPECT_EQ(strikers, want_strikers);
  EXPECT_EQ(goalies, want_goalies);
  EXPECT_EQ(strikers, (std::vector<std::string>{"s1", "s2", "s3", "s4", "s5"}));
  EXPECT_EQ(goalies, (std::vector<std::string>{"g1", "g2", "g3"}));
}

// Plays trials of striker against goalie and calls check(world, striker, goalie) every cycle.
template <class Check>
void Play(const Params& params, const std::string& s, const std::string& g, int cycles,
          std::uint64_t seed, Check check) {
  World w = MakeWorld(params, seed);
  AddPlayer(params, w, Side::kLeft, 9, false, {0, 0}, 0);
  AddPlayer(params, w, Side::kRight, 1, true, {50, 0}, 180);
  const int ks = SlotOf(Side::kLeft, 9), kg = SlotOf(Side::kRight, 1);
  auto striker = MakeAgent(params, ParseStrategy(s, Role::kStriker));
  auto goalie = MakeAgent(params, ParseStrategy(g, Role::kGoalie));
  const experiment::TrialSetup setup;
  experiment::StartTrial(params, setup, w);
  Commands cmds{};
  int trial = 0;
  for (int c = 0; c < cycles; ++c) {
    cmds[ks] = striker->Act(params, ExactBelief(w, ks));
    cmds[kg] = goalie->Act(params, ExactBelief(w, kg));
    check(w, dynamic_cast<const BreakawayStriker&>(*striker),
          dynamic_cast<const BreakawayGoalie&>(*goalie));
    Step(params, w, cmds);
    if (w.play_mode != PlayMode::kPlayOn || w.ball_catcher >= 0 || ++trial > 300) {
      experiment::StartTrial(params, setup, w);
      striker->Reset();
      goalie->Reset();
      trial = 0;
    }
  }
}

double GoalDistance(Vec2 p) {
  return p.dist({52.5, 0.0});
}

TEST(StrikerTest, DistanceStrategyNeverShootsFromBeyondItsDistance) {
  for (const char* g : {"g1", "g2", "g3"}) {
    int shots = 0;
    Play(Params::Era1999(), "distance(d=17)", g, 6000, 3,
         [&](const World& w, const auto& s, const auto&) {
           if (const auto shot = s.shot(); shot && shot->time == w.time) {
             ++shots;
             EXPECT_LE(shot->goal_distance, 17.0) << g;
             EXPECT_NEAR(shot->goal_distance, GoalDistance(w.ball.pos), 1e-9);
           }
         });
    EXPECT_GT(shots, 20) << g;
  }
}

TEST(StrikerTest, ModelStrategiesShootOnlyWhenTheirModelSaysSo) {
  // margin: shot-margin < 1, steal: cycles-to-steal < 6, imbbop: either; or at the end of the
  // dribble (within 6 m of the goal line) where every striker shoots regardless
  struct Case {
    const char* spec;
    bool use_margin, use_steal;
  };
  for (const Case c : {Case{"s1", true, true}, Case{"s2", false, true}, Case{"s3", true, false}}) {
    int shots = 0;
    Play(Params::Era1999(), c.spec, "g3", 6000, 11,
         [&](const World& w, const auto& s, const auto&) {
           const auto shot = s.shot();
           if (!shot || shot->time != w.time) return;
           ++shots;
           const bool by_margin = c.use_margin && shot->shot_margin < 1.0;
           const bool by_steal = c.use_steal && shot->cycles_to_steal < 6.0;
           const bool at_end = w.ball.pos.x > 49.5 || GoalDistance(w.ball.pos) < 9.0;
           EXPECT_TRUE(by_margin || by_steal || at_end)
               << c.spec << " margin " << shot->shot_margin << " steal " << shot->cycles_to_steal
               << " at " << w.ball.pos.x << "," << w.ball.pos.y;
         });
    EXPECT_GT(shots, 20) << c.spec;
  }
}

TEST(GoalieTest, WaitNeverLeavesItsLineBeforeTheShot) {
  int checked = 0;
  Play(Params::Era1999(), "s4", "g1", 6000, 5, [&](const World& w, const auto& s, const auto& g) {
    if (s.shot()) return;  // from the shot on it may go
    const Player& k = w.players[SlotOf(Side::kRight, 1)];
    const Vec2 goal{52.5, 0.0};
    const Vec2 axis = (w.ball.pos - goal).with_length(1.0);
    const Vec2 rel = k.pos - goal;
    // within a metre of the ball-goal line, and never more than 6 m out
    EXPECT_LE(std::fabs(rel.cross(axis)), 1.0) << w.time;
    EXPECT_LE(rel.r(), 6.0) << w.time;
    EXPECT_FALSE(g.left_line()) << w.time;
    ++checked;
  });
  EXPECT_GT(checked, 1000);
}

TEST(GoalieTest, RunoutLeavesOnlyOnceTheBallIsWithinItsDistance) {
  int left = 0;
  Play(Params::Era1999(), "s4", "runout(at=24)", 6000, 6,
       [&](const World& w, const auto& s, const auto& g) {
         if (g.left_line() && !s.shot()) {
           ++left;
           EXPECT_LE(GoalDistance(w.ball.pos), 24.0 + 1.5);  // it reacts within a cycle or so
         }
       });
  EXPECT_GT(left, 100);
}

TEST(StrategySpecTest, OptionalParametersAreWrittenOnlyWhenSet) {
  // noise_z (the noise-aware aim) is optional: the paper's strings stay as they were
  EXPECT_EQ(ParseStrategy("s1", Role::kStriker).ToString(), "imbbop(margin=1,steal=6)");
  EXPECT_EQ(ParseStrategy("s1", Role::kStriker).params.at("noise_z"), 1.96);
  EXPECT_EQ(ParseStrategy("imbbop(noise_z=0)", Role::kStriker).ToString(),
            "imbbop(margin=1,steal=6,noise_z=0)");
  EXPECT_EQ(ParseStrategy("distance(d=20,noise_z=1)", Role::kStriker).ToString(),
            "distance(d=20,noise_z=1)");
  // and a set value reads back as itself
  const StrategySpec back =
      ParseStrategy(ParseStrategy("steal(noise_z=0.5)", Role::kStriker).ToString(), Role::kStriker);
  EXPECT_EQ(back.params.at("noise_z"), 0.5);
}

TEST(TrialTest, TrialsEndForTheirReasonsAndCountOnce) {
  struct Counter : experiment::CycleObserver {
    int ends = 0, goals = 0, caught = 0, other = 0;
    int score = 0;
    World last;
    void OnCycle(const World& w) override { last = w; }
    void OnTrialEnd(const experiment::TrialRecord& t) override {
      const experiment::Outcome o = experiment::OutcomeOf(t.cause);
      ++ends;
      if (o == experiment::Outcome::kGoal) {
        ++goals;
        EXPECT_EQ(last.score[0], score + 1);  // a goal is a real goal of the referee
        EXPECT_EQ(last.play_mode, PlayMode::kAfterGoalLeft);
      } else if (o == experiment::Outcome::kCaught) {
        ++caught;
        EXPECT_EQ(last.ball_catcher, SlotOf(Side::kRight, 1));
      } else {
        ++other;
      }
      score = last.score[0];
    }
  };
  for (const char* s : {"s1", "s4", "s5"}) {
    Counter c;
    const auto r = experiment::RunPairing(Params::Era1999(), ParseStrategy(s, Role::kStriker),
                                          ParseStrategy("g3", Role::kGoalie), 20000, 9, {}, &c);
    EXPECT_EQ(r.attempts, c.ends);
    EXPECT_EQ(r.attempts, r.goals + r.caught + r.missed + r.timeouts);
    EXPECT_EQ(r.goals, c.goals);
    EXPECT_EQ(r.caught, c.caught);
    EXPECT_EQ(r.cycles, 20000);
    EXPECT_GT(r.attempts, 50);
  }
}

TEST(StudyTest, SameSeedSameResultsForAnyThreadCount) {
  experiment::StudyConfig cfg;
  cfg.strikers = ParseStrategyList({"s1", "s4"}, Role::kStriker);
  cfg.goalies = ParseStrategyList({"all"}, Role::kGoalie);
  cfg.cycles_per_pairing = 25000;
  cfg.setup.shard_cycles = 10000;  // three shards per pairing
  cfg.seed = 77;
  cfg.threads = 1;
  const auto one = experiment::RunStudy(cfg);
  cfg.threads = 4;
  const auto four = experiment::RunStudy(cfg);
  ASSERT_EQ(one.cells.size(), 6u);
  for (std::size_t i = 0; i < one.cells.size(); ++i) {
    EXPECT_EQ(one.cells[i].attempts, four.cells[i].attempts);
    EXPECT_EQ(one.cells[i].goals, four.cells[i].goals);
    EXPECT_EQ(one.cells[i].caught, four.cells[i].caught);
    EXPECT_EQ(one.cells[i].cycles, 25000);
    EXPECT_EQ(one.cells[i].shot_distance_sum, four.cells[i].shot_distance_sum);
  }
  cfg.seed = 78;
  const auto other = experiment::RunStudy(cfg);
  int differ = 0;
  for (std::size_t i = 0; i < one.cells.size(); ++i) {
    differ += one.cells[i].attempts != other.cells[i].attempts;
  }
  EXPECT_GT(differ, 0);
}

}  // namespace
}  // namespace imbbop::agent
