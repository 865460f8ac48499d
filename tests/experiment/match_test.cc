// The match statistics: the shot path check against a cycle-by-cycle rollout, the recorder on
// scripted cycles (passes completed, shots on target and scored, breakaways' ends, drop balls
// after a set play), on whole games of random agents (its counts agree with the game's events
// and the world), and whole matches of the teams of eleven (deterministic, every figure filled).
#include "imbbop/experiment/match.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "imbbop/agent/random_agent.h"
#include "imbbop/agent/team.h"
#include "imbbop/sim/rng.h"

namespace imbbop::experiment {
namespace {

Params GameParams() {
  Params p = Params::Rcss19();
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = 0;
  return p;
}

// --- ShotOnTarget ----------------------------------------------------------------------------

// the ball rolled out cycle by cycle as the simulator moves a free ball (no noise): whether its
// centre goes beyond the line plus its radius, and its y where it crossed the goal line
bool RolloutOnTarget(const Params& p, Vec2 pos, Vec2 vel, Side attacking) {
  const double s = Sign(attacking);
  const double line = Params::kPitchLength * 0.5;
  if (pos.x * s > line + p.ball_size) return false;
  double y_at_line = 0.0;
  bool crossed = false;
  for (int i = 0; i < 10000 && vel.r() > 1e-12; ++i) {
    const Vec2 next = pos + vel;
    if (!crossed && pos.x * s <= line && next.x * s > line) {
      crossed = true;
      y_at_line = pos.y + (next.y - pos.y) * (line - pos.x * s) / ((next.x - pos.x) * s);
    }
    pos = next;
    vel = vel * p.ball_decay;
    if (pos.x * s > line + p.ball_size) {
      if (!crossed) y_at_line = pos.y;  // started between the line and the line + radius
      return std::fabs(y_at_line) <= p.goal_width * 0.5 - p.ball_size;
    }
  }
  return false;
}

TEST(ShotOnTargetTest, SimpleCases) {
  const Params p = Params::Rcss19();
  // 2 m/cycle from 12.5 m out reaches the line (2 / (1 - 0.94) = 33 m); 0.5 m/cycle stops short
  EXPECT_TRUE(ShotOnTarget(p, {40.0, 0.0}, {2.0, 0.0}, Side::kLeft));
  EXPECT_FALSE(ShotOnTarget(p, {40.0, 0.0}, {0.5, 0.0}, Side::kLeft));
  // y at the line 12.5 * 1 / 2 = 6.25 m (inside 7.01 - 0.085), 12.5 * 1.2 / 2 = 7.5 m (wide)
  EXPECT_TRUE(ShotOnTarget(p, {40.0, 0.0}, {2.0, 1.0}, Side::kLeft));
  EXPECT_FALSE(ShotOnTarget(p, {40.0, 0.0}, {2.0, 1.2}, Side::kLeft));
  // away from the goal, or the other goal
  EXPECT_FALSE(ShotOnTarget(p, {40.0, 0.0}, {-2.0, 0.0}, Side::kLeft));
  EXPECT_FALSE(ShotOnTarget(p, {40.0, 0.0}, {2.0, 0.0}, Side::kRight));
  // the right side attacks -x: the mirror
  EXPECT_TRUE(ShotOnTarget(p, {-40.0, 0.0}, {-2.0, -1.0}, Side::kRight));
  EXPECT_FALSE(ShotOnTarget(p, {-40.0, 0.0}, {-2.0, -1.2}, Side::kRight));
  // already over the line and its radius
  EXPECT_FALSE(ShotOnTarget(p, {53.0, 0.0}, {1.0, 0.0}, Side::kLeft));
  EXPECT_FALSE(ShotOnTarget(p, {0.0, 0.0}, {0.0, 0.0}, Side::kLeft));
}

TEST(ShotOnTargetTest, AgreesWithTheRollout) {
  // random releases around the goal, both sides, with two decays: the closed form against the
  // cycle-by-cycle path
  Rng rng(7);
  int on = 0, off = 0;
  for (const double decay : {0.94, 0.8}) {
    Params p = Params::Rcss19();
    p.ball_decay = decay;
    for (int i = 0; i < 20000; ++i) {
      const Side side = rng.Bernoulli(0.5) ? Side::kLeft : Side::kRight;
      const double s = Sign(side);
      const Vec2 pos{s * rng.Uniform(20.0, 52.0), rng.Uniform(-30.0, 30.0)};
      const Vec2 vel = Vec2::FromPolar(rng.Uniform(0.1, 3.0), rng.Uniform(-3.2, 3.2));
      const bool want = RolloutOnTarget(p, pos, vel, side);
      ASSERT_EQ(ShotOnTarget(p, pos, vel, side), want)
          << "pos (" << pos.x << ", " << pos.y << ") vel (" << vel.x << ", " << vel.y << ") decay "
          << decay;
      (want ? on : off) += 1;
    }
  }
  // both outcomes were exercised
  EXPECT_GT(on, 500);
  EXPECT_GT(off, 500);
}

// --- the recorder on scripted cycles --------------------------------------------------------

// A decision of the cycle at time (cycles) doing action.
agent::TeamDecision Decision(int time, agent::TeamAction action = agent::TeamAction::kNone) {
  agent::TeamDecision d;
  d.time = time;
  d.action = action;
  return d;
}

// A player whose decisions the test sets.
class Scripted : public agent::Agent, public agent::TeamMember {
 public:
  const agent::TeamDecision& last_decision() const override { return d; }
  std::string Spec() const override { return "scripted"; }
  agent::TeamDecision d;

