#include "imbbop/agent/learner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "imbbop/agent/skills.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

constexpr int kStriker = SlotOf(Side::kLeft, 9);
constexpr int kMate = SlotOf(Side::kLeft, 10);
constexpr int kGoalie = SlotOf(Side::kRight, 1);

// A breakaway-like world: the striker 0.5 m behind the ball (facing the goal), the goalie in
// front of its goal, optionally a teammate at mate.
World Start(const Params& p, Vec2 ball, std::uint64_t seed, const Vec2* mate = nullptr) {
  World w = MakeWorld(p, seed);
  const Vec2 goal{52.5, 0.0};
  const Vec2 dir = (goal - ball).with_length(1.0);
  AddPlayer(p, w, Side::kLeft, 9, false, ball - dir * 0.5, dir.th_deg());
  AddPlayer(p, w, Side::kRight, 1, true, {51.5, 0.0}, 180.0);
  if (mate != nullptr) AddPlayer(p, w, Side::kLeft, 10, false, *mate, 0.0);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  TrainerMoveBall(w, ball, {});
  return w;
}

bool SameBody(const BodyCommand& a, const BodyCommand& b) {
  return a.kind == b.kind && a.a == b.a && a.b == b.b;
}

// The plan Preview rates is the plan a kShoot then executes: same margin, speed and kicks.
TEST(LearnerStriker, PreviewIsTheExecutedPlan) {
  const Params p = Params::Era1999();
  Rng rng(1);
  int rated = 0;
  for (int k = 0; k < 60; ++k) {
    const Vec2 ball{rng.Uniform(20.0, 45.0), rng.Uniform(-15.0, 15.0)};
    const World w = Start(p, ball, std::uint64_t(k));
    WorldModel wm(kStriker);
    wm.UpdateFromFullState(w);
    auto s = MakeLearnerStriker();
    s->Start(p);
    const StrikerPreview a = s->Preview(wm.belief());
    const StrikerPreview b = s->Preview(wm.belief());
    ASSERT_TRUE(a.kickable);
    ASSERT_FALSE(a.shooting);
    ASSERT_TRUE(a.decision.rated);
    EXPECT_EQ(a.decision.shot_margin, b.decision.shot_margin);
    EXPECT_EQ(a.teammate_gain, 0.0);  // no teammate
    if (!a.decision.planned) continue;
    ++rated;
    s->Choose(StrikerChoice::kShoot);
    const PlayerCommands cmd = s->Act(wm.belief());
    EXPECT_EQ(cmd.body.kind, BodyCommand::Kind::kKick);
    ASSERT_TRUE(s->shot().has_value());
    EXPECT_EQ(s->shot()->shot_margin, a.decision.shot_margin);
    EXPECT_EQ(s->shot()->model_speed, a.decision.shot_speed);
    EXPECT_EQ(s->shot()->model_kicks, a.decision.shot_kicks);
    EXPECT_EQ(s->shot()->cycles_to_steal, a.decision.cycles_to_steal);
    EXPECT_EQ(s->shot()->goal_distance, a.decision.goal_distance);
  }
  EXPECT_GT(rated, 40);
}

