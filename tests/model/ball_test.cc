// Ball travel and kick speed models against the simulator they idealise.
#include "imbbop/model/ball.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "imbbop/model/kick.h"
#include "imbbop/sim/formulas.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/step.h"

namespace imbbop::model {
namespace {

Params NoNoise(Params p) {
  p.ball_rand = p.player_rand = p.kick_rand = 0.0;
  return p;
}

TEST(BallModelTest, DistanceMatchesTheSimulatedBall) {
  for (const Params& p : {NoNoise(Params::Rcss19()), NoNoise(Params::Era1999())}) {
    World w = MakeWorld(p, 1);
    w.play_mode = PlayMode::kPlayOn;
    TrainerMoveBall(w, {-30.0, 0.0}, {2.5, 0.0});
    for (int n = 1; n <= 40; ++n) {
      Step(p, w);
      ASSERT_NEAR(w.ball.pos.x + 30.0, BallDistance(p, 2.5, n), 1e-9) << n;
    }
  }
}

TEST(BallModelTest, CyclesAreTheFirstCycleThatCovers) {
  const Params p = Params::Rcss19();
  Rng rng(7);
  for (int i = 0; i < 5000; ++i) {
    const double v = rng.Uniform(0.1, 3.0);
    const double d = rng.Uniform(0.0, 60.0);
    const auto n = BallCycles(p, v, d);
    const double limit = v / (1.0 - p.ball_decay);
    if (d >= limit) {
      EXPECT_FALSE(n.has_value()) << v << " " << d;
      continue;
    }
    ASSERT_TRUE(n.has_value()) << v << " " << d;
    EXPECT_GE(BallDistance(p, v, *n), d - 1e-9);
    if (*n > 0) {
      EXPECT_LT(BallDistance(p, v, *n - 1), d);
    }
  }
  EXPECT_EQ(BallCycles(p, 2.0, 0.0), 0);
  EXPECT_EQ(BallCycles(p, 2.0, 2.0), 1);
  EXPECT_FALSE(BallCycles(p, 0.0, 1.0).has_value());
  // a 2.0 m/cycle ball stops short of 2 / 0.06 = 33.3 m
  EXPECT_FALSE(BallCycles(p, 2.0, 34.0).has_value());
}

TEST(BallModelTest, OneKickSpeedIsReachedInTheSimulator) {
  // the kick that the model says is the fastest along u, executed in the simulator, leaves the
  // ball moving along u at that speed
  const Params p = NoNoise(Params::Rcss19());
  Rng rng(99);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const double body = rng.Uniform(-180.0, 180.0);
    const Vec2 rel = Vec2::FromPolar(rng.Uniform(0.4, 1.05), rng.Uniform(-kPi, kPi));
    const Vec2 vel = Vec2::FromPolar(rng.Uniform(0.0, 1.0), rng.Uniform(-kPi, kPi));
    const Vec2 u = Vec2::FromPolar(1.0, rng.Uniform(-kPi, kPi));
    const Vec2 player{0.0, 0.0};
    const double s = OneKickSpeed(p, player, body, rel, vel, u);
    if (s <= 0.0 || s >= p.ball_speed_max) continue;  // capped shots are checked elsewhere
    // the kick: accel = s u - vel, as power and direction
    const Vec2 a = u * s - vel;
    const double dir_diff = std::fabs(NormalizeRad(rel.th() - Deg2Rad(body)));
    const double dist_ball = rel.r() - p.player_size - p.ball_size;
    const double rate =
        p.kick_power_rate * (1 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / p.kickable_margin);
    const double power = a.r() / rate;
    ASSERT_LE(power, p.maxpower + 1e-6);
    World w = MakeWorld(p, 1);
    w.play_mode = PlayMode::kPlayOn;
    AddPlayer(p, w, Side::kLeft, 9, false, player, body);
    TrainerMoveBall(w, rel, vel);
    ASSERT_TRUE(ApplyBody(p, w, SlotOf(Side::kLeft, 9),
                          BodyCommand::Kick(power, NormalizeDeg(a.th_deg() - body))));
    Step(p, w);
    if (w.players[SlotOf(Side::kLeft, 9)].collided_ball) continue;
    const Vec2 v_after = w.ball.vel / p.ball_decay;
    EXPECT_NEAR(v_after.r(), s, 1e-6);
    EXPECT_NEAR(v_after.dot(u), s, 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(BallModelTest, IdealShot) {
  // rcss19: one kick gives at most kick_power_rate * 100 = 2.7 < 3.0, two reach the cap
  const KickPlan r19 = IdealShot(Params::Rcss19());
  EXPECT_EQ(r19.kicks, 2);
  EXPECT_NEAR(r19.speed, 3.0, 1e-9);
  // era1999: one kick gives 1.6; two kicks keeping the ball kickable get much more
  const KickPlan e99 = IdealShot(Params::Era1999());
  EXPECT_EQ(e99.kicks, 2);
  EXPECT_GT(e99.speed, 2.0);
  EXPECT_LE(e99.speed, 2.7);
  // a strong kicker needs one kick
  Params strong = Params::Rcss19();
  strong.kick_power_rate = 0.05;
  strong.ball_accel_max = 5.0;
  EXPECT_EQ(IdealShot(strong).kicks, 1);
  EXPECT_EQ(IdealShot(strong).speed, strong.ball_speed_max);
}

TEST(BallModelTest, NotKickableMeansNoKick) {
  const Params p = Params::Rcss19();
  EXPECT_EQ(MaxKickAccel(p, {0, 0}, 0.0, {1.2, 0.0}), 0.0);
  EXPECT_GT(MaxKickAccel(p, {0, 0}, 0.0, {1.0, 0.0}), 0.0);
  // straight ahead and touching: the full kick_power_rate * maxpower
  EXPECT_NEAR(MaxKickAccel(p, {0, 0}, 0.0, {0.385, 0.0}), 2.7, 1e-12);
  // behind the player the kick is weaker (dir_diff penalty)
  EXPECT_LT(MaxKickAccel(p, {0, 0}, 0.0, {-0.385, 0.0}), 2.7 * 0.76);
}

TEST(BallModelTest, TheModelsUseTheServersFormulas) {
  for (const Params& p : {Params::Rcss19(), Params::Era1999()}) {
    const Vec2 me{3.0, -2.0};
    for (const double body : {0.0, 70.0, -150.0}) {
      for (const Vec2 rel : {Vec2{0.5, 0.1}, Vec2{-0.3, 0.6}, Vec2{0.0, -0.9}}) {
        const double dd = rcss::KickDirDiff(rel, body);
        const double dist = std::max(0.0, rcss::KickDistBall(p, rel.r()));
        // the ball model's maximum kick is the server's
        EXPECT_EQ(MaxKickAccel(p, me, body, me + rel),
                  rcss::MaxKickAccel(p, rcss::KickDirDiff(me + rel - me, body),
                                     std::max(0.0, rcss::KickDistBall(p, (me + rel - me).r()))));
        // the planner's (dir_diff from acos) agrees to rounding
        EXPECT_NEAR(KickAccelMax(p, rel, Vec2::FromPolarDeg(1.0, body)),
                    rcss::MaxKickAccel(p, dd, dist), 1e-9);
      }
    }
    // the ball travel tables are the inertia series
    const BallTravel t(p.ball_decay);
    for (const int n : {0, 1, 5, 40, 300}) {
      EXPECT_EQ(BallDistance(p, 2.0, n), rcss::InertiaDistance(2.0, p.ball_decay, n));
      EXPECT_NEAR(t.Distance(2.0, n), rcss::InertiaDistance(2.0, p.ball_decay, n), 1e-9);
    }
  }
}

}  // namespace
}  // namespace imbbop::model