 protected:
  PlayerCommands Decide(const agent::Belief&) override { return {}; }
};

// Three players a side (unums 1..3, 1 the goalie) of scripted agents, a world in play_on at
// time 100 and a recorder over them; Step() makes the next cycle's world.
struct Script {
  Script() {
    for (int i = 0; i < 6; ++i) {
      agents.push_back(std::make_unique<Scripted>());
      agents.back()->Start(params);
    }
    for (int unum = 1; unum <= 3; ++unum) {
      left.players.push_back(
          {unum, unum == 1, agents[static_cast<std::size_t>(unum - 1)].get(), {}});
      right.players.push_back(
          {unum, unum == 1, agents[static_cast<std::size_t>(unum + 2)].get(), {}});
    }
    world = MakeWorld(params, 1);
    for (int unum = 1; unum <= 3; ++unum) {
      AddPlayer(params, world, Side::kLeft, unum, unum == 1, {-10.0 * unum, 0.0}, 0.0);
      AddPlayer(params, world, Side::kRight, unum, unum == 1, {10.0 * unum, 0.0}, 180.0);
    }
    world.play_mode = PlayMode::kPlayOn;
    world.time = 100;
    recorder = std::make_unique<MatchRecorder>(params, left, right, world);
  }
  Scripted& agent(Side side, int unum) {
    return *agents[static_cast<std::size_t>((side == Side::kLeft ? 0 : 3) + unum - 1)];
  }
  // every agent's decision for the cycle about to be played: nothing (time = world.time)
  void Idle() {
    for (auto& a : agents) a->d = Decision(world.time);
  }
  // a kick of side's unum in the cycle about to be played
  void Kick(Side side, int unum) {
    const int slot = SlotOf(side, unum);
    ++world.players[static_cast<std::size_t>(slot)].counts.kick;
    world.referee.touch.last_toucher = slot;
    world.referee.touch.last_touch_time = world.time;
  }
  // an event of the cycle about to be played (its time: the cycle's end)
  GameEvent Event(GameEventKind kind, Side side, PlayMode mode, int player = -1) const {
    GameEvent e;
    e.kind = kind;
    e.time = world.time + 1;
    e.side = side;
    e.player = player;
    e.mode = mode;
    return e;
  }
  // the cycle: the clock runs, the ball moves as given, the recorder sees it
  void Step(Vec2 ball, Vec2 vel, std::vector<GameEvent> events = {}) {
    ++world.time;
    world.ball.pos = ball;
    world.ball.vel = vel;
    recorder->OnCycle(world, events);
    Idle();
  }
  Params params = Params::Rcss19();
  std::vector<std::unique_ptr<Scripted>> agents;
  GameTeam left{"l", {}}, right{"r", {}};
  World world;
  std::unique_ptr<MatchRecorder> recorder;
};

TEST(MatchRecorderTest, PassCompletedOnlyWhenATeammateTouchesNext) {
  Script s;
  s.Idle();
  // left 2 passes to 3; it rolls (the passer touching it again does not end it); 3 takes it
  agent::TeamDecision pass = Decision(s.world.time, agent::TeamAction::kPass);
  pass.kicked = pass.release = true;
  pass.receiver = 3;
  pass.pass_margin = 2.5;
  s.agent(Side::kLeft, 2).d = pass;
  s.Kick(Side::kLeft, 2);
  s.Step({-18.0, 0.0}, {1.0, 0.0});
  s.Step({-17.0, 0.0}, {1.0, 0.0});
  s.Kick(Side::kLeft, 2);  // the passer again: still in flight
  s.Step({-16.0, 0.0}, {1.0, 0.0});
  s.Kick(Side::kLeft, 3);
  s.Step({-15.0, 0.0}, {0.0, 0.0});
  // left 3 passes to 2, right 2 touches it first, then left 2
  pass.time = s.world.time;
  pass.receiver = 2;
  pass.pass_margin = -1.0;
  s.agent(Side::kLeft, 3).d = pass;
  s.Kick(Side::kLeft, 3);
  s.Step({-14.0, 0.0}, {1.0, 0.0});
  s.Kick(Side::kRight, 2);
  s.Step({-13.0, 0.0}, {1.0, 0.0});
  s.Kick(Side::kLeft, 2);
  s.Step({-12.0, 0.0}, {1.0, 0.0});
  // left 2 passes to 3, the ball goes out for a kick-in: not completed
  pass.time = s.world.time;
  pass.receiver = 3;
  s.agent(Side::kLeft, 2).d = pass;
  s.Kick(Side::kLeft, 2);
  s.Step({-11.0, 33.0}, {0.0, 1.0});
  s.world.play_mode = PlayMode::kKickInRight;
  s.Step({-11.0, 34.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kKickIn, Side::kRight, PlayMode::kKickInRight)});

