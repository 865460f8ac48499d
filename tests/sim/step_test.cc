// Focused behaviours of the step and the commands, rcss19 with noise off (rcssserver.md's
// "Check" numbers, the kickable boundary, the speed clip, catches, goals).
#include <array>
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

// rcss19 with every noise rate 0
Params NoNoise() {
  Params p = Params::Rcss19();
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

// an empty world in play_on, the ball at the centre at rest
World PlayOn(const Params& p, std::uint64_t seed = 1) {
  World w = MakeWorld(p, seed);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  return w;
}

constexpr int kL1 = SlotOf(Side::kLeft, 1);
constexpr int kL2 = SlotOf(Side::kLeft, 2);
constexpr int kR1 = SlotOf(Side::kRight, 1);

// --- dash and turn (rcssserver.md "Dash ... Check", "Turn ... Check") ---

TEST(StepTest, DashFromRestMatchesCheckNumbers) {
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {-20.0, 10.0}, 0.0);
  TrainerMoveBall(w, {20.0, -20.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));
  Step(p, w);
  const Player& pl = w.players[kL1];
  // accel 0.6 from rest: the player moves by 0.6, then vel = 0.6 * player_decay = 0.24
  EXPECT_NEAR(pl.pos.x, -20.0 + 0.6, 1e-12);
  EXPECT_NEAR(pl.pos.y, 10.0, 1e-12);
  EXPECT_NEAR(pl.vel.x, 0.24, 1e-12);
  EXPECT_NEAR(pl.vel.y, 0.0, 1e-12);
  // 8000 - 100 (dash) + 45 (stamina_inc_max * recovery 1)
  EXPECT_NEAR(pl.stamina, 7945.0, 1e-9);
  EXPECT_NEAR(pl.effort, 1.0, 1e-12);
  EXPECT_NEAR(pl.recovery, 1.0, 1e-12);
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));
  Step(p, w);
  // (0.24 + 0.6) * 0.4
  EXPECT_NEAR(w.players[kL1].vel.x, 0.336, 1e-12);
  EXPECT_NEAR(w.players[kL1].pos.x, -20.0 + 0.6 + 0.84, 1e-12);
  EXPECT_NEAR(w.players[kL1].stamina, 7945.0 - 100.0 + 45.0, 1e-9);
}

TEST(StepTest, TurnIsSlowedByInertiaAsInCheckNumbers) {
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {-20.0, 10.0}, 0.0);
  TrainerMoveBall(w, {20.0, -20.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));
  Step(p, w);
  ASSERT_NEAR(w.players[kL1].vel.r(), 0.24, 1e-12);
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Turn(180.0)));
  // the turn sets the next body at once and commits it at the step
  EXPECT_EQ(w.players[kL1].body, 0.0);
  Step(p, w);
  // 180 / (1 + 5 * 0.24) = 81.818 deg
  EXPECT_NEAR(w.players[kL1].body, 180.0 / 2.2, 1e-9);
  EXPECT_NEAR(w.players[kL1].body, 81.818, 1e-3);
  // a moment beyond maxmoment is clipped: 400 acts as 180 (at the current |vel| 0.096)
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Turn(400.0)));
  const double v = w.players[kL1].vel.r();
  Step(p, w);
  EXPECT_NEAR(w.players[kL1].body, NormalizeDeg(180.0 / 2.2 + 180.0 / (1.0 + 5.0 * v)), 1e-9);
}

// --- one body command per cycle ---

TEST(StepTest, OnlyTheFirstBodyCommandOfACycleCounts) {
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w, {-0.3, 0.7});  // kickable, and clear of the dash's path
  ASSERT_TRUE(Kickable(p, w, kL1));
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));
  EXPECT_FALSE(ApplyBody(p, w, kL1, BodyCommand::Turn(90.0)));
  EXPECT_FALSE(ApplyBody(p, w, kL1, BodyCommand::Kick(100.0, 0.0)));
  EXPECT_FALSE(ApplyBody(p, w, kL1, BodyCommand::Dash(30.0, 90.0)));
  EXPECT_EQ(w.ball.accel, (Vec2{0.0, 0.0}));  // the refused kick did not push the ball
  Step(p, w);
  const Player& pl = w.players[kL1];
  EXPECT_EQ(pl.body, 0.0);             // the turn was ignored
  EXPECT_NEAR(pl.vel.x, 0.24, 1e-12);  // the first dash acted, the second did not
  EXPECT_NEAR(pl.vel.y, 0.0, 1e-12);
  EXPECT_EQ(pl.counts.dash, 1);
  EXPECT_EQ(pl.counts.turn, 0);
  EXPECT_EQ(pl.counts.kick, 0);
  // the next cycle accepts a body command again
  EXPECT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Turn(90.0)));
  EXPECT_FALSE(ApplyBody(p, w, kL1, BodyCommand::Turn(-90.0)));
  // turn_neck is not a body command: one per cycle besides the body command
  EXPECT_TRUE(ApplyTurnNeck(p, w, kL1, 30.0));
  EXPECT_FALSE(ApplyTurnNeck(p, w, kL1, 30.0));
}

