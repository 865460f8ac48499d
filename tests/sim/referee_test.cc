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

// --- OffsideRef (offside) ---

constexpr int kL3 = SlotOf(Side::kLeft, 3);
constexpr int kL4 = SlotOf(Side::kLeft, 4);

// play_on; left's l2 about to pass from pass_from (ball 0.4 m ahead of it) with the right goalie
// r1 at (50, 0) and the right defender r2 at defender; l3 at receiver.
World OffsidePass(const Params& p, Vec2 pass_from, Vec2 defender, Vec2 receiver) {
  World w = InMode(p, PlayMode::kPlayOn, pass_from + Vec2{0.4, 0.0});
  AddPlayer(p, w, Side::kLeft, 2, false, pass_from, 0.0);
  AddPlayer(p, w, Side::kLeft, 3, false, receiver, 0.0);
  AddPlayer(p, w, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
  AddPlayer(p, w, Side::kRight, 2, false, defender, 180.0);
  return w;
}

// slot touches the ball in the next cycle: the ball put 0.5 m ahead of it, then a kick.
void Receive(const Params& p, World& w, int slot) {
  Step(p, w);
  TrainerMoveBall(w, w.players[slot].pos + Vec2{0.5, 0.0});
  ApplyBody(p, w, slot, BodyCommand::Kick(10.0, 0.0));
}

TEST(RefereeOffsideTest, APlayerBeyondTheSecondLastDefenderWhoReceivesIsOffside) {
  const Params p = NoNoise();
  World w = OffsidePass(p, {10.0, 0.0}, {20.0, -3.0}, {30.0, 5.0});
  AddPlayer(p, w, Side::kLeft, 4, false, {21.0, 5.5}, 0.0);  // beyond too, 1.1 m from l3's spot
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
  // the line is r2's x (the goalie is the last defender, the ball is behind r2): l3 and l4
  // are marked with their spot (line's x, their y) at the kick
  const OffsideRefState& r = w.referee.offside;
  ASSERT_EQ(r.n_candidates, 2);
  EXPECT_EQ(r.candidates[0].slot, kL3);
  EXPECT_EQ(r.candidates[0].pos, (Vec2{20.0, 5.0}));
  EXPECT_EQ(r.candidates[1].slot, kL4);
  EXPECT_EQ(r.last_kicker_side, Side::kLeft);
  Receive(p, w, kL3);
  EXPECT_EQ(w.play_mode, PlayMode::kOffsideLeft);
  EXPECT_EQ(w.ball.pos, (Vec2{20.0, 5.0}));  // at the spot, at rest
  EXPECT_EQ(w.ball.vel, (Vec2{}));
  EXPECT_EQ(w.kick_off_side, Side::kRight);
  EXPECT_EQ(r.n_candidates, 0);
  Step(p, w);
  // the offside team: out of 2.5 m around the spot, then offside_kick_margin behind it
  EXPECT_DOUBLE_EQ(w.players[kL3].pos.x, 20.0 - p.offside_kick_margin);
  EXPECT_DOUBLE_EQ(w.players[kL3].pos.y, 5.0);
  EXPECT_DOUBLE_EQ(w.players[kL4].pos.x, 20.0 - p.offside_kick_margin);
  EXPECT_NEAR(w.players[kL4].pos.y, 5.0 + 0.5 * 2.5 / std::sqrt(1.25), 1e-12);
  EXPECT_EQ(w.players[kR2].pos, (Vec2{20.0, -3.0}));  // the other team stays
  // 30 cycles of stoppage (the offside team cleared from the ball in the last 5), then the
  // free kick to the other team where the ball is
  int wait = 1;
  while (w.play_mode == PlayMode::kOffsideLeft && wait < 100) {
    Step(p, w);
    ++wait;
  }
  EXPECT_EQ(wait, 31);
  EXPECT_EQ(w.play_mode, PlayMode::kFreeKickRight);
  EXPECT_EQ(w.ball.pos, (Vec2{20.0, 5.0}));
  EXPECT_GE(w.players[kL3].pos.dist(w.ball.pos), kClearRadius);
  EXPECT_GE(w.players[kL4].pos.dist(w.ball.pos), kClearRadius);
}

TEST(RefereeOffsideTest, APlayerLevelWithTheSecondLastDefenderIsNotOffside) {
  const Params p = NoNoise();
  World w = OffsidePass(p, {10.0, 0.0}, {20.0, -3.0}, {20.0, 5.0});
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
  EXPECT_EQ(w.referee.offside.n_candidates, 0);
  Receive(p, w, kL3);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
}

TEST(RefereeOffsideTest, APlayerInHisOwnHalfIsNotOffside) {
  const Params p = NoNoise();
  // beyond r2 but in its own half: the line is never behind the halfway line
  World w = OffsidePass(p, {-10.0, 0.0}, {-20.0, -3.0}, {-5.0, 5.0});
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
  EXPECT_EQ(w.referee.offside.n_candidates, 0);
  Receive(p, w, kL3);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
}

TEST(RefereeOffsideTest, APlayerBeyondTheBallIsOffsideEvenBehindTheDefenders) {
  const Params p = NoNoise();
  // the ball is further forward than r2: the ball's x is the line
  World w = OffsidePass(p, {30.0, 0.0}, {20.0, -3.0}, {32.0, 5.0});
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
  ASSERT_EQ(w.referee.offside.n_candidates, 1);
  EXPECT_EQ(w.referee.offside.candidates[0].pos, (Vec2{30.0 + 0.4, 5.0}));
}

TEST(RefereeOffsideTest, AMissedKickIsOffsideOnlyWithinTheActiveArea) {
  const Params p = NoNoise();
  World w = OffsidePass(p, {10.0, 0.0}, {20.0, -3.0}, {30.0, 5.0});
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
  ASSERT_EQ(w.referee.offside.n_candidates, 1);
  // 3 m from the ball (beyond offside_active_area_size 2.5): not kickable, no call
  Step(p, w);
  TrainerMoveBall(w, w.players[kL3].pos + Vec2{0.0, 3.0});
  ApplyBody(p, w, kL3, BodyCommand::Kick(10.0, 0.0));
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_EQ(w.referee.offside.n_candidates, 1);
  // 2 m: not kickable either, but within the area: offside
  Step(p, w);
  TrainerMoveBall(w, w.players[kL3].pos + Vec2{0.0, 2.0});
  ApplyBody(p, w, kL3, BodyCommand::Kick(10.0, 0.0));
  EXPECT_EQ(w.play_mode, PlayMode::kOffsideLeft);
  EXPECT_EQ(w.ball.pos, (Vec2{20.0, 5.0}));
}

TEST(RefereeOffsideTest, TheFreeKickPlaceLeavesTheGoalAreaAndThePitchEdge) {
  const Params p = NoNoise();
  {
    // the spot (47.9, 3) is in the right goal area: its corner on the spot's side
    World w = OffsidePass(p, {47.5, -3.0}, {40.0, -3.0}, {50.0, 3.0});
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0)));
    ASSERT_EQ(w.referee.offside.n_candidates, 1);
    EXPECT_EQ(w.referee.offside.candidates[0].pos, (Vec2{47.5 + 0.4, 3.0}));
    Receive(p, w, kL3);
    EXPECT_EQ(w.play_mode, PlayMode::kOffsideLeft);
    EXPECT_EQ(w.ball.pos, (Vec2{47.0, 9.16}));
  }
  {
    // the spot (20, 33.5) is within ckick_margin of the touch line: moved onto that margin
    World w = OffsidePass(p, {10.0, 0.0}, {20.0, -3.0}, {30.0, 33.5});
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0)));
    Receive(p, w, kL3);
    EXPECT_EQ(w.play_mode, PlayMode::kOffsideLeft);
    EXPECT_EQ(w.ball.pos, (Vec2{20.0, 34.0 - p.ckick_margin}));
  }
}