  const MatchResult r = s.recorder->Result();
  ASSERT_EQ(r.passes.size(), 3u);
  EXPECT_EQ(r.passes[0].passer, 2);
  EXPECT_EQ(r.passes[0].receiver, 3);
  EXPECT_EQ(r.passes[0].pass_margin, 2.5);
  EXPECT_TRUE(r.passes[0].completed);
  EXPECT_EQ(r.passes[1].passer, 3);
  EXPECT_EQ(r.passes[1].pass_margin, -1.0);
  EXPECT_FALSE(r.passes[1].completed);
  EXPECT_FALSE(r.passes[2].completed);
  EXPECT_EQ(r.teams[0].passes, 3);
  EXPECT_EQ(r.teams[0].passes_completed, 1);
  EXPECT_EQ(r.teams[1].passes, 0);
  EXPECT_EQ(r.teams[1].set_plays, 1);
  // touches: left 2 kicked in three cycles (two of the passes and the retouch) and once more
  EXPECT_EQ(r.teams[0].touches[1], 4);
  EXPECT_EQ(r.teams[0].touches[2], 2);
  EXPECT_EQ(r.teams[1].touches[1], 1);
  EXPECT_EQ(r.teams[0].players_touched(), 2);
  EXPECT_EQ(r.teams[1].players_touched(), 1);
  // possession: play_on cycles by the last toucher (the kick-in's cycle is not play_on)
  EXPECT_EQ(r.in_play_cycles, 8);
  EXPECT_EQ(r.play_cycles, 9);
  EXPECT_EQ(r.teams[0].possession_cycles, 7);
  EXPECT_EQ(r.teams[1].possession_cycles, 1);
}

TEST(MatchRecorderTest, ShotsOnTargetAndGoals) {
  Script s;
  s.Idle();
  agent::TeamDecision shot = Decision(s.world.time, agent::TeamAction::kShoot);
  shot.kicked = shot.release = true;
  shot.speed = 2.0;
  shot.shot_margin = 3.0;
  // left 3 shoots on target from (40, 0) and scores
  s.agent(Side::kLeft, 3).d = shot;
  s.Kick(Side::kLeft, 3);
  s.Step({42.0, 0.0}, {1.88, 0.0});
  s.world.score[0] = 1;
  s.world.play_mode = PlayMode::kAfterGoalLeft;
  s.Step({52.7, 0.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kGoal, Side::kLeft, PlayMode::kAfterGoalLeft,
                  SlotOf(Side::kLeft, 3))});
  s.world.play_mode = PlayMode::kPlayOn;
  // left 3 shoots wide: a goal kick
  shot.time = s.world.time;
  shot.shot_margin = -2.0;
  s.agent(Side::kLeft, 3).d = shot;
  s.Kick(Side::kLeft, 3);
  s.Step({42.0, 2.0}, {1.88, 1.88});
  s.world.play_mode = PlayMode::kGoalKickRight;
  s.Step({47.0, 9.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kGoalKick, Side::kRight, PlayMode::kGoalKickRight)});
  s.world.play_mode = PlayMode::kPlayOn;
  // left 2 shoots on target, the right goalie kicks it away
  shot.time = s.world.time;
  shot.shot_margin = 1.0;
  s.agent(Side::kLeft, 2).d = shot;
  s.Kick(Side::kLeft, 2);
  s.Step({42.0, 0.0}, {1.88, 0.0});
  s.Kick(Side::kRight, 1);
  s.Step({44.0, 0.0}, {-1.0, 0.0});
  // a kick flagged as a shot that is not the release is no shot
  shot.time = s.world.time;
  shot.release = false;
  s.agent(Side::kLeft, 2).d = shot;
  s.Kick(Side::kLeft, 2);
  s.Step({42.0, 0.0}, {0.1, 0.0});
  // nor is a release the ball did not leave with (at the kicker's feet after the cycle: a
  // contest kept it)
  shot.time = s.world.time;
  shot.release = true;
  s.agent(Side::kLeft, 2).d = shot;
  s.Kick(Side::kLeft, 2);
  const Vec2 feet =
      s.world.players[static_cast<std::size_t>(SlotOf(Side::kLeft, 2))].pos + Vec2{0.5, 0.0};
  s.Step(feet, {0.1, 0.0});

  const MatchResult r = s.recorder->Result();
  ASSERT_EQ(r.shots.size(), 3u);
  EXPECT_EQ(r.shots[0].shooter, 3);
  EXPECT_EQ(r.shots[0].shot_margin, 3.0);
  EXPECT_TRUE(r.shots[0].on_target);
  EXPECT_TRUE(r.shots[0].goal);
  EXPECT_FALSE(r.shots[1].on_target);
  EXPECT_FALSE(r.shots[1].goal);
  EXPECT_TRUE(r.shots[2].on_target);
  EXPECT_FALSE(r.shots[2].goal);
  EXPECT_EQ(r.teams[0].shots, 3);
  EXPECT_EQ(r.teams[0].shots_on_target, 2);
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_EQ(r.goals[0].scorer, 3);
  EXPECT_FALSE(r.goals[0].own_goal);
  EXPECT_EQ(r.score[0], 1);
  EXPECT_EQ(r.teams[0].goals, 1);
  EXPECT_EQ(r.teams[1].set_plays, 1);
}

