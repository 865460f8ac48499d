// The team's field players in scripted scenes built as Worlds: better-shot(k) passes, the
// dribble stopped by cycles-to-steal, the shot on shot-margin executed as rated, one release per
// shot (on the kick the ball leaves with), the breakaway delegated to the striker (its shot's
// kicks carrying its margin), who goes for a loose ball, the team memo against a fresh race, set
// plays taken once by the right side, direct free kicks shot in one kick, the penalty shoot-out
// through the referee, and cmu98's rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "../../src/agent/team_internal.h"
#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/game_loop.h"
#include "imbbop/agent/skills.h"
#include "imbbop/agent/team.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/model/kick.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

Params NoNoise(Params p) {
  p.ball_rand = p.player_rand = p.kick_rand = 0.0;
  return p;
}

// a started field player of spec
std::unique_ptr<Agent> Player(const Params& p, const std::string& spec, int unum) {
  std::unique_ptr<Agent> a = detail::MakeFieldPlayer(detail::ConfigOf(ParseTeam(spec)), unum);
  a->Start(p);
  return a;
}

const TeamDecision& DecisionOf(const Agent& a) {
  return dynamic_cast<const TeamMember&>(a).last_decision();
}

// A play_on scene: the left player 9 holding the ball (0.4 m ahead of it, facing +x).
struct Scene {
  Params p = NoNoise(Params::Rcss19());
  World w = MakeWorld(p, 7);
  static constexpr int kHolder = SlotOf(Side::kLeft, 9);
  explicit Scene(Vec2 holder, double body = 0.0) {
    w.play_mode = PlayMode::kPlayOn;
    AddPlayer(p, w, Side::kLeft, 9, false, holder, body);
    TrainerMoveBall(w, holder + Vec2::FromPolarDeg(0.4, body));
  }
  void Mate(int unum, Vec2 pos) { AddPlayer(p, w, Side::kLeft, unum, false, pos, 0.0); }
  void Opp(int unum, Vec2 pos, bool goalie = false) {
    AddPlayer(p, w, Side::kRight, unum, goalie, pos, 180.0);
  }
  // holder's decision (spec's team)
  TeamDecision Decide(const std::string& spec, PlayerCommands* cmd = nullptr) {
    auto a = Player(p, spec, 9);
    const PlayerCommands c = a->Act(ExactBelief(w, kHolder));
    if (cmd != nullptr) *cmd = c;
    return DecisionOf(*a);
  }
};

TEST(TeamPlayerTest, BetterShotPassesToTheOpenTeammate) {
  // the holder wide at a bad angle, the goalie on the near post; teammate 10 in front of the
  // far half of the goal with nobody near it
  const auto scene = [](Vec2 goalie, bool marked) {
    Scene s({40.0, -22.0}, 90.0);
    s.Opp(1, goalie, true);
    s.Opp(2, {49.0, -10.0});  // two defenders in the holder's cone: no breakaway
    s.Opp(3, {50.0, -8.0});
    s.Mate(10, {37.0, -6.0});
    if (marked) s.Opp(4, {37.5, -4.8});
    return s;
  };
  Scene s = scene({51.0, -6.0}, false);
  PlayerCommands cmd;
  const TeamDecision d = s.Decide("cmu99", &cmd);
  ASSERT_EQ(d.action, TeamAction::kPass) << TeamActionName(d.action) << " shot_margin "
                                         << d.shot_margin << " pass_margin " << d.pass_margin;
  EXPECT_EQ(d.receiver, 10);
  EXPECT_EQ(d.better_shot, 10);
  EXPECT_TRUE(d.kicked);
  EXPECT_TRUE(d.release);
  EXPECT_FALSE(d.breakaway);
  EXPECT_GE(d.shot_margin, 1.0);  // its own shot was rated, and is poor
  EXPECT_GT(d.pass_margin, 0.0);  // the pass is safe by the pass model
  EXPECT_EQ(cmd.body.kind, BodyCommand::Kind::kKick);

  // the same with teammate 10 marked: better-shot still names it, but the pass is not safe
  Scene m = scene({51.0, -6.0}, true);
  const TeamDecision dm = m.Decide("cmu99");
  EXPECT_EQ(dm.better_shot, 10);
  EXPECT_LE(dm.pass_margin, 0.0);
  EXPECT_NE(dm.action, TeamAction::kPass) << "receiver " << dm.receiver;

  // and with the goalie in the middle of the goal: the teammate's shot is no better
  Scene g = scene({51.5, 0.0}, false);
  const TeamDecision dg = g.Decide("cmu99");
  EXPECT_EQ(dg.better_shot, 0);
  EXPECT_NE(dg.shot_margin, model::kNever);
  EXPECT_NE(dg.receiver, 10);
}

TEST(TeamPlayerTest, DribblesOnlyWhileNoOpponentCanSteal) {
  // midfield, two opponents far ahead in the cone (no breakaway); the nearest opponent moves in
  const auto scene = [](Vec2 nearest) {
    Scene s({0.0, 0.0});
    s.Opp(1, {50.0, 0.0}, true);
    s.Opp(2, {35.0, 1.0});
    s.Opp(3, nearest);
    return s;
  };
  Scene far = scene({10.0, 15.0});
  const TeamDecision d = far.Decide("cmu99");
  EXPECT_EQ(d.action, TeamAction::kDribble);
  ASSERT_NE(d.steal_margin, model::kNever);
  EXPECT_LT(d.steal_margin, 1.0);  // T - t < 1: cycles-to-steal allows the dribble
  EXPECT_TRUE(d.kicked);

  int stopped = 0;
  for (const Vec2 at : {Vec2{1.8, 0.8}, Vec2{1.5, -1.0}, Vec2{2.0, 0.0}, Vec2{0.5, 1.6}}) {
    Scene near = scene(at);
    const TeamDecision dn = near.Decide("cmu99");
    ASSERT_NE(dn.steal_margin, model::kNever);
    EXPECT_GE(dn.steal_margin, 1.0) << at.x << "," << at.y;
    EXPECT_NE(dn.action, TeamAction::kDribble) << at.x << "," << at.y;
    stopped += dn.action != TeamAction::kDribble;
  }
  EXPECT_EQ(stopped, 4);

  // a larger dribble_threshold lets it dribble on at the same distance
  Scene near = scene({1.8, 0.8});
  const TeamDecision dt = near.Decide("cmu99(dribble_threshold=20)");
  EXPECT_EQ(dt.action, TeamAction::kDribble);
}