TEST(RefereeOffsideTest, TheMarksAreForgottenWhenPlayStopsOrTwoTouchInACycle) {
  const Params p = NoNoise();
  {
    World w = OffsidePass(p, {10.0, 0.0}, {20.0, -3.0}, {30.0, 5.0});
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
    ASSERT_EQ(w.referee.offside.n_candidates, 1);
    TrainerChangeMode(p, w, PlayMode::kKickInRight);
    EXPECT_EQ(w.referee.offside.n_candidates, 0);
  }
  {
    // l2's kick and r2's kick in the same cycle: nobody's kick, nobody is offside
    World w = OffsidePass(p, {10.0, 0.0}, {10.8, 0.3}, {30.0, 5.0});
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(50.0, 0.0)));
    ASSERT_TRUE(ApplyBody(p, w, kR2, BodyCommand::Kick(50.0, 180.0)));
    EXPECT_EQ(w.referee.offside.last_kicker_side, Side::kNeutral);
    EXPECT_EQ(w.referee.offside.n_candidates, 0);
  }
  {
    // use_offside off: no marks
    Params off = p;
    off.use_offside = 0.0;
    World w = OffsidePass(off, {10.0, 0.0}, {20.0, -3.0}, {30.0, 5.0});
    ASSERT_TRUE(ApplyBody(off, w, kL2, BodyCommand::Kick(50.0, 0.0)));
    EXPECT_EQ(w.referee.offside.n_candidates, 0);
  }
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