TEST(MatchRecorderTest, BreakawaysEndAsTheyHappen) {
  Script s;
  s.Idle();
  const auto holding = [&](Side side, int unum) {
    s.agent(side, unum).d = Decision(s.world.time, agent::TeamAction::kBreakaway);
    s.agent(side, unum).d.breakaway = true;
  };
  // 1: left 3 on breakaway (two cycles: one breakaway), the right goalie catches
  holding(Side::kLeft, 3);
  s.Kick(Side::kLeft, 3);
  s.Step({30.0, 0.0}, {0.5, 0.0});
  holding(Side::kLeft, 3);
  s.Step({30.5, 0.0}, {0.5, 0.0});
  ++s.world.players[static_cast<std::size_t>(SlotOf(Side::kRight, 1))].counts.catch_;
  s.world.play_mode = PlayMode::kFreeKickRight;
  s.Step({31.0, 0.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kGoalieCatch, Side::kRight, PlayMode::kFreeKickRight,
                  SlotOf(Side::kRight, 1))});
  s.world.play_mode = PlayMode::kPlayOn;
  // 2: left 2 on breakaway, right 2 touches the ball
  holding(Side::kLeft, 2);
  s.Kick(Side::kLeft, 2);
  s.Step({30.0, 0.0}, {0.5, 0.0});
  s.Kick(Side::kRight, 2);
  s.Step({30.0, 0.0}, {-0.5, 0.0});
  // 3: left 3 on breakaway, the right goalie kicks the ball away: saved by a touch
  holding(Side::kLeft, 3);
  s.Kick(Side::kLeft, 3);
  s.Step({40.0, 0.0}, {1.5, 0.0});
  s.Kick(Side::kRight, 1);
  s.Step({41.0, 0.0}, {-1.5, 0.0});
  // 4: right 3 on breakaway, the game ends (no event: the result counts it as ongoing)
  holding(Side::kRight, 3);
  s.Kick(Side::kRight, 3);
  s.Step({-30.0, 0.0}, {-0.5, 0.0});

  const MatchResult r = s.recorder->Result();
  EXPECT_EQ(r.teams[0].breakaways, 3);
  EXPECT_EQ(r.teams[0].breakaway_ends[static_cast<std::size_t>(BreakawayEnd::kSaved)], 2);
  EXPECT_EQ(r.teams[0].breakaway_ends[static_cast<std::size_t>(BreakawayEnd::kLost)], 1);
  EXPECT_EQ(r.teams[1].breakaways, 1);
  EXPECT_EQ(r.teams[1].breakaway_ends[static_cast<std::size_t>(BreakawayEnd::kOngoing)], 1);
  EXPECT_EQ(r.teams[0].touches[0] + r.teams[1].touches[0], 2);  // the catch, the goalie's kick
  // the list: when each started and ended, who held the ball first
  ASSERT_EQ(r.breakaways.size(), 4u);
  EXPECT_EQ(r.breakaways[0].start, 101);
  EXPECT_EQ(r.breakaways[0].end, 103);
  EXPECT_EQ(r.breakaways[0].holder, 3);
  EXPECT_EQ(r.breakaways[0].ending, BreakawayEnd::kSaved);
  EXPECT_EQ(r.breakaways[1].start, 104);
  EXPECT_EQ(r.breakaways[1].end, 105);
  EXPECT_EQ(r.breakaways[1].holder, 2);
  EXPECT_EQ(r.breakaways[1].ending, BreakawayEnd::kLost);
  EXPECT_EQ(r.breakaways[1].lost_to, 2);
  EXPECT_FALSE(r.breakaways[1].to_goalie);
  EXPECT_EQ(r.breakaways[2].holder, 3);
  EXPECT_EQ(r.breakaways[2].ending, BreakawayEnd::kSaved);
  EXPECT_EQ(r.breakaways[2].lost_to, 1);
  EXPECT_TRUE(r.breakaways[2].to_goalie);
  EXPECT_EQ(r.breakaways[3].side, Side::kRight);
  EXPECT_EQ(r.breakaways[3].start, 108);
  EXPECT_EQ(r.breakaways[3].ending, BreakawayEnd::kOngoing);
}