TEST(TeamPlayerTest, ShootsOnShotMarginAndExecutesTheRatedShot) {
  // 16 m out, the goalie off its line on one side, two defenders in the cone but far from the
  // shot's line to the other post; no teammate to pass to
  Scene s({37.0, -3.0}, 0.0);
  s.Opp(1, {49.0, -3.0}, true);
  s.Opp(2, {46.0, -2.0});
  s.Opp(3, {47.0, -4.0});
  PlayerCommands cmd;
  const TeamDecision d = s.Decide("cmu99", &cmd);
  ASSERT_EQ(d.action, TeamAction::kShoot) << TeamActionName(d.action) << " " << d.shot_margin;
  EXPECT_LT(d.shot_margin, 1.0);  // shoot_margin's default
  EXPECT_TRUE(d.kicked);
  EXPECT_EQ(d.better_shot, 0);
  // the first kick is the rated plan's first kick: the planner's plan to the decision's target
  const model::KickPlanner planner(s.p);
  const model::ShotPlan plan =
      planner.Plan(KickStateOf(ExactBelief(s.w, Scene::kHolder)), d.target, 4);
  ASSERT_TRUE(plan.valid);
  ASSERT_EQ(cmd.body.kind, BodyCommand::Kind::kKick);
  EXPECT_EQ(cmd.body.a, plan.first_power);
  EXPECT_EQ(cmd.body.b, plan.first_dir);
  EXPECT_EQ(d.release, plan.kicks == 1);
  EXPECT_EQ(d.speed, plan.speed);
  EXPECT_GT(d.target.x, 52.0);
  EXPECT_GT(d.target.y, 0.0);  // the post away from the goalie

  // with shoot_margin below its margin it does not shoot (it dribbles or passes instead)
  Scene t({37.0, -3.0}, 0.0);
  t.Opp(1, {49.0, -3.0}, true);
  t.Opp(2, {46.0, -2.0});
  t.Opp(3, {47.0, -4.0});
  const TeamDecision dt =
      t.Decide("cmu99(shoot_margin=" + std::to_string(d.shot_margin - 0.5) + ")");
  EXPECT_EQ(dt.shot_margin, d.shot_margin);
  EXPECT_NE(dt.action, TeamAction::kShoot);
}

TEST(TeamPlayerTest, ShotIsFollowedThroughToItsRelease) {
  // the multi-kick shot: committed, its kicks sent cycle after cycle until the release
  Scene s({37.0, -3.0}, 90.0);  // facing sideways: the shot needs set-up kicks
  s.Opp(1, {49.0, -3.0}, true);
  s.Opp(2, {46.0, -2.0});
  s.Opp(3, {47.0, -4.0});
  auto a = Player(s.p, "cmu99", 9);
  std::vector<TeamDecision> ds;
  for (int k = 0; k < 6; ++k) {
    const PlayerCommands c = a->Act(ExactBelief(s.w, Scene::kHolder));
    ds.push_back(DecisionOf(*a));
    ApplyBody(s.p, s.w, Scene::kHolder, c.body);
    Step(s.p, s.w);
    if (ds.back().release) break;
  }
  ASSERT_EQ(ds.front().action, TeamAction::kShoot);
  ASSERT_TRUE(ds.back().release);
  for (const TeamDecision& d : ds) EXPECT_EQ(d.action, TeamAction::kShoot);
  EXPECT_LE(ds.size(), 4u);  // at most 4 kicks
  EXPECT_GT(s.w.ball.vel.r(), 2.0);
}

// Whether the ball at pos moving at vel (undisturbed) crosses the goal line at x = goal_x
// between the posts.
bool OnTarget(const Params& p, Vec2 pos, Vec2 vel, double goal_x) {
  for (int k = 0; k < 200 && vel.r() > 0.05; ++k) {
    const Vec2 next = pos + vel;
    if (std::fabs(next.x) >= std::fabs(goal_x) && next.x * goal_x > 0.0) {
      const double f = (goal_x - pos.x) / (next.x - pos.x);
      return std::fabs(pos.y + f * (next.y - pos.y)) < p.goal_width * 0.5;
    }
    pos = next;
    vel = vel * p.ball_decay;
  }
  return false;
}

TEST(TeamPlayerTest, AShotReportsOneReleaseOnTheKickTheBallLeavesWith) {
  // the multi-kick shot, its ball disturbed after a set-up kick (as an opponent's touch or a
  // kick's noise does) so that the rest of the plan must be re-planned: whatever the rest is,
  // release is reported on a kick exactly when the ball leaves the kicker with it, and so once
  // for the shot (a final kick that leaves the ball at its feet releases nothing)
  int disturbed = 0, again = 0;
  for (int i = 0; i < 24; ++i) {
    Scene s({37.0, -3.0}, 90.0);
    // the ball behind the holder at the edge of its kickable area: the shot needs set-up kicks
    TrainerMoveBall(s.w, Vec2{37.0, -3.0} + Vec2::FromPolarDeg(0.9, -90.0));
    s.Opp(1, {49.0, -3.0}, true);
    s.Opp(2, {46.0, -2.0});
    s.Opp(3, {47.0, -4.0});
    auto a = Player(s.p, "cmu99", 9);
    int releases = 0, shot_kicks = 0;
    double first_margin = model::kNever;
    const double area = s.p.kickable_area();
    for (int k = 0; k < 12; ++k) {
      const PlayerCommands c = a->Act(ExactBelief(s.w, Scene::kHolder));
      const TeamDecision d = DecisionOf(*a);
      ApplyBody(s.p, s.w, Scene::kHolder, c.body);
      Step(s.p, s.w);
      const bool left = s.w.ball.pos.dist(s.w.players[Scene::kHolder].pos) > area;
      if (d.action == TeamAction::kShoot) {
        ++shot_kicks;
        if (k == 0) {
          EXPECT_FALSE(d.release);  // the shot takes set-up kicks
          ASSERT_NE(d.shot_margin, model::kNever);
          first_margin = d.shot_margin;
        }
        if (shot_kicks <= 2) {
          EXPECT_EQ(d.shot_margin, first_margin);  // carried by its kicks
        }
        EXPECT_EQ(d.release, left) << "disturbance " << i << " cycle " << k;
        releases += d.release;
        // a third shot kick (the undisturbed shot takes two): a shot decided afresh before the
        // ball left, the one before it ended with the ball still at the kicker's feet
        if (shot_kicks == 3) ++again;
      }
      if (k == 0) {
        // after the set-up kick: the ball knocked back, away from the goal (as by an
        // opponent's kick in the same cycle), 0.8 to 1.9 m/cycle
        s.w.ball.vel = Vec2::FromPolarDeg(0.8 + 0.1 * (i / 2), i % 2 == 0 ? 160.0 : -160.0);
        ++disturbed;
      }
      if (left) break;
    }
    EXPECT_LE(releases, 1) << "disturbance " << i;
  }
  EXPECT_EQ(disturbed, 24);
  EXPECT_GT(again, 0);  // some disturbed shot did not get the ball away at its final kick
}