TEST(RefereeFreeKickTest, WithProperGoalKicksAKickThatStopsInTheAreaIsRetakenThenAFreeKick) {
  // FreeKickRef::analyse with proper_goal_kicks: a goal kick's ball that stops inside the
  // penalty area gives the goal kick again, and after max_goal_kicks of them in a row a free
  // kick to the other side where the ball lies
  Params p = NoNoise();
  p.proper_goal_kicks = 1.0;
  const Vec2 spot{-(Params::kPitchLength / 2.0 - Params::kGoalAreaLength),
                  Params::kGoalAreaWidth / 2.0};
  World w = InMode(p, PlayMode::kGoalKickLeft, spot);
  AddPlayer(p, w, Side::kLeft, 2, false, {spot.x - 0.5, spot.y}, 0.0);
  int retaken = 0;
  for (int kick = 0; kick < 3; ++kick) {
    ASSERT_EQ(w.play_mode, PlayMode::kGoalKickLeft) << kick;
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0))) << kick;
    bool stopped = false;
    for (int c = 0; c < 200 && !stopped; ++c) {
      Step(p, w);
      stopped = w.play_mode != PlayMode::kGoalKickLeft || w.ball.pos == spot;
      if (!stopped) {
        ASSERT_LT(w.ball.pos.x, -36.0) << "the soft kick stays in the area";
      }
    }
    ASSERT_TRUE(stopped) << kick;
    if (w.play_mode == PlayMode::kGoalKickLeft) ++retaken;
  }
  EXPECT_EQ(retaken, 2);  // max_goal_kicks 3: the first goal kick and two retaken
  EXPECT_EQ(w.play_mode, PlayMode::kFreeKickRight);
  // where the third kick stopped, moved out of the left penalty area (Referee::awardFreeKick)
  EXPECT_NEAR(w.ball.pos.x, -Params::kPitchLength / 2.0 + Params::kPenaltyAreaLength, 1e-9);
  EXPECT_EQ(w.ball.vel, Vec2{});
}

TEST(RefereeFreeKickTest, WithoutProperGoalKicksAStoppedGoalKickWaitsForTheDropBall) {
  const Params p = NoNoise();
  ASSERT_EQ(p.proper_goal_kicks, 0.0);
  const Vec2 spot{-(Params::kPitchLength / 2.0 - Params::kGoalAreaLength),
                  Params::kGoalAreaWidth / 2.0};
  World w = InMode(p, PlayMode::kGoalKickLeft, spot);
  AddPlayer(p, w, Side::kLeft, 2, false, {spot.x - 0.5, spot.y}, 0.0);
  ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0)));
  for (int c = 0; c < 99; ++c) Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kGoalKickLeft);
  EXPECT_NE(w.ball.pos, spot);  // never retaken
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);  // drop_ball_time: a drop ball, then play on
}

TEST(RefereeTest, TheScoreStartsAtStartGoal) {
  Params p = NoNoise();
  p.start_goal_l = 2.0;
  p.start_goal_r = 5.0;
  const World w = MakeWorld(p, 1);
  EXPECT_EQ(w.score, (std::array<int, 2>{2, 5}));
  EXPECT_EQ(MakeWorld(NoNoise(), 1).score, (std::array<int, 2>{0, 0}));
}

