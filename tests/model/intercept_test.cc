// The ideal interception model (intercept.h) against the simulator, noise off (rcss19 and
// era1999 with ball_rand = player_rand = kick_rand = 0), and its edge cases.
//
// Soundness: for kSituations random situations per profile (a moving ball that stays on the
// pitch, one player up to 25 m away, random body), two simulated players chase the ball and the
// first cycle at which each is within kickable_area of it (or collides with it) is compared
// with ideal_intercept_cycles (Bound::kSpeed):
//  - scripted: the simulator's own turn and dash commands (full power) toward the model's
//    interception point, recomputed every cycle from its real state;
//  - ideal: the model's player made real: the trainer moves it at player_speed_max straight at
//    the interception point the model gave at cycle 0.
// Claims: neither ever gets there sooner than the model says (a lower bound); the ideal one
// gets there exactly then (the bound is tight); Bound::kDynamics (from rest) bounds the
// scripted one too and is often exact; a real player already on the ball's path and
// facing it gets there at most one cycle later.
#include "imbbop/model/intercept.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

#include "chase.h"

#include "imbbop/sim/formulas.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/slot.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

using test::NoNoise;

using model::BallState;
using model::InterceptModel;
using model::InterceptPlayer;
using model::kNever;

constexpr int kSituations = 2000;  // random chases per profile
constexpr int kMaxCycles = 60;     // the chase and the model's horizon (cycles)
constexpr int kSlot = SlotOf(Side::kLeft, 2);

enum class Chaser { kScripted, kIdeal, kStanding };

struct Situation {
  Vec2 ball, ball_vel, player;
  double body = 0.0;
};

// the first cycle (0 = now) at which the player is within reach of the ball in the simulator
// (within kickable_area + tol, or colliding with it); -1 if not within kMaxCycles
int Chase(const Params& p, const InterceptModel& m, const Situation& s, Chaser kind,
          double tol = 0.0) {
  World w = MakeWorld(p, 1);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  AddPlayer(p, w, Side::kLeft, 2, false, s.player, s.body);
  TrainerMoveBall(w, s.ball, s.ball_vel);
  const double reach = p.kickable_area();
  const InterceptPlayer me{model::AgentEstimate::Exact(s.player), s.body, false};
  const Vec2 fixed = m.Explain(me, {s.ball, s.ball_vel}).point;
  for (int c = 0; c <= kMaxCycles; ++c) {
    const Player& pl = w.players[kSlot];
    if (pl.pos.dist(w.ball.pos) <= reach + tol) return c;
    if (c > 0 && pl.collided_ball) return c;
    if (kind == Chaser::kScripted) {
      const model::InterceptExplain e = m.Explain(
          {model::AgentEstimate::Exact(pl.pos), pl.body, false}, {w.ball.pos, w.ball.vel});
      ApplyBody(p, w, kSlot, test::ChaseCommand(p, pl, e.reachable() ? e.point : w.ball.pos));
    } else if (kind == Chaser::kIdeal) {
      const Vec2 vel = test::IdealChaseVelocity(p, pl.pos, fixed, reach);
      TrainerMovePlayer(p, w, kSlot, pl.pos, nullptr, &vel);
    }
    Step(p, w);
    if (w.play_mode != PlayMode::kPlayOn) return -2;  // left the pitch: not expected
  }
  return -1;
}

// a random situation whose ball stays well on the pitch
Situation Random(const Params& p, Rng& rng) {
  for (;;) {
    Situation s;
    s.ball = {rng.Uniform(-20.0, 20.0), rng.Uniform(-12.0, 12.0)};
    s.ball_vel = Vec2::FromPolar(rng.Uniform(0.0, 2.0), rng.Uniform(-kPi, kPi));
    s.player = s.ball + Vec2::FromPolar(rng.Uniform(0.0, 25.0), rng.Uniform(-kPi, kPi));
    s.body = rng.Uniform(-180.0, 180.0);
    const Vec2 end = s.ball + s.ball_vel / (1.0 - p.ball_decay);
    if (std::fabs(end.x) < 50.0 && std::fabs(end.y) < 32.0 && std::fabs(s.player.x) < 50.0 &&
        std::fabs(s.player.y) < 32.0) {
      return s;
    }
  }
}

