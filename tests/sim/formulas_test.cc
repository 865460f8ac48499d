// rcssserver's formulas (sim/formulas.h) against the step: each formula gives what a command or
// a free cycle does in the simulator (noise off, so the step's result is the formula's).
#include "imbbop/sim/formulas.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

Params NoNoise(Params p) {
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

World PlayOn(const Params& p, std::uint64_t seed = 1) {
  World w = MakeWorld(p, seed);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  return w;
}

constexpr int kL1 = SlotOf(Side::kLeft, 1);

// --- kick ---

TEST(FormulasTest, KickGivesTheBallTheKickAccel) {
  for (const Params& p : {NoNoise(Params::Rcss19()), NoNoise(Params::Era1999())}) {
    for (const double body : {0.0, 35.0, -120.0}) {
      for (const double power : {30.0, 70.0, 100.0}) {
        World w = PlayOn(p);
        const Vec2 me{-10.0, 5.0};
        AddPlayer(p, w, Side::kLeft, 1, false, me, body);
        const Vec2 rel = Vec2::FromPolarDeg(p.player_size + p.ball_size + 0.3, body + 50.0);
        TrainerMoveBall(w, me + rel);
        ASSERT_TRUE(Kickable(p, w, kL1));
        ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Kick(power, 20.0)));
        const Vec2 rpos = w.ball.pos - w.players[kL1].pos;  // rel, as the step sees it
        const double dir_diff = rcss::KickDirDiff(rpos, body);
        EXPECT_NEAR(dir_diff, Deg2Rad(50.0), 1e-12);
        const double dist_ball = rcss::KickDistBall(p, rpos.r());
        EXPECT_NEAR(dist_ball, 0.3, 1e-12);
        const double accel = rcss::KickAccel(p, power, dir_diff, dist_ball);
        // the accel the step gives the ball is the formula's, bit for bit
        EXPECT_EQ(w.ball.accel, Vec2::FromPolar(accel, Deg2Rad(20.0) + Deg2Rad(body)));
        EXPECT_DOUBLE_EQ(accel, power * rcss::KickPowerRate(p, dir_diff, dist_ball));
        if (power == p.maxpower && accel <= p.ball_accel_max) {
          EXPECT_EQ(rcss::MaxKickAccel(p, dir_diff, dist_ball), accel);
        }
        // after the step the ball has moved by it (capped at ball_accel_max)
        Step(p, w);
        EXPECT_NEAR(w.ball.pos.dist(me + rel), std::min(accel, p.ball_accel_max), 1e-12);
      }
    }
  }
}

TEST(FormulasTest, KickRateFactorAtTheBestSpotIsOne) {
  const Params p = Params::Rcss19();
  EXPECT_EQ(rcss::KickRateFactor(p, 0.0, 0.0), 1.0);
  EXPECT_EQ(rcss::KickPowerRate(p, 0.0, 0.0), p.kick_power_rate);
  // behind the player at the kickable edge: 1 - 0.25 - 0.25
  EXPECT_NEAR(rcss::KickRateFactor(p, kPi, p.kickable_margin), 0.5, 1e-15);
  EXPECT_EQ(rcss::MaxKickAccel(p, 0.0, 0.0),
            std::min(p.maxpower * p.kick_power_rate, p.ball_accel_max));
  EXPECT_GE(rcss::MaxKickAccel(p, kPi, 10.0), 0.0);  // never negative
}

// --- inertia ---

TEST(FormulasTest, ARollingBallIsWhereTheInertiaFormulaSays) {
  for (const Params& p : {NoNoise(Params::Rcss19()), NoNoise(Params::Era1999())}) {
    World w = PlayOn(p);
    const Vec2 pos0{-20.0, 3.0}, vel0{1.5, -0.5};
    TrainerMoveBall(w, pos0, vel0);
    Vec2 pos = pos0, vel = vel0;
    for (int n = 1; n <= 12; ++n) {
      Step(p, w);
      // one cycle of the step is one InertiaStep, bit for bit
      rcss::InertiaStep(pos, vel, p.ball_decay);
      EXPECT_EQ(w.ball.pos, pos) << n;
      EXPECT_EQ(w.ball.vel, vel) << n;
      // and n cycles are the closed form
      const Vec2 at = rcss::InertiaPoint(pos0, vel0, p.ball_decay, n);
      EXPECT_NEAR(w.ball.pos.x, at.x, 1e-12) << n;
      EXPECT_NEAR(w.ball.pos.y, at.y, 1e-12) << n;
      EXPECT_NEAR(w.ball.pos.dist(pos0), rcss::InertiaDistance(vel0.r(), p.ball_decay, n), 1e-12);
    }
  }
  EXPECT_EQ(rcss::InertiaDistance(2.0, 0.94, 0), 0.0);
  EXPECT_EQ(rcss::InertiaDistance(2.0, 1.0, 3), 6.0);
  EXPECT_EQ(rcss::InertiaPoint({1.0, 2.0}, {3.0, 4.0}, 0.5, 0), (Vec2{1.0, 2.0}));
}

// --- turn ---