TEST(RefereeFreeKickTest, DuringGoalLAndGoalRTheScorersAreHeldOnTheCircleEveryCycle) {
  // FreeKickRef::analyse clears the kick-off side's opponents in goal_l/r too: the kick-off
  // side is the team that conceded, so every scorer is held 9.15 m + its size from the ball,
  // at rest, every cycle of the stoppage; the conceding team is left alone
  const Params p = NoNoise();
  for (const Side scorer : {Side::kLeft, Side::kRight}) {
    const double s = Sign(scorer);  // the scorer attacks the goal at x = 52.5 * s
    World w = InMode(p, PlayMode::kPlayOn, {50.0 * s, 0.0});
    const Side conceding = Opponent(scorer);
    AddPlayer(p, w, scorer, 2, false, {46.0 * s, 1.0}, scorer == Side::kLeft ? 0.0 : 180.0);
    AddPlayer(p, w, scorer, 3, false, {44.0 * s, -2.0}, scorer == Side::kLeft ? 0.0 : 180.0);
    AddPlayer(p, w, conceding, 2, false, {49.0 * s, 3.0}, 0.0);
    TrainerMoveBall(w, {52.0 * s, 0.0}, {0.6 * s, 0.0});  // slow: the dashers keep up with it
    const PlayMode goal =
        scorer == Side::kLeft ? PlayMode::kAfterGoalLeft : PlayMode::kAfterGoalRight;
    for (int i = 0; i < 5 && w.play_mode == PlayMode::kPlayOn; ++i) Step(p, w);
    ASSERT_EQ(w.play_mode, goal);
    const Vec2 keeper_pos = w.player(conceding, 2).pos;
    int held = 0;
    for (int cycle = 0; cycle < 50; ++cycle) {
      // the scorers keep dashing at the ball
      for (const int unum : {2, 3}) {
        const Player& pl = w.player(scorer, unum);
        const double dir = NormalizeDeg((w.ball.pos - pl.pos).th_deg() - pl.body);
        ApplyBody(p, w, SlotOf(scorer, unum), BodyCommand::Dash(100.0, dir));
      }
      Step(p, w);
      if (w.play_mode != goal) break;
      for (const int unum : {2, 3}) {
        const Player& pl = w.player(scorer, unum);
        EXPECT_GE(pl.pos.dist(w.ball.pos), kClearRadius) << "cycle " << cycle << " " << unum;
        if (pl.pos.dist(w.ball.pos) < kClearRadius + 1.0e-4) {
          EXPECT_EQ(pl.vel, Vec2{}) << "cycle " << cycle;
          ++held;
        }
      }
      // the conceding side is not moved
      EXPECT_EQ(w.player(conceding, 2).pos, keeper_pos);
    }
    EXPECT_EQ(w.play_mode, goal);
    EXPECT_EQ(held, 100);  // both scorers, every cycle of the stoppage
  }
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

TEST(RefereeTouchTest, AnIndirectFreeKickScoresOnlyAfterAnotherPlayerTouchedIt) {
  const Params p = NoNoise();
  // straight into the goal: no goal, a goal kick for the defenders
  {
    World w = InMode(p, PlayMode::kIndirectFreeKickLeft, {45.0, 0.0});
    AddPlayer(p, w, Side::kLeft, 2, false, {44.5, 0.0}, 0.0);
    EXPECT_TRUE(w.referee.touch.indirect_mode);
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(100.0, 0.0)));
    EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
    EXPECT_EQ(w.referee.touch.last_indirect_kicker, kL2);
    for (int i = 0; i < 10 && w.play_mode == PlayMode::kPlayOn; ++i) Step(p, w);
    EXPECT_EQ(w.play_mode, PlayMode::kGoalKickRight);
    EXPECT_EQ(w.score[0], 0);
    EXPECT_FALSE(w.referee.touch.indirect_mode);
  }
  // a teammate's touch ends the indirect mode: its shot counts
  {
    World w = InMode(p, PlayMode::kIndirectFreeKickLeft, {40.0, 0.0});
    AddPlayer(p, w, Side::kLeft, 2, false, {39.5, 0.0}, 0.0);
    AddPlayer(p, w, Side::kLeft, 3, false, {40.0, 5.0}, 0.0);
    ASSERT_TRUE(ApplyBody(p, w, kL2, BodyCommand::Kick(10.0, 0.0)));
    Step(p, w);
    TrainerMovePlayer(p, w, SlotOf(Side::kLeft, 3), w.ball.pos - Vec2{0.5, 0.0});
    ASSERT_TRUE(ApplyBody(p, w, SlotOf(Side::kLeft, 3), BodyCommand::Kick(100.0, 0.0)));
    EXPECT_FALSE(w.referee.touch.indirect_mode);
    for (int i = 0; i < 10 && w.play_mode == PlayMode::kPlayOn; ++i) Step(p, w);
    EXPECT_EQ(w.play_mode, PlayMode::kAfterGoalLeft);
    EXPECT_EQ(w.score[0], 1);
  }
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

