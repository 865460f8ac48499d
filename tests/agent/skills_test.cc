// The skills against the simulator they plan with (noise off, so plans can be checked exactly).
#include "imbbop/agent/skills.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/sim/step.h"

#include <gtest/gtest.h>

#include "imbbop/model/ball.h"
#include "imbbop/sim/formulas.h"
#include "imbbop/sim/rng.h"

namespace imbbop::agent {
namespace {

Params NoNoise(Params p) {
  p.ball_rand = p.player_rand = p.kick_rand = 0.0;
  return p;
}

constexpr int kMe = SlotOf(Side::kLeft, 9);

World OnePlayer(const Params& p, Vec2 pos, double body) {
  World w = MakeWorld(p, 1);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(p, w, Side::kLeft, 9, false, pos, body);
  return w;
}

TEST(SkillsTest, PredictBallMatchesTheSimulator) {
  const Params p = NoNoise(Params::Rcss19());
  World w = OnePlayer(p, {-40, 30}, 0);
  TrainerMoveBall(w, {0, 0}, {2.0, -1.0});
  const BallBelief start{w.ball.pos, w.ball.vel, 0};
  for (int k = 1; k <= 30; ++k) {
    Step(p, w);
    const Vec2 q = PredictBall(p, start, k);
    EXPECT_EQ(q, rcss::InertiaPoint(start.pos, start.vel, p.ball_decay, k));  // the server's series
    ASSERT_NEAR(q.x, w.ball.pos.x, 1e-9);
    ASSERT_NEAR(q.y, w.ball.pos.y, 1e-9);
  }
}

TEST(SkillsTest, GoToTurnsThenRunsAndArrives) {
  const Params p = NoNoise(Params::Rcss19());
  World w = OnePlayer(p, {0, 0}, 90.0);
  const Vec2 target{10.0, 0.0};
  // first a turn that faces the target, then dashes
  BodyCommand c = GoTo(p, ExactBelief(w, kMe).me(), target);
  ASSERT_EQ(c.kind, BodyCommand::Kind::kTurn);
  ApplyBody(p, w, kMe, c);
  Step(p, w);
  EXPECT_NEAR(NormalizeDeg(w.players[kMe].body - 0.0), 0.0, 1e-9);
  int cycles = 1;
  while (w.players[kMe].pos.dist(target) > 0.3 && cycles < 40) {
    c = GoTo(p, ExactBelief(w, kMe).me(), target);
    ApplyBody(p, w, kMe, c);
    Step(p, w);
    ++cycles;
  }
  EXPECT_LE(w.players[kMe].pos.dist(target), 0.3);
  EXPECT_LE(cycles, 13);  // 1 turn + about 10 m at up to 1 m/cycle
}

TEST(SkillsTest, InterceptionPredictionIsKeptInTheSimulator) {
  // the player follows Intercept every cycle; it reaches the ball no later than predicted (+1
  // for the turn tolerance) in at least 95% of random situations
  const Params p = NoNoise(Params::Rcss19());
  Rng rng(21);
  int reachable = 0, kept = 0;
  for (int i = 0; i < 300; ++i) {
    World w = OnePlayer(p, {rng.Uniform(-10, 10), rng.Uniform(-10, 10)}, rng.Uniform(-180, 180));
    TrainerMoveBall(w, {rng.Uniform(-15, 15), rng.Uniform(-15, 15)},
                    Vec2::FromPolar(rng.Uniform(0.0, 2.0), rng.Uniform(-kPi, kPi)));
    const double reach = p.kickable_area();
    const Belief b0 = ExactBelief(w, kMe);
    const Interception plan = PredictInterception(p, b0.me(), b0.ball(), reach);
    if (!plan.reachable) continue;
    ++reachable;
    int k = 0;
    while (!Kickable(p, w, kMe) && k <= plan.cycles + 1) {
      ApplyBody(p, w, kMe, Intercept(p, ExactBelief(w, kMe), reach * 0.9));
      Step(p, w);
      ++k;
    }
    if (Kickable(p, w, kMe)) ++kept;
  }
  ASSERT_GT(reachable, 200);
  EXPECT_GE(kept, reachable * 95 / 100) << kept << " of " << reachable;
}

TEST(SkillsTest, KickTowardGivesTheSpeedItPromises) {
  const Params p = NoNoise(Params::Era1999());
  Rng rng(5);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    World w = OnePlayer(p, {0, 0}, rng.Uniform(-180, 180));
    TrainerMoveBall(w, Vec2::FromPolar(rng.Uniform(0.45, 1.0), rng.Uniform(-kPi, kPi)),
                    Vec2::FromPolar(rng.Uniform(0.0, 0.5), rng.Uniform(-kPi, kPi)));
    const Belief b = ExactBelief(w, kMe);
    const Vec2 target{rng.Uniform(-30, 30), rng.Uniform(-30, 30)};
    double achieved = 0.0;
    const BodyCommand c = KickToward(p, b.me(), b.ball(), target, 1.2, &achieved);
    if (achieved <= 0.0) continue;
    ApplyBody(p, w, kMe, c);
    Step(p, w);
    if (w.players[kMe].collided_ball) continue;
    const Vec2 v = w.ball.vel / p.ball_decay;
    EXPECT_NEAR(v.r(), achieved, 1e-6);
    EXPECT_LE(achieved, 1.2 + 1e-12);
    // along the direction from the ball to the target
    const Vec2 u = (target - b.ball().pos).with_length(1.0);
    EXPECT_NEAR(v.dot(u), v.r(), 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(SkillsTest, HardShotIsAtLeastAsFastAsOneKickAndKeepsItsPlan) {
  // the hard shot's kicks, its set-up spots followed, end in a ball at least as fast as the
  // best single kick, at the planned speed, in the planned number of kicks
  const Params p = NoNoise(Params::Era1999());
  const model::KickPlanner planner(p);
  Rng rng(8);
  int setups = 0;
  for (int i = 0; i < 200; ++i) {
    World w = OnePlayer(p, {30, 0}, rng.Uniform(-60, 60));
    TrainerMoveBall(w,
                    Vec2{30, 0} + Vec2::FromPolar(rng.Uniform(0.45, 1.0), rng.Uniform(-kPi, kPi)));
    const Vec2 target{52.5, 5.0};
    Belief b = ExactBelief(w, kMe);
    const double one = model::OneKickSpeed(p, b.me().pos, b.me().body, b.ball().pos, b.ball().vel,
                                           (target - b.ball().pos).with_length(1.0));
    model::ShotPlan first;
    ApplyBody(p, w, kMe, HardShot(planner, b, target, 4, &first));
    ASSERT_TRUE(first.valid);
    Step(p, w);
    int kicks = 1;
    for (int done = 1; done < first.kicks; ++done) {
      ASSERT_TRUE(Kickable(p, w, kMe)) << "a set-up kick lost the ball, case " << i;
      b = ExactBelief(w, kMe);
      model::ShotPlan next;
      bool replanned = true;
      ApplyBody(p, w, kMe, FollowShot(planner, b, first, done, target, &next, &replanned));
      ASSERT_TRUE(next.valid);
      ASSERT_FALSE(replanned) << "noise off: the plan's spots stay reachable, case " << i;
      Step(p, w);
      ++kicks;
    }
    setups += first.kicks > 1;
    EXPECT_EQ(kicks, first.kicks);
    EXPECT_NEAR(w.ball.vel.r() / p.ball_decay, first.speed, 1e-6) << "case " << i;
    EXPECT_GE(w.ball.vel.r() / p.ball_decay, one - 1e-6) << "case " << i;
  }
  EXPECT_GT(setups, 20);  // era1999's weak single kick makes set-ups common
}

TEST(SkillsTest, HardShotNeedsAKickableBall) {
  const Params p = NoNoise(Params::Rcss19());
  World w = OnePlayer(p, {30, 0}, 0);
  TrainerMoveBall(w, {32, 0});
  model::ShotPlan plan;
  EXPECT_EQ(HardShot(model::KickPlanner(p), ExactBelief(w, kMe), {52.5, 0}, 4, &plan).kind,
            BodyCommand::Kind::kNone);
  EXPECT_FALSE(plan.valid);
}

TEST(SkillsTest, CatchOnlyWhenCatchableAndAllowed) {
  const Params p = NoNoise(Params::Rcss19());
  World w = MakeWorld(p, 1);
  w.play_mode = PlayMode::kPlayOn;
  const int g = SlotOf(Side::kRight, 1);
  AddPlayer(p, w, Side::kRight, 1, true, {50, 0}, 180.0);
  TrainerMoveBall(w, {49.0, 0.3});
  const Belief b = ExactBelief(w, g);
  BodyCommand c = CatchIfPossible(p, b);
  ASSERT_EQ(c.kind, BodyCommand::Kind::kCatch);
  // the catch it proposes succeeds
  World copy = w;
  ApplyBody(p, copy, g, c);
  EXPECT_EQ(copy.ball_catcher, g);
  // out of reach, banned, outside the penalty area, or not play_on: no catch
  TrainerMoveBall(w, {47.0, 0.0});
  EXPECT_EQ(CatchIfPossible(p, ExactBelief(w, g)).kind, BodyCommand::Kind::kNone);
  TrainerMoveBall(w, {49.0, 0.3});
  World banned = w;
  banned.players[g].catch_ban = 2;
  EXPECT_EQ(CatchIfPossible(p, ExactBelief(banned, g)).kind, BodyCommand::Kind::kNone);
  World goal_kick = w;
  goal_kick.play_mode = PlayMode::kGoalKickRight;
  EXPECT_EQ(CatchIfPossible(p, ExactBelief(goal_kick, g)).kind, BodyCommand::Kind::kNone);
  World far = MakeWorld(p, 1);
  far.play_mode = PlayMode::kPlayOn;
  AddPlayer(p, far, Side::kRight, 1, true, {20, 0}, 180.0);
  TrainerMoveBall(far, {19.2, 0.0});
  EXPECT_EQ(CatchIfPossible(p, ExactBelief(far, g)).kind, BodyCommand::Kind::kNone);
}

}  // namespace
}  // namespace imbbop::agent
