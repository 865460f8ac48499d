// The team goalie (src/agent/team_goalie.cc) in scripted worlds, driven through the game loop:
// the goalie decides from its Belief; the other players are scripted commands.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../../src/agent/team_internal.h"
#include "imbbop/agent/game_loop.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/agent/team.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop::agent {
namespace {

constexpr int kGoalie = SlotOf(Side::kLeft, 1);

const Params& P() {
  static const Params p = Params::Rcss19();
  return p;
}

std::unique_ptr<Agent> MakeGoalie(TeamKind kind) {
  detail::TeamConfig c;
  c.kind = kind;
  std::unique_ptr<Agent> g = detail::MakeTeamGoalie(c);
  g->Start(P());
  return g;
}

const TeamDecision& DecisionOf(const Agent& a) {
  return dynamic_cast<const TeamMember&>(a).last_decision();
}

// whether global p lies inside the left side's penalty area
bool InLeftArea(Vec2 p) {
  return p.x <= -52.5 + Params::kPenaltyAreaLength && p.x >= -52.5 &&
         std::fabs(p.y) <= Params::kPenaltyAreaWidth * 0.5;
}

// A world in play_on with the left goalie at pos facing body (deg).
World WithGoalie(std::uint64_t seed, Vec2 pos = {-50.0, 0.0}, double body = 0.0) {
  World w = MakeWorld(P(), seed);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(P(), w, Side::kLeft, 1, true, pos, body);
  return w;
}

// Runs cycles of the game loop with the goalie seated; script(cycle, commands) sets the other
// players' commands (cleared every cycle) before the goalie decides; each(cycle, events,
// decision) sees the outcome. Stops early when each returns false.
struct Driver {
  Agent* goalie;
  std::vector<TeamDecision> decisions;
  template <typename Script, typename Each>
  void Play(World& w, int cycles, Script script, Each each) {
    std::array<Seat, 1> seats{Seat(kGoalie, goalie)};
    Commands commands{};
    for (int c = 0; c < cycles; ++c) {
      commands = Commands{};
      script(c, commands);
      const Events e = PlayCycle(P(), w, seats, commands);
      decisions.push_back(DecisionOf(*goalie));
      if (!each(c, e, decisions.back())) break;
    }
  }
};

const auto kNoScript = [](int, Commands&) {};

// A kick by the player in slot at cycle 0 only: power, direction relative to its body.
auto KickAtStart(int slot, double power, double dir = 0.0) {
  return [=](int c, Commands& cmds) {
    if (c == 0) cmds[slot].body = BodyCommand::Kick(power, dir);
  };
}

// The goalie at (-50, 0) and a kicker of kicker_side (left 2 or right 9) at (-41.4, 0) facing it
// with the ball 0.6 m ahead: its kick of power 45 sends the ball to the goalie at about
// 1.1 m/cycle. *kicker_slot receives the kicker's slot.
World SlowBallToGoalie(std::uint64_t seed, Side kicker_side, int* kicker_slot) {
  World w = WithGoalie(seed);
  const int unum = kicker_side == Side::kLeft ? 2 : 9;
  AddPlayer(P(), w, kicker_side, unum, false, {-41.4, 0.0}, 180.0);
  *kicker_slot = SlotOf(kicker_side, unum);
  TrainerMoveBall(w, {-42.0, 0.0});
  return w;
}

TEST(TeamGoalieTest, SpecAndMember) {
  auto g = MakeGoalie(TeamKind::kCmu99);
  EXPECT_EQ(g->Spec(), "cmu99#1");
  EXPECT_EQ(DecisionOf(*g).time, -1);
  EXPECT_EQ(MakeGoalie(TeamKind::kCmu98)->Spec(), "cmu98#1");
}

TEST(TeamGoalieTest, CatchesAShotAtItsGoal) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      World w = WithGoalie(seed, {-50.0, 0.5}, 0.0);
      // the shooter 15 m out, the ball 0.6 m ahead of it toward a point 1.5 m off the goal centre
      const Vec2 shooter{-37.0, 4.0}, aim{-52.5, 1.5 * (seed % 2 == 0 ? 1.0 : -1.0)};
      const Vec2 u = (aim - shooter).with_length(1.0);
      AddPlayer(P(), w, Side::kRight, 9, false, shooter, u.th_deg());
      TrainerMoveBall(w, shooter + u * 0.6);
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      bool caught = false;
      run.Play(w, 30, KickAtStart(SlotOf(Side::kRight, 9), 100.0),
               [&](int, const Events& e, const TeamDecision&) {
                 EXPECT_EQ(e.goal, Side::kNeutral);
                 caught = caught || e.caught;
                 return !caught;
               });
      EXPECT_TRUE(caught) << "seed " << seed;
      EXPECT_EQ(w.ball_catcher, kGoalie);
      EXPECT_EQ(w.play_mode, PlayMode::kFreeKickLeft);
      EXPECT_EQ(run.decisions.back().action, TeamAction::kCatch);
    }
  }
}