TEST(MatchRecorderTest, OwnGoalsAndGoalsFromABreakaway) {
  Script s;
  s.Idle();
  // right 3 on breakaway; left 2 puts the ball in its own goal: an own goal for the right,
  // scored from the right's breakaway
  s.agent(Side::kRight, 3).d = Decision(s.world.time, agent::TeamAction::kBreakaway);
  s.agent(Side::kRight, 3).d.breakaway = true;
  s.Kick(Side::kRight, 3);
  s.Step({-40.0, 0.0}, {-1.0, 0.0});
  s.Kick(Side::kLeft, 2);
  s.world.score[1] = 1;
  s.world.play_mode = PlayMode::kAfterGoalRight;
  s.Step({-52.7, 0.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kGoal, Side::kRight, PlayMode::kAfterGoalRight,
                  SlotOf(Side::kLeft, 2))});
  const MatchResult r = s.recorder->Result();
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_EQ(r.goals[0].side, Side::kRight);
  EXPECT_EQ(r.goals[0].scorer, 2);
  EXPECT_TRUE(r.goals[0].own_goal);
  EXPECT_TRUE(r.goals[0].from_breakaway);
  EXPECT_EQ(r.teams[1].goals, 1);
  EXPECT_EQ(r.teams[0].own_goals, 1);
  EXPECT_EQ(r.teams[1].own_goals, 0);
  // the left's touch came in the goal's cycle: the goal event ended the breakaway first
  EXPECT_EQ(r.teams[1].breakaway_ends[static_cast<std::size_t>(BreakawayEnd::kGoal)], 1);
}

TEST(MatchRecorderTest, AShotWhoseBallWasPlacedAtOnceTakesTheDecisionsPath) {
  Script s;
  s.Idle();
  // the kick's cycle ended in a goal kick (the ball placed, at rest): the aim and speed decide
  agent::TeamDecision shot = Decision(s.world.time, agent::TeamAction::kShoot);
  shot.kicked = shot.release = true;
  shot.speed = 2.5;
  shot.target = {52.5, 20.0};  // wide
  s.agent(Side::kLeft, 3).d = shot;
  s.world.ball.pos = {51.0, 0.0};
  s.Step({51.0, 0.0}, {0.0, 0.0});  // prev_ball: (51, 0)
  s.agent(Side::kLeft, 3).d = shot;
  s.agent(Side::kLeft, 3).d.time = s.world.time;
  s.Kick(Side::kLeft, 3);
  s.world.play_mode = PlayMode::kGoalKickRight;
  s.Step({47.0, 9.0}, {0.0, 0.0});
  s.world.play_mode = PlayMode::kPlayOn;
  shot.time = s.world.time;
  shot.target = {52.5, 1.0};  // on target
  s.agent(Side::kLeft, 3).d = shot;
  s.Kick(Side::kLeft, 3);
  s.world.play_mode = PlayMode::kCornerKickLeft;
  s.Step({52.5, 34.0}, {0.0, 0.0});
  const MatchResult r = s.recorder->Result();
  ASSERT_EQ(r.shots.size(), 2u);
  EXPECT_FALSE(r.shots[0].on_target);
  EXPECT_EQ(r.shots[0].ball, Vec2(51.0, 0.0));
  EXPECT_TRUE(r.shots[1].on_target);
  EXPECT_FALSE(r.shots[1].goal);
}