TEST(TeamPlayerTest, OnOurBreakawayDelegatesToTheStriker) {
  // only the goalie between the holder and the goal: our-breakaway
  Scene s({20.0, 0.0});
  s.Opp(1, {50.0, 0.0}, true);
  s.Opp(2, {10.0, 5.0});  // behind the holder, out of the cone
  auto a = Player(s.p, "cmu99", 9);
  const PlayerCommands c = a->Act(ExactBelief(s.w, Scene::kHolder));
  const TeamDecision& d = DecisionOf(*a);
  EXPECT_EQ(d.action, TeamAction::kBreakaway);
  EXPECT_TRUE(d.breakaway);
  EXPECT_FALSE(d.breakaway_shot);           // 32 m out: the striker dribbles
  EXPECT_NE(d.shot_margin, model::kNever);  // the striker's record (s1 rates its shot)
  // the command is the striker strategy's own for the same belief
  auto striker = MakeStartedAgent(s.p, ParseStrategy("s1", Role::kStriker));
  const PlayerCommands e = striker->Act(ExactBelief(s.w, Scene::kHolder));
  EXPECT_EQ(c.body.kind, e.body.kind);
  EXPECT_EQ(c.body.a, e.body.a);
  EXPECT_EQ(c.body.b, e.body.b);

  // a second opponent in the cone: no breakaway
  Scene n({20.0, 0.0});
  n.Opp(1, {50.0, 0.0}, true);
  n.Opp(2, {35.0, 2.0});
  const TeamDecision dn = n.Decide("cmu99");
  EXPECT_NE(dn.action, TeamAction::kBreakaway);
  EXPECT_FALSE(dn.breakaway);

  // played on to the end: the breakaway's shot is reported as one
  Scene r({30.0, 0.0});
  r.Opp(1, {51.5, 0.0}, true);
  auto p = Player(r.p, "cmu99(breakaway=s4)", 9);
  bool shot = false, released = false;
  for (int k = 0; k < 60 && !released; ++k) {
    const PlayerCommands cmd = p->Act(ExactBelief(r.w, Scene::kHolder));
    const TeamDecision& dd = DecisionOf(*p);
    if (dd.action == TeamAction::kBreakaway) {
      shot = shot || dd.breakaway_shot;
      released = dd.release;
      if (dd.breakaway_shot) {
        EXPECT_LE(r.w.ball.pos.dist({52.5, 0.0}), 17.0 + 1.0);
      }
    }
    ApplyBody(r.p, r.w, Scene::kHolder, cmd.body);
    Step(r.p, r.w);
  }
  EXPECT_TRUE(shot);
  EXPECT_TRUE(released);
}

TEST(TeamPlayerTest, BreakawayShotKicksCarryTheStrikersMargin) {
  // breakaways played on to their shots: every kick of the shot (the striker records nothing
  // in the middle of a shot) reports the shot-margin the striker rated when it decided to shoot,
  // for strategies that decide with the model (s1) and without it (s4, s5); a twin striker fed
  // the same beliefs says what the team player's striker recorded
  for (const std::string strategy : {"s1", "s4", "s5"}) {
    Scene r({38.0, 5.0}, 90.0);
    // the ball behind the holder at the edge of its kickable area: the shot takes set-up kicks
    TrainerMoveBall(r.w, Vec2{38.0, 5.0} + Vec2::FromPolarDeg(0.9, -90.0));
    r.Opp(1, {50.5, 5.0}, true);  // on the near post's side: the far post is open (s1 shoots)
    auto p = Player(r.p, "cmu99(breakaway=" + strategy + ")", 9);
    auto twin = MakeStartedAgent(r.p, ParseStrategy(strategy, Role::kStriker));
    auto* record = dynamic_cast<BreakawayStriker*>(twin.get());
    ASSERT_NE(record, nullptr);
    record->RecordDecisions(true);
    double decided = model::kNever;
    int shot_kicks = 0, releases = 0;
    for (int k = 0; k < 80 && releases == 0; ++k) {
      const Belief b = ExactBelief(r.w, Scene::kHolder);
      const PlayerCommands cmd = p->Act(b);
      twin->Act(b);
      if (const DecisionRecord* rec = record->last_decision(); rec != nullptr && rec->shoot) {
        decided = rec->shot_margin;
      }
      const TeamDecision& d = DecisionOf(*p);
      if (d.action == TeamAction::kBreakaway && d.breakaway_shot) {
        ++shot_kicks;
        releases += d.release;
        EXPECT_NE(decided, model::kNever) << strategy;
        EXPECT_EQ(d.shot_margin, decided) << strategy << " kick " << shot_kicks;
      }
      ApplyBody(r.p, r.w, Scene::kHolder, cmd.body);
      Step(r.p, r.w);
    }
    EXPECT_EQ(releases, 1) << strategy;
    EXPECT_GE(shot_kicks, 2) << strategy;  // a multi-kick shot: kicks without a record of their own
  }
}

