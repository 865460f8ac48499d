// The ideal-opponent pass model (pass.h) against the simulator, noise off (rcss19 and
// era1999), and its edge cases.
//
// Sign of pass_margin: for kPasses random passes per profile (the ball kicked from a random
// spot at a random speed that reaches the reception point 8-30 m away, one to three opponents
// around the path), every opponent is simulated on its own, twice: as the model's ideal
// opponent (the trainer moves it at player_speed_max straight to its kFirstReachable
// blocking-point, fixed at cycle 0) and as a scripted player (turn and full dashes toward the
// interception point of intercept.h, recomputed every cycle). An opponent "gets the ball" if
// it is within kickable_area of it (or collides with it) at some cycle <= the ball's cycles to
// the reception point (the trainer ends the ball's last cycle at the reception point, where
// the receiver takes it). Claims (kFirstReachable): pass_margin > 0 => no simulated opponent gets
// the ball (a bound); pass_margin <= 0 => the worst opponent, run ideally, does (tight).
// kClosestPoint is measured beside it (not a bound: its safe passes are sometimes cut out).
#include "imbbop/model/pass.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

#include "chase.h"

#include "imbbop/model/intercept.h"
#include "imbbop/sim/formulas.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/slot.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

using test::NoNoise;

using model::AgentEstimate;
using model::BlockingRule;
using model::InterceptPlayer;
using model::kNever;
using model::PassExplain;
using model::PassInput;
using model::PassModel;
using model::PassOptions;

constexpr int kPasses = 2000;  // random passes per profile
constexpr int kSlot = SlotOf(Side::kRight, 2);

struct Pass {
  Vec2 ball, reception;
  double speed = 0.0;
  int n = 0;  // opponents
  std::array<Vec2, 3> opp;
  std::array<double, 3> body{};
};

// whether opponent i, simulated alone, gets the ball by cycle last: ideal (to target at full
// speed) or scripted (turn and dash toward its interception point)
bool Gets(const Params& p, const Pass& s, int i, bool ideal, Vec2 target, int last) {
  World w = MakeWorld(p, 1);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  AddPlayer(p, w, Side::kRight, 2, false, s.opp[i], s.body[i]);
  TrainerMoveBall(w, s.ball, (s.reception - s.ball).with_length(s.speed));
  const double reach = p.kickable_area();
  model::InterceptOptions io;
  io.horizon = last;
  const model::InterceptModel im(p, io);
  for (int c = 0; c <= last; ++c) {
    const Player& pl = w.players[kSlot];
    if (pl.pos.dist(w.ball.pos) <= reach + (ideal ? 1e-6 : 0.0)) return true;
    if (c > 0 && pl.collided_ball) return true;
    if (ideal) {
      const Vec2 vel = test::IdealChaseVelocity(p, pl.pos, target, reach);
      TrainerMovePlayer(p, w, kSlot, pl.pos, nullptr, &vel);
    } else {
      const model::InterceptExplain e =
          im.Explain({AgentEstimate::Exact(pl.pos), pl.body, false}, {w.ball.pos, w.ball.vel});
      ApplyBody(p, w, kSlot, test::ChaseCommand(p, pl, e.reachable() ? e.point : w.ball.pos));
    }
    // the receiver takes the ball at the reception point in cycle last: it ends that cycle there
    if (c == last - 1) TrainerMoveBall(w, w.ball.pos, s.reception - w.ball.pos);
    Step(p, w);
    EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  }
  return false;
}

Pass RandomPass(const Params& p, Rng& rng) {
  Pass s;
  s.ball = {rng.Uniform(-20.0, 20.0), rng.Uniform(-12.0, 12.0)};
  const double d = rng.Uniform(8.0, 30.0);
  do {
    s.reception = s.ball + Vec2::FromPolar(d, rng.Uniform(-kPi, kPi));
  } while (std::fabs(s.reception.x) > 50.0 || std::fabs(s.reception.y) > 32.0);
  const double v_min = std::max(1.0, 1.3 * d * (1.0 - p.ball_decay));
  s.speed = rng.Uniform(v_min, std::max(v_min, 2.7));
  s.n = 1 + static_cast<int>(rng.Below(3));
  const Vec2 mid = (s.ball + s.reception) * 0.5;
  for (int i = 0; i < s.n; ++i) {
    s.opp[i] = mid + Vec2::FromPolar(rng.Uniform(2.0, 18.0), rng.Uniform(-kPi, kPi));
    s.body[i] = rng.Uniform(-180.0, 180.0);
  }
  return s;
}

PassExplain Evaluate(const PassModel& m, const Pass& s, std::array<InterceptPlayer, 3>& opps) {
  for (int i = 0; i < s.n; ++i) opps[i] = {AgentEstimate::Exact(s.opp[i]), s.body[i], false};
  PassInput in;
  in.ball = s.ball;
  in.speed = s.speed;
  in.reception = s.reception;
  in.receiver = {AgentEstimate::Exact(s.reception), 0.0, false};
  in.opponents = std::span<const InterceptPlayer>(opps.data(), static_cast<std::size_t>(s.n));
  return m.Explain(in);
}