TEST(RefereeCatchTest, ABackPassClearsTheFaultySideToTheGoalAreaLengthLeavingTheGoalLine) {
  // Referee::clearPlayersFromBall in back_pass_l: after 25 cycles the left players go to
  // 5.5 m + their size from the ball (not 9.15 m); a defender on its goal line stays, and one
  // pushed beyond the line is put on it, along the line from the ball
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kBackPassLeft, {-47.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 1, true, {-52.5, 1.0}, 0.0);    // on the goal line
  AddPlayer(p, w, Side::kLeft, 2, false, {-45.0, 0.0}, 0.0);   // 2 m away: cleared
  AddPlayer(p, w, Side::kLeft, 3, false, {-50.0, 0.0}, 0.0);   // cleared onto the goal line
  AddPlayer(p, w, Side::kLeft, 4, false, {-40.0, 0.0}, 0.0);   // 7 m away: beyond 5.8 m
  AddPlayer(p, w, Side::kRight, 2, false, {-46.0, 0.5}, 0.0);  // the attackers stay
  const World start = w;
  for (int i = 0; i < 25; ++i) Step(p, w);
  EXPECT_EQ(w.player(Side::kLeft, 2).pos, start.player(Side::kLeft, 2).pos);
  EXPECT_EQ(w.play_mode, PlayMode::kBackPassLeft);
  Step(p, w);
  const double r = Params::kGoalAreaLength + p.player_size;
  EXPECT_NEAR(w.player(Side::kLeft, 2).pos.dist(w.ball.pos), r + 1.0e-5, 1.0e-9);
  EXPECT_EQ(w.player(Side::kLeft, 1).pos, (Vec2{-52.5, 1.0}));
  EXPECT_DOUBLE_EQ(w.player(Side::kLeft, 3).pos.x, -52.5);
  EXPECT_DOUBLE_EQ(w.player(Side::kLeft, 3).pos.y, 0.0);
  EXPECT_EQ(w.player(Side::kLeft, 4).pos, (Vec2{-40.0, 0.0}));
  EXPECT_EQ(w.player(Side::kRight, 2).pos, (Vec2{-46.0, 0.5}));
}

// --- TimeRef ---