TEST(TeamGoalieTest, KicksATeammatesBallAwayButCatchesAnOpponents) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      // a teammate's kick: never caught (a back pass), kicked instead
      int kicker = -1;
      World w = SlowBallToGoalie(seed, Side::kLeft, &kicker);
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      bool kicked = false;
      run.Play(w, 30, KickAtStart(kicker, 45.0), [&](int, const Events& e, const TeamDecision& d) {
        EXPECT_FALSE(e.caught);
        EXPECT_NE(d.action, TeamAction::kCatch);
        EXPECT_NE(e.mode_after, PlayMode::kBackPassLeft);
        kicked = kicked || d.kicked;
        return true;
      });
      EXPECT_TRUE(kicked) << "seed " << seed;
      EXPECT_GE(w.player(Side::kLeft, 1).counts.kick, 1);
      EXPECT_EQ(w.player(Side::kLeft, 1).counts.catch_, 0);
      // the same ball kicked by an opponent: caught
      World v = SlowBallToGoalie(seed, Side::kRight, &kicker);
      auto h = MakeGoalie(kind);
      Driver again{h.get(), {}};
      bool caught = false;
      again.Play(v, 30, KickAtStart(kicker, 45.0), [&](int, const Events& e, const TeamDecision&) {
        caught = caught || e.caught;
        return !caught;
      });
      EXPECT_TRUE(caught) << "seed " << seed;
      EXPECT_EQ(v.play_mode, PlayMode::kFreeKickLeft);
    }
  }
}

TEST(TeamGoalieTest, CatchesATeammatesBallOnceAnOpponentHasKickedIt) {
  // a teammate's ball toward the goalie, kicked on by an opponent standing in its path: the
  // opponent is the last kicker, the catch is no back pass
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      World w = WithGoalie(seed);
      AddPlayer(P(), w, Side::kLeft, 2, false, {-30.4, 0.0}, 180.0);
      AddPlayer(P(), w, Side::kRight, 9, false, {-38.0, 0.6}, 180.0);
      TrainerMoveBall(w, {-31.0, 0.0});
      const int mate = SlotOf(Side::kLeft, 2), opp = SlotOf(Side::kRight, 9);
      bool opp_kicked = false;
      const auto script = [&](int c, Commands& cmds) {
        if (c == 0) cmds[mate].body = BodyCommand::Kick(60.0, 0.0);
        if (c > 0 && !opp_kicked && Kickable(P(), w, opp)) {
          // on toward the goal centre, body 180: straight ahead
          const Vec2 to = Vec2{-52.5, 0.0} - w.ball.pos;
          cmds[opp].body = BodyCommand::Kick(40.0, NormalizeDeg(to.th_deg() - 180.0));
          opp_kicked = true;
        }
      };
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      bool caught = false;
      run.Play(w, 40, script, [&](int, const Events& e, const TeamDecision&) {
        EXPECT_NE(e.mode_after, PlayMode::kBackPassLeft);
        caught = caught || e.caught;
        return !caught;
      });
      ASSERT_TRUE(opp_kicked) << "seed " << seed;
      EXPECT_TRUE(caught) << "seed " << seed;
    }
  }
}

// The ball at (-42, 0) with two players within their kickable area: kicker_side's kicker 0.6 m
// behind it facing the goalie (its kick straight ahead has the full kick power rate but for
// the distance), the other side's player 1.05 m beside it facing away (the ball right behind
// it at the edge of its kickable area: about half the kick power rate). *kicker_slot receives
// the kicker's slot.
World TwoNearTheBall(std::uint64_t seed, Side kicker_side, int* kicker_slot) {
  World w = WithGoalie(seed);
  const Side other = kicker_side == Side::kLeft ? Side::kRight : Side::kLeft;
  const int unum = kicker_side == Side::kLeft ? 2 : 9;
  AddPlayer(P(), w, kicker_side, unum, false, {-41.4, 0.0}, 180.0);
  AddPlayer(P(), w, other, kicker_side == Side::kLeft ? 9 : 2, false, {-42.0, 1.05}, 90.0);
  *kicker_slot = SlotOf(kicker_side, unum);
  TrainerMoveBall(w, {-42.0, 0.0});
  return w;
}

