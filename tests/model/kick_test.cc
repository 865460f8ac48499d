// The hard-shot planner against the simulator: from many ball states, the plan executed kick by
// kick (its set-up spots followed, as the striker does) sends the ball at the speed, in the
// kicks and along the direction the plan predicted.
#include "imbbop/model/kick.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "imbbop/model/ball.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/step.h"

namespace imbbop::model {
namespace {

Params NoNoise(Params p) {
  p.ball_rand = p.player_rand = p.kick_rand = 0.0;
  return p;
}

constexpr int kSlot = SlotOf(Side::kLeft, 9);

KickState StateOf(const World& w) {
  const Player& p = w.players[kSlot];
  return {p.pos, p.vel, p.body, w.ball.pos, w.ball.vel};
}

struct Executed {
  int kicks = 0;
  double speed = 0.0;  // m/cycle as the final kick left it
  Vec2 velocity;
  Vec2 release;
};

// executes a plan from w until the final kick: its first kick, then its set-up spots followed
Executed Execute(const Params& p, World& w, Vec2 target, int max_kicks) {
  const KickPlanner planner(p);
  Executed e;
  const ShotPlan first = planner.Plan(StateOf(w), target, max_kicks);
  for (int done = 0; done < first.kicks; ++done) {
    const ShotPlan plan = done == 0 ? first : planner.Follow(StateOf(w), first, done, target);
    if (!plan.valid) return e;
    EXPECT_EQ(plan.kicks, first.kicks - done);
    // noise off: following the spots changes nothing (but rounding: a spot is stored as a
    // vector and its direction recovered from it)
    EXPECT_NEAR(plan.speed, first.speed, 1e-7);
    const Vec2 before = w.ball.pos;
    Commands c{};
    c[kSlot].body = BodyCommand::Kick(plan.first_power, plan.first_dir);
    Step(p, w, c);
    ++e.kicks;
    if (plan.kicks == 1) {
      e.release = before;
      e.velocity = w.ball.vel / p.ball_decay;
      e.speed = e.velocity.r();
      return e;
    }
  }
  return e;
}

struct Case {
  World world;
  Vec2 target;
};

// a player near (30, y) facing roughly the goal, the ball somewhere in its kickable area with a
// dribble-like velocity
std::vector<Case> Cases(const Params& p, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Case> out;
  for (int i = 0; i < n; ++i) {
    World w = MakeWorld(p, seed + i);
    w.play_mode = PlayMode::kPlayOn;
    const Vec2 me{rng.Uniform(20.0, 40.0), rng.Uniform(-15.0, 15.0)};
    const double body = rng.Uniform(-60.0, 60.0);
    AddPlayer(p, w, Side::kLeft, 9, false, me, body);
    w.players[kSlot].vel = Vec2::FromPolarDeg(rng.Uniform(0.0, 0.6), body);
    const double r = p.player_size + p.ball_size + 0.05 + rng.Uniform(0.0, p.kickable_margin - 0.1);
    const Vec2 ball = me + Vec2::FromPolarDeg(r, rng.Uniform(-180.0, 180.0));
    TrainerMoveBall(w, ball,
                    Vec2::FromPolarDeg(rng.Uniform(0.0, 0.8), body + rng.Uniform(-30, 30)));
    const Vec2 target{52.5, rng.Uniform(-6.3, 6.3)};
    out.push_back({w, target});
  }
  return out;
}

TEST(KickPlannerTest, ExecutedShotsMatchThePlan) {
  for (const Params& p : {NoNoise(Params::Era1999()), NoNoise(Params::Rcss19())}) {
    const KickPlanner planner(p);
    int n = 0, multi = 0;
    for (Case& c : Cases(p, 400, 11)) {
      const ShotPlan plan = planner.Plan(StateOf(c.world), c.target, 3);
      ASSERT_TRUE(plan.valid) << p.profile;
      World w = c.world;
      const Executed e = Execute(p, w, c.target, 3);
      ASSERT_GT(e.kicks, 0);
      // noise off: the executed shot is the plan's, kick for kick
      EXPECT_EQ(e.kicks, plan.kicks) << p.profile << " case " << n;
      EXPECT_NEAR(e.speed, plan.speed, 1e-6) << p.profile << " case " << n;
      EXPECT_NEAR(e.release.dist(plan.release), 0.0, 1e-6);
      // along the line from the release point to the target
      const double err =
          std::fabs(NormalizeDeg(e.velocity.th_deg() - (c.target - e.release).th_deg()));
      EXPECT_LT(err, 1e-4) << p.profile << " case " << n;
      multi += plan.kicks > 1;
      ++n;
    }
    EXPECT_GT(multi, 0) << "some states need set-up kicks";
  }
}

TEST(KickPlannerTest, FromRestInFrontItNearlyReachesTheIdealShot) {
  // the ball at rest just in front of a still player, 22.5 m out: four kicks come within 5% of
  // IdealShot's search (the ideal teammate's shot, whose ball starts at the best spot); rcss19's
  // one kick already arrives as soon as anything (1 kick of 2.6 vs the cap 3.0)
  const Params era = NoNoise(Params::Era1999());
  KickState s;
  s.player_pos = {30.0, 0.0};
  s.ball_pos = {30.0 + era.player_size + era.ball_size + 0.1, 0.0};
  const ShotPlan four = PlanShot(era, s, {52.5, 0.0}, 4);
  ASSERT_TRUE(four.valid);
  EXPECT_EQ(four.kicks, 4);
  EXPECT_GE(four.speed, 0.95 * IdealShot(era).speed);
  EXPECT_LE(four.speed, era.ball_speed_max + 1e-12);
  const ShotPlan one = PlanShot(era, s, {52.5, 0.0}, 1);
  EXPECT_LT(four.arrival, one.arrival - 10) << "the four kicks make up for their 3 cycles";
  const Params rcss = NoNoise(Params::Rcss19());
  s.ball_pos = {30.0 + rcss.player_size + rcss.ball_size + 0.1, 0.0};
  const ShotPlan r = PlanShot(rcss, s, {52.5, 0.0}, 4);
  EXPECT_EQ(r.kicks, 1);
  EXPECT_GT(r.speed, 2.55);
}

TEST(KickPlannerTest, MoreKicksAreNeverWorseAndAreUsedWhenFaster) {
  const Params p = NoNoise(Params::Era1999());
  const KickPlanner planner(p);
  int improved = 0;
  for (Case& c : Cases(p, 300, 5)) {
    const KickState s = StateOf(c.world);
    const ShotPlan one = planner.Plan(s, c.target, 1);
    const ShotPlan three = planner.Plan(s, c.target, 3);
    ASSERT_TRUE(three.valid);
    if (!one.valid) continue;
    EXPECT_EQ(one.kicks, 1);
    // soonest arrival first: three kicks never arrive later than one
    if (one.arrival >= 0) {
      ASSERT_GE(three.arrival, 0);
      EXPECT_LE(three.arrival, one.arrival);
      improved += three.arrival < one.arrival;
    }
  }
  EXPECT_GT(improved, 30) << "set-up kicks make a shot arrive sooner in many states";
}

TEST(KickPlannerTest, NotKickableIsInvalid) {
  const Params p = Params::Rcss19();
  KickState s;
  s.ball_pos = {p.kickable_area() + 0.01, 0.0};
  EXPECT_FALSE(PlanShot(p, s, {52.5, 0.0}).valid);
}

TEST(KickNoiseTest, LateralNoiseSdMatchesTheSimulatedSpread) {
  // balls rolling along +x from a trainer's move, movement noise only (kick_rand 0): the
  // sideways spread after 20 m is the model's, within 5% (4,000 balls per profile: the sd of an
  // sd estimate is about 1.1%)
  for (Params p : {Params::Era1999(), Params::Rcss19()}) {
    p.kick_rand = 0.0;
    const double speed = 2.5, dist = 20.0;
    const int n = *BallCycles(p, speed, dist);
    double sum2 = 0.0;
    const int kBalls = 4000;
    for (int i = 0; i < kBalls; ++i) {
      World w = MakeWorld(p, 1000 + i);
      w.play_mode = PlayMode::kPlayOn;
      TrainerMoveBall(w, {0.0, 0.0}, {speed, 0.0});
      for (int k = 0; k < n; ++k) Step(p, w);
      sum2 += w.ball.pos.y * w.ball.pos.y;
    }
    const double simulated = std::sqrt(sum2 / kBalls);
    const double model = LateralNoiseSd(p, speed, dist);
    EXPECT_NEAR(simulated, model, 0.05 * model) << p.profile;
  }
  Params off = Params::Rcss19();
  off.ball_rand = off.kick_rand = 0.0;
  EXPECT_EQ(LateralNoiseSd(off, 2.5, 20.0), 0.0);
  const Params r = Params::Rcss19();
  EXPECT_GT(LateralNoiseSd(r, 2.5, 25.0), LateralNoiseSd(r, 2.5, 15.0));
  // kick noise adds to movement noise
  Params no_kick = r;
  no_kick.kick_rand = 0.0;
  EXPECT_GT(LateralNoiseSd(r, 2.5, 20.0), LateralNoiseSd(no_kick, 2.5, 20.0));
}

TEST(KickNoiseTest, TheKickNoiseTermIsAnUpperBoundOnTheServers) {
  // full-power kicks along the body from random spots of the kickable area, ball noise off: the
  // sideways miss 15 m on (the kicked velocity's sideways error carried at its speed) spreads no
  // more than the model says (it takes the kick noise at its largest)
  Params p = Params::Rcss19();
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  Rng rng(4);
  double err2 = 0.0, model2 = 0.0;
  int balls = 0;
  for (int i = 0; i < 3000; ++i) {
    World w = MakeWorld(p, 50 + i);
    w.play_mode = PlayMode::kPlayOn;
    AddPlayer(p, w, Side::kLeft, 9, false, {0.0, 0.0}, 0.0);
    const double r = p.player_size + p.ball_size + rng.Uniform(0.0, p.kickable_margin);
    TrainerMoveBall(w, Vec2::FromPolarDeg(r, rng.Uniform(-180.0, 180.0)));
    Commands c{};
    c[kSlot].body = BodyCommand::Kick(100.0, 0.0);  // along +x: any y velocity is noise
    Step(p, w, c);
    const Vec2 v = w.ball.vel / p.ball_decay;
    const auto n = BallCycles(p, v.r(), 15.0);
    if (!n) continue;
    const double err = v.y * BallDistance(p, 1.0, *n);
    err2 += err * err;
    const double m = LateralNoiseSd(p, v.r(), 15.0);
    model2 += m * m;
    ++balls;
  }
  ASSERT_GT(balls, 2000);
  EXPECT_LT(std::sqrt(err2 / balls), std::sqrt(model2 / balls));
  EXPECT_GT(std::sqrt(err2 / balls), 0.3 * std::sqrt(model2 / balls)) << "not a loose bound";
}

}  // namespace
}  // namespace imbbop::model