// --- the kick (rcssserver.md "Kick ... Check") ---

TEST(StepTest, KickMatchesCheckNumbers) {
  // the player 0.5 m behind the ball, body 0, the ball at rest at the origin: one (kick 100 0)
  // then one Step leaves the ball at x = 2.58911 with speed 2.43376
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {-0.5, 0.0}, 0.0);
  TrainerMoveBall(w, {0.0, 0.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Kick(100.0, 0.0)));
  Step(p, w);
  EXPECT_NEAR(w.ball.pos.x, 2.58911, 5e-6);
  EXPECT_NEAR(w.ball.pos.y, 0.0, 1e-12);
  EXPECT_NEAR(w.ball.vel.r(), 2.43376, 5e-6);
  // the same from the formula: 100 * 0.027 * (1 - 0.25 * 0.115 / 0.7)
  const double eff = 100.0 * p.kick_power_rate *
                     (1.0 - 0.25 * (0.5 - p.player_size - p.ball_size) / p.kickable_margin);
  EXPECT_NEAR(w.ball.pos.x, eff, 1e-12);
  EXPECT_NEAR(w.ball.vel.x, eff * p.ball_decay, 1e-12);
  EXPECT_EQ(w.players[kL1].counts.kick, 1);
}

TEST(StepTest, KickableBoundaryIs1085Millimetres) {
  const Params p = NoNoise();
  ASSERT_NEAR(p.kickable_area(), 1.085, 1e-12);
  for (const double dir_deg : {0.0, 37.0, -120.0}) {
    const Vec2 at = {3.0, -4.0};
    World in = PlayOn(p);
    AddPlayer(p, in, Side::kLeft, 1, false, at, 10.0);
    TrainerMoveBall(in, at + Vec2::FromPolarDeg(1.084, dir_deg));
    EXPECT_TRUE(Kickable(p, in, kL1)) << dir_deg;
    World out = PlayOn(p);
    AddPlayer(p, out, Side::kLeft, 1, false, at, 10.0);
    const Vec2 ball_out = at + Vec2::FromPolarDeg(1.086, dir_deg);
    TrainerMoveBall(out, ball_out);
    EXPECT_FALSE(Kickable(p, out, kL1)) << dir_deg;
    // a kick out of range is a body command that leaves the ball alone
    EXPECT_TRUE(ApplyBody(p, out, kL1, BodyCommand::Kick(100.0, 0.0)));
    EXPECT_EQ(out.ball.accel, (Vec2{0.0, 0.0}));
    Step(p, out);
    EXPECT_EQ(out.ball.pos, ball_out) << dir_deg;
    EXPECT_EQ(out.ball.vel, (Vec2{0.0, 0.0})) << dir_deg;
    // the same kick in range moves it
    EXPECT_TRUE(ApplyBody(p, in, kL1, BodyCommand::Kick(100.0, 0.0)));
    Step(p, in);
    EXPECT_GT(in.ball.vel.r(), 0.5) << dir_deg;
  }
}

// --- speed caps (rcssserver.md `_inc`: the caps apply only when accelerated) ---