TEST(FormulasTest, ATurnTurnsByTheEffectiveTurn) {
  const Params p = NoNoise(Params::Rcss19());
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {-20.0, 10.0}, 0.0);
  TrainerMoveBall(w, {20.0, -20.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));
  Step(p, w);
  for (const double moment : {120.0, -45.0, 400.0}) {
    const double body_rad = w.players[kL1].body_rad;
    const double speed = w.players[kL1].vel.r();
    ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Turn(moment)));
    Step(p, w);
    // the server turns in radians: normalize_angle(body + Deg2Rad(clipped) / (1 + I * speed))
    const double clipped = std::clamp(moment, p.minmoment, p.maxmoment);
    const double expected =
        NormalizeRad(body_rad + rcss::EffectiveTurn(Deg2Rad(clipped), speed, p.inertia_moment));
    EXPECT_EQ(w.players[kL1].body_rad, expected) << moment;
    EXPECT_EQ(w.players[kL1].body, Rad2Deg(expected)) << moment;
  }
  // TurnMomentFor is its inverse
  EXPECT_NEAR(rcss::EffectiveTurn(rcss::TurnMomentFor(37.0, 0.4, 5.0), 0.4, 5.0), 37.0, 1e-12);
}

// --- dash ---

TEST(FormulasTest, ADashFromRestMovesByTheDashAccel) {
  struct Case {
    Params p;
    double power, dir;
  };
  const Case cases[] = {
      {NoNoise(Params::Rcss19()), 100.0, 0.0},  {NoNoise(Params::Rcss19()), 60.0, 0.0},
      {NoNoise(Params::Rcss19()), 100.0, 90.0}, {NoNoise(Params::Rcss19()), 80.0, -135.0},
      {NoNoise(Params::Era1999()), 100.0, 0.0}, {NoNoise(Params::Era1999()), 45.0, 0.0},
  };
  for (const Case& c : cases) {
    const Params& p = c.p;
    World w = PlayOn(p);
    const Vec2 start{-20.0, 10.0};  // y > 0: no slowness on top
    AddPlayer(p, w, Side::kLeft, 1, false, start, 0.0);
    TrainerMoveBall(w, {20.0, -20.0});
    ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(c.power, c.dir)));
    Step(p, w);
    const double rate = p.omni_dash ? rcss::DashDirRate(p, c.dir) : 1.0;
    const double accel = rcss::DashAccel(p, c.power, w.players[kL1].effort, rate);
    const double moved_dir = p.omni_dash ? c.dir : 0.0;
    const Vec2 moved = w.players[kL1].pos - start;
    EXPECT_NEAR(moved.r(), std::min(accel, p.player_accel_max), 1e-12) << c.power << " " << c.dir;
    if (moved.r() > 0.0) {
      EXPECT_NEAR(NormalizeDeg(moved.th_deg() - moved_dir), 0.0, 1e-9);
    }
  }
  const Params p = Params::Rcss19();
  EXPECT_EQ(rcss::DashDirRate(p, 0.0), 1.0);
  EXPECT_NEAR(rcss::DashDirRate(p, 90.0), p.side_dash_rate, 1e-15);
  EXPECT_NEAR(rcss::DashDirRate(p, -180.0), p.back_dash_rate, 1e-15);
}

// --- goals ---

TEST(FormulasTest, TheAttackedGoalIsWhereASideScores) {
  EXPECT_EQ(rcss::OwnGoal(Side::kLeft), (Vec2{-52.5, 0.0}));
  EXPECT_EQ(rcss::OwnGoal(Side::kRight), (Vec2{52.5, 0.0}));
  EXPECT_EQ(rcss::AttackedGoal(Side::kLeft), (Vec2{52.5, 0.0}));
  EXPECT_EQ(rcss::AttackedGoal(Side::kRight), (Vec2{-52.5, 0.0}));
  const Params p = NoNoise(Params::Rcss19());
  for (const Side side : {Side::kLeft, Side::kRight}) {
    World w = PlayOn(p);
    AddPlayer(p, w, Side::kLeft, 5, false, {0.0, 20.0}, 0.0);
    AddPlayer(p, w, Side::kRight, 5, false, {0.0, -20.0}, 180.0);
    const Vec2 goal = rcss::AttackedGoal(side);
    const Vec2 from{goal.x * (50.0 / 52.5), 1.0};
    TrainerMoveBall(w, from, (goal - from).with_length(2.0));
    Side scorer = Side::kNeutral;
    for (int k = 0; k < 5 && scorer == Side::kNeutral; ++k) scorer = Step(p, w).goal;
    EXPECT_EQ(scorer, side);
    EXPECT_EQ(rcss::OwnGoal(Opponent(side)), goal);
  }
}

// --- movement limits ---

TEST(FormulasTest, PlayerLimitsBoundTheStep) {
  const Params p = NoNoise(Params::Rcss19());
  const rcss::PlayerLimits l = rcss::PlayerLimitsOf(p, 1.0);
  EXPECT_EQ(l.speed_max, p.player_speed_max);
  EXPECT_EQ(l.accel_max, rcss::DashAccel(p, p.max_dash_power, 1.0));
  EXPECT_EQ(l.decay, p.player_decay);
  EXPECT_EQ(l.turn_max, p.maxmoment);
  EXPECT_EQ(l.inertia, p.inertia_moment);
  // full dashes: each cycle's move is at most speed_max, and the 1-D recursion of the limits
  // (accelerate, cap, move, decay) is what the step does along the body
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {-30.0, 10.0}, 0.0);
  TrainerMoveBall(w, {20.0, -20.0});
  double x = -30.0, v = 0.0;
  for (int k = 0; k < 20; ++k) {
    const double before = w.players[kL1].pos.x;
    ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(p.max_dash_power)));
    Step(p, w);
    EXPECT_LE(w.players[kL1].pos.x - before, l.speed_max + 1e-12);
    v = std::min(v + l.accel_max * w.players[kL1].effort, l.speed_max);
    rcss::InertiaStep(x, v, l.decay);
    EXPECT_NEAR(w.players[kL1].pos.x, x, 1e-9) << k;
  }
}

}  // namespace
}  // namespace imbbop