TEST(RefereeTimeTest, HalfTimeAfterHalfTimeCyclesWithTheOtherSidesKickOff) {
  const Params p = NoNoise();  // half_time 300 s: 3000 cycles
  World w = InMode(p, PlayMode::kPlayOn, {10.0, 5.0});
  AddPlayer(p, w, Side::kLeft, 2, false, {20.0, 10.0}, 0.0);  // in the opponent half
  AddPlayer(p, w, Side::kRight, 2, false, {-3.0, 1.0}, 0.0);  // in the opponent half
  AddPlayer(p, w, Side::kLeft, 3, false, {-4.0, -2.0}, 0.0);  // in the centre circle
  w.time = 2998;
  Step(p, w);
  EXPECT_EQ(w.time, 2999);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  Step(p, w);
  EXPECT_EQ(w.time, 3000);
  EXPECT_EQ(w.play_mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(w.referee.time.half_time_count, 1);
  EXPECT_EQ(w.kick_off_side, Side::kRight);
  EXPECT_EQ(w.ball.pos, (Vec2{0.0, 0.0}));
  // everyone in their own half, the left team (not kicking off) out of the centre circle
  EXPECT_LE(w.player(Side::kLeft, 2).pos.x, 0.0);
  EXPECT_GE(w.player(Side::kRight, 2).pos.x, 0.0);
  EXPECT_GE(w.player(Side::kLeft, 3).pos.r(), kClearRadius - 1.0e-9);
  // the clock stands in before_kick_off; the trainer's (start) gives the right kick-off with
  // stamina, effort, recovery and capacity as at the start of a half
  w.players[kL2].stamina = 100.0;
  w.players[kL2].capacity = 10.0;
  Step(p, w);
  EXPECT_EQ(w.time, 3000);
  TrainerStart(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kKickOffRight);
  EXPECT_EQ(w.players[kL2].stamina, p.stamina_max);
  EXPECT_EQ(w.players[kL2].capacity, p.stamina_capacity);
  // a second half's end is no new half time
  w.play_mode = PlayMode::kPlayOn;
  w.time = 4500;
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
}

TEST(RefereeTimeTest, TimeOverAfterTheNormalHalvesUnlessDrawnThenExtraHalves) {
  const Params p = NoNoise();  // 2 halves of 3000, 2 extra halves of 1000, penalties on
  auto at_full_time = [&](int left, int right) {
    World w = InMode(p, PlayMode::kPlayOn, {10.0, 5.0});
    AddPlayer(p, w, Side::kLeft, 2, false, {-20.0, 10.0}, 0.0);
    AddPlayer(p, w, Side::kRight, 2, false, {20.0, 10.0}, 0.0);
    w.referee.time.half_time_count = 1;
    w.time = 5999;
    w.score = {left, right};
    w.players[kL2].stamina = 5000.0;  // above the thresholds: recovery stays 1
    w.players[kL2].capacity = 10.0;
    Step(p, w);
    return w;
  };
  // decided: time over
  World won = at_full_time(1, 0);
  EXPECT_EQ(won.time, 6000);
  EXPECT_EQ(won.play_mode, PlayMode::kTimeOver);
  Step(p, won);
  EXPECT_EQ(won.time, 6000);  // nothing moves in time_over
  // drawn: extra time, left kicks off (third half), only the capacity comes back
  World drawn = at_full_time(1, 1);
  EXPECT_EQ(drawn.play_mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(drawn.referee.time.half_time_count, 2);
  EXPECT_EQ(drawn.kick_off_side, Side::kLeft);
  // (then the step's stamina update spends the cycle's recovery from it)
  EXPECT_DOUBLE_EQ(drawn.players[kL2].capacity, p.stamina_capacity - p.stamina_inc_max);
  EXPECT_LT(drawn.players[kL2].stamina, p.stamina_max);
  TrainerStart(p, drawn);
  EXPECT_EQ(drawn.play_mode, PlayMode::kKickOffLeft);
  EXPECT_LT(drawn.players[kL2].stamina, p.stamina_max);  // no recovery after normal time
  // at the end of extra time a draw goes to penalties (referee_penalty_test.cc); without:
  // time over
  drawn.play_mode = PlayMode::kPlayOn;
  drawn.referee.time.half_time_count = 3;
  drawn.time = 7999;
  World shoot_out = drawn;
  Step(p, shoot_out);
  EXPECT_EQ(shoot_out.time, 8000);
  EXPECT_TRUE(IsPenaltyShootOut(shoot_out.play_mode)) << PlayModeName(shoot_out.play_mode);
  Params no_pen = p;
  no_pen.penalty_shoot_outs = 0.0;
  drawn.time = 7999;
  Step(no_pen, drawn);
  EXPECT_EQ(drawn.play_mode, PlayMode::kTimeOver);
}

TEST(RefereeTimeTest, GoldenGoalEndsExtraTimeAndAMissingTeamEndsIt) {
  Params p = NoNoise();
  p.golden_goal = 1.0;
  World w = InMode(p, PlayMode::kPlayOn, {10.0, 5.0});
  AddPlayer(p, w, Side::kLeft, 2, false, {-20.0, 10.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 2, false, {20.0, 10.0}, 0.0);
  w.referee.time.half_time_count = 2;
  w.time = 6500;
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);  // drawn: play on
  w.score = {0, 1};
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kTimeOver);
  // a single team after normal time: time over
  const Params q = NoNoise();
  World alone = InMode(q, PlayMode::kPlayOn, {10.0, 5.0});
  AddPlayer(q, alone, Side::kLeft, 2, false, {-20.0, 10.0}, 0.0);
  alone.referee.time.half_time_count = 1;
  alone.time = 5999;
  Step(q, alone);
  EXPECT_EQ(alone.play_mode, PlayMode::kTimeOver);
}

TEST(RefereeTimeTest, TheTrainersStartActsOnlyOnAHalfsFirstCycle) {
  const Params p = NoNoise();
  World w = InMode(p, PlayMode::kBeforeKickOff, {0.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 2, false, {-20.0, 10.0}, 0.0);
  w.time = 1234;
  TrainerStart(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kBeforeKickOff);
  w.time = 0;
  TrainerStart(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kKickOffLeft);
  EXPECT_EQ(w.kick_off_side, Side::kLeft);
}

// --- FoulRef (docs/rcssserver-rules.md §4.10) ---

constexpr int kR1 = SlotOf(Side::kRight, 1);

// l1 at (-1, 0) facing the ball at (0, 0); r1 between them with the ball kickable, facing the
// ball's way, having dashed last cycle: a tackle by l1 fouls r1
World FoulSituation(const Params& p) {
  World w = InMode(p, PlayMode::kPlayOn, {0.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 1, false, {-1.0, 0.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 1, false, {-0.3, 0.4}, 0.0);
  EXPECT_TRUE(ApplyBody(p, w, kR1, BodyCommand::Dash(1.0)));
  Step(p, w);
  const Vec2 still{};
  const double body = 0.0;
  TrainerMovePlayer(p, w, kR1, {-0.3, 0.4}, &body, &still);
  TrainerMoveBall(w, {0.0, 0.0});
  return w;
}

constexpr ForcedDraws kTackle{1, -1, -1};

TEST(RefereeFoulTest, ASeenTackleFoulStopsPlayAtTheTacklerThenAFreeKick) {
  Params p = NoNoise();
  p.foul_detect_probability = 1.0;
  World w = FoulSituation(p);
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kTackle));
  EXPECT_EQ(w.play_mode, PlayMode::kFoulChargeLeft);
  EXPECT_EQ(w.ball.pos, (Vec2{-1.0, 0.0}));  // the tackler's place, the ball at rest
  EXPECT_EQ(w.ball.accel, Vec2{});
  EXPECT_EQ(w.players[kL1].foul_count, 1);
  EXPECT_FALSE(w.players[kL1].yellow_card);    // an accidental foul (red draw at 0)
  EXPECT_EQ(w.players[kR1].foul_cycles, 0);    // only intentional fouls freeze
  EXPECT_GT(w.players[kL1].tackle_cycles, 0);  // the tackler is held as after any tackle
  for (int k = 0; k < 30; ++k) {
    Step(p, w);
    ASSERT_EQ(w.play_mode, PlayMode::kFoulChargeLeft) << k;
  }
  EXPECT_EQ(w.referee.foul.after_foul_time, 30);
  // the fouling side was cleared from the ball in the last cycles
  EXPECT_GT(w.players[kL1].pos.dist(w.ball.pos), kClearRadius);
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kFreeKickRight);
}

TEST(RefereeFoulTest, NoFoulUnseenOrWhenTheOpponentHadNotDashed) {
  Params p = NoNoise();
  p.foul_detect_probability = 0.0;
  World w = FoulSituation(p);
  ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kTackle);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_GT(w.ball.accel.x, 2.6);  // the ball is tackled away
  // seen for sure, but r1 has not dashed for two cycles
  p.foul_detect_probability = 1.0;
  World w2 = FoulSituation(p);
  Step(p, w2);
  TrainerMoveBall(w2, {0.0, 0.0});
  ApplyBody(p, w2, kL1, BodyCommand::Tackle(0.0), nullptr, &kTackle);
  EXPECT_EQ(w2.play_mode, PlayMode::kPlayOn);
  // a draw in (0, 1) is taken as forced
  p.foul_detect_probability = 0.5;
  World w3 = FoulSituation(p);
  const ForcedDraws unseen{1, 0, -1};
  ApplyBody(p, w3, kL1, BodyCommand::Tackle(0.0), nullptr, &unseen);
  EXPECT_EQ(w3.play_mode, PlayMode::kPlayOn);
  World w4 = FoulSituation(p);
  const ForcedDraws seen{1, 1, -1};
  ApplyBody(p, w4, kL1, BodyCommand::Tackle(0.0), nullptr, &seen);
  EXPECT_EQ(w4.play_mode, PlayMode::kFoulChargeLeft);
}