TEST(StepTest, BallSpeedIsClippedOnlyWhenAccelerated) {
  const Params p = NoNoise();
  const Vec2 fast{4.5, -1.0};  // |v| = 4.61 > ball_speed_max 3
  {
    World w = PlayOn(p);
    TrainerMoveBall(w, {-20.0, 0.0}, fast);
    Step(p, w);
    EXPECT_NEAR(w.ball.pos.x, -20.0 + 4.5, 1e-12);
    EXPECT_NEAR(w.ball.pos.y, -1.0, 1e-12);
    EXPECT_NEAR(w.ball.vel.x, 4.5 * p.ball_decay, 1e-12);
    EXPECT_NEAR(w.ball.vel.y, -1.0 * p.ball_decay, 1e-12);
    Step(p, w);  // still no clip: it just decays again
    EXPECT_NEAR(w.ball.vel.r(), fast.r() * p.ball_decay * p.ball_decay, 1e-12);
  }
  {
    // the same ball kicked, however gently, is clipped to ball_speed_max before it moves
    World w = PlayOn(p);
    AddPlayer(p, w, Side::kLeft, 1, false, {-20.5, 0.0}, 0.0);
    TrainerMoveBall(w, {-20.0, 0.0}, fast);
    ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Kick(1.0, 0.0)));
    Step(p, w);
    EXPECT_NEAR((w.ball.pos - Vec2{-20.0, 0.0}).r(), p.ball_speed_max, 1e-12);
    EXPECT_NEAR(w.ball.vel.r(), p.ball_speed_max * p.ball_decay, 1e-12);
  }
}

// --- goalie catch (rcssserver.md "Catch") ---

constexpr Vec2 kGoaliePos{48.0, 2.0};  // inside the right team's penalty area
constexpr double kGoalieBody = 180.0;

// a world with the right goalie at kGoaliePos and the ball at (cx, cy) in the catch frame of
// a catch toward dir (x along body + dir)
World CatchWorld(const Params& p, double cx, double cy, double dir, bool goalie = true) {
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kRight, 1, goalie, kGoaliePos, kGoalieBody);
  AddPlayer(p, w, Side::kLeft, 9, false, {20.0, 0.0}, 0.0);
  TrainerMoveBall(w, kGoaliePos + Vec2{cx, cy}.rotated(Deg2Rad(kGoalieBody + dir)));
  return w;
}

TEST(StepTest, GoalieCatchInsideTheRectangleSucceeds) {
  const Params p = NoNoise();
  // the centre, the rectangle's far corners just inside (1.19, +-0.49), and points close to
  // the near edge
  const double cases[][2] = {{0.6, 0.0}, {1.19, 0.49}, {1.19, -0.49}, {0.4, 0.45}, {0.4, -0.45}};
  for (const auto& c : cases) {
    World w = CatchWorld(p, c[0], c[1], 0.0);
    Events ev;
    ASSERT_TRUE(ApplyBody(p, w, kR1, BodyCommand::Catch(0.0), &ev));
    EXPECT_TRUE(ev.caught) << c[0] << "," << c[1];
    EXPECT_EQ(w.ball_catcher, kR1);
    EXPECT_EQ(w.play_mode, PlayMode::kFreeKickRight);
    EXPECT_EQ(w.players[kR1].catch_ban, static_cast<int>(p.catch_ban_cycle));
    EXPECT_EQ(w.players[kR1].counts.catch_, 1);
    Step(p, w);
    // the held ball sits at goalie + polar(player_size + ball_size, body), at rest
    const Player& g = w.players[kR1];
    const Vec2 held = g.pos + Vec2::FromPolarDeg(p.player_size + p.ball_size, g.body);
    EXPECT_NEAR(w.ball.pos.x, held.x, 1e-9);
    EXPECT_NEAR(w.ball.pos.y, held.y, 1e-9);
    EXPECT_EQ(w.ball.vel, (Vec2{0.0, 0.0}));
    EXPECT_EQ(w.ball_catcher, kR1);
  }
}

TEST(StepTest, GoalieCatchOutsideTheRectangleFailsAndStillStartsTheBan) {
  const Params p = NoNoise();
  // beyond the length, beyond the half width on both sides, behind the goalie
  const double cases[][2] = {{1.25, 0.0}, {0.6, 0.55}, {0.6, -0.55}, {-0.45, 0.0}};
  for (const auto& c : cases) {
    World w = CatchWorld(p, c[0], c[1], 0.0);
    const Vec2 ball = w.ball.pos;
    Events ev;
    ApplyBody(p, w, kR1, BodyCommand::Catch(0.0), &ev);
    EXPECT_FALSE(ev.caught) << c[0] << "," << c[1];
    EXPECT_EQ(w.ball_catcher, -1);
    EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
    EXPECT_EQ(w.players[kR1].catch_ban, static_cast<int>(p.catch_ban_cycle));
    Step(p, w);
    EXPECT_EQ(w.ball.pos, ball);  // a miss outside the area does not touch the ball
    EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  }
}