// ten field players a side at random places, the ball loose and moving
World RandomScene(const Params& p, Rng& rng) {
  World w = MakeWorld(p, 3);
  w.play_mode = PlayMode::kPlayOn;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    for (int u = 2; u <= 11; ++u) {
      AddPlayer(p, w, side, u, false, {rng.Uniform(-50, 50), rng.Uniform(-32, 32)},
                rng.Uniform(-180, 180));
    }
  }
  TrainerMoveBall(w, {rng.Uniform(-40, 40), rng.Uniform(-25, 25)},
                  Vec2::FromPolar(rng.Uniform(0.0, 2.5), rng.Uniform(-kPi, kPi)));
  return w;
}

// a side's ten field players sharing one memo
std::vector<std::unique_ptr<Agent>> FieldTeam(const Params& p, const std::string& spec,
                                              std::shared_ptr<detail::TeamMemo>* memo) {
  detail::TeamConfig c = detail::ConfigOf(ParseTeam(spec));
  c.memo = std::make_shared<detail::TeamMemo>(p);
  if (memo != nullptr) *memo = c.memo;
  std::vector<std::unique_ptr<Agent>> team;
  for (int u = 2; u <= 11; ++u) {
    team.push_back(detail::MakeFieldPlayer(c, u));
    team.back()->Start(p);
  }
  return team;
}

TEST(TeamPlayerTest, ExactlyOneFieldPlayerGoesForALooseBall) {
  const Params p = NoNoise(Params::Rcss19());
  Rng rng(5);
  for (const std::string spec : {"cmu99", "cmu98"}) {
    std::shared_ptr<detail::TeamMemo> memo;
    auto team = FieldTeam(p, spec, &memo);
    int scenes = 0;
    for (int i = 0; i < 200; ++i) {
      World w = RandomScene(p, rng);
      // nobody holds it (kickable): that is a holder's decision, not the race
      bool held = false;
      for (int s = 0; s < kMaxPlayers; ++s)
        held = held || (w.players[s].enabled && Kickable(p, w, s));
      if (held) continue;
      ++scenes;
      for (const Side side : {Side::kLeft, Side::kRight}) {
        int goers = 0, goer = 0;
        for (int u = 2; u <= 11; ++u) {
          Agent& a = *team[static_cast<std::size_t>(u - 2)];
          const Belief b = ExactBelief(w, SlotOf(side, u));
          a.Act(b);
          const TeamDecision& d = DecisionOf(a);
          if (d.action == TeamAction::kIntercept) {
            ++goers;
            goer = u;
            if (spec == "cmu99") {
              EXPECT_NE(d.intercept_cycles, model::kNever);
            } else {
              EXPECT_EQ(d.intercept_cycles, model::kNever);
            }
          } else {
            EXPECT_EQ(d.action, TeamAction::kPosition);
          }
        }
        EXPECT_EQ(goers, 1) << spec << " scene " << i;
        (void)goer;
      }
    }
    EXPECT_GT(scenes, 150);
    if (spec == "cmu99") {
      // one race computed per side and scene, the other nine teammates answered by the memo
      EXPECT_EQ(memo->misses(), 2 * scenes);
      EXPECT_EQ(memo->hits(), 18 * scenes);
    }
  }
}

TEST(TeamPlayerTest, TheFastestByIdealTimeGoes) {
  // the ball rolls toward player 4 while player 3 stands nearer its current position
  const Params p = NoNoise(Params::Rcss19());
  World w = MakeWorld(p, 3);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(p, w, Side::kLeft, 3, false, {-2.0, 3.0}, 0.0);
  AddPlayer(p, w, Side::kLeft, 4, false, {15.0, 0.5}, 180.0);
  AddPlayer(p, w, Side::kRight, 5, false, {30.0, 10.0}, 180.0);
  TrainerMoveBall(w, {0.0, 0.0}, {2.5, 0.0});
  auto team = FieldTeam(p, "cmu99", nullptr);
  team[1]->Act(ExactBelief(w, SlotOf(Side::kLeft, 3)));
  team[2]->Act(ExactBelief(w, SlotOf(Side::kLeft, 4)));
  EXPECT_EQ(DecisionOf(*team[1]).action, TeamAction::kPosition);
  EXPECT_EQ(DecisionOf(*team[2]).action, TeamAction::kIntercept);
  const model::InterceptModel m(p);
  EXPECT_EQ(
      DecisionOf(*team[2]).intercept_cycles,
      m.Cycles({model::AgentEstimate::Exact({15.0, 0.5}), 180.0, false}, {{0.0, 0.0}, {2.5, 0.0}}));
  // once player 3 holds the ball (within its kickable area) nobody else goes for it
  World h = w;
  TrainerMoveBall(h, {-1.6, 3.0});
  team[2]->Act(ExactBelief(h, SlotOf(Side::kLeft, 4)));
  EXPECT_EQ(DecisionOf(*team[2]).action, TeamAction::kPosition);
  EXPECT_EQ(DecisionOf(*team[2]).intercept_cycles, model::kNever);
}