// Preview changes nothing: a striker previewed every cycle plays as one never previewed, and
// once it shoots a multi-kick shot the preview says shooting (and rates nothing).
TEST(LearnerStriker, PreviewChangesNoState) {
  const Params p = Params::Era1999();
  int shooting_seen = 0;
  for (int k = 0; k < 10; ++k) {
    World w = Start(p, {25.0 + k, -8.0 + 2 * k}, std::uint64_t(k));
    auto a = MakeLearnerStriker();
    auto b = MakeLearnerStriker();
    a->Start(p);
    b->Start(p);
    WorldModel wm(kStriker), gm(kGoalie);
    auto goalie = MakeLearnerGoalie();
    goalie->Start(p);
    Commands cmds{};
    for (int t = 0; t < 60 && w.play_mode == PlayMode::kPlayOn; ++t) {
      wm.UpdateFromFullState(w);
      gm.UpdateFromFullState(w);
      const StrikerPreview pv = a->Preview(wm.belief());
      if (pv.shooting) {
        ++shooting_seen;
        EXPECT_FALSE(pv.decision.rated);
      }
      if (!pv.kickable) {
        EXPECT_FALSE(pv.decision.rated);
      }
      const StrikerChoice c = t < 15 ? StrikerChoice::kDribble : StrikerChoice::kShoot;
      a->Choose(c);
      b->Choose(c);
      const PlayerCommands ca = a->Act(wm.belief());
      const PlayerCommands cb = b->Act(wm.belief());
      ASSERT_TRUE(SameBody(ca.body, cb.body)) << "cycle " << t;
      cmds[kStriker] = ca;
      cmds[kGoalie] = goalie->Act(gm.belief());
      Step(p, w, cmds);
    }
  }
  EXPECT_GT(shooting_seen, 0);
}

TEST(LearnerStriker, DribbleDoesNotShootAndMoveRunsToTheSupportSpot) {
  const Params p = Params::Era1999();
  World w = Start(p, {20.0, 5.0}, 3);
  WorldModel wm(kStriker);
  wm.UpdateFromFullState(w);
  auto s = MakeLearnerStriker();
  s->Start(p);
  s->Choose(StrikerChoice::kDribble);
  EXPECT_EQ(s->Act(wm.belief()).body.kind, BodyCommand::Kind::kKick);
  EXPECT_FALSE(s->shot().has_value());
  // without the ball: kMove runs to the support spot, kDribble intercepts
  TrainerMoveBall(w, {35.0, 5.0}, {});
  wm.UpdateFromFullState(w);
  const Belief& b = wm.belief();
  s->Choose(StrikerChoice::kMove);
  EXPECT_TRUE(SameBody(s->Act(b).body, GoTo(p, b.me(), SupportSpot(b))));
  s->Choose(StrikerChoice::kDribble);
  EXPECT_TRUE(SameBody(s->Act(b).body, Intercept(p, b, p.kickable_area() * 0.6)));
  const StrikerPreview pv = s->Preview(b);
  EXPECT_FALSE(pv.kickable);
  EXPECT_FALSE(pv.decision.rated);
  EXPECT_EQ(s->Spec(), "learner");
}

TEST(LearnerStriker, PassKicksTowardTheTeammate) {
  const Params p = Params::Era1999();
  const Vec2 mate{40.0, -6.0};
  World w = Start(p, {30.0, 8.0}, 4, &mate);
  WorldModel wm(kStriker);
  wm.UpdateFromFullState(w);
  auto s = MakeLearnerStriker();
  s->Start(p);
  s->set_teammate(kMate);
  const StrikerPreview pv = s->Preview(wm.belief());
  ASSERT_TRUE(pv.decision.rated);
  EXPECT_NE(pv.teammate_gain, 0.0);
  s->Choose(StrikerChoice::kPass);
  const PlayerCommands cmd = s->Act(wm.belief());
  ASSERT_EQ(cmd.body.kind, BodyCommand::Kind::kKick);
  EXPECT_FALSE(s->shot().has_value());
  Commands cmds{};
  cmds[kStriker] = cmd;
  Step(p, w, cmds);
  // the ball heads at the teammate
  const Vec2 to_mate = mate - w.ball.pos;
  const double off = std::fabs(NormalizeDeg(w.ball.vel.th_deg() - to_mate.th_deg()));
  EXPECT_LT(off, 10.0);
  EXPECT_GT(w.ball.vel.r(), 0.8);
  // it arrives at about 0.8 m/cycle
  int t = 0;
  while (w.ball.pos.dist(mate) > 1.0 && t++ < 60) Step(p, w, Commands{});
  EXPECT_NEAR(w.ball.vel.r(), 0.8, 0.3);
}