void Soundness(const Params& p, std::uint64_t seed) {
  model::InterceptOptions o;
  o.horizon = kMaxCycles;
  const InterceptModel m(p, o);
  Rng rng(seed);
  int reachable = 0, ideal_exact = 0, scripted_sooner = 0, ideal_sooner = 0, off_pitch = 0;
  int scripted_within2 = 0, dyn_sooner = 0, dyn_exact = 0;
  o.bound = model::Bound::kDynamics;
  const InterceptModel dyn(p, o);
  double scripted_gap = 0.0;
  for (int i = 0; i < kSituations; ++i) {
    const Situation s = Random(p, rng);
    const double t =
        m.Cycles({model::AgentEstimate::Exact(s.player), s.body, false}, {s.ball, s.ball_vel});
    const int scripted = Chase(p, m, s, Chaser::kScripted);
    const int ideal = Chase(p, m, s, Chaser::kIdeal, 1e-6);
    if (scripted == -2 || ideal == -2) ++off_pitch;
    // a lower bound: no chaser within reach before t (an unreached chase is later than any t)
    if (scripted >= 0 && scripted < t) ++scripted_sooner;
    const double td =
        dyn.Cycles({model::AgentEstimate::Exact(s.player), s.body, false}, {s.ball, s.ball_vel});
    if (scripted >= 0 && scripted < td) ++dyn_sooner;
    if (scripted >= 0 && scripted == td) ++dyn_exact;
    if (ideal >= 0 && ideal < t) ++ideal_sooner;
    if (t != kNever) {
      ++reachable;
      if (ideal == t) ++ideal_exact;
      if (scripted >= 0) {
        scripted_gap += scripted - t;
        if (scripted - t <= 2) ++scripted_within2;
      }
    }
  }
  std::printf(
      "%s: %d situations, %d reachable within %d cycles; ideal chaser exact in %d; "
      "scripted chaser: mean %.2f cycles later, within 2 cycles in %d\n",
      p.profile.c_str(), kSituations, reachable, kMaxCycles, ideal_exact, scripted_gap / reachable,
      scripted_within2);
  // observed (rcss19 / era1999, seeds 12 / 1212): all 2000 reachable within 60 cycles, the
  // ideal chaser exact in all, the scripted one 3.8 / 3.6 cycles later on average
  std::printf(
      "%s: Bound::kDynamics (from rest): scripted chaser sooner in %d, exactly then in "
      "%d\n",
      p.profile.c_str(), dyn_sooner, dyn_exact);
  EXPECT_EQ(off_pitch, 0);
  EXPECT_GE(reachable, kSituations / 2);
  EXPECT_EQ(scripted_sooner, 0);
  EXPECT_EQ(ideal_sooner, 0);
  EXPECT_EQ(ideal_exact, reachable);
  // Bound::kDynamics (turn, then dash from rest, as these players start) bounds the scripted
  // chaser too, and is often exact (observed 1477 / 1267 of 2000)
  EXPECT_EQ(dyn_sooner, 0);
  EXPECT_GE(dyn_exact, kSituations / 2);
}

TEST(InterceptSoundnessTest, Rcss19NoNoise) {
  Soundness(NoNoise(Params::Rcss19()), 12);
}

TEST(InterceptSoundnessTest, Era1999NoNoise) {
  Soundness(NoNoise(Params::Era1999()), 1212);
}

