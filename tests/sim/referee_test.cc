// The referee, one sub-referee at a time (src/sim/referee_*.cc), through the public step and
// trainer verbs, rcss19 with noise off: each test checks the decision and the sub-referee's own
// part of RefereeState (docs/rcssserver-rules.md §4).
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

Params NoNoise() {
  Params p = Params::Rcss19();
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

World InMode(const Params& p, PlayMode mode, Vec2 ball) {
  World w = MakeWorld(p, 1);
  TrainerMoveBall(w, ball);
  TrainerChangeMode(p, w, mode);
  return w;
}

constexpr int kL1 = SlotOf(Side::kLeft, 1);
constexpr int kL2 = SlotOf(Side::kLeft, 2);
constexpr int kR2 = SlotOf(Side::kRight, 2);
constexpr double kEps = 1.0e-10;                                      // rcssserver's EPS
constexpr double kClearRadius = Params::kKickOffClearDistance + 0.3;  // m, 9.15 + player_size

// --- BallStuckRef ---

TEST(RefereeBallStuckTest, ABallAtRestInPlayBecomesADropBallOutOfThePenaltyArea) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kPlayOn, {-45.0, 0.0});
  AddPlayer(p, w, Side::kRight, 2, false, {-42.0, 0.0}, 0.0);  // 3 m away, standing still
  const int drop_time = static_cast<int>(p.drop_ball_time);
  const Vec2 start{-45.0, 0.0};
  int steps = 0;
  while (w.ball.pos == start && steps < 2 * drop_time) {
    Step(p, w);
    ++steps;
    if (w.ball.pos == start) {
      EXPECT_GE(w.referee.ball_stuck.cycles, steps - 1);
    }
  }
  // anchored at the first analysis, then drop_ball_time cycles within 3 m of it
  EXPECT_EQ(steps, drop_time + 1);
  EXPECT_EQ(w.referee.ball_stuck.cycles, 0);
  // moved out of the left penalty area to its corner line (y = 0 counts as negative)
  EXPECT_DOUBLE_EQ(w.ball.pos.x, -(36.0 - kEps));
  EXPECT_DOUBLE_EQ(w.ball.pos.y, -(20.16 + kEps));
  // a drop ball lasts no cycle; every player within 9.15 m was cleared
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_GE(w.players[kR2].pos.dist(w.ball.pos), kClearRadius);
}

TEST(RefereeBallStuckTest, ARollingBallMovesTheAnchor) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kPlayOn, {0.0, 0.0});
  TrainerMoveBall(w, {0.0, 0.0}, {2.5, 0.0});
  for (int i = 0; i < 5; ++i) Step(p, w);
  // the ball left the 3 m circle: the anchor followed it and the count restarted
  EXPECT_GT(w.referee.ball_stuck.anchor.x, 3.0);
  EXPECT_LT(w.referee.ball_stuck.cycles, 5);
}

// --- OffsideRef (the kick-off part) ---

TEST(RefereeOffsideTest, AtKickOffEveryoneIsInTheirHalfAndTheOpponentsOutOfTheCircle) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kBeforeKickOff, {0.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 2, false, {10.0, 5.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 2, false, {-20.0, 10.0}, 180.0);
  TrainerChangeMode(p, w, PlayMode::kKickOffLeft);
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kKickOffLeft);
  // kick-off variant: the offender goes to its side of the half-way line, y kept
  EXPECT_DOUBLE_EQ(w.players[kL2].pos.x, -p.player_size);
  EXPECT_DOUBLE_EQ(w.players[kL2].pos.y, 5.0);
  // the right player goes to x = +size, then out of the centre circle
  EXPECT_GT(w.players[kR2].pos.x, 0.0);
  EXPECT_GE(w.players[kR2].pos.r(), Params::kCenterCircleRadius + p.player_size);
}

// --- FreeKickRef ---