void Sign(const Params& p, std::uint64_t seed) {
  PassOptions fo;
  fo.rule = BlockingRule::kFirstReachable;
  PassOptions co = fo;
  co.rule = BlockingRule::kClosestPoint;
  const PassModel first(p, fo), closest(p, co);
  Rng rng(seed);
  int safe = 0, unsafe = 0, safe_cut = 0, unsafe_cut = 0, cp_safe = 0, cp_safe_cut = 0;
  int consistent = 0, opponents = 0;
  for (int k = 0; k < kPasses; ++k) {
    const Pass s = RandomPass(p, rng);
    std::array<InterceptPlayer, 3> opps;
    const PassExplain e = Evaluate(first, s, opps);
    const PassExplain c = Evaluate(closest, s, opps);
    ASSERT_TRUE(e.reaches_reception);
    ASSERT_TRUE(e.receiver_in_time());
    const int last = static_cast<int>(e.ball_cycles);
    bool any_gets = false;
    for (int i = 0; i < s.n; ++i) {
      const model::PassOpponentExplain& o = e.opponents[static_cast<std::size_t>(i)];
      const bool ideal = Gets(p, s, i, true, o.blocking_point, last);
      const bool scripted = Gets(p, s, i, false, {}, last);
      any_gets = any_gets || ideal || scripted;
      if ((e.pass_margin > 0.0 && (ideal || scripted)) ||
          (e.pass_margin <= 0.0 && i == e.worst && !ideal))
        std::printf(
            "DBG margin %g ideal %d scripted %d ball %.17g %.17g rec %.17g %.17g speed %.17g opp "
            "%.17g %.17g bp %g %g T %g t %g last %d\n",
            e.pass_margin, ideal, scripted, s.ball.x, s.ball.y, s.reception.x, s.reception.y,
            s.speed, s.opp[i].x, s.opp[i].y, o.blocking_point.x, o.blocking_point.y, o.ball_cycles,
            o.opponent_cycles, last);
      // the same bound as intercept.h: in time at a point of the path before the reception
      // point iff it intercepts the ball before the ball gets there
      model::InterceptOptions io;
      io.horizon = last - 1;
      const double t = model::InterceptModel(p, io).Cycles(
          opps[static_cast<std::size_t>(i)], {s.ball, (s.reception - s.ball).with_length(s.speed)});
      ++opponents;
      const bool before = o.in_time && o.ball_cycles < last;
      if (before == (t != kNever)) ++consistent;
      if (before) {
        EXPECT_EQ(o.ball_cycles, t);
      }
      if (e.pass_margin <= 0.0 && i == e.worst && ideal) ++unsafe_cut;
    }
    if (e.pass_margin > 0.0) {
      ++safe;
      if (any_gets) ++safe_cut;
    } else {
      ++unsafe;
    }
    if (c.pass_margin > 0.0) {
      ++cp_safe;
      if (any_gets) ++cp_safe_cut;
    }
  }
  std::printf(
      "%s: %d passes, %d opponents; first-reachable: %d safe (%d cut out by a simulated "
      "opponent), %d unsafe (%d cut out by the worst, run ideally); closest-point: %d "
      "safe (%d cut out)\n",
      p.profile.c_str(), kPasses, opponents, safe, safe_cut, unsafe, unsafe_cut, cp_safe,
      cp_safe_cut);
  // observed (rcss19 / era1999, seeds 21 / 2121): 394 / 460 safe, none cut out; 1606 / 1540
  // unsafe, all cut out by the worst opponent run ideally; kClosestPoint: 534 / 605 safe, of
  // which 148 / 153 cut out
  EXPECT_GE(safe, 200);
  EXPECT_GE(unsafe, 200);
  EXPECT_EQ(consistent, opponents);
  EXPECT_EQ(safe_cut, 0);         // a bound
  EXPECT_EQ(unsafe_cut, unsafe);  // and tight
  EXPECT_LE(safe_cut, cp_safe_cut);
}

TEST(PassSignTest, Rcss19NoNoise) {
  Sign(NoNoise(Params::Rcss19()), 21);
}

TEST(PassSignTest, Era1999NoNoise) {
  Sign(NoNoise(Params::Era1999()), 2121);
}

PassInput Simple(std::span<const InterceptPlayer> opps) {
  PassInput in;
  in.ball = {0.0, 0.0};
  in.speed = 2.0;
  in.reception = {20.0, 0.0};
  in.receiver = {AgentEstimate::Exact({20.0, 0.0}), 0.0, false};
  in.opponents = opps;
  return in;
}