TEST(TeamPlayerTest, MemoAnswersAsAFreshRace) {
  const Params p = NoNoise(Params::Rcss19());
  detail::TeamMemo memo(p);
  const model::InterceptModel fresh(p);
  Rng rng(11);
  const auto random_query = [&] {
    detail::RaceQuery q;
    q.time = static_cast<int>(rng.Uniform(0, 5));
    q.ball = {{rng.Uniform(-40, 40), rng.Uniform(-25, 25)},
              Vec2::FromPolar(rng.Uniform(0.0, 2.5), rng.Uniform(-kPi, kPi))};
    q.mate_count = static_cast<int>(rng.Uniform(1, 10.99));
    q.opponent_count = static_cast<int>(rng.Uniform(1, 11.99));
    for (int i = 0; i < q.mate_count; ++i) {
      q.mates[static_cast<std::size_t>(i)] = {
          {{rng.Uniform(-50, 50), rng.Uniform(-32, 32)}, static_cast<int>(rng.Uniform(0, 3))},
          0.0,
          false};
      q.mate_unums[static_cast<std::size_t>(i)] = i + 2;
    }
    for (int i = 0; i < q.opponent_count; ++i) {
      q.opponents[static_cast<std::size_t>(i)] = {
          {{rng.Uniform(-50, 50), rng.Uniform(-32, 32)}, static_cast<int>(rng.Uniform(0, 3))},
          0.0,
          i == 0};
    }
    return q;
  };
  const auto check = [&](const detail::RaceQuery& q) {
    const model::InterceptRace& r = memo.Race(q);
    const model::InterceptRace e =
        fresh.Race(std::span<const model::InterceptPlayer>(q.mates.data(),
                                                           static_cast<std::size_t>(q.mate_count)),
                   std::span<const model::InterceptPlayer>(
                       q.opponents.data(), static_cast<std::size_t>(q.opponent_count)),
                   q.ball);
    ASSERT_EQ(r.teammate.index, e.teammate.index);
    ASSERT_EQ(r.teammate.cycles, e.teammate.cycles);
    ASSERT_EQ(r.opponent.index, e.opponent.index);
    ASSERT_EQ(r.opponent.cycles, e.opponent.cycles);
  };
  for (int i = 0; i < 2000; ++i) {
    detail::RaceQuery q = random_query();
    check(q);
    check(q);  // a hit
    // the same query changed in one input: never the cached answer
    detail::RaceQuery v = q;
    switch (i % 6) {
      case 0:
        v.ball.pos.x += 1e-9;
        break;
      case 1:
        v.ball.vel.y -= 0.3;
        break;
      case 2:
        v.mates[0].estimate.pos.x += 8.0;
        break;
      case 3:
        v.opponents[0].estimate.unseen_cycles += 3;
        break;
      case 4:
        --v.mate_count;
        break;
      default:
        ++v.time;
        break;
    }
    check(v);
    EXPECT_FALSE(v.SameAs(q));
    EXPECT_TRUE(q.SameAs(q));
  }
  EXPECT_GE(memo.hits(), 2000);
}

// What a set play came to: who kicked first, whether that kick was the decision's set play.
struct SetPlayOutcome {
  int first_kicker = -1;           // slot
  int kicks_before_other = 0;      // the first kicker's kicks before anybody else's
  bool fault = false;              // free_kick_fault seen
  bool set_play_decision = false;  // the first kicker's decision of that kick said set_play
  int cycles = 0;                  // cycles until the first kick
};

// Plays mode (awarded by TrainerChangeMode with the ball at ball) for up to 80 cycles between a
// cmu99 left and a cmu98 right side (or swapped), ten field players each within 6 m of their
// formation positions for the ball (where play would have left them).
SetPlayOutcome PlaySetPlay(PlayMode mode, Vec2 ball, bool swap, std::uint64_t seed) {
  const Params p = Params::Rcss19();  // with noise: as in a game
  Rng rng(seed);
  World w = MakeWorld(p, seed);
  const Formation f = Formation::CMUnitedLike();
  for (const Side side : {Side::kLeft, Side::kRight}) {
    for (int u = 2; u <= 11; ++u) {
      const Vec2 home = f.Position(u, GlobalToOwn(side, ball));
      const Vec2 own{std::clamp(home.x + rng.Uniform(-6, 6), -52.0, 52.0),
                     std::clamp(home.y + rng.Uniform(-6, 6), -33.0, 33.0)};
      AddPlayer(p, w, side, u, false, OwnToGlobal(side, own), side == Side::kLeft ? 0.0 : 180.0);
    }
  }
  auto left = FieldTeam(p, swap ? "cmu98" : "cmu99", nullptr);
  auto right = FieldTeam(p, swap ? "cmu99" : "cmu98", nullptr);
  std::vector<Seat> seats;
  for (int u = 2; u <= 11; ++u) {
    seats.emplace_back(SlotOf(Side::kLeft, u), left[static_cast<std::size_t>(u - 2)].get());
    seats.emplace_back(SlotOf(Side::kRight, u), right[static_cast<std::size_t>(u - 2)].get());
  }
  if (mode == PlayMode::kKickOffLeft || mode == PlayMode::kKickOffRight) {
    w.play_mode = PlayMode::kBeforeKickOff;
    Commands cmds{};
    for (int k = 0; k < 5; ++k) PlayCycle(p, w, seats, cmds);
  }
  TrainerMoveBall(w, ball);
  TrainerChangeMode(p, w, mode);
  SetPlayOutcome o;
  Commands cmds{};
  std::array<int, kMaxPlayers> kicks{};
  for (int k = 0; k < 80; ++k) {
    PlayCycle(p, w, seats, cmds);
    if (w.play_mode == PlayMode::kFreeKickFaultLeft ||
        w.play_mode == PlayMode::kFreeKickFaultRight) {
      o.fault = true;
    }
    for (int s = 0; s < kMaxPlayers; ++s) {
      if (!w.players[s].enabled) continue;
      const int n = w.players[s].counts.kick - kicks[static_cast<std::size_t>(s)];
      kicks[static_cast<std::size_t>(s)] = w.players[s].counts.kick;
      if (n == 0) continue;
      if (o.first_kicker < 0) {
        o.first_kicker = s;
        o.cycles = k + 1;
        for (const Seat& seat : seats) {
          if (seat.slot == s) o.set_play_decision = DecisionOf(*seat.agent).set_play;
        }
      }
      if (s == o.first_kicker) {
        if (o.kicks_before_other >= 0) o.kicks_before_other += n;
      } else if (o.kicks_before_other > 0) {
        o.kicks_before_other = -o.kicks_before_other;  // frozen: someone else touched
      }
    }
  }
  o.kicks_before_other = std::abs(o.kicks_before_other);
  return o;
}