// a real player on the ball's path, facing the oncoming ball, dashing at it: at most one cycle
// later than the bound, and never sooner (200 random cases per profile)
TEST(InterceptTightnessTest, PlayerOnThePath) {
  for (const Params& p : {NoNoise(Params::Rcss19()), NoNoise(Params::Era1999())}) {
    const InterceptModel m(p, {model::Bound::kSpeed, kMaxCycles});
    Rng rng(7);
    for (int i = 0; i < 200; ++i) {
      Situation s;
      s.ball = {rng.Uniform(-20.0, 0.0), rng.Uniform(-10.0, 10.0)};
      const Vec2 u = Vec2::FromPolar(1.0, rng.Uniform(-0.5, 0.5));
      s.ball_vel = u * rng.Uniform(0.8, 2.0);
      s.player = s.ball + u * rng.Uniform(3.0, 20.0);
      s.body = (s.ball - s.player).th_deg();
      const double t =
          m.Cycles({model::AgentEstimate::Exact(s.player), s.body, false}, {s.ball, s.ball_vel});
      const int real = Chase(p, m, s, Chaser::kScripted);
      ASSERT_NE(t, kNever);
      EXPECT_GE(real, t) << p.profile << " case " << i;
      EXPECT_LE(real, t + 1) << p.profile << " case " << i;
      // standing still is never sooner (a slow ball may stop short of it: -1)
      const int standing = Chase(p, m, s, Chaser::kStanding);
      EXPECT_TRUE(standing < 0 || standing >= t) << standing << " vs " << t;
    }
  }
}

TEST(InterceptTest, BallAtRestIsDistanceOverSpeed) {
  const Params p = Params::Rcss19();
  const InterceptModel m(p);
  const double reach = p.kickable_area();
  const model::InterceptExplain e =
      m.Explain({model::AgentEstimate::Exact({0.0, 0.0}), 0.0, false}, {{10.0, 0.0}, {}});
  EXPECT_EQ(e.cycles, std::ceil((10.0 - reach) / p.player_speed_max));
  EXPECT_EQ(e.point, (Vec2{10.0, 0.0}));
  EXPECT_NEAR(e.distance, 10.0 - reach, 1e-12);
  EXPECT_LE(e.player_cycles, e.cycles);
  EXPECT_DOUBLE_EQ(e.reach, reach);
  // within reach now: 0
  EXPECT_EQ(m.Cycles({model::AgentEstimate::Exact({0.5, 0.0}), 0.0, false}, {{0.0, 0.0}, {}}), 0.0);
}

TEST(InterceptTest, HorizonAndOutOfReach) {
  const Params p = Params::Rcss19();
  const InterceptPlayer me{model::AgentEstimate::Exact({0.0, 0.0}), 0.0, false};
  const BallState rest{{10.0, 0.0}, {}};
  const double need = std::ceil((10.0 - p.kickable_area()) / p.player_speed_max);  // 9
  model::InterceptOptions o;
  o.horizon = static_cast<int>(need);
  EXPECT_EQ(InterceptModel(p, o).Cycles(me, rest), need);
  o.horizon = static_cast<int>(need) - 1;
  const model::InterceptExplain e = InterceptModel(p, o).Explain(me, rest);
  EXPECT_EQ(e.cycles, kNever);
  EXPECT_FALSE(e.reachable());
  // a ball running away at 3 m/cycle from a player 2 m behind it: it covers 50 m before it
  // stops; the player gets it after it has (all but) stopped, not within 30 cycles
  const BallState away{{2.0, 0.0}, {3.0, 0.0}};
  o.horizon = 30;
  EXPECT_EQ(InterceptModel(p, o).Cycles(me, away), kNever);
  o.horizon = 200;
  const double late = InterceptModel(p, o).Cycles(me, away);
  EXPECT_GT(late, 30.0);
  EXPECT_LT(late, 60.0);
}