TEST(PassTest, ClosestPointValues) {
  const Params p = Params::Rcss19();
  PassOptions o;
  o.rule = BlockingRule::kClosestPoint;
  const std::array<InterceptPlayer, 1> opp = {
      InterceptPlayer{AgentEstimate::Exact({10.0, 5.0}), 0.0, false}};
  const PassExplain e = PassModel(p, o).Explain(Simple(opp));
  const model::PassOpponentExplain& x = e.opponents[0];
  EXPECT_EQ(x.blocking_point, (Vec2{10.0, 0.0}));
  EXPECT_EQ(x.ball_cycles, *model::BallCycles(p, 2.0, 10.0));
  EXPECT_EQ(x.opponent_cycles, std::ceil((5.0 - p.kickable_area()) / p.player_speed_max));
  EXPECT_EQ(e.pass_margin, x.opponent_cycles - x.ball_cycles);
  EXPECT_EQ(e.ball_cycles, *model::BallCycles(p, 2.0, 20.0));
  EXPECT_EQ(e.receiver_cycles, 0.0);
  EXPECT_EQ(e.worst, 0);
  EXPECT_EQ(e.count, 1u);
}

TEST(PassTest, FirstReachableOpponentOnThePath) {
  const Params p = Params::Rcss19();
  // an opponent standing on the path: in time, its blocking-point is where the ball first comes
  // within its reach, and the pass is not safe
  const std::array<InterceptPlayer, 1> opp = {
      InterceptPlayer{AgentEstimate::Exact({12.0, 0.0}), 0.0, false}};
  const PassExplain e = PassModel(p).Explain(Simple(opp));
  EXPECT_TRUE(e.opponents[0].in_time);
  EXPECT_LE(e.pass_margin, 0.0);
  EXPECT_FALSE(e.safe());
  EXPECT_LT(e.opponents[0].blocking_point.x, 12.0);
}

TEST(PassTest, NoOpponentsShortBallLateReceiver) {
  const Params p = Params::Rcss19();
  const PassModel m(p);
  PassExplain e = m.Explain(Simple({}));
  EXPECT_EQ(e.pass_margin, kNever);
  EXPECT_EQ(e.worst, -1);
  EXPECT_TRUE(e.safe());
  // 20 m needs more than 20 * (1 - ball_decay) = 1.2 m/cycle
  PassInput in = Simple({});
  in.speed = 1.1;
  e = m.Explain(in);
  EXPECT_FALSE(e.reaches_reception);
  EXPECT_EQ(e.ball_cycles, kNever);
  EXPECT_FALSE(e.safe());
  // the receiver 25 m from the reception point cannot be there in time for a 2 m/cycle ball
  in = Simple({});
  in.receiver = {AgentEstimate::Exact({20.0, 25.0}), 0.0, false};
  e = m.Explain(in);
  EXPECT_GT(e.receiver_cycles, e.ball_cycles);
  EXPECT_FALSE(e.safe());
  // kick_cycles delays the ball
  in = Simple({});
  in.kick_cycles = 3;
  EXPECT_EQ(m.Explain(in).ball_cycles, 2.0 + *model::BallCycles(p, 2.0, 20.0));
}

TEST(PassTest, UnseenOpponentAndGoalieReachGrow) {
  const Params p = Params::Rcss19();
  const PassModel m(p);
  // while the ball leads (margin > 0, the least lead over the path) an older sighting can only
  // shrink the lead; once an ideal opponent is in time it stays in time
  double prev = kNever;
  int decreases = 0;
  for (int age = 0; age <= 8; ++age) {
    const std::array<InterceptPlayer, 1> opp = {InterceptPlayer{{{10.0, 9.0}, age}, 0.0, false}};
    const double margin = m.Explain(Simple(opp)).pass_margin;
    if (prev > 0.0) {
      EXPECT_LE(margin, prev) << age;
    } else {
      EXPECT_LE(margin, 0.0) << age;
    }
    if (margin < prev) ++decreases;
    prev = margin;
  }
  EXPECT_GE(decreases, 3);
  EXPECT_LE(prev, 0.0);  // unseen long enough, it could be anywhere near the path
  // a goalie's catch reach is larger: never a larger lead, a smaller one somewhere
  int smaller = 0;
  for (double y = 2.0; y <= 12.0; y += 0.25) {
    const std::array<InterceptPlayer, 1> field = {
        InterceptPlayer{AgentEstimate::Exact({10.0, y}), 0.0, false}};
    const std::array<InterceptPlayer, 1> goalie = {
        InterceptPlayer{AgentEstimate::Exact({10.0, y}), 0.0, true}};
    const double f = m.Explain(Simple(field)).pass_margin;
    const double g = m.Explain(Simple(goalie)).pass_margin;
    if (f > 0.0) {
      EXPECT_LE(g, f) << y;
    }
    if (g < f) ++smaller;
  }
  EXPECT_GT(smaller, 0);
}

TEST(PassTest, RejectsBadInput) {
  const PassModel m(Params::Rcss19());
  std::array<InterceptPlayer, 12> many{};
  EXPECT_THROW(m.Explain(Simple(many)), std::invalid_argument);
  PassInput in = Simple({});
  in.speed = 0.0;
  EXPECT_THROW(m.Explain(in), std::invalid_argument);
  in = Simple({});
  in.kick_cycles = 0;
  EXPECT_THROW(m.Explain(in), std::invalid_argument);
  in = Simple({});
  in.reception = {NAN, 0.0};
  EXPECT_THROW(m.Explain(in), std::invalid_argument);
}

}  // namespace
}  // namespace imbbop