TEST(TeamGoalieTest, TellsAnOpponentsHardKickFromATeammatesBesideTheBall) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      // the opponent's full-power kick: a push about twice what the teammate beside the ball
      // could give it, so not the teammate's kick alone: caught (the referee: no back pass)
      int kicker = -1;
      World w = TwoNearTheBall(seed, Side::kRight, &kicker);
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      bool caught = false;
      run.Play(w, 30, KickAtStart(kicker, 100.0), [&](int, const Events& e, const TeamDecision&) {
        EXPECT_NE(e.mode_after, PlayMode::kBackPassLeft);
        EXPECT_EQ(e.goal, Side::kNeutral);
        caught = caught || e.caught;
        return !caught;
      });
      EXPECT_TRUE(caught) << "seed " << seed;
      EXPECT_EQ(w.play_mode, PlayMode::kFreeKickLeft);
      // the teammate's gentle kick with the opponent beside the ball: either could have given
      // that push, so it counts as the teammate's: never caught
      World v = TwoNearTheBall(seed, Side::kLeft, &kicker);
      auto h = MakeGoalie(kind);
      Driver again{h.get(), {}};
      again.Play(v, 30, KickAtStart(kicker, 45.0),
                 [&](int, const Events& e, const TeamDecision& d) {
                   EXPECT_FALSE(e.caught);
                   EXPECT_NE(d.action, TeamAction::kCatch);
                   EXPECT_NE(e.mode_after, PlayMode::kBackPassLeft);
                   return true;
                 });
      EXPECT_EQ(v.player(Side::kLeft, 1).counts.catch_, 0) << "seed " << seed;
    }
  }
}

// The goalie 1 m off its goal line facing along it (body -90: a ball passing on its +y side
// is behind its body, at a poor kick power rate) and a teammate at (-46.4, 0.95) with the
// ball 0.6 m ahead facing the goal: its full-power kick passes about 0.9 m beside the goalie
// at over 2 m/cycle, 1 m from the line, where one kick of the goalie cannot keep it out.
World FastBallPastTheGoalie(std::uint64_t seed) {
  World w = WithGoalie(seed, {-51.5, 0.0}, -90.0);
  AddPlayer(P(), w, Side::kLeft, 2, false, {-46.4, 0.95}, 180.0);
  TrainerMoveBall(w, {-47.0, 0.95});
  return w;
}

TEST(TeamGoalieTest, CatchesABallNoKickKeepsOutEvenIfATeammateKickedIt) {
  // the last resort: the back-pass rule forbids the catch, but no kick keeps the ball out of
  // the goal: caught (the referee's back-pass free kick), never a goal. (A ball that hits the
  // goalie's body is cleared as before.)
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    int caught_seeds = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      World w = FastBallPastTheGoalie(seed);
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      bool caught = false, conceded = false;
      run.Play(w, 30, KickAtStart(SlotOf(Side::kLeft, 2), 100.0),
               [&](int, const Events& e, const TeamDecision&) {
                 caught = caught || e.caught || e.mode_after == PlayMode::kBackPassLeft;
                 conceded = conceded || e.goal == Side::kRight;
                 return !caught && !conceded && w.play_mode == PlayMode::kPlayOn;
               });
      EXPECT_FALSE(conceded) << "seed " << seed;
      if (caught) ++caught_seeds;
    }
    EXPECT_GE(caught_seeds, 2);
  }
}