TEST(RefereeFreeKickTest, TheTakerTouchingTheBallAgainAfterADashIsAFault) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kFreeKickLeft, {0.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 2, false, {-0.5, 0.0}, 0.0);
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0)));
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);  // the kick starts play at once
  EXPECT_TRUE(w.referee.free_kick.kick_taken);
  EXPECT_EQ(w.referee.free_kick.taker, kL2);
  Step(p, w);
  // dash after the ball until touching it again (a kick or a collision)
  int steps = 0;
  while (w.play_mode == PlayMode::kPlayOn && steps < 20) {
    if (Kickable(p, w, kL2)) {
      ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0));
    } else {
      ApplyBody(p, w, kL2, BodyCommand::Dash(100.0));
    }
    if (w.play_mode == PlayMode::kPlayOn) Step(p, w);
    ++steps;
  }
  ASSERT_EQ(w.play_mode, PlayMode::kFreeKickFaultLeft);
  // the stoppage waits, then the free kick goes to the other side
  int wait = 0;
  while (w.play_mode == PlayMode::kFreeKickFaultLeft && wait < 100) {
    Step(p, w);
    ++wait;
  }
  EXPECT_EQ(wait, 31);
  EXPECT_EQ(w.play_mode, PlayMode::kFreeKickRight);
}

TEST(RefereeFreeKickTest, ASetPlayNobodyTakesBecomesADropBall) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kKickInRight, {10.0, -34.0});
  const int drop_time = static_cast<int>(p.drop_ball_time);
  EXPECT_EQ(w.referee.free_kick.drop_timer, drop_time);
  Step(p, w);
  EXPECT_EQ(w.referee.free_kick.drop_timer, drop_time - 1);
  for (int i = 1; i < drop_time - 1; ++i) Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kKickInRight);
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_EQ(w.referee.free_kick.drop_timer, -1);
}

TEST(RefereeFreeKickTest, AGoalKickEndsWhenTheBallLeavesThePenaltyArea) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kGoalKickLeft, {-47.0, 9.16});
  AddPlayer(p, w, Side::kLeft, 2, false, {-47.5, 9.16}, 0.0);
  AddPlayer(p, w, Side::kRight, 2, false, {-45.0, 0.0}, 180.0);  // in the area: put out of it
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kGoalKickLeft);
  EXPECT_GT(w.players[kR2].pos.x, -36.0);
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(100.0, 0.0)));
  EXPECT_EQ(w.play_mode, PlayMode::kGoalKickLeft);  // the mode stays until the ball is out
  int steps = 0;
  while (w.play_mode == PlayMode::kGoalKickLeft && steps < 20) {
    Step(p, w);
    ++steps;
  }
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_GT(w.ball.pos.x, -36.0 - p.ball_size);
}

// --- TouchRef ---

TEST(RefereeTouchTest, TheLastToucherDecidesKickInAndCorner) {
  const Params p = NoNoise();
  {
    // a left kick over the touch line: kick-in right on the line
    World w = InMode(p, PlayMode::kPlayOn, {0.0, 32.0});
    AddPlayer(p, w, Side::kLeft, 2, false, {0.0, 31.5}, 90.0);
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(100.0, 0.0)));
    EXPECT_EQ(w.referee.touch.last_toucher, kL2);
    Events ev;
    for (int i = 0; i < 5 && w.play_mode == PlayMode::kPlayOn; ++i) ev = Step(p, w);
    EXPECT_EQ(w.play_mode, PlayMode::kKickInRight);
    EXPECT_TRUE(ev.out_of_play);
    EXPECT_DOUBLE_EQ(w.ball.pos.y, 34.0);
    EXPECT_EQ(w.referee.touch.last_toucher, -1);  // a set play forgets it
  }
  {
    // a right (defender's) kick over its own goal line, outside the posts: corner left
    World w = InMode(p, PlayMode::kPlayOn, {50.0, 15.0});
    AddPlayer(p, w, Side::kRight, 2, false, {49.5, 15.0}, 0.0);
    ASSERT_TRUE(ApplyBody(p, w, kR2, BodyCommand::Kick(100.0, 0.0)));
    for (int i = 0; i < 5 && w.play_mode == PlayMode::kPlayOn; ++i) Step(p, w);
    EXPECT_EQ(w.play_mode, PlayMode::kCornerKickLeft);
    EXPECT_DOUBLE_EQ(w.ball.pos.x, 52.5 - p.ckick_margin);
    EXPECT_DOUBLE_EQ(w.ball.pos.y, 34.0 - p.ckick_margin);
  }
}