TEST(SupportSpot, LevelWithTheBallAheadAndBeside) {
  const Params p = Params::Era1999();
  const Vec2 mate{25.0, -3.0};
  World w = Start(p, {30.0, 5.0}, 5, &mate);
  WorldModel wm(kMate);
  wm.UpdateFromFullState(w);
  const Vec2 s = SupportSpot(wm.belief());
  EXPECT_DOUBLE_EQ(s.x, 34.0);
  EXPECT_DOUBLE_EQ(s.y, -5.0);
  EXPECT_DOUBLE_EQ(SupportSpot(wm.belief(), 4.0).y, 1.0);
  // near the goal line and the touchline: clamped
  TrainerMoveBall(w, {50.0, 30.0}, {});
  TrainerMovePlayer(p, w, kMate, {45.0, 31.0});
  wm.UpdateFromFullState(w);
  const Vec2 c = SupportSpot(wm.belief());
  EXPECT_DOUBLE_EQ(c.x, 46.5);
  EXPECT_DOUBLE_EQ(c.y, 32.0);
}

TEST(LearnerGoalie, GuardsInterceptsAndCatches) {
  const Params p = Params::Era1999();
  World w = Start(p, {30.0, 5.0}, 6);
  WorldModel gm(kGoalie);
  gm.UpdateFromFullState(w);
  auto g = MakeLearnerGoalie();
  g->Start(p);
  // guard: as a goalie strategy that never goes (runout at 0 m) guards
  auto guard = MakeStartedAgent(p, ParseStrategy("runout(at=0)", Role::kGoalie));
  g->Choose(GoalieChoice::kGuard);
  EXPECT_TRUE(SameBody(g->Act(gm.belief()).body, guard->Act(gm.belief()).body));
  EXPECT_FALSE(g->left_line());
  g->Choose(GoalieChoice::kIntercept);
  EXPECT_TRUE(
      SameBody(g->Act(gm.belief()).body, Intercept(p, gm.belief(), p.catchable_area_l * 0.8)));
  EXPECT_TRUE(g->left_line());
  g->Reset();
  EXPECT_FALSE(g->left_line());
  // the ball in reach: it catches whatever it chose
  TrainerMoveBall(w, {50.8, 0.3}, {});
  gm.UpdateFromFullState(w);
  for (GoalieChoice c : {GoalieChoice::kGuard, GoalieChoice::kIntercept}) {
    g->Choose(c);
    EXPECT_EQ(g->Act(gm.belief()).body.kind, BodyCommand::Kind::kCatch);
  }
}

TEST(SupportStriker, GoesWhenFirstElseSupports) {
  const Params p = Params::Era1999();
  const StrategySpec spec = ParseStrategy("s1", Role::kStriker);
  auto support = MakeSupportStriker(MakeStartedAgent(p, spec), kStriker);
  support->Start(p);
  auto plain = MakeStartedAgent(p, spec);
  EXPECT_EQ(support->Spec(), "support(" + spec.ToString() + ")");
  ASSERT_NE(dynamic_cast<BreakawayStriker*>(support.get()), nullptr);
  // the other striker (left 9) has the ball: run to the support spot
  const Vec2 mate{25.0, -8.0};
  World w = Start(p, {30.0, 5.0}, 7, &mate);
  WorldModel wm(kMate);
  wm.UpdateFromFullState(w);
  EXPECT_TRUE(SameBody(support->Act(wm.belief()).body,
                       GoTo(p, wm.belief().me(), SupportSpot(wm.belief()))));
  // the ball loose nearer to it: it plays the striker strategy
  TrainerMoveBall(w, {26.0, -9.0}, {});
  wm.UpdateFromFullState(w);
  EXPECT_TRUE(SameBody(support->Act(wm.belief()).body, plain->Act(wm.belief()).body));
  // with the ball on its foot it decides as the strategy (dribble or shoot: a kick)
  TrainerMoveBall(w, {25.5, -8.0}, {});
  wm.UpdateFromFullState(w);
  EXPECT_EQ(support->Act(wm.belief()).body.kind, BodyCommand::Kind::kKick);
}

}  // namespace
}  // namespace imbbop::agent