// The breakaway study's scene (src/experiment/breakaway.cc, StartTrial): the left striker and
// the ball 30 m from the right goal's centre at a bearing spread evenly over +-15 deg, the
// right goalie 1 m in front of the goal centre; trials of at most 300 cycles on the paper's
// server (era1999). The share of trials that end in the striker's goal.
double BreakawayGoalShare(const std::string& striker_spec, Agent& goalie, int trials) {
  const Params p = Params::Era1999();
  std::unique_ptr<Agent> striker = MakeStartedAgent(p, ParseStrategy(striker_spec, Role::kStriker));
  const int s_slot = SlotOf(Side::kLeft, 9), g_slot = SlotOf(Side::kRight, 1);
  int goals = 0;
  for (int k = 0; k < trials; ++k) {
    World w = MakeWorld(p, 100 + static_cast<std::uint64_t>(k));
    AddPlayer(p, w, Side::kLeft, 9, false, {0.0, 0.0}, 0.0);
    AddPlayer(p, w, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
    const Vec2 goal{52.5, 0.0};
    const double bearing = 165.0 + 30.0 * k / (trials - 1);
    const double s_body = NormalizeDeg(bearing + 180.0), g_body = 180.0;
    const Vec2 still{};
    TrainerChangeMode(p, w, PlayMode::kPlayOn);
    TrainerMoveBall(w, goal + Vec2::FromPolarDeg(30.0, bearing), still);
    TrainerMovePlayer(p, w, s_slot, goal + Vec2::FromPolarDeg(30.5, bearing), &s_body, &still);
    TrainerMovePlayer(p, w, g_slot, {51.5, 0.0}, &g_body, &still);
    TrainerRecover(p, w);
    striker->Reset();
    goalie.Reset();
    std::array<Seat, 2> seats{Seat(s_slot, striker.get()), Seat(g_slot, &goalie)};
    Commands commands{};
    for (int c = 0; c < 300; ++c) {
      const Events e = PlayCycle(p, w, seats, commands);
      EXPECT_NE(e.mode_after, PlayMode::kCatchFaultRight);
      if (e.goal == Side::kLeft) ++goals;
      if (w.play_mode != PlayMode::kPlayOn) break;
    }
  }
  return static_cast<double>(goals) / trials;
}

TEST(TeamGoalieTest, StopsBreakawaysAtLeastAsWellAsTheStudysBestGoalie) {
  // In the study's own scene (StartTrial's random start, 300 trials) the team goalie concedes
  // 2.7% against distance(d=17) (s4) and 25.7% against imbbop(margin=1,steal=6) (s1); the
  // study's goalies wait / runout(at=24) / runout(at=35) concede 22 / 10 / 18% against s4 and
  // 99 / 28 / 91% against s1. In this scene's 150 trials: cmu99's goalie 3.3% (s4) and 13.3%
  // (s1), cmu98's 2.7% and 15.3%, runout(at=24) 8.7% (s4); the goalie of the previous version
  // (half-way block point within 15 m) 34% and 32-33%. The bounds are about 3 binomial sd
  // (1.4 and 2.9 points) above the measured shares; runout(at=24), the study's best, plays the
  // same trials against s4 and must concede at least as often.
  const Params p = Params::Era1999();
  constexpr int kTrials = 150;
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    detail::TeamConfig c;
    c.kind = kind;
    std::unique_ptr<Agent> g = detail::MakeTeamGoalie(c);
    g->Start(p);
    const double s4 = BreakawayGoalShare("s4", *g, kTrials);
    const double s1 = BreakawayGoalShare("s1", *g, kTrials);
    EXPECT_LE(s4, 0.07) << TeamKindName(kind);
    EXPECT_LE(s1, 0.24) << TeamKindName(kind);
    std::unique_ptr<Agent> g2 = MakeStartedAgent(p, ParseStrategy("g2", Role::kGoalie));
    EXPECT_LE(s4, BreakawayGoalShare("s4", *g2, kTrials)) << TeamKindName(kind);
  }
}

// An opponent standing still with the ball at (-38, 3), 12.4 m from the goalie.
World Holder(std::uint64_t seed) {
  World w = WithGoalie(seed);
  AddPlayer(P(), w, Side::kRight, 9, false, {-37.5, 3.0}, 180.0);
  TrainerMoveBall(w, {-38.0, 3.0});
  return w;
}

