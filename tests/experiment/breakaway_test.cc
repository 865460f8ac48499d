// The strategies inside the breakaway trial protocol: strikers shoot when their rule says so,
// goalies leave their line when theirs does, trials end for their reasons, studies are
// deterministic for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

// Plays trials of striker against goalie and calls check(world, striker, goalie) every cycle.
template <class Check>
void Play(const Params& params, const std::string& s, const std::string& g, int cycles,
          std::uint64_t seed, Check check) {
  World w = MakeWorld(params, seed);
  AddPlayer(params, w, Side::kLeft, 9, false, {0, 0}, 0);
  AddPlayer(params, w, Side::kRight, 1, true, {50, 0}, 180);
  const int ks = SlotOf(Side::kLeft, 9), kg = SlotOf(Side::kRight, 1);
  auto striker = MakeStartedAgent(params, ParseStrategy(s, Role::kStriker));
  auto goalie = MakeStartedAgent(params, ParseStrategy(g, Role::kGoalie));
  const experiment::TrialSetup setup;
  experiment::StartTrial(params, setup, w);
  Commands cmds{};
  int trial = 0;
  for (int c = 0; c < cycles; ++c) {
    cmds[ks] = striker->Act(ExactBelief(w, ks));
    cmds[kg] = goalie->Act(ExactBelief(w, kg));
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
