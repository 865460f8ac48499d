// PenaltyRef (src/sim/referee_penalty.cc) and IllegalDefenseRef
// (src/sim/referee_illegal_defense.cc) through the public step and trainer verbs, rcss19 with
// noise off (docs/rcssserver-rules.md §4.14, §4.15), and the parameters that drive them.
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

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

constexpr double kHalfLength = 52.5;

bool IsSetup(PlayMode m) {
  return m == PlayMode::kPenaltySetupLeft || m == PlayMode::kPenaltySetupRight;
}
bool IsReady(PlayMode m) {
  return m == PlayMode::kPenaltyReadyLeft || m == PlayMode::kPenaltyReadyRight;
}
bool IsTaken(PlayMode m) {
  return m == PlayMode::kPenaltyTakenLeft || m == PlayMode::kPenaltyTakenRight;
}
PlayMode ForSide(Side s, PlayMode left, PlayMode right) {
  return s == Side::kLeft ? left : right;
}

// two full teams: the goalies in their goals, the field players on a ring of 5 m (inside the
// centre circle, as a shoot-out wants them)
World FullTeams(const Params& p, std::uint64_t seed) {
  World w = MakeWorld(p, seed);
  AddPlayer(p, w, Side::kLeft, 1, true, {-50.0, 0.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
  for (int k = 0; k < 20; ++k) {
    const Side side = k % 2 == 0 ? Side::kLeft : Side::kRight;
    const double a = 2.0 * 3.14159265358979323846 * k / 20.0;
    AddPlayer(p, w, side, 2 + k / 2, false, Vec2::FromPolar(5.0, a), 0.0);
  }
  return w;
}

// one cycle before the end of the extra halves, play on, the match score level
World DrawnAtTheEnd(const Params& p, std::uint64_t seed) {
  World w = FullTeams(p, seed);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  w.referee.time.half_time_count = static_cast<int>(p.nr_normal_halfs + p.nr_extra_halfs) - 1;
  w.time = static_cast<int>(p.half_time * 10 * p.nr_normal_halfs +
                            p.extra_half_time * 10 * p.nr_extra_halfs) -
           1;
  w.score = {2, 2};
  return w;
}

// steps until the mode is no longer mode (at most limit steps); the number of steps taken
int StepsWhile(const Params& p, World& w, PlayMode mode, int limit = 1000) {
  int n = 0;
  while (w.play_mode == mode && n < limit) {
    Step(p, w);
    ++n;
  }
  return n;
}

// +1 if the shoot-out is on the right goal's... the sign of the goal's end: the goal is at
// x = -Sign(pen_side) * 52.5
double GoalSign(const World& w) {
  return -Sign(w.referee.penalty.pen_side);
}

// the taker team's first field player that has not taken a penalty
int FreshTaker(const World& w) {
  const PenaltyRefState& r = w.referee.penalty;
  for (int unum = 2; unum <= 11; ++unum) {
    if ((r.taken_by[r.taker_side == Side::kLeft ? 0 : 1] >> unum & 1U) == 0) {
      return SlotOf(r.taker_side, unum);
    }
  }
  return -1;
}

// in penalty_ready: the trainer puts a fresh taker 0.4 m behind the ball facing the goal and
// it kicks with power; returns its slot
int KickTowardGoal(const Params& p, World& w, double power, double aim_y = 0.0) {
  const int taker = FreshTaker(w);
  const Vec2 goal{GoalSign(w) * kHalfLength, aim_y};
  const Vec2 dir = (goal - w.ball.pos).with_length(1.0);
  const double body = dir.th() * 180.0 / 3.14159265358979323846;
  TrainerMovePlayer(p, w, taker, w.ball.pos - dir * 0.4, &body);
  EXPECT_TRUE(ApplyBody(p, w, taker, BodyCommand::Kick(power, 0.0)));
  return taker;
}

// one penalty from its setup to the next setup (or time over): a kick in ready, then either a
// goal (the trainer sends the ball over the goal line) or a miss (the ball over the touch line);
// *decided gets the mode the goal or miss left (time_over if it ended the shoot-out at once)
void PlayPenalty(const Params& p, World& w, bool score, PlayMode* decided = nullptr) {
  ASSERT_TRUE(IsSetup(w.play_mode)) << PlayModeName(w.play_mode);
  const Side taker = w.referee.penalty.taker_side;
  StepsWhile(p, w, w.play_mode);
  ASSERT_EQ(w.play_mode, ForSide(taker, PlayMode::kPenaltyReadyLeft, PlayMode::kPenaltyReadyRight));
  KickTowardGoal(p, w, 20.0);
  ASSERT_EQ(w.play_mode, ForSide(taker, PlayMode::kPenaltyTakenLeft, PlayMode::kPenaltyTakenRight));
  if (score) {
    TrainerMoveBall(w, {GoalSign(w) * (kHalfLength - 0.3), 1.0}, {GoalSign(w) * 1.0, 0.0});
  } else {
    TrainerMoveBall(w, {w.ball.pos.x, 33.8}, {0.0, 1.0});
  }
  Step(p, w);
  const PlayMode after = w.play_mode;
  if (decided != nullptr) *decided = after;
  if (after == PlayMode::kTimeOver) return;
  ASSERT_EQ(after, score ? ForSide(taker, PlayMode::kPenaltyScoreLeft, PlayMode::kPenaltyScoreRight)
                         : ForSide(taker, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
  StepsWhile(p, w, after);
}

// --- the shoot-out's start ---

TEST(RefereePenaltyTest, ADrawnGameGoesToPenaltiesAfterTheExtraHalves) {
  // a whole game at the defaults, the trainer starting each half: nothing is scored, so after
  // two halves and two extra halves (8000 cycles) the shoot-out begins
  const Params p = NoNoise();
  World w = FullTeams(p, 7);
  int starts = 0;
  while (!IsPenaltyShootOut(w.play_mode) && w.play_mode != PlayMode::kTimeOver && w.time < 9000) {
    if (w.play_mode == PlayMode::kBeforeKickOff) {
      TrainerStart(p, w);
      ++starts;
    }
    Step(p, w);
  }
  EXPECT_EQ(starts, 4);
  EXPECT_EQ(w.time, 8000);
  EXPECT_EQ(w.referee.time.half_time_count, 3);
  const PenaltyRefState& r = w.referee.penalty;
  ASSERT_TRUE(r.started);
  EXPECT_NE(r.pen_side, Side::kNeutral);
  EXPECT_EQ(w.play_mode,
            ForSide(r.taker_side, PlayMode::kPenaltySetupLeft, PlayMode::kPenaltySetupRight));
  // the ball on the spot, pen_dist_x from the shoot-out's goal line (referee.cpp:3655)
  EXPECT_DOUBLE_EQ(w.ball.pos.x, GoalSign(w) * (kHalfLength - p.pen_dist_x));
  EXPECT_DOUBLE_EQ(w.ball.pos.y, 0.0);
  EXPECT_EQ(w.kick_off_side, Side::kNeutral);
  // the goalie of the far end's team brought near the shoot-out's goal (referee.cpp:3154)
  const Player& far_goalie = w.player(Opponent(r.pen_side), 1);
  EXPECT_EQ(far_goalie.pos, (Vec2{GoalSign(w) * (kHalfLength - 10.0), 10.0}));
  // the match score stays; time runs on in the shoot-out (not a stoppage)
  EXPECT_EQ(w.score[0], w.score[1]);
  Step(p, w);
  EXPECT_EQ(w.time, 8001);
}

TEST(RefereePenaltyTest, NoShootOutWhenDecidedOrOff) {
  const Params p = NoNoise();
  World won = DrawnAtTheEnd(p, 3);
  won.score = {1, 0};
  Step(p, won);
  EXPECT_EQ(won.play_mode, PlayMode::kTimeOver);
  EXPECT_FALSE(won.referee.penalty.started);
  Params off = p;
  off.penalty_shoot_outs = 0.0;
  World drawn = DrawnAtTheEnd(off, 3);
  Step(off, drawn);
  EXPECT_EQ(drawn.play_mode, PlayMode::kTimeOver);
  EXPECT_FALSE(drawn.referee.penalty.started);
  // straight into penalties: no halves at all (the server's penalty_shoot_outs help text)
  Params none = p;
  none.nr_normal_halfs = 0.0;
  none.nr_extra_halfs = 0.0;
  World at_once = FullTeams(none, 3);
  TrainerChangeMode(none, at_once, PlayMode::kPlayOn);
  Step(none, at_once);
  EXPECT_TRUE(IsSetup(at_once.play_mode)) << PlayModeName(at_once.play_mode);
}

// --- one penalty, cycle by cycle ---

TEST(RefereePenaltyTest, ModesFollowTheWaitsAndTheRefereePlacesThePlayers) {
  const Params p = NoNoise();
  World w = DrawnAtTheEnd(p, 11);
  Step(p, w);  // the start: setup, its timer already counted once
  const PenaltyRefState& r = w.referee.penalty;
  const Side t = r.taker_side;
  const Side d = Opponent(t);
  const double g = GoalSign(w);
  ASSERT_TRUE(IsSetup(w.play_mode));
  EXPECT_EQ(r.timer, static_cast<int>(p.pen_setup_wait) - 1);
  // misplace everybody the referee places at the end of the setup
  const int taker = SlotOf(t, 2);
  TrainerMovePlayer(p, w, taker, w.ball.pos + Vec2{0.0, 4.0});  // nearest, 4 m off
  TrainerMovePlayer(p, w, SlotOf(t, 1), {0.0, -20.0});          // its goalie
  TrainerMovePlayer(p, w, SlotOf(d, 1), {g * 30.0, 3.0});       // too far forward
  TrainerMovePlayer(p, w, SlotOf(d, 5), {-g * 2.0, 15.0});      // out of the circle
  const Vec2 stays = w.player(t, 3).pos;
  // setup lasts pen_setup_wait cycles counting the start
  EXPECT_EQ(StepsWhile(p, w, w.play_mode), static_cast<int>(p.pen_setup_wait));
  ASSERT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyReadyLeft, PlayMode::kPenaltyReadyRight));
  // PenaltyRef::placeTakerTeamPlayers / placeOtherTeamPlayers (referee.cpp:3991, 4051)
  const Vec2 ball = w.ball.pos;
  EXPECT_NEAR(w.players[taker].pos.dist(ball), 2.0, 1e-9);
  EXPECT_NEAR(w.players[taker].pos.x, ball.x, 1e-9);  // straight towards where it stood
  const Vec2 wait{g * (kHalfLength + 2.0), -25.0};
  EXPECT_NEAR(w.player(t, 1).pos.dist(wait), 2.0, 1e-9);
  EXPECT_EQ(w.player(d, 1).pos, (Vec2{g * (kHalfLength - p.pen_max_goalie_dist_x + 1.5), 0.0}));
  EXPECT_NEAR(w.player(d, 5).pos.r(), Params::kKickOffClearDistance - p.player_size, 1e-9);
  EXPECT_EQ(w.player(t, 3).pos, stays);
  // no kick: ready lasts pen_ready_wait + 1 cycles, then the penalty is missed
  EXPECT_EQ(StepsWhile(p, w, w.play_mode), static_cast<int>(p.pen_ready_wait) + 1);
  ASSERT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
  EXPECT_EQ(r.nr_taken, 1);
  EXPECT_EQ(r.taken[t == Side::kLeft ? 0 : 1], 1);
  EXPECT_EQ(r.points[0] + r.points[1], 0);
  // penalty_miss: pen_before_setup_wait + 1 cycles, then the other team's setup
  EXPECT_EQ(StepsWhile(p, w, w.play_mode), static_cast<int>(p.pen_before_setup_wait) + 1);
  ASSERT_EQ(w.play_mode, ForSide(d, PlayMode::kPenaltySetupLeft, PlayMode::kPenaltySetupRight));
  EXPECT_EQ(r.taker_side, d);
  EXPECT_EQ(w.ball.pos, ball);  // the same spot, the same goal
  // this setup did not start in a cycle's analysis of its own: pen_setup_wait + 1 cycles
  EXPECT_EQ(StepsWhile(p, w, w.play_mode), static_cast<int>(p.pen_setup_wait) + 1);
  ASSERT_EQ(w.play_mode, ForSide(d, PlayMode::kPenaltyReadyLeft, PlayMode::kPenaltyReadyRight));
  // a kick in ready: taken, pen_taken_wait cycles for the ball to go in; a weak kick does not
  const int kicker = KickTowardGoal(p, w, 5.0);
  ASSERT_EQ(w.play_mode, ForSide(d, PlayMode::kPenaltyTakenLeft, PlayMode::kPenaltyTakenRight));
  EXPECT_EQ(r.last_taker, kicker);
  EXPECT_NE(r.taken_by[d == Side::kLeft ? 0 : 1] >> w.players[kicker].unum & 1U, 0U);
  EXPECT_EQ(StepsWhile(p, w, w.play_mode), static_cast<int>(p.pen_taken_wait) + 1);
  EXPECT_EQ(w.play_mode, ForSide(d, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
  EXPECT_EQ(r.nr_taken, 2);
}

TEST(RefereePenaltyTest, AGoalScoresAPenaltyPointNotAMatchGoal) {
  const Params p = NoNoise();
  World w = DrawnAtTheEnd(p, 5);
  Step(p, w);
  const Side t = w.referee.penalty.taker_side;
  StepsWhile(p, w, w.play_mode);
  KickTowardGoal(p, w, 100.0, 4.0);  // a real shot, past the goalie
  // it crosses the goal line within pen_taken_wait: penalty_score, the ball frozen there
  const int n = StepsWhile(p, w, w.play_mode);
  EXPECT_LT(n, static_cast<int>(p.pen_taken_wait));
  ASSERT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyScoreLeft, PlayMode::kPenaltyScoreRight));
  EXPECT_GT(std::fabs(w.ball.pos.x), kHalfLength + p.ball_size);
  EXPECT_EQ(w.ball.vel, (Vec2{}));
  EXPECT_EQ(w.referee.penalty.points[t == Side::kLeft ? 0 : 1], 1);
  EXPECT_EQ(w.score, (std::array<int, 2>{2, 2}));
}

// --- the shoot-out's end ---

// plays penalties with outcomes given per side ('g': a goal, anything else or past the end: a
// miss) until time over, checking that the teams alternate; the number played. *last gets the
// mode the last goal or miss left.
int Shootout(const Params& p, World& w, const std::string& left, const std::string& right,
             PlayMode* last = nullptr) {
  std::array<int, 2> next{};
  int played = 0;
  Side before = Side::kNeutral;
  while (w.play_mode != PlayMode::kTimeOver && played < 40) {
    const Side t = w.referee.penalty.taker_side;
    if (before != Side::kNeutral) {
      EXPECT_EQ(t, Opponent(before)) << played;
    }
    before = t;
    const int team = t == Side::kLeft ? 0 : 1;
    const std::string& plan = team == 0 ? left : right;
    const bool score = next[team] < static_cast<int>(plan.size()) && plan[next[team]] == 'g';
    ++next[team];
    PlayPenalty(p, w, score, last);
    ++played;
    if (::testing::Test::HasFatalFailure()) return played;
  }
  return played;
}

// the first team's plan as given, the second's; by the drawn first taker
std::pair<std::string, std::string> Plans(const World& w, const std::string& first,
                                          const std::string& second) {
  if (w.referee.penalty.taker_side == Side::kLeft) return {first, second};
  return {second, first};
}

TEST(RefereePenaltyTest, AlternatesAndEndsOnceOneTeamCannotCatchUp) {
  // the first team scores every penalty, the second misses: after three each it is 3 - 0 with
  // two each left, decided (penalty_check_score, referee.cpp:3790). A right win ends in the
  // same analysis, a left win at the next (referee.cpp:3815, 3825).
  const Params p = NoNoise();
  bool saw[2] = {false, false};
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    World w = DrawnAtTheEnd(p, seed);
    Step(p, w);
    const Side first = w.referee.penalty.taker_side;
    saw[first == Side::kLeft ? 0 : 1] = true;
    const auto [left, right] = Plans(w, "ggggg", "mmmmm");
    PlayMode last = PlayMode::kNull;
    EXPECT_EQ(Shootout(p, w, left, right, &last), 6) << seed;
    if (HasFatalFailure()) return;
    const PenaltyRefState& r = w.referee.penalty;
    EXPECT_EQ(r.points[first == Side::kLeft ? 0 : 1], 3);
    EXPECT_EQ(r.points[first == Side::kLeft ? 1 : 0], 0);
    EXPECT_EQ(r.nr_taken, 6);
    EXPECT_EQ(r.taken, (std::array<int, 2>{3, 3}));
    EXPECT_EQ(PenaltyShootOutWinner(w), first);
    // the deciding miss was the second team's
    if (first == Side::kRight) {
      EXPECT_EQ(last, PlayMode::kTimeOver) << seed;
    } else {
      EXPECT_EQ(last, PlayMode::kPenaltyMissRight) << seed;
      EXPECT_TRUE(r.time_over);
    }
  }
  EXPECT_TRUE(saw[0] && saw[1]);  // the draw gave each side the first penalty
}

TEST(RefereePenaltyTest, SuddenDeathAndItsLimit) {
  Params p = NoNoise();
  p.pen_nr_kicks = 1.0;
  p.pen_max_extra_kicks = 2.0;
  // 0 - 0 after the normal kick each, then the first scores and the second misses: decided
  // after the pair
  {
    World w = DrawnAtTheEnd(p, 21);
    Step(p, w);
    const Side first = w.referee.penalty.taker_side;
    const auto [left, right] = Plans(w, "mg", "mm");
    const int played = Shootout(p, w, left, right);
    EXPECT_EQ(played, 4);
    EXPECT_EQ(PenaltyShootOutWinner(w), first);
  }
  // all missed: over after one kick more than 2 * (pen_nr_kicks + pen_max_extra_kicks), drawn
  for (const bool random_winner : {false, true}) {
    Params q = p;
    q.pen_random_winner = random_winner ? 1.0 : 0.0;
    World w = DrawnAtTheEnd(q, 22);
    Step(q, w);
    const int played = Shootout(q, w, "", "");
    EXPECT_EQ(played, 7);
    EXPECT_EQ(w.referee.penalty.nr_taken, 7);
    ASSERT_EQ(w.play_mode, PlayMode::kTimeOver);
    if (random_winner) {
      EXPECT_NE(w.referee.penalty.coin_toss_winner, Side::kNeutral);
      EXPECT_EQ(PenaltyShootOutWinner(w), w.referee.penalty.coin_toss_winner);
    } else {
      EXPECT_EQ(PenaltyShootOutWinner(w), Side::kNeutral);
    }
  }
}

TEST(RefereePenaltyTest, TimeOverIsFinal) {
  Params p = NoNoise();
  p.pen_nr_kicks = 1.0;
  p.pen_max_extra_kicks = 0.0;
  World w = DrawnAtTheEnd(p, 8);
  Step(p, w);
  Shootout(p, w, "g", "g");
  ASSERT_EQ(w.play_mode, PlayMode::kTimeOver);
  const int time = w.time;
  for (int i = 0; i < 20; ++i) Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kTimeOver);
  EXPECT_EQ(w.time, time);
}