TEST(TeamPlayerTest, EverySetPlayIsTakenOnceByTheAwardedSide) {
  struct Case {
    PlayMode mode;
    Vec2 ball;
  };
  const Case cases[] = {
      {PlayMode::kKickOffLeft, {0, 0}},           {PlayMode::kKickOffRight, {0, 0}},
      {PlayMode::kKickInLeft, {10, 34}},          {PlayMode::kKickInRight, {-20, -34}},
      {PlayMode::kCornerKickLeft, {51.5, -33}},   {PlayMode::kCornerKickRight, {-51.5, 33}},
      {PlayMode::kFreeKickLeft, {-5, 12}},        {PlayMode::kFreeKickRight, {15, -8}},
      {PlayMode::kIndirectFreeKickLeft, {30, 5}}, {PlayMode::kIndirectFreeKickRight, {-25, 0}},
  };
  std::uint64_t seed = 1;
  for (const Case& c : cases) {
    for (const bool swap : {false, true}) {
      const SetPlayOutcome o = PlaySetPlay(c.mode, c.ball, swap, seed++);
      const std::string what = std::string(PlayModeName(c.mode)) + (swap ? " swapped" : "");
      ASSERT_GE(o.first_kicker, 0) << what << ": nobody kicked";
      EXPECT_EQ(SideOfSlot(o.first_kicker), SetPlaySide(c.mode)) << what;
      EXPECT_EQ(o.kicks_before_other, 1) << what;  // once, then not again before another
      EXPECT_FALSE(o.fault) << what;
      EXPECT_TRUE(o.set_play_decision) << what;
      EXPECT_LE(o.cycles, 40) << what;  // well before drop_ball_time (100)
    }
  }
}

TEST(TeamPlayerTest, Cmu98NeverPassesNearTheGoalAndRecordsNoModel) {
  const Params p = NoNoise(Params::Rcss19());
  Rng rng(9);
  auto team = FieldTeam(p, "cmu98", nullptr);
  int decided = 0, passes_far = 0;
  for (int i = 0; i < 400; ++i) {
    World w = RandomScene(p, rng);
    // left 9 holds the ball somewhere in the attacking half
    const Vec2 at{rng.Uniform(5, 50), rng.Uniform(-30, 30)};
    TrainerMovePlayer(p, w, SlotOf(Side::kLeft, 9), at);
    TrainerMoveBall(w, at + Vec2::FromPolarDeg(0.4, w.players[SlotOf(Side::kLeft, 9)].body));
    AddPlayer(p, w, Side::kRight, 1, true, {rng.Uniform(40, 52), rng.Uniform(-8, 8)}, 180.0);
    Agent& a = *team[7];
    a.Act(ExactBelief(w, SlotOf(Side::kLeft, 9)));
    const TeamDecision& d = DecisionOf(a);
    ++decided;
    const double goal_dist = w.ball.pos.dist({52.5, 0.0});
    if (goal_dist <= 30.0) {
      EXPECT_NE(d.action, TeamAction::kPass) << i;
    }
    if (goal_dist > 30.0 && d.action == TeamAction::kPass) ++passes_far;
    EXPECT_EQ(d.shot_margin, model::kNever);
    EXPECT_EQ(d.pass_margin, model::kNever);
    EXPECT_EQ(d.steal_margin, model::kNever);
    EXPECT_EQ(d.better_shot, 0);
    EXPECT_EQ(d.intercept_cycles, model::kNever);
  }
  EXPECT_EQ(decided, 400);
  EXPECT_GT(passes_far, 0);  // it does pass elsewhere
}

// A whole game of two teams MakeTeam builds, driven by the game loop: both halves (of
// half_time 100 s here, to keep the test short) with the kick-offs started as rcssserver's auto
// mode starts them (TrainerStart after kick_off_wait cycles of before_kick_off).
struct GameSummary {
  std::array<int, 2> score{};
  int play_on = 0, set_play = 0;         // cycles (after the step) in play_on / a set play
  std::array<int, kMaxPlayers> kicks{};  // kick commands the server took, per slot
  int decisions_off = 0;                 // decisions whose time was not the belief's
  bool time_over = false;
};

GameSummary PlayWholeGame(const std::string& left, const std::string& right, std::uint64_t seed) {
  Params p = Params::Rcss19();
  p.half_time = 100;
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = 0;
  auto lt = MakeTeam(ParseTeam(left), p);
  auto rt = MakeTeam(ParseTeam(right), p);
  World w = MakeWorld(p, seed);
  std::vector<Seat> seats;
  for (int u = 1; u <= 11; ++u) {
    AddPlayer(p, w, Side::kLeft, u, u == 1, OwnToGlobal(Side::kLeft, {-10.0 - 3.0 * u, 0.0}), 0.0);
    AddPlayer(p, w, Side::kRight, u, u == 1, OwnToGlobal(Side::kRight, {-10.0 - 3.0 * u, 0.0}),
              180.0);
    seats.emplace_back(SlotOf(Side::kLeft, u), lt[static_cast<std::size_t>(u - 1)].get());
    seats.emplace_back(SlotOf(Side::kRight, u), rt[static_cast<std::size_t>(u - 1)].get());
  }
  GameSummary g;
  Commands cmds{};
  int wait = 0;
  for (int cycle = 0; cycle < 20000 && w.play_mode != PlayMode::kTimeOver; ++cycle) {
    PlayCycle(p, w, seats, cmds);
    for (const Seat& s : seats) {
      const auto* m = dynamic_cast<const TeamMember*>(s.agent);
      if (m == nullptr || m->last_decision().time != s.world_model.belief().time()) {
        ++g.decisions_off;
      }
    }
    if (w.play_mode == PlayMode::kPlayOn) ++g.play_on;
    if (SetPlaySide(w.play_mode) != Side::kNeutral) ++g.set_play;
    if (w.play_mode == PlayMode::kBeforeKickOff) {
      if (++wait >= static_cast<int>(p.kick_off_wait)) {
        TrainerStart(p, w);
        wait = 0;
      }
    }
  }
  g.time_over = w.play_mode == PlayMode::kTimeOver;
  g.score = w.score;
  for (int s = 0; s < kMaxPlayers; ++s)
    g.kicks[static_cast<std::size_t>(s)] = w.players[s].counts.kick;
  return g;
}