TEST(RefereeFoulTest, IntentionalFoulsFreezeTheFouledAndEarnYellowThenRed) {
  Params p = NoNoise();
  p.foul_detect_probability = 1.0;
  World w = FoulSituation(p);
  ASSERT_TRUE(ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0, true), nullptr, &kTackle));
  EXPECT_EQ(w.play_mode, PlayMode::kFoulChargeLeft);
  EXPECT_TRUE(w.players[kL1].yellow_card);
  EXPECT_EQ(w.players[kL1].tackle_cycles, 0);  // an intentional foul's tackler is not held
  EXPECT_EQ(w.players[kR1].foul_cycles, static_cast<int>(p.foul_cycles));
  EXPECT_FALSE(ApplyBody(p, w, kR1, BodyCommand::Turn(10.0)));  // frozen at once
  for (int k = 0; k + 1 < static_cast<int>(p.foul_cycles); ++k) Step(p, w);
  EXPECT_FALSE(ApplyBody(p, w, kR1, BodyCommand::Turn(10.0)));
  Step(p, w);
  EXPECT_TRUE(ApplyBody(p, w, kR1, BodyCommand::Turn(10.0)));
  // the same again: a second yellow card is a red card, the player is sent off
  World again = FoulSituation(p);
  again.players[kL1].yellow_card = true;
  ApplyBody(p, again, kL1, BodyCommand::Tackle(0.0, true), nullptr, &kTackle);
  EXPECT_EQ(again.play_mode, PlayMode::kFoulChargeLeft);
  EXPECT_FALSE(again.players[kL1].enabled);
  EXPECT_TRUE(again.players[kL1].red_card);
  EXPECT_FALSE(again.players[kL1].yellow_card);
  // red_card_probability 1: straight to red
  p.red_card_probability = 1.0;
  World red = FoulSituation(p);
  ApplyBody(p, red, kL1, BodyCommand::Tackle(0.0, true), nullptr, &kTackle);
  EXPECT_FALSE(red.players[kL1].enabled);
  EXPECT_TRUE(red.players[kL1].red_card);
}

