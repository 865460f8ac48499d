// The ideal goalie model: shot-target, blocking-point, T, t, shot-margin and better-shot.
#include "imbbop/model/shot.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace imbbop::model {
namespace {

const Params kP = Params::Rcss19();

ShotInput Shot(Vec2 ball, Vec2 goalie, double speed = 2.5) {
  ShotInput in;
  in.ball = ball;
  in.speed = speed;
  in.goalie = AgentEstimate::Exact(goalie);
  return in;
}

TEST(ShotTest, TargetsAreJustInsideThePosts) {
  ShotOptions o;
  auto t = ShotTargets(kP, o);
  EXPECT_EQ(t[0], (Vec2{52.5, -(7.01 - 0.7)}));
  EXPECT_EQ(t[1], (Vec2{52.5, 7.01 - 0.7}));
  o.attacking = Side::kRight;
  EXPECT_EQ(ShotTargets(kP, o)[0].x, -52.5);
}

TEST(ShotTest, ShotTargetIsThePathFurtherFromTheGoalie) {
  // goalie toward the +y post: shoot at the -y post, and vice versa
  EXPECT_EQ(EvaluateShot(kP, Shot({40, 0}, {51, 4})).chosen, 0);
  EXPECT_EQ(EvaluateShot(kP, Shot({40, 0}, {51, -4})).chosen, 1);
  const ShotEval e = EvaluateShot(kP, Shot({40, 0}, {51, 4}));
  EXPECT_GT(e.candidates[0].path_distance, e.candidates[1].path_distance);
}

TEST(ShotTest, ClosestPointIsTheProjectionOnThePath) {
  const ShotInput in = Shot({40, 0}, {48, 3});
  const ShotExplain e = ExplainShotAt(kP, in, {52.5, 0.0});
  EXPECT_NEAR(e.blocking_point.x, 48.0, 1e-12);
  EXPECT_NEAR(e.blocking_point.y, 0.0, 1e-12);
  EXPECT_NEAR(e.path_distance, 3.0, 1e-12);
  // T: the ball covers 8 m at 2.5 m/cycle with decay 0.94: 2.5 + 2.35 + 2.209 = 7.06 < 8 <= 9.12
  EXPECT_EQ(e.ball_to_goalie_cycles, 4);
  // t: the goalie gets within reach hypot(1.2, 0.5) = 1.3 of it: (3 - 1.3) / 1.05 -> 2 cycles
  EXPECT_EQ(e.goalie_to_ball_cycles, 2);
  EXPECT_EQ(e.shot_margin(), 2);
  EXPECT_TRUE(e.reaches_target);
}

TEST(ShotTest, GoalieFarOffIsUnstoppableAndGoalieInTheWayIsNot) {
  // the goalie on the far touchline cannot stop anything
  EXPECT_TRUE(EvaluateShot(kP, Shot({40, 0}, {40, 30})).unstoppable());
  // the goalie standing on the shot's path can
  const ShotEval blocked = EvaluateShot(kP, Shot({45, 0}, {50, 0}));
  EXPECT_FALSE(blocked.unstoppable());
  EXPECT_GE(blocked.shot_margin(), 0.0);
  // a faster shot is never worse
  for (const double v : {1.5, 2.0, 2.5, 3.0}) {
    EXPECT_LE(EvaluateShot(kP, Shot({38, 6}, {50, -2}, v + 0.1)).shot_margin(),
              EvaluateShot(kP, Shot({38, 6}, {50, -2}, v)).shot_margin());
  }
}

TEST(ShotTest, TheTwoRules) {
  ShotOptions first;
  first.rule = BlockingRule::kFirstReachable;
  // where the goalie can reach the path, the first reachable point has T >= t by construction
  // and is the earliest such cycle
  const ShotInput near = Shot({40, 0}, {48, 0});
  for (int i = 0; i < 2; ++i) {
    const ShotExplain e = ExplainShotAt(kP, near, ShotTargets(kP, first)[i], first);
    EXPECT_GE(e.shot_margin(), 0.0);
    EXPECT_LE(e.shot_margin(), 1.0);
    EXPECT_LT(e.blocking_point.x, 48.0);  // it meets the ball before the closest point
  }
  // the goalie at (50, 2) cannot reach the path to the far post in time under either rule
  EXPECT_TRUE(EvaluateShot(kP, Shot({40, 0}, {50, 2}), first).unstoppable());
  EXPECT_TRUE(EvaluateShot(kP, Shot({40, 0}, {50, 2})).unstoppable());
  EXPECT_TRUE(EvaluateShot(kP, Shot({40, 0}, {40, 30}), first).unstoppable());
  // closest point can rate a shot unstoppable that a later interception stops: a slow shot
  // from far, the goalie beside the path's end. first-reachable never calls it unstoppable.
  const ShotInput slow = Shot({20, 0}, {50, 3}, 1.6);
  EXPECT_FALSE(EvaluateShot(kP, slow, first).unstoppable());
}

TEST(ShotTest, GeometryEdgeCases) {
  // ball on the goal line, just inside the post: the path is short, T small
  const ShotEval on_line = EvaluateShot(kP, Shot({52.4, 0.0}, {51.0, -5.0}));
  EXPECT_TRUE(std::isfinite(on_line.shot_margin()));
  EXPECT_LE(on_line.best().ball_to_goalie_cycles, 3);
  // goalie behind the ball: the closest point of the path is the ball itself
  const ShotExplain behind = ExplainShotAt(kP, Shot({45, 0}, {40, 0}), {52.5, 3.0});
  EXPECT_EQ(behind.blocking_point, (Vec2{45, 0}));
  EXPECT_EQ(behind.ball_to_goalie_cycles, 0);
  EXPECT_GT(behind.goalie_to_ball_cycles, 0);
  // shooter outside the posts' angle (near the corner flag): still a finite verdict
  const ShotEval corner = EvaluateShot(kP, Shot({51.0, 30.0}, {52.0, 5.0}));
  EXPECT_TRUE(std::isfinite(corner.best().ball_to_goalie_cycles));
  // coincident points: the goalie on the ball stops it at once
  const ShotEval same = EvaluateShot(kP, Shot({45, 0}, {45, 0}));
  EXPECT_EQ(same.best().goalie_to_ball_cycles, 0);
  EXPECT_FALSE(same.unstoppable());
  // the ball exactly at a target: a zero-length path
  const ShotExplain at = ExplainShotAt(kP, Shot({52.5, 6.31}, {50, 0}), {52.5, 6.31});
  EXPECT_EQ(at.ball_to_goalie_cycles, 0);
  // a shot too slow to arrive never reaches, and is not unstoppable
  const ShotEval weak = EvaluateShot(kP, Shot({0.0, 0.0}, {52, 30}, 1.0));
  EXPECT_FALSE(weak.best().reaches_target);
  EXPECT_FALSE(weak.unstoppable());
}

TEST(ShotTest, PreconditionsAreChecked) {
  EXPECT_THROW(EvaluateShot(kP, Shot({40, 0}, {50, 0}, 0.0)), std::invalid_argument);
  EXPECT_THROW(EvaluateShot(kP, Shot({std::nan(""), 0}, {50, 0})), std::invalid_argument);
  ShotInput in = Shot({40, 0}, {50, 0});
  in.kick_cycles = 0;
  EXPECT_THROW(EvaluateShot(kP, in), std::invalid_argument);
}

TEST(ShotTest, UnseenGoalieIsAssumedAtItsBestCase) {
  // the paper: fill missing information with the best case for the other agent
  const ShotInput seen = Shot({40, 0}, {49, 6});
  double prev = EvaluateShot(kP, seen).candidates[0].shot_margin();
  for (int n = 1; n <= 6; ++n) {
    ShotInput in = seen;
    in.goalie.unseen_cycles = n;
    const ShotExplain e = EvaluateShot(kP, in).candidates[0];
    // the goalie may have moved up to n * player_speed_max toward the blocking point
    EXPECT_NEAR(e.goalie.dist(seen.goalie.pos),
                std::min(n * kP.player_speed_max, seen.goalie.pos.dist(e.blocking_point)), 1e-9);
    EXPECT_GE(e.shot_margin(), prev);  // never better for the shooter
    prev = e.shot_margin();
  }
}

TEST(ShotTest, KickCyclesDelayTheBall) {
  ShotInput one = Shot({40, 0}, {50, 3});
  ShotInput two = one;
  two.kick_cycles = 2;
  EXPECT_EQ(EvaluateShot(kP, two).best().ball_to_goalie_cycles,
            EvaluateShot(kP, one).best().ball_to_goalie_cycles + 1);
}

TEST(BetterShotTest, PassOnlyWhenTheTeammateBeatsTheGoalieByTheThreshold) {
  ShotOptions o;
  o.teammate_shot = IdealShot(kP);
  // holder far out on the left wing, the goalie covering it; teammate unmarked at the far post
  const ShotInput holder = Shot({42, -20}, {50, -5}, 2.0);
  const BetterShotExplain b = BetterShot(kP, holder, {47, 6}, o);
  EXPECT_TRUE(b.teammate_beats_goalie);
  EXPECT_GT(b.teammate_advantage - b.holder_advantage, 5.0);
  EXPECT_TRUE(b.better_shot());
  // rule 2: the same situation with a huge threshold does not pass
  EXPECT_FALSE(BetterShot(kP, holder, {47, 6}, o, 100.0).better_shot());
  // rule 1: a teammate whose own shot the goalie stops is never passed to
  const BetterShotExplain blocked = BetterShot(kP, Shot({30, 0}, {51, 0}, 1.2), {49, 0.5}, o);
  EXPECT_FALSE(blocked.teammate_beats_goalie);
  EXPECT_FALSE(blocked.better_shot());
  // T and t are swapped from the teammate's view: advantage = -shot-margin
  EXPECT_EQ(b.teammate_advantage, -b.teammate.shot_margin());
  EXPECT_EQ(b.holder_advantage, -b.holder.shot_margin());
}

TEST(BetterShotTest, BestPassTargetPicksTheBest) {
  ShotOptions o;
  o.teammate_shot = IdealShot(kP);
  const ShotInput holder = Shot({42, -20}, {50, -5}, 2.0);
  const std::vector<Vec2> mates = {{20, 20}, {47, 6}, {30, -30}};
  EXPECT_EQ(BestPassTarget(kP, holder, mates, o), 1);
  const std::vector<Vec2> none = {{-40, 0}};
  EXPECT_EQ(BestPassTarget(kP, holder, none, o), -1);
}

}  // namespace
}  // namespace imbbop::model