TEST(TeamPlayerTest, WholeGamesRunWithTheBallInPlay) {
  for (const auto& [left, right, seed] :
       {std::tuple{"cmu99", "cmu98", 1}, std::tuple{"cmu98", "cmu99(breakaway=s2)", 2}}) {
    const GameSummary g = PlayWholeGame(left, right, static_cast<std::uint64_t>(seed));
    EXPECT_TRUE(g.time_over) << left << " v " << right;
    EXPECT_EQ(g.decisions_off, 0);  // every player decided every cycle, on its belief's time
    // the ball in play for at least 80% of the play time (set plays taken promptly)
    EXPECT_GE(g.play_on, 4 * g.set_play) << g.play_on << " " << g.set_play;
    // every field player of both sides kicks the ball in the game
    for (const Side side : {Side::kLeft, Side::kRight}) {
      int kicked = 0;
      for (int u = 2; u <= 11; ++u)
        kicked += g.kicks[static_cast<std::size_t>(SlotOf(side, u))] > 0;
      EXPECT_GE(kicked, 8) << left << " v " << right << " side " << static_cast<int>(side);
    }
  }
}

// The first kick of a set play awarded (TrainerChangeMode) to the left side with the ball at
// ball: ten left field players of spec near their formation places against ten right cmu98
// field players and a right goalie standing at goalie (no agent: it does not move); played for
// up to 40 cycles. Its decision, the kicks its kicker made before anyone else touched the ball
// and the ball's velocity after it.
struct FirstKick {
  bool kicked = false;
  TeamDecision decision;
  int kicks_before_other = 0;
  Vec2 vel;
  bool fault = false;
};
FirstKick PlayFreeKick(PlayMode mode, Vec2 ball, const std::string& spec, Vec2 goalie) {
  const Params p = NoNoise(Params::Rcss19());
  Rng rng(3);
  World w = MakeWorld(p, 3);
  const Formation f = Formation::CMUnitedLike();
  for (const Side side : {Side::kLeft, Side::kRight}) {
    for (int u = 2; u <= 11; ++u) {
      const Vec2 home = f.Position(u, GlobalToOwn(side, ball));
      const Vec2 own{std::clamp(home.x + rng.Uniform(-4, 4), -50.0, 50.0),
                     std::clamp(home.y + rng.Uniform(-4, 4), -33.0, 33.0)};
      AddPlayer(p, w, side, u, false, OwnToGlobal(side, own), side == Side::kLeft ? 0.0 : 180.0);
    }
  }
  AddPlayer(p, w, Side::kRight, 1, true, goalie, 180.0);
  auto left = FieldTeam(p, spec, nullptr);
  auto right = FieldTeam(p, "cmu98", nullptr);
  std::vector<Seat> seats;
  for (int u = 2; u <= 11; ++u) {
    seats.emplace_back(SlotOf(Side::kLeft, u), left[static_cast<std::size_t>(u - 2)].get());
    seats.emplace_back(SlotOf(Side::kRight, u), right[static_cast<std::size_t>(u - 2)].get());
  }
  TrainerMoveBall(w, ball);
  TrainerChangeMode(p, w, mode);
  FirstKick o;
  int kicker = -1;
  Commands cmds{};
  std::array<int, kMaxPlayers> kicks{};
  for (int k = 0; k < 40; ++k) {
    PlayCycle(p, w, seats, cmds);
    o.fault = o.fault || w.play_mode == PlayMode::kFreeKickFaultLeft;
    for (int sl = 0; sl < kMaxPlayers; ++sl) {
      if (!w.players[sl].enabled) continue;
      const int n = w.players[sl].counts.kick - kicks[static_cast<std::size_t>(sl)];
      kicks[static_cast<std::size_t>(sl)] = w.players[sl].counts.kick;
      if (n == 0) continue;
      if (kicker < 0) {
        kicker = sl;
        o.kicked = true;
        o.vel = w.ball.vel;
        for (const Seat& seat : seats) {
          if (seat.slot == sl) o.decision = DecisionOf(*seat.agent);
        }
      }
      if (sl == kicker && o.kicks_before_other >= 0) {
        o.kicks_before_other += n;
      } else if (sl != kicker && o.kicks_before_other > 0) {
        o.kicks_before_other = -o.kicks_before_other;
      }
    }
  }
  o.kicks_before_other = std::abs(o.kicks_before_other);
  return o;
}

TEST(TeamPlayerTest, DirectFreeKickNearTheGoalIsShotInOneKick) {
  // 15 m out, the goalie standing off the far side of its goal: cmu99's one-kick shot's margin
  // is below shoot_margin, so the free kick is shot, in one kick (never a multi-kick shot from
  // a set play: free_kick_faults); with a shoot_margin below any margin it is not
  const Vec2 ball{38.0, 4.0}, goalie{51.0, 3.5};
  const FirstKick s = PlayFreeKick(PlayMode::kFreeKickLeft, ball, "cmu99", goalie);
  ASSERT_TRUE(s.kicked);
  EXPECT_EQ(s.decision.action, TeamAction::kShoot) << TeamActionName(s.decision.action);
  EXPECT_TRUE(s.decision.set_play);
  EXPECT_TRUE(s.decision.release);
  EXPECT_LT(s.decision.shot_margin, 1.0);
  EXPECT_EQ(s.kicks_before_other, 1);
  EXPECT_FALSE(s.fault);
  EXPECT_GT(s.vel.r(), 1.5);
  EXPECT_TRUE(OnTarget(NoNoise(Params::Rcss19()), ball + s.vel, s.vel * 0.94, 52.5));
  const FirstKick n =
      PlayFreeKick(PlayMode::kFreeKickLeft, ball, "cmu99(shoot_margin=-20)", goalie);
  ASSERT_TRUE(n.kicked);
  EXPECT_NE(n.decision.action, TeamAction::kShoot);
  EXPECT_EQ(n.decision.shot_margin, s.decision.shot_margin);  // the same shot, rated alike
  // an indirect free kick at the same place is never shot
  const FirstKick i = PlayFreeKick(PlayMode::kIndirectFreeKickLeft, ball, "cmu99", goalie);
  ASSERT_TRUE(i.kicked);
  EXPECT_NE(i.decision.action, TeamAction::kShoot);
  // cmu98: shot within shot_distance (17 m), not from 25 m, and never an indirect free kick
  const FirstKick c = PlayFreeKick(PlayMode::kFreeKickLeft, ball, "cmu98", goalie);
  ASSERT_TRUE(c.kicked);
  EXPECT_EQ(c.decision.action, TeamAction::kShoot);
  EXPECT_EQ(c.kicks_before_other, 1);
  EXPECT_TRUE(c.decision.release);
  const FirstKick f = PlayFreeKick(PlayMode::kFreeKickLeft, {28.0, 4.0}, "cmu98", goalie);
  ASSERT_TRUE(f.kicked);
  EXPECT_NE(f.decision.action, TeamAction::kShoot);
  const FirstKick ci = PlayFreeKick(PlayMode::kIndirectFreeKickLeft, ball, "cmu98", goalie);
  ASSERT_TRUE(ci.kicked);
  EXPECT_NE(ci.decision.action, TeamAction::kShoot);
}