TEST(TeamGoalieTest, LeavesItsLineOnTheirBreakawayButGuardsWithDefendersBetween) {
  const Vec2 holder{-37.5, 3.0};
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    // their-breakaway: no defender in the cone (one far behind the holder)
    World w = Holder(7);
    AddPlayer(P(), w, Side::kLeft, 6, false, {-20.0, 0.0}, 180.0);
    auto g = MakeGoalie(kind);
    Driver run{g.get(), {}};
    const double d0 = w.player(Side::kLeft, 1).pos.dist(holder);
    run.Play(w, 8, kNoScript, [](int, const Events&, const TeamDecision&) { return true; });
    EXPECT_EQ(run.decisions.front().action, TeamAction::kIntercept);
    EXPECT_LT(w.player(Side::kLeft, 1).pos.dist(holder), d0 - 3.0);
    // two defenders between ball and goal: not a breakaway, the goalie keeps its guard
    World v = Holder(7);
    AddPlayer(P(), v, Side::kLeft, 2, false, {-43.0, 2.0}, 0.0);
    AddPlayer(P(), v, Side::kLeft, 3, false, {-45.0, 1.0}, 0.0);
    auto h = MakeGoalie(kind);
    Driver guard{h.get(), {}};
    guard.Play(v, 12, kNoScript, [](int, const Events&, const TeamDecision& d) {
      EXPECT_EQ(d.action, TeamAction::kPosition);
      return true;
    });
    EXPECT_LT(v.player(Side::kLeft, 1).pos.dist({-52.5, 0.0}), 5.5);
  }
}

TEST(TeamGoalieTest, AfterACatchMovesAtMostTwiceStaysInItsAreaAndKicksOnce) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      int kicker = -1;
      World w = SlowBallToGoalie(seed, Side::kRight, &kicker);
      AddPlayer(P(), w, Side::kLeft, 4, false, {-30.0, 2.0}, 0.0);
      AddPlayer(P(), w, Side::kLeft, 6, false, {-22.0, 22.0}, 0.0);
      AddPlayer(P(), w, Side::kLeft, 7, false, {-22.0, -22.0}, 0.0);
      AddPlayer(P(), w, Side::kRight, 10, false, {-30.0, 10.0}, 180.0);
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      int caught_at = -1, kicked_at = -1, left_at = -1;
      int kicks_at_catch = 0;
      TeamDecision kick;
      run.Play(
          w, 80, KickAtStart(kicker, 45.0), [&](int c, const Events& e, const TeamDecision& d) {
            EXPECT_NE(e.mode_after, PlayMode::kCatchFaultLeft);
            EXPECT_NE(e.mode_after, PlayMode::kFreeKickFaultLeft);
            EXPECT_NE(e.mode_after, PlayMode::kBackPassLeft);
            const Player& me = w.player(Side::kLeft, 1);
            if (e.caught) {
              caught_at = c;
              kicks_at_catch = me.counts.kick;
            }
            if (w.ball_catcher == kGoalie) {
              EXPECT_TRUE(InLeftArea(w.ball.pos)) << "cycle " << c;
              EXPECT_LE(me.goalie_moves, static_cast<int>(P().goalie_max_moves));
            }
            if (caught_at >= 0 && kicked_at < 0 && d.kicked) {
              kicked_at = c;
              kick = d;
            }
            if (kicked_at >= 0 && left_at < 0) {
              bool reached = !InLeftArea(w.ball.pos);
              for (int u : {4, 6, 7}) {
                reached =
                    reached || w.player(Side::kLeft, u).pos.dist(w.ball.pos) <= P().kickable_area();
              }
              if (reached) left_at = c;
            }
            return left_at < 0 || c < left_at + 10;
          });
      ASSERT_GE(caught_at, 0) << "seed " << seed;
      ASSERT_GE(kicked_at, 0) << "seed " << seed;
      EXPECT_LE(kicked_at - caught_at, 20);
      EXPECT_GE(left_at, 0) << "seed " << seed;
      EXPECT_EQ(w.player(Side::kLeft, 1).counts.kick, kicks_at_catch + 1);
      EXPECT_GE(w.player(Side::kLeft, 1).counts.move, 1);
      EXPECT_LE(w.player(Side::kLeft, 1).counts.move, static_cast<int>(P().goalie_max_moves));
      EXPECT_TRUE(kick.release);
      EXPECT_TRUE(kick.set_play);
      // two teammates unmarked on the wings: a pass (cmu99: a safe one by the pass model)
      EXPECT_EQ(kick.action, TeamAction::kPass);
      EXPECT_GT(kick.speed, 1.0);
      EXPECT_TRUE(kick.receiver == 4 || kick.receiver == 6 || kick.receiver == 7);
      if (kind == TeamKind::kCmu99) {
        EXPECT_GT(kick.pass_margin, 0.0);
        EXPECT_NE(kick.pass_margin, model::kNever);
      } else {
        EXPECT_EQ(kick.pass_margin, model::kNever);
      }
    }
  }
}