TEST(StepTest, CatchRectangleIsRotatedByTheCatchDirection) {
  const Params p = NoNoise();
  // the ball 1.0 m away at 60 deg from the body: outside the rectangle of (catch 0)
  // (frame y = sin 60 = 0.87 > 0.5), inside that of (catch 60)
  const Vec2 rel = Vec2::FromPolarDeg(1.0, 60.0);
  World miss = CatchWorld(p, rel.x, rel.y, 0.0);
  Events ev_miss;
  ApplyBody(p, miss, kR1, BodyCommand::Catch(0.0), &ev_miss);
  EXPECT_FALSE(ev_miss.caught);
  World hit = CatchWorld(p, rel.x, rel.y, 0.0);
  Events ev_hit;
  ApplyBody(p, hit, kR1, BodyCommand::Catch(60.0), &ev_hit);
  EXPECT_TRUE(ev_hit.caught);
  EXPECT_EQ(hit.ball_catcher, kR1);
  // the direction is clipped to +-90: (catch 150) acts as (catch 90), so a ball at 150 deg is
  // not caught while one at 90 deg is
  World at150 = CatchWorld(p, 0.8, 0.0, 150.0);
  Events ev150;
  ApplyBody(p, at150, kR1, BodyCommand::Catch(150.0), &ev150);
  EXPECT_FALSE(ev150.caught);
  World at90 = CatchWorld(p, 0.8, 0.0, 90.0);
  Events ev90;
  ApplyBody(p, at90, kR1, BodyCommand::Catch(150.0), &ev90);
  EXPECT_TRUE(ev90.caught);
}

TEST(StepTest, CatchBanRefusesCatchesForCatchBanCycles) {
  // as the catch_ban_repeat trace: a missed catch at cycle 1, catches at cycles 2..5 refused,
  // the catch at cycle 6 succeeds
  const Params p = NoNoise();
  World w = CatchWorld(p, 1.0, 0.0, 0.0);
  Events ev;
  ApplyBody(p, w, kR1, BodyCommand::Catch(90.0), &ev);
  EXPECT_FALSE(ev.caught);
  for (int i = 1; i < static_cast<int>(p.catch_ban_cycle); ++i) {
    Step(p, w);
    ApplyBody(p, w, kR1, BodyCommand::Catch(0.0), &ev);
    EXPECT_FALSE(ev.caught) << "attempt " << i << " after the miss";
    EXPECT_EQ(w.ball_catcher, -1);
    EXPECT_EQ(w.players[kR1].catch_ban, static_cast<int>(p.catch_ban_cycle) - i);
  }
  Step(p, w);
  EXPECT_EQ(w.players[kR1].catch_ban, 0);
  ApplyBody(p, w, kR1, BodyCommand::Catch(0.0), &ev);
  EXPECT_TRUE(ev.caught);
  EXPECT_EQ(w.ball_catcher, kR1);
}

TEST(StepTest, FieldPlayersCatchDoesNothing) {
  const Params p = NoNoise();
  World with = CatchWorld(p, 0.6, 0.0, 0.0, /*goalie=*/false);
  World without = with;
  Events ev;
  ApplyBody(p, with, kR1, BodyCommand::Catch(0.0), &ev);
  EXPECT_FALSE(ev.caught);
  EXPECT_EQ(with.ball_catcher, -1);
  EXPECT_EQ(with.players[kR1].catch_ban, 0);
  EXPECT_EQ(with.players[kR1].counts.catch_, 0);
  EXPECT_EQ(with.play_mode, PlayMode::kPlayOn);
  Step(p, with);
  Step(p, without);
  // the whole state (positions, modes, ban, generator) is as if nothing had been sent
  EXPECT_EQ(Hash(with), Hash(without));
}

// --- goals (rcssserver.md "Goal") ---

struct GoalCase {
  Vec2 from;
  Vec2 vel;
  Side scorer;
  PlayMode after;
  std::array<int, 2> score;
};