// A penalty shoot-out through the game loop and the referee: two teams MakeTeam builds, a game
// of one 1 s half a side (0 - 0 unless a goal falls in it), then PenaltyRef's shoot-out. Per
// side: penalties set up, kicked (ready to taken), kicked first by a field player of the side,
// shots released with the ball on target, and kicks by anybody but the taker.
struct ShootOut {
  bool played = false;
  std::array<int, 2> setups{}, kicked{}, by_field_player{}, shots{}, on_target{};
  int other_kicks = 0;
};
ShootOut PlayShootOut(const std::string& left, const std::string& right, std::uint64_t seed) {
  Params p = Params::Rcss19();
  p.half_time = 1;
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = 1;
  auto lt = MakeTeam(ParseTeam(left), p);
  auto rt = MakeTeam(ParseTeam(right), p);
  World w = MakeWorld(p, seed);
  std::vector<Seat> seats;
  for (int u = 1; u <= 11; ++u) {
    AddPlayer(p, w, Side::kLeft, u, u == 1, OwnToGlobal(Side::kLeft, {-10.0 - 3.0 * u, 0.0}), 0.0);
    AddPlayer(p, w, Side::kRight, u, u == 1, OwnToGlobal(Side::kRight, {-10.0 - 3.0 * u, 0.0}),
              180.0);
    seats.emplace_back(SlotOf(Side::kLeft, u), lt[static_cast<std::size_t>(u - 1)].get());
    seats.emplace_back(SlotOf(Side::kRight, u), rt[static_cast<std::size_t>(u - 1)].get());
  }
  ShootOut o;
  Commands cmds{};
  int wait = 0, taker = -1;
  for (int cycle = 0; cycle < 8000 && w.play_mode != PlayMode::kTimeOver; ++cycle) {
    const PlayMode before = w.play_mode;
    PlayCycle(p, w, seats, cmds);
    const PlayMode m = w.play_mode;
    if (w.play_mode == PlayMode::kBeforeKickOff && ++wait >= static_cast<int>(p.kick_off_wait)) {
      TrainerStart(p, w);
      wait = 0;
    }
    if (!IsPenaltyShootOut(before) && !IsPenaltyShootOut(m)) continue;
    o.played = true;
    const bool left_pen = m == PlayMode::kPenaltySetupLeft || m == PlayMode::kPenaltyTakenLeft;
    const std::size_t t = left_pen || before == PlayMode::kPenaltyReadyLeft ||
                                  before == PlayMode::kPenaltyTakenLeft ||
                                  before == PlayMode::kPenaltySetupLeft
                              ? 0
                              : 1;
    if (m != before && (m == PlayMode::kPenaltySetupLeft || m == PlayMode::kPenaltySetupRight)) {
      ++o.setups[t];
      taker = -1;
    }
    for (const Seat& s : seats) {
      const imbbop::Player& pl = w.players[s.slot];
      if (!pl.kicked) continue;
      if (taker < 0 &&
          (before == PlayMode::kPenaltyReadyLeft || before == PlayMode::kPenaltyReadyRight)) {
        taker = s.slot;
        ++o.kicked[t];
        o.by_field_player[t] +=
            !pl.goalie && SideOfSlot(s.slot) == (t == 0 ? Side::kLeft : Side::kRight);
      } else if (s.slot != taker) {
        ++o.other_kicks;
      }
      const TeamDecision& d = DecisionOf(*s.agent);
      if (s.slot == taker && d.action == TeamAction::kShoot && d.release) {
        ++o.shots[t];
        const double goal_x = w.ball.pos.x > 0.0 ? 52.5 : -52.5;
        o.on_target[t] += OnTarget(p, w.ball.pos, w.ball.vel, goal_x);
      }
    }
  }
  return o;
}

TEST(TeamPlayerTest, TakesItsSidesPenaltiesInTheShootOut) {
  // every penalty is kicked by a field player of its side, who dribbles and shoots (most shots
  // on target); nobody else kicks the ball (a foul)
  int played = 0;
  for (const auto& [left, right, seed] :
       {std::tuple{"cmu99", "cmu98", 1}, std::tuple{"cmu98", "cmu99", 2}}) {
    const ShootOut o = PlayShootOut(left, right, static_cast<std::uint64_t>(seed));
    if (!o.played) continue;  // a goal in the short game: no shoot-out
    ++played;
    for (std::size_t t = 0; t < 2; ++t) {
      EXPECT_GE(o.setups[t], 3) << left << " v " << right << " side " << t;
      EXPECT_GE(o.kicked[t], o.setups[t] - 1) << t;  // (the last may be cut off by time over)
      EXPECT_EQ(o.by_field_player[t], o.kicked[t]) << t;
      EXPECT_GE(o.shots[t], o.kicked[t] * 2 / 3) << t;  // shot, not lost to the goalie first
      EXPECT_GT(2 * o.on_target[t], o.shots[t]) << t;   // most often on target
    }
    EXPECT_GE(o.setups[0] + o.setups[1], 8);  // (over once a side cannot catch up)
    EXPECT_EQ(o.other_kicks, 0);
  }
  EXPECT_GE(played, 1);
}

}  // namespace
}  // namespace imbbop::agent