TEST(TeamGoalieTest, AfterACatchClearsWhenEveryTeammateIsMarked) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    int kicker = -1;
    World w = SlowBallToGoalie(2, Side::kRight, &kicker);
    // the one teammate out of the area, an opponent 1 m from it on the goalie's side
    AddPlayer(P(), w, Side::kLeft, 6, false, {-25.0, 15.0}, 0.0);
    AddPlayer(P(), w, Side::kRight, 10, false, {-26.0, 14.5}, 0.0);
    auto g = MakeGoalie(kind);
    Driver run{g.get(), {}};
    TeamDecision kick;
    bool caught = false, left = false;
    run.Play(w, 60, KickAtStart(kicker, 45.0), [&](int, const Events& e, const TeamDecision& d) {
      caught = caught || e.caught;
      if (caught && d.kicked) kick = d;
      left = left || (kick.kicked && !InLeftArea(w.ball.pos));
      return !left;
    });
    ASSERT_TRUE(caught);
    EXPECT_EQ(kick.action, TeamAction::kClear);
    EXPECT_EQ(kick.receiver, 0);
    EXPECT_TRUE(left);
  }
}

TEST(TeamGoalieTest, TakesItsOwnGoalKickButNotTheOpponents) {
  for (const TeamKind kind : {TeamKind::kCmu99, TeamKind::kCmu98}) {
    for (const double y : {9.16, -9.16}) {
      World w = WithGoalie(3);
      AddPlayer(P(), w, Side::kLeft, 6, false, {-22.0, 22.0}, 0.0);
      AddPlayer(P(), w, Side::kRight, 9, false, {-30.0, 0.0}, 180.0);
      TrainerMoveBall(w, {-47.0, y});
      TrainerChangeMode(P(), w, PlayMode::kGoalKickLeft);
      auto g = MakeGoalie(kind);
      Driver run{g.get(), {}};
      int play_on_at = -1;
      run.Play(w, 60, kNoScript, [&](int c, const Events& e, const TeamDecision& d) {
        EXPECT_NE(e.mode_after, PlayMode::kFreeKickFaultLeft);
        EXPECT_NE(e.mode_after, PlayMode::kDropBall);
        if (e.mode_after == PlayMode::kGoalKickLeft) {
          EXPECT_TRUE(d.set_play);
        }
        if (play_on_at < 0 && e.mode_after == PlayMode::kPlayOn) play_on_at = c;
        return play_on_at < 0 || c < play_on_at + 5;
      });
      EXPECT_GE(play_on_at, 0);
      EXPECT_LE(play_on_at, 30);
      EXPECT_EQ(w.player(Side::kLeft, 1).counts.kick, 1);
      EXPECT_FALSE(InLeftArea(w.ball.pos));
    }
    // the opponents' goal kick: the goalie keeps its guard and never touches the ball
    World v = WithGoalie(3);
    AddPlayer(P(), v, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
    TrainerMoveBall(v, {47.0, 9.16});
    TrainerChangeMode(P(), v, PlayMode::kGoalKickRight);
    auto h = MakeGoalie(kind);
    Driver run{h.get(), {}};
    run.Play(v, 20, kNoScript, [](int, const Events&, const TeamDecision& d) {
      EXPECT_EQ(d.action, TeamAction::kPosition);
      EXPECT_FALSE(d.set_play);
      EXPECT_FALSE(d.kicked);
      return true;
    });
    EXPECT_EQ(v.player(Side::kLeft, 1).counts.kick, 0);
  }
}

TEST(TeamGoalieTest, MovesToItsKickOffPositionBeforeKickOff) {
  World w = MakeWorld(P(), 2);
  AddPlayer(P(), w, Side::kRight, 1, true, {10.0, 20.0}, 0.0);
  auto g = MakeGoalie(TeamKind::kCmu99);
  std::array<Seat, 1> seats{Seat(SlotOf(Side::kRight, 1), g.get())};
  Commands commands{};
  PlayCycle(P(), w, seats, commands);
  EXPECT_EQ(DecisionOf(*g).action, TeamAction::kMove);
  const Vec2 own = Formation::CMUnitedLike().KickOffPosition(1, false);
  EXPECT_LT(w.player(Side::kRight, 1).pos.dist(OwnToGlobal(Side::kRight, own)), 1e-6);
  PlayCycle(P(), w, seats, commands);
  EXPECT_EQ(DecisionOf(*g).action, TeamAction::kNone);  // there: no second move
}

TEST(TeamGoalieTest, Cmu99GoesForALooseBallByTheIdealModelCmu98RecordsNoModelValue) {
  // a loose ball rolling slowly into the area, the nearest opponent 12 m behind it
  const auto world = [] {
    World w = WithGoalie(5);
    AddPlayer(P(), w, Side::kRight, 9, false, {-25.0, 8.0}, 180.0);
    TrainerMoveBall(w, {-37.0, 8.0}, {-0.8, -0.2});
    return w;
  };
  World w = world();
  auto g = MakeGoalie(TeamKind::kCmu99);
  Driver run{g.get(), {}};
  run.Play(w, 3, kNoScript, [](int, const Events&, const TeamDecision&) { return true; });
  const TeamDecision& first = run.decisions.front();
  EXPECT_EQ(first.action, TeamAction::kIntercept);
  EXPECT_NE(first.intercept_cycles, model::kNever);
  EXPECT_GT(first.intercept_cycles, 0.0);
  // cmu98 in the same and in the other scripted situations: no model value, ever
  const auto no_model = [](const TeamDecision& d) {
    EXPECT_EQ(d.intercept_cycles, model::kNever);
    EXPECT_EQ(d.pass_margin, model::kNever);
    EXPECT_EQ(d.shot_margin, model::kNever);
    EXPECT_EQ(d.steal_margin, model::kNever);
  };
  World v = world();
  auto h = MakeGoalie(TeamKind::kCmu98);
  Driver r98{h.get(), {}};
  bool went = false;
  r98.Play(v, 60, kNoScript, [&](int, const Events&, const TeamDecision& d) {
    no_model(d);
    went = went || d.action == TeamAction::kIntercept;
    return true;
  });
  EXPECT_TRUE(went);  // the distance rule sends it too
  int kicker = -1;
  World u = SlowBallToGoalie(4, Side::kRight, &kicker);
  AddPlayer(P(), u, Side::kLeft, 6, false, {-22.0, 22.0}, 0.0);
  auto k = MakeGoalie(TeamKind::kCmu98);
  Driver after{k.get(), {}};
  int kicks = 0;
  after.Play(u, 40, KickAtStart(kicker, 45.0), [&](int, const Events&, const TeamDecision& d) {
    no_model(d);
    kicks += d.kicked;
    return true;
  });
  EXPECT_EQ(kicks, 1);
}

TEST(TeamGoalieTest, SavesAShootOutPenaltyOnEitherGoal) {
  // the right side takes a penalty on the goal pen_side names; the left goalie defends it,
  // whichever side's goal it is (the shoot-out is played on one goal)
  for (const Side pen_side : {Side::kLeft, Side::kRight}) {
    const double s = pen_side == Side::kLeft ? -1.0 : 1.0;  // the goal's x sign
    World w = MakeWorld(P(), 11);
    AddPlayer(P(), w, Side::kLeft, 1, true, {s * 51.0, 0.0}, 0.0);
    AddPlayer(P(), w, Side::kRight, 1, true, {s * 53.0, 24.0}, 0.0);
    AddPlayer(P(), w, Side::kRight, 9, false, {s * 40.5, 0.0}, s > 0 ? 0.0 : 180.0);
    w.referee.penalty.started = true;
    w.referee.penalty.pen_side = pen_side;
    w.referee.penalty.taker_side = Side::kRight;
    w.referee.penalty.timer = static_cast<int>(P().pen_taken_wait);
    w.play_mode = PlayMode::kPenaltyTakenRight;
    // the shot from 11 m toward a point 1.5 m inside the centre
    const Vec2 from{s * 41.5, 0.0}, aim{s * 52.5, 1.5};
    TrainerMoveBall(w, from, (aim - from).with_length(2.2));
    auto g = MakeGoalie(TeamKind::kCmu99);
    Driver run{g.get(), {}};
    bool saved = false;
    run.Play(w, 20, kNoScript, [&](int, const Events& e, const TeamDecision&) {
      EXPECT_NE(e.mode_after, PlayMode::kPenaltyScoreRight);
      saved = saved || e.mode_after == PlayMode::kPenaltyMissRight;
      return !saved;
    });
    EXPECT_TRUE(saved) << "pen_side " << static_cast<int>(pen_side);
    EXPECT_EQ(run.decisions.back().action, TeamAction::kCatch);
  }
}

}  // namespace
}  // namespace imbbop::agent