TEST(StepTest, BallRollingIntoAGoalScores) {
  const Params p = NoNoise();
  const GoalCase cases[] = {
      {{50.0, 0.0}, {2.0, 0.0}, Side::kLeft, PlayMode::kAfterGoalLeft, {1, 0}},
      // just inside the post (goal_right_just_inside_post: crosses at y ~ 6.8)
      {{50.0, 6.8}, {2.0, 0.0}, Side::kLeft, PlayMode::kAfterGoalLeft, {1, 0}},
      {{-50.0, -3.0}, {-2.0, 0.0}, Side::kRight, PlayMode::kAfterGoalRight, {0, 1}},
  };
  const double line = Params::kPitchLength / 2.0 + p.ball_size;
  for (const GoalCase& c : cases) {
    World w = PlayOn(p);
    // one player a side, far from the ball (a team with no player gets no point)
    AddPlayer(p, w, Side::kLeft, 5, false, {0.0, 20.0}, 0.0);
    AddPlayer(p, w, Side::kRight, 5, false, {0.0, -20.0}, 180.0);
    TrainerMoveBall(w, c.from, c.vel);
    // the first step leaves the ball at |x| = 52 (< 52.585): no goal yet
    Events ev = Step(p, w);
    ASSERT_LT(std::fabs(w.ball.pos.x), line);
    EXPECT_EQ(ev.goal, Side::kNeutral);
    EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
    // the second crosses the line (|x| = 53.88)
    ev = Step(p, w);
    ASSERT_GT(std::fabs(w.ball.pos.x), line);
    EXPECT_EQ(ev.goal, c.scorer) << c.from.x << "," << c.from.y;
    EXPECT_EQ(w.score, c.score) << c.from.x << "," << c.from.y;
    EXPECT_EQ(w.play_mode, c.after) << PlayModeName(w.play_mode);
    EXPECT_EQ(ev.mode_after, c.after);
  }
}

TEST(StepTest, BallPassingOutsideThePostIsNoGoal) {
  // an untouched ball crossing the right goal line at |y| = 7.6 > 7.07 is no goal but a goal
  // kick for the right team (trace goal_kick_r_untouched)
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 5, false, {0.0, 20.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 5, false, {0.0, -20.0}, 180.0);
  TrainerMoveBall(w, {50.0, 7.6}, {2.0, 0.0});
  Events ev = Step(p, w);
  ASSERT_EQ(w.play_mode, PlayMode::kPlayOn);
  ev = Step(p, w);  // the ball reaches x = 53.88
  EXPECT_EQ(ev.goal, Side::kNeutral);
  EXPECT_EQ(w.score, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(w.play_mode, PlayMode::kGoalKickRight) << PlayModeName(w.play_mode);
}

TEST(TrainerTest, RecoverRestoresStaminaRecoveryEffortAndCapacity) {
  Params p = Params::Rcss19();
  World w = MakeWorld(p, 3);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(p, w, Side::kLeft, 9, false, {0.0, 0.0}, 0.0);
  const int s = SlotOf(Side::kLeft, 9);
  Commands c{};
  c[s].body = BodyCommand::Dash(100.0);
  for (int k = 0; k < 400; ++k) Step(p, w, c);  // to exhaustion: effort and recovery fall
  Player& pl = w.players[s];
  ASSERT_LT(pl.stamina, p.stamina_max * 0.5);
  ASSERT_LT(pl.effort, p.effort_init);
  ASSERT_LT(pl.capacity, p.stamina_capacity);
  pl.recovery = 0.7;
  TrainerRecover(p, w);
  EXPECT_EQ(pl.stamina, p.stamina_max);
  EXPECT_EQ(pl.recovery, 1.0);
  EXPECT_EQ(pl.effort, p.effort_init);
  EXPECT_EQ(pl.capacity, p.stamina_capacity);
}

// --- tackle (Player::tackle, docs/rcssserver-rules.md §2.8) ---

constexpr ForcedDraws kSucceed{1, -1, -1};
constexpr ForcedDraws kFail{0, -1, -1};

TEST(StepTest, TackleStraightAheadPushesTheBallWithTheFullTacklePower) {
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w, {0.5, 0.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kSucceed));
  // 100 * tackle_power_rate 0.027 along the body, the ball straight ahead (no angle loss)
  EXPECT_NEAR(w.ball.accel.x, 2.7, 1e-12);
  EXPECT_NEAR(w.ball.accel.y, 0.0, 1e-12);
  EXPECT_EQ(w.players[kL1].counts.tackle, 1);
  Step(p, w);
  EXPECT_NEAR(w.ball.vel.x, 2.7 * p.ball_decay, 1e-12);  // the trace's 2.538
}