TEST(MatchRecorderTest, DropBallAfterAnUntakenSetPlayIsCountedForItsSide) {
  Script s;
  s.Idle();
  s.world.play_mode = PlayMode::kFreeKickLeft;
  s.Step({0.0, 0.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kFreeKick, Side::kLeft, PlayMode::kFreeKickLeft)});
  s.Step({0.0, 0.0}, {0.0, 0.0});
  s.world.play_mode = PlayMode::kPlayOn;
  s.Step({0.0, 0.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kDropBall, Side::kNeutral, PlayMode::kDropBall)});
  // a drop ball in play (a stuck ball) is no set play's
  s.Step({0.0, 0.0}, {0.0, 0.0},
         {s.Event(GameEventKind::kDropBall, Side::kNeutral, PlayMode::kDropBall)});
  const MatchResult r = s.recorder->Result();
  EXPECT_EQ(r.drop_balls, 2);
  EXPECT_EQ(r.teams[0].set_plays, 1);
  EXPECT_EQ(r.teams[0].set_plays_dropped, 1);
  EXPECT_EQ(r.teams[1].set_plays_dropped, 0);
  EXPECT_EQ(r.in_play_cycles, 2);
}

// --- whole games of random agents ------------------------------------------------------------

struct RandomTeams {
  RandomTeams(const Params& params, std::uint64_t seed) {
    for (const Side side : {Side::kLeft, Side::kRight}) {
      GameTeam& team = side == Side::kLeft ? left : right;
      for (int unum = 1; unum <= kTeamSize; ++unum) {
        Rng r = Rng::ForStream(seed, static_cast<std::uint64_t>(SlotOf(side, unum)));
        agents.push_back(std::make_unique<agent::RandomAgent>(r.Next()));
        agents.back()->Start(params);
        team.players.push_back({unum, unum == 1, agents.back().get(), {}});
      }
    }
  }
  std::vector<std::unique_ptr<agent::RandomAgent>> agents;
  GameTeam left{"random_l", {}}, right{"random_r", {}};
};

struct RandomGame {
  MatchResult result;
  GameResult game;
};

RandomGame PlayRandom(std::uint64_t seed) {
  const Params params = GameParams();
  RandomTeams teams(params, seed);
  GameOptions o;
  o.seed = seed;
  GameRunner runner(params, teams.left, teams.right, o);
  MatchRecorder recorder(params, teams.left, teams.right, runner.world());
  runner.Run(&recorder);
  return {recorder.Result(), runner.Result()};
}