TEST(InterceptTest, UnseenPlayerAndGoalieReachGrow) {
  const Params p = Params::Rcss19();
  const InterceptModel m(p);
  const BallState rest{{20.0, 0.0}, {}};
  double prev = kNever;
  for (int age = 0; age <= 6; ++age) {
    const model::InterceptExplain e = m.Explain({{{0.0, 0.0}, age}, 0.0, false}, rest);
    // the disc of radius age * player_speed_max: the best case starts that much nearer
    EXPECT_EQ(e.cycles,
              std::ceil((20.0 - p.kickable_area() - age * p.player_speed_max) / p.player_speed_max -
                        1e-12));
    EXPECT_NEAR(e.player.x, age * p.player_speed_max, 1e-12);
    EXPECT_LT(e.cycles, prev);
    prev = e.cycles;
  }
  const double field = m.Cycles({model::AgentEstimate::Exact({0.0, 0.0}), 0.0, false}, rest);
  const double goalie = m.Cycles({model::AgentEstimate::Exact({0.0, 0.0}), 0.0, true}, rest);
  EXPECT_DOUBLE_EQ(m.ReachOf({{}, 0.0, true}), model::CatchReach(p));
  EXPECT_EQ(goalie, std::ceil((20.0 - model::CatchReach(p)) / p.player_speed_max));
  EXPECT_LE(goalie, field);
}

TEST(InterceptTest, DynamicsBoundIsNoFasterThanSpeedBound) {
  const Params p = Params::Rcss19();
  const InterceptModel speed(p, {model::Bound::kSpeed, 100});
  const InterceptModel dyn(p, {model::Bound::kDynamics, 100});
  Rng rng(3);
  int slower = 0;
  for (int i = 0; i < 500; ++i) {
    const Situation s = Random(p, rng);
    const InterceptPlayer me{model::AgentEstimate::Exact(s.player), s.body, false};
    const double a = speed.Cycles(me, {s.ball, s.ball_vel});
    const double b = dyn.Cycles(me, {s.ball, s.ball_vel});
    EXPECT_GE(b, a);
    if (b > a) ++slower;
  }
  EXPECT_GT(slower, 250);  // turning and accelerating cost most situations a cycle or more
}

TEST(InterceptTest, RankAndRace) {
  const Params p = Params::Rcss19();
  const InterceptModel m(p);
  const BallState ball{{0.0, 0.0}, {1.5, 0.0}};
  // teammates behind and beside the ball; one opponent on its path
  const std::array<InterceptPlayer, 3> mates = {
      InterceptPlayer{model::AgentEstimate::Exact({-15.0, 0.0}), 0.0, false},
      InterceptPlayer{model::AgentEstimate::Exact({5.0, 8.0}), 0.0, false},
      InterceptPlayer{model::AgentEstimate::Exact({-5.0, -3.0}), 0.0, false}};
  const std::array<InterceptPlayer, 2> opps = {
      InterceptPlayer{model::AgentEstimate::Exact({30.0, 20.0}), 0.0, false},
      InterceptPlayer{model::AgentEstimate::Exact({12.0, 1.0}), 0.0, false}};
  std::array<model::InterceptRank, 3> rank;
  ASSERT_EQ(m.Rank(mates, ball, rank), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(rank[i].cycles, m.Cycles(mates[static_cast<std::size_t>(rank[i].index)], ball));
    if (i > 0) {
      EXPECT_LE(rank[i - 1].cycles, rank[i].cycles);
    }
  }
  const model::InterceptRace race = m.Race(mates, opps, ball);
  EXPECT_EQ(race.teammate.index, rank[0].index);
  EXPECT_EQ(race.teammate.cycles, rank[0].cycles);
  EXPECT_EQ(race.opponent.index, 1);
  EXPECT_EQ(race.opponent.cycles, m.Cycles(opps[1], ball));
  EXPECT_TRUE(race.opponent_first());
  // without the opponent on the path, the teammates are first
  const model::InterceptRace race2 = m.Race(mates, std::span(opps).first(1), ball);
  EXPECT_FALSE(race2.opponent_first());
  std::array<model::InterceptRank, 2> small;
  EXPECT_THROW(m.Rank(mates, ball, small), std::invalid_argument);
}

TEST(InterceptTest, RejectsBadInput) {
  const InterceptModel m(Params::Rcss19());
  EXPECT_THROW(m.Explain({{{NAN, 0.0}, 0}, 0.0, false}, {}), std::invalid_argument);
  EXPECT_THROW(m.Explain({{{0.0, 0.0}, -1}, 0.0, false}, {}), std::invalid_argument);
  EXPECT_THROW(m.Explain({}, {{0.0, 0.0}, {INFINITY, 0.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace imbbop