TEST(StepTest, TackleSidewaysLosesPowerWithTheAngle) {
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w, {0.5, 0.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Tackle(90.0), nullptr, &kSucceed));
  // (1 - 90/180) of 2.7, toward +y (w2_tackle_free_ball: vel.y 1.269 after the decay)
  EXPECT_NEAR(w.ball.accel.x, 0.0, 1e-12);
  EXPECT_NEAR(w.ball.accel.y, 1.35, 1e-12);
  // a ball off the body's axis: the push loses 0.5 * |angle to the ball| / pi
  World w2 = PlayOn(p);
  AddPlayer(p, w2, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w2, {0.5, 0.5});
  ASSERT_TRUE(ApplyBody(p, w2, kL1, BodyCommand::Tackle(0.0), nullptr, &kSucceed));
  EXPECT_NEAR(w2.ball.accel.x, 2.7 * (1.0 - 0.5 * 0.25), 1e-12);
}

TEST(StepTest, TackleFailsBehindOutOfReachOrByTheDraw) {
  const Params p = NoNoise();
  // behind the body: tackle_back_dist 0, no tackle area at all
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {0.0, 0.0}, 180.0);
  TrainerMoveBall(w, {0.5, 0.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kSucceed));
  EXPECT_EQ(w.ball.accel, Vec2{});
  EXPECT_EQ(w.players[kL1].tackle_cycles, static_cast<int>(p.tackle_cycles));
  // beyond tackle_dist ahead: failure probability >= 1
  World w2 = PlayOn(p);
  AddPlayer(p, w2, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w2, {2.0, 0.0});
  ApplyBody(p, w2, kL1, BodyCommand::Tackle(0.0), nullptr, &kSucceed);
  EXPECT_EQ(w2.ball.accel, Vec2{});
  // within reach, but the draw fails
  World w3 = PlayOn(p);
  AddPlayer(p, w3, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w3, {0.5, 0.0});
  ApplyBody(p, w3, kL1, BodyCommand::Tackle(0.0), nullptr, &kFail);
  EXPECT_EQ(w3.ball.accel, Vec2{});
  EXPECT_EQ(w3.players[kL1].counts.tackle, 1);
}

TEST(StepTest, ASuccessfulTackleInAStoppageLeavesTheBall) {
  const Params p = NoNoise();
  World w = MakeWorld(p, 1);
  TrainerChangeMode(p, w, PlayMode::kFreeKickFaultLeft);
  AddPlayer(p, w, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w, {0.5, 0.0});
  ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kSucceed);
  EXPECT_EQ(w.ball.accel, Vec2{});
  // catch_fault is not among those modes
  World w2 = MakeWorld(p, 1);
  TrainerChangeMode(p, w2, PlayMode::kCatchFaultLeft);
  AddPlayer(p, w2, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w2, {0.5, 0.0});
  ApplyBody(p, w2, kL1, BodyCommand::Tackle(0.0), nullptr, &kSucceed);
  EXPECT_NEAR(w2.ball.accel.x, 2.7, 1e-12);
}

TEST(StepTest, ATackleBansBodyCommandsForTheNextTackleCyclesMinusOneCycles) {
  const Params p = NoNoise();
  World w = PlayOn(p);
  AddPlayer(p, w, Side::kLeft, 1, false, {0.0, 0.0}, 0.0);
  TrainerMoveBall(w, {0.5, 0.0});
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kFail));
  EXPECT_FALSE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));  // one body command a cycle
  Step(p, w);
  const int banned = static_cast<int>(p.tackle_cycles) - 1;  // 9 (w2_tackle_free_ball)
  for (int k = 0; k < banned; ++k) {
    EXPECT_GT(w.players[kL1].tackle_cycles, 0) << k;  // fullstate's 't'
    for (const BodyCommand& c : {BodyCommand::Dash(100.0), BodyCommand::Turn(30.0),
                                 BodyCommand::Kick(100.0, 0.0), BodyCommand::Tackle(0.0)}) {
      EXPECT_FALSE(ApplyBody(p, w, kL1, c)) << k;
    }
    EXPECT_TRUE(ApplyTurnNeck(p, w, kL1, 10.0)) << k;  // the neck is free
    Step(p, w);
  }
  EXPECT_EQ(w.players[kL1].tackle_cycles, 0);
  EXPECT_EQ(w.players[kL1].counts.dash, 0);
  EXPECT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Dash(100.0)));
}

}  // namespace
}  // namespace imbbop