TEST(MatchRecorderTest, RandomGamesAgreeWithTheGame) {
  int all_drops = 0, all_dropped = 0;
  for (const std::uint64_t seed : {3u, 45u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RandomGame g = PlayRandom(seed);
    const MatchResult& r = g.result;
    EXPECT_TRUE(r.time_over);
    EXPECT_EQ(r.cycles, g.game.cycles);
    EXPECT_EQ(r.score, g.game.world.score);
    EXPECT_EQ(r.teams[0].goals, r.score[0]);
    EXPECT_EQ(r.teams[1].goals, r.score[1]);
    EXPECT_EQ(static_cast<int>(r.goals.size()), r.score[0] + r.score[1]);
    EXPECT_GT(r.score[0] + r.score[1], 0);  // random agents score (about 4 a side a game)
    // the events the game recorded
    int drops = 0, own_goals[2] = {0, 0};
    std::array<int, 2> set_plays{};
    for (const GameEvent& e : g.game.events) {
      if (e.kind == GameEventKind::kDropBall) ++drops;
      if (e.kind == GameEventKind::kGoal && e.player >= 0 &&
          g.game.world.players[static_cast<std::size_t>(e.player)].side != e.side) {
        ++own_goals[e.side == Side::kLeft ? 1 : 0];
      }
      switch (e.kind) {
        case GameEventKind::kKickOff:
        case GameEventKind::kKickIn:
        case GameEventKind::kCornerKick:
        case GameEventKind::kGoalKick:
        case GameEventKind::kFreeKick:
        case GameEventKind::kIndirectFreeKick:
        case GameEventKind::kGoalieCatch:
          ++set_plays[e.side == Side::kLeft ? 0 : 1];
          break;
        default:
          break;
      }
    }
    EXPECT_EQ(r.drop_balls, drops);
    all_drops += drops;
    all_dropped += r.teams[0].set_plays_dropped + r.teams[1].set_plays_dropped;
    EXPECT_EQ(r.teams[0].own_goals, own_goals[0]);
    EXPECT_EQ(r.teams[1].own_goals, own_goals[1]);
    EXPECT_EQ(r.teams[0].set_plays, set_plays[0]);
    EXPECT_EQ(r.teams[1].set_plays, set_plays[1]);
    for (const TeamStats& t : r.teams) {
      EXPECT_LE(t.set_plays_dropped, t.set_plays);
      EXPECT_EQ(t.shots, 0);  // random agents report no decisions
      EXPECT_EQ(t.passes, 0);
      EXPECT_EQ(t.breakaways, 0);
    }
    EXPECT_LE(r.teams[0].set_plays_dropped + r.teams[1].set_plays_dropped, r.drop_balls);
    // touches: a cycle per kick at least, and only cycles the player kicked, tackled or caught
    for (const Side side : {Side::kLeft, Side::kRight}) {
      for (int unum = 1; unum <= kTeamSize; ++unum) {
        const Player& p = g.game.world.player(side, unum);
        const int touches =
            r.teams[side == Side::kLeft ? 0 : 1].touches[static_cast<std::size_t>(unum - 1)];
        EXPECT_GE(touches, p.counts.kick) << unum;
        EXPECT_LE(touches, p.counts.kick + p.counts.tackle + p.counts.catch_) << unum;
      }
    }
    EXPECT_GT(r.teams[0].players_touched(), 5);
    // the cycles
    EXPECT_LE(r.teams[0].possession_cycles + r.teams[1].possession_cycles, r.in_play_cycles);
    EXPECT_GT(r.teams[0].possession_cycles, 0);
    EXPECT_GT(r.teams[1].possession_cycles, 0);
    EXPECT_LE(r.in_play_cycles, r.play_cycles);
    EXPECT_LT(r.play_cycles, r.cycles);  // the waits before kick-off
    EXPECT_EQ(r.play_cycles, GameParams().half_time_cycles() * 2);
    EXPECT_GT(r.ball_in_play(), 0.0);
    EXPECT_LE(r.ball_in_play(), 1.0);
  }
  // the seeds' drop balls, some after a set play the random agents left (they leave one in 5)
  EXPECT_GT(all_drops, 0);
  EXPECT_GT(all_dropped, 0);
}

TEST(MatchRecorderTest, SameSeedSameResult) {
  const RandomGame a = PlayRandom(9), b = PlayRandom(9), c = PlayRandom(10);
  EXPECT_EQ(MatchResultJson(a.result).dump(), MatchResultJson(b.result).dump());
  EXPECT_NE(MatchResultJson(a.result).dump(), MatchResultJson(c.result).dump());
}

// --- matches of the teams of eleven ----------------------------------------------------------

TEST(PlayMatchTest, Cmu99AgainstCmu98FillsEveryFigure) {
  const Params params = GameParams();
  MatchOptions o;
  o.seed = 5;
  const MatchResult r = PlayMatch(params, agent::ParseTeam("cmu99"), agent::ParseTeam("cmu98"), o);
  EXPECT_TRUE(r.time_over);
  EXPECT_EQ(r.left, "cmu99");
  EXPECT_EQ(r.right, "cmu98");
  EXPECT_EQ(r.seed, 5u);
  EXPECT_EQ(r.play_cycles, params.half_time_cycles() * 2);
  EXPECT_EQ(r.teams[0].goals, r.score[0]);
  EXPECT_EQ(r.teams[1].goals, r.score[1]);
  EXPECT_EQ(static_cast<int>(r.goals.size()), r.score[0] + r.score[1]);
  int shots = 0, passes = 0;
  for (std::size_t t = 0; t < 2; ++t) {
    const TeamStats& s = r.teams[t];
    shots += s.shots;
    passes += s.passes;
    EXPECT_LE(s.shots_on_target, s.shots);
    EXPECT_LE(s.passes_completed, s.passes);
    EXPECT_GE(s.players_touched(), 3);
    EXPECT_GT(s.possession_cycles, 0);
    EXPECT_GT(s.set_plays, 0);  // kick-offs at least
    int ends = 0;
    for (const int e : s.breakaway_ends) ends += e;
    EXPECT_EQ(ends, s.breakaways);
  }
  EXPECT_GT(shots, 0);
  EXPECT_GT(passes, 0);
  EXPECT_EQ(static_cast<int>(r.shots.size()), shots);
  EXPECT_EQ(static_cast<int>(r.passes.size()), passes);
  // cmu99's decisions carry their margins, cmu98's none; a shot that scored is one of the goals
  int shot_goals[2] = {0, 0};
  for (const MatchShot& s : r.shots) {
    if (s.side == Side::kRight) {
      EXPECT_FALSE(std::isfinite(s.shot_margin));
    }
    EXPECT_GE(s.shooter, 1);
    EXPECT_LE(s.shooter, 11);
    shot_goals[s.side == Side::kLeft ? 0 : 1] += s.goal ? 1 : 0;
  }
  EXPECT_LE(shot_goals[0], r.score[0]);
  EXPECT_LE(shot_goals[1], r.score[1]);
  for (const MatchPass& p : r.passes) {
    if (p.side == Side::kRight) {
      EXPECT_FALSE(std::isfinite(p.pass_margin));
    }
    EXPECT_NE(p.passer, p.receiver);
  }
  EXPECT_GT(r.ball_in_play(), 0.3);
  EXPECT_LE(r.ball_in_play(), 1.0);
}

TEST(PlayMatchTest, SameSeedSameMatch) {
  const Params params = GameParams();
  MatchOptions o;
  o.seed = 11;
  const agent::TeamSpec left = agent::ParseTeam("cmu99(breakaway=s2)");
  const agent::TeamSpec right = agent::ParseTeam("cmu98");
  const MatchResult a = PlayMatch(params, left, right, o);
  EXPECT_TRUE(a.annotations.is_null());
  // the same match again, annotated: the annotations change nothing else
  o.annotate = true;
  const MatchResult b = PlayMatch(params, left, right, o);
  EXPECT_EQ(MatchResultJson(a).dump(), MatchResultJson(b).dump());
  ASSERT_TRUE(b.annotations.is_object());
  EXPECT_EQ(b.annotations["format"], "imbbop-annotations");
  // every shot and pass counted was a releasing kick annotated at its time
  int released_shots = 0, released_passes = 0;
  for (const auto& c : b.annotations["cycles"]) {
    if (!c["release"].get<bool>()) continue;
    released_shots += c["decision"] == "shoot" ? 1 : 0;
    released_passes += c["decision"] == "pass" ? 1 : 0;
  }
  EXPECT_GE(released_shots, a.teams[0].shots + a.teams[1].shots);
  EXPECT_GE(released_passes, a.teams[0].passes + a.teams[1].passes);
  for (const MatchShot& shot : a.shots) {
    bool found = false;
    for (const auto& c : b.annotations["cycles"]) {
      found = found || (c["time"] == shot.time && c["decision"] == "shoot" &&
                        c["holder"]["unum"] == shot.shooter);
    }
    EXPECT_TRUE(found) << "shot at " << shot.time;
  }
  o.annotate = false;
  o.keep_records = false;
  const MatchResult c = PlayMatch(params, left, right, o);
  EXPECT_TRUE(c.shots.empty());
  EXPECT_TRUE(c.passes.empty());
  EXPECT_EQ(c.score, a.score);
  EXPECT_EQ(c.teams[0].passes_completed, a.teams[0].passes_completed);
  EXPECT_EQ(c.teams[1].shots_on_target, a.teams[1].shots_on_target);
  EXPECT_EQ(c.teams[0].breakaway_ends, a.teams[0].breakaway_ends);
  EXPECT_EQ(a.left, left.ToString());
  EXPECT_NE(a.left, "cmu99");  // the breakaway strategy given is kept
}

TEST(PlayMatchTest, TeamNamesAreGameLogNames) {
  EXPECT_EQ(MatchTeamName(agent::ParseTeam("cmu98")), "cmu98");
  const std::string s2 = MatchTeamName(agent::ParseTeam("cmu99(breakaway=s2)"));
  EXPECT_EQ(s2.find_first_of("() \t"), std::string::npos) << s2;
  EXPECT_EQ(s2.rfind("cmu99", 0), 0u) << s2;
}

}  // namespace
}  // namespace imbbop::experiment