TEST(RefereeTouchTest, AfterAGoalTheConcedingSideKicksOffAfterTheWait) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kPlayOn, {50.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 5, false, {0.0, 20.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 5, false, {0.0, -20.0}, 180.0);
  TrainerMoveBall(w, {50.0, 0.0}, {2.0, 0.0});
  Step(p, w);
  Step(p, w);
  ASSERT_EQ(w.play_mode, PlayMode::kAfterGoalLeft);
  EXPECT_EQ(w.referee.touch.after_goal_time, 0);
  for (int i = 0; i < 50; ++i) Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kAfterGoalLeft);
  EXPECT_EQ(w.referee.touch.after_goal_time, 50);
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kKickOffRight);
  EXPECT_EQ(w.ball.pos, (Vec2{0.0, 0.0}));
}

// --- CatchRef ---

TEST(RefereeCatchTest, CatchingATeammatesKickIsABackPass) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kPlayOn, {-40.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 1, true, {-45.0, 0.0}, 0.0);
  AddPlayer(p, w, Side::kLeft, 2, false, {-39.5, 0.0}, 180.0);
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(20.0, 0.0)));
  EXPECT_EQ(w.referee.catch_.last_passer, kL2);
  EXPECT_EQ(w.referee.catch_.before_passer, -1);
  Events ev;
  int steps = 0;
  while (!ev.caught && steps < 30) {
    Step(p, w);
    ++steps;
    const Vec2 d = w.ball.pos - w.players[kL1].pos;
    if (d.r() < 1.5) {
      ApplyBody(p, w, kL1, BodyCommand::Catch(NormalizeDeg(d.th_deg() - w.players[kL1].body)), &ev);
    }
  }
  ASSERT_TRUE(ev.caught);
  EXPECT_EQ(w.play_mode, PlayMode::kBackPassLeft);
  EXPECT_EQ(w.ball_catcher, -1);
  EXPECT_EQ(w.referee.catch_.last_passer, -1);
  // the stoppage waits, then an indirect free kick for the other side
  int wait = 0;
  while (w.play_mode == PlayMode::kBackPassLeft && wait < 100) {
    Step(p, w);
    ++wait;
  }
  EXPECT_EQ(wait, 31);
  EXPECT_EQ(w.play_mode, PlayMode::kIndirectFreeKickRight);
}

TEST(RefereeCatchTest, AHeldBallTakenOutOfTheAreaIsACatchFault) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kPlayOn, {-44.4, 0.0});
  AddPlayer(p, w, Side::kLeft, 1, true, {-45.0, 0.0}, 0.0);
  Events ev;
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Catch(0.0), &ev));
  ASSERT_TRUE(ev.caught);
  EXPECT_EQ(w.play_mode, PlayMode::kFreeKickLeft);
  EXPECT_EQ(w.ball_catcher, kL1);
  Step(p, w);
  // a goalie move outside its area carries the ball there
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Move(-30.0, 0.0)));
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kCatchFaultLeft);
  EXPECT_EQ(w.ball_catcher, -1);
  // called by the analysis' last check, after the stoppage count: it counts from the next step
  EXPECT_EQ(w.referee.catch_.catch_counter, 0);
  Step(p, w);
  EXPECT_EQ(w.referee.catch_.catch_counter, 1);
}

}  // namespace
}  // namespace imbbop