// --- the faults ---

// a world in penalty_ready: the defending goalie on its line, the taker team's at its waiting
// place, everybody else in the centre circle
World Ready(const Params& p, std::uint64_t seed) {
  World w = DrawnAtTheEnd(p, seed);
  Step(p, w);
  const Side t = w.referee.penalty.taker_side;
  const double g = GoalSign(w);
  TrainerMovePlayer(p, w, SlotOf(Opponent(t), 1), {g * (kHalfLength - 1.0), 0.0});
  TrainerMovePlayer(p, w, SlotOf(t, 1), {g * (kHalfLength + 2.0), -25.0});
  StepsWhile(p, w, w.play_mode);
  EXPECT_TRUE(IsReady(w.play_mode)) << PlayModeName(w.play_mode);
  return w;
}

TEST(RefereePenaltyTest, AGoalieTooFarForwardIsPlacedBackOrConcedes) {
  for (const bool coach : {true, false}) {
    Params p = NoNoise();
    p.pen_coach_moves_players = coach ? 1.0 : 0.0;
    World w = Ready(p, 31);
    const Side t = w.referee.penalty.taker_side;
    const Side d = Opponent(t);
    const double g = GoalSign(w);
    const Vec2 forward{g * (kHalfLength - p.pen_max_goalie_dist_x - 1.0), 0.0};
    TrainerMovePlayer(p, w, SlotOf(d, 1), forward);
    Step(p, w);
    if (coach) {
      // placed back behind the line; ready goes on
      EXPECT_TRUE(IsReady(w.play_mode));
      EXPECT_EQ(w.player(d, 1).pos, (Vec2{g * (kHalfLength - p.pen_max_goalie_dist_x + 1.5), 0.0}));
    } else {
      // the defending team's foul is a goal for the taker (penalty_foul, referee.cpp:3705)
      EXPECT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyScoreLeft, PlayMode::kPenaltyScoreRight));
      EXPECT_EQ(w.referee.penalty.points[t == Side::kLeft ? 0 : 1], 1);
    }
  }
}