TEST(RefereeFoulTest, AnIntentionalFoulWithoutAnOpponentOnTheBallIsAPlainTackle) {
  Params p = NoNoise();
  p.foul_detect_probability = 1.0;
  World w = InMode(p, PlayMode::kPlayOn, {0.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 1, false, {-1.0, 0.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 1, false, {20.0, 0.0}, 0.0);
  ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0, true), nullptr, &kTackle);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_GT(w.players[kL1].tackle_cycles, 0);  // not a foul: the tackler is held
  EXPECT_EQ(w.players[kR1].foul_cycles, 0);
}

TEST(RefereeFoulTest, AFoulInTheFoulersPenaltyAreaGivesAnIndirectFreeKick) {
  Params p = NoNoise();
  p.foul_detect_probability = 1.0;
  World w = InMode(p, PlayMode::kPlayOn, {-40.0, 0.0});
  AddPlayer(p, w, Side::kLeft, 1, false, {-41.0, 0.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 1, false, {-40.3, 0.4}, 0.0);
  ASSERT_TRUE(ApplyBody(p, w, kR1, BodyCommand::Dash(1.0)));
  Step(p, w);
  const Vec2 still{};
  const double body = 0.0;
  TrainerMovePlayer(p, w, kR1, {-40.3, 0.4}, &body, &still);
  TrainerMoveBall(w, {-40.0, 0.0});
  ApplyBody(p, w, kL1, BodyCommand::Tackle(0.0), nullptr, &kTackle);
  ASSERT_EQ(w.play_mode, PlayMode::kFoulChargeLeft);
  for (int k = 0; k < 30; ++k) Step(p, w);
  // in the stoppage the fouling side is cleared to the goal area's length (5.5 m), not 9.15 m
  const double d = w.players[kL1].pos.dist(w.ball.pos);
  EXPECT_GT(d, Params::kGoalAreaLength + 0.3);
  EXPECT_LT(d, kClearRadius);
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kIndirectFreeKickRight);
}

}  // namespace
}  // namespace imbbop