TEST(RefereePenaltyTest, ASecondKickIsAMissUnlessMultipleKicksAreAllowed) {
  for (const bool mult : {true, false}) {
    Params p = NoNoise();
    p.pen_allow_mult_kicks = mult ? 1.0 : 0.0;
    World w = Ready(p, 41);
    const Side t = w.referee.penalty.taker_side;
    const int taker = KickTowardGoal(p, w, 10.0);
    Step(p, w);
    ASSERT_TRUE(IsTaken(w.play_mode));
    // the ball back at the taker's feet, and a second kick
    TrainerMoveBall(w, w.players[taker].pos + Vec2::FromPolar(0.5, w.players[taker].body_rad));
    ASSERT_TRUE(Kickable(p, w, taker));
    ASSERT_TRUE(ApplyBody(p, w, taker, BodyCommand::Kick(10.0, 0.0)));
    if (mult) {
      EXPECT_TRUE(IsTaken(w.play_mode));  // dribbling allowed
      EXPECT_GT(w.ball.accel.r(), 0.0);
    } else {
      EXPECT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
      EXPECT_EQ(w.ball.vel, (Vec2{}));  // the kick does not move the ball
      EXPECT_EQ(w.ball.accel, (Vec2{}));
    }
    // another player of the taker's team kicking is a foul either way
    World v = Ready(p, 41);
    const int first = KickTowardGoal(p, v, 10.0);
    Step(p, v);
    const int other = SlotOf(t, v.players[first].unum == 11 ? 10 : 11);
    TrainerMovePlayer(p, v, other, v.ball.pos + Vec2{0.4, 0.0});
    ASSERT_TRUE(Kickable(p, v, other));
    ASSERT_TRUE(ApplyBody(p, v, other, BodyCommand::Kick(10.0, 0.0)));
    EXPECT_EQ(v.play_mode, ForSide(t, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
  }
}

TEST(RefereePenaltyTest, KicksInSetupAndByDefendersAreFouls) {
  const Params p = NoNoise();
  World w = DrawnAtTheEnd(p, 51);
  Step(p, w);
  const Side t = w.referee.penalty.taker_side;
  const Side d = Opponent(t);
  // the taker's team kicking in setup: its miss
  World a = w;
  const int taker = SlotOf(t, 2);
  TrainerMovePlayer(p, a, taker, a.ball.pos + Vec2{0.4, 0.0});
  ASSERT_TRUE(ApplyBody(p, a, taker, BodyCommand::Kick(50.0, 0.0)));
  EXPECT_EQ(a.play_mode, ForSide(t, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
  EXPECT_EQ(a.ball.accel, (Vec2{}));
  // a defending field player kicking in ready: the taker's goal
  World b = Ready(p, 51);
  const int defender = SlotOf(d, 4);
  TrainerMovePlayer(p, b, defender, b.ball.pos + Vec2{0.4, 0.0});
  ASSERT_TRUE(ApplyBody(p, b, defender, BodyCommand::Kick(50.0, 0.0)));
  EXPECT_EQ(b.play_mode, ForSide(t, PlayMode::kPenaltyScoreLeft, PlayMode::kPenaltyScoreRight));
}

TEST(RefereePenaltyTest, TheGoaliesCatchIsASaveInsideTheAreaAndAFoulOutside) {
  const Params p = NoNoise();
  for (const bool inside : {true, false}) {
    World w = Ready(p, 61);
    const Side t = w.referee.penalty.taker_side;
    const Side d = Opponent(t);
    const double g = GoalSign(w);
    KickTowardGoal(p, w, 10.0);
    Step(p, w);
    ASSERT_TRUE(IsTaken(w.play_mode));
    // the ball at the goalie's hands, inside or outside the penalty area
    const Vec2 at = inside ? Vec2{g * 45.0, 0.0} : Vec2{g * 30.0, 0.0};
    const int goalie = SlotOf(d, 1);
    const double body = g > 0.0 ? 180.0 : 0.0;
    TrainerMovePlayer(p, w, goalie, at + Vec2{g * 1.0, 0.0}, &body);
    TrainerMoveBall(w, at);
    ASSERT_TRUE(ApplyBody(p, w, goalie, BodyCommand::Catch(0.0)));
    EXPECT_EQ(w.ball.vel, (Vec2{}));
    EXPECT_EQ(w.ball_catcher, -1);  // the shoot-out's catch holds nothing
    if (inside) {
      EXPECT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
    } else {
      EXPECT_EQ(w.play_mode, ForSide(t, PlayMode::kPenaltyScoreLeft, PlayMode::kPenaltyScoreRight));
    }
  }
}

// --- IllegalDefenseRef ---

// a right attack: the left team's players in their area after a right kick, the ball in the
// left half
World Defending(const Params& p, int defenders) {
  World w = MakeWorld(p, 9);
  AddPlayer(p, w, Side::kRight, 9, false, {-30.0, 0.0}, 180.0);
  for (int k = 0; k < defenders; ++k) {
    AddPlayer(p, w, Side::kLeft, 2 + k, false, {-45.0, -8.0 + 4.0 * k}, 0.0);
  }
  AddPlayer(p, w, Side::kLeft, 11, false, {-20.0, 20.0}, 0.0);  // outside the area
  TrainerMoveBall(w, {-30.0 - 0.5, 0.0});
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  const int kicker = SlotOf(Side::kRight, 9);
  TrainerMovePlayer(p, w, kicker, {-30.0, 0.0});
  EXPECT_TRUE(ApplyBody(p, w, kicker, BodyCommand::Kick(1.0, 0.0)));  // a tap
  return w;
}

TEST(RefereeIllegalDefenseTest, OffByDefault) {
  const Params p = NoNoise();
  EXPECT_EQ(p.illegal_defense_number, 0.0);
  World w = Defending(p, 5);
  for (int i = 0; i < 60; ++i) Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kPlayOn);
  EXPECT_EQ(w.referee.illegal_defense.counter[0], 0);
}

TEST(RefereeIllegalDefenseTest, TooManyDefendersForTheDurationAreCalled) {
  Params p = NoNoise();
  p.illegal_defense_number = 4.0;
  // three are allowed
  World few = Defending(p, 3);
  for (int i = 0; i < 60; ++i) Step(p, few);
  EXPECT_EQ(few.play_mode, PlayMode::kPlayOn);
  // four: called at the illegal_defense_duration-th analysis in a row
  World w = Defending(p, 4);
  const int duration = static_cast<int>(p.illegal_defense_duration);
  for (int i = 1; i < duration; ++i) {
    Step(p, w);
    ASSERT_EQ(w.play_mode, PlayMode::kPlayOn) << i;
    EXPECT_EQ(w.referee.illegal_defense.counter[0], i);
  }
  const int time = w.time;
  Step(p, w);
  ASSERT_EQ(w.play_mode, PlayMode::kIllegalDefenseLeft);
  EXPECT_EQ(w.ball.pos, (Vec2{-41.5, 0.0}));
  EXPECT_EQ(w.kick_off_side, Side::kRight);
  // a stoppage: the clock stands; the left team cleared to the goal area's length in the last
  // 5 of 30 cycles; then the right team's free kick
  for (int i = 0; i < 30; ++i) {
    Step(p, w);
    ASSERT_EQ(w.play_mode, PlayMode::kIllegalDefenseLeft) << i;
  }
  EXPECT_EQ(w.time, time + 1);
  for (const Player& pl : w.players) {
    if (pl.enabled && pl.side == Side::kLeft) {
      EXPECT_GT(pl.pos.dist(w.ball.pos), Params::kGoalAreaLength + p.player_size) << pl.unum;
    }
  }
  Step(p, w);
  EXPECT_EQ(w.play_mode, PlayMode::kFreeKickRight);
  EXPECT_EQ(w.time, time + 2);
}

// --- the parameters ---

TEST(RefereePenaltyParamsTest, TheRefereesParametersAreListedWithTheServersDefaults) {
  const std::pair<const char*, double> expected[] = {
      {"penalty_shoot_outs", 1.0},
      {"pen_before_setup_wait", 10.0},
      {"pen_setup_wait", 70.0},
      {"pen_ready_wait", 10.0},
      {"pen_taken_wait", 150.0},
      {"pen_nr_kicks", 5.0},
      {"pen_max_extra_kicks", 5.0},
      {"pen_dist_x", 42.5},
      {"pen_random_winner", 0.0},
      {"pen_max_goalie_dist_x", 14.0},
      {"pen_allow_mult_kicks", 1.0},
      {"pen_coach_moves_players", 1.0},
      {"illegal_defense_number", 0.0},
      {"illegal_defense_duration", 20.0},
      {"illegal_defense_dist_x", 16.5},
      {"illegal_defense_width", 40.32},
      {"keepaway", 0.0},
      {"golden_goal", 0.0},
      {"nr_extra_halfs", 2.0},
  };
  for (const auto& [name, value] : expected) {
    const ParamInfo* info = Params::Find(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_EQ(info->rcss19_default, value) << name;
    EXPECT_EQ(UnsimulatedReason(name), "") << name;
  }
  // era1999: no shoot-outs and no illegal defence (rcssserver 5/6 had neither)
  const Params e = Params::Era1999();
  EXPECT_EQ(e.penalty_shoot_outs, 0.0);
  EXPECT_EQ(e.illegal_defense_number, 0.0);
  World w = DrawnAtTheEnd(e, 1);
  Step(e, w);
  EXPECT_EQ(w.play_mode, PlayMode::kTimeOver);
}

TEST(RefereePenaltyParamsTest, UnsimulatedCombinationsAreRefused) {
  auto message = [](const Params& p) {
    try {
      p.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(Params::Rcss19()), "");
  EXPECT_EQ(message(Params::Era1999()), "");
  Params k = Params::Rcss19();
  k.keepaway = 1.0;
  EXPECT_NE(message(k).find("keepaway = 1: keepaway mode"), std::string::npos) << message(k);
  EXPECT_NE(message(k).find("not simulated"), std::string::npos);
  Params n = Params::Rcss19();
  n.pen_taken_wait = -1.0;
  EXPECT_EQ(message(n).rfind("pen_taken_wait = -1: must be >= 0", 0), 0u) << message(n);
  Params f = Params::Rcss19();
  f.pen_random_winner = 0.5;
  EXPECT_NE(message(f).find("pen_random_winner = 0.5"), std::string::npos) << message(f);
}

}  // namespace
}  // namespace imbbop
