// The breakaway cone and our-breakaway / their-breakaway.
#include "imbbop/model/breakaway.h"

#include <gtest/gtest.h>

#include <vector>

namespace imbbop::model {
namespace {

const Params kP = Params::Rcss19();

TEST(BreakawayTest, ConeOpensToThePostsAndWidensNearTheGoal) {
  const BreakawayCone far = MakeCone(kP, {22.5, 0}, Side::kLeft);   // 30 m out
  EXPECT_NEAR(far.half_angle(), std::atan(7.01 / 18.0), 1e-12);     // capped at 18 m
  const BreakawayCone near = MakeCone(kP, {42.5, 0}, Side::kLeft);  // 10 m out
  EXPECT_NEAR(near.half_angle(), std::atan(7.01 / 10.0), 1e-12);
  // theirs uses 12 m
  EXPECT_NEAR(MakeCone(kP, {-22.5, 0}, Side::kRight, 12.0).half_angle(), std::atan(7.01 / 12.0),
              1e-12);
  EXPECT_EQ(MakeCone(kP, {0, 0}, Side::kRight).goal, (Vec2{-52.5, 0}));
}

TEST(BreakawayTest, ConeContainment) {
  const BreakawayCone c = MakeCone(kP, {22.5, 0}, Side::kLeft);
  EXPECT_TRUE(c.Contains({50.0, 0.0}));  // the goalie in front of the goal
  EXPECT_TRUE(c.Contains({30.0, 2.0}));
  EXPECT_FALSE(c.Contains({30.0, 6.0}));  // outside the opening
  EXPECT_FALSE(c.Contains({20.0, 0.0}));  // behind the holder
  EXPECT_FALSE(c.Contains({53.0, 0.0}));  // beyond the goal
  EXPECT_FALSE(c.Contains({22.5, 0.0}));  // the vertex itself
}

TEST(BreakawayTest, ControllingPlayerIsTheNearestWithinKickableArea) {
  const std::vector<Vec2> players = {{1.0, 0.0}, {0.5, 0.0}, {5.0, 0.0}};
  EXPECT_EQ(ControllingPlayer(kP, {0, 0}, players), 1);
  const std::vector<Vec2> far = {{1.2, 0.0}};
  EXPECT_EQ(ControllingPlayer(kP, {0, 0}, far), -1);
  EXPECT_EQ(ControllingPlayer(kP, {0, 0}, {}), -1);
}

TEST(BreakawayTest, OurBreakaway) {
  const Vec2 ball{22.5, 0.0};
  const std::vector<Vec2> us = {{22.0, 0.0}, {0.0, 10.0}};
  const std::vector<Vec2> goalie_only = {{51.0, 0.0}, {10.0, 20.0}};
  // the paper's definition: a teammate controls, no opponent does, <= 1 opponent in the cone
  BreakawayExplain e = OurBreakaway(kP, ball, us, goalie_only, Side::kLeft);
  EXPECT_EQ(e.controlling_teammate, 0);
  EXPECT_EQ(e.controlling_opponent, -1);
  EXPECT_EQ(e.opponents_in_cone, 1);
  EXPECT_TRUE(e.breakaway());
  // a defender in the cone as well: no breakaway
  const std::vector<Vec2> defended = {{51.0, 0.0}, {35.0, 1.0}};
  EXPECT_FALSE(OurBreakaway(kP, ball, us, defended, Side::kLeft).breakaway());
  // an opponent also controlling the ball: no breakaway
  const std::vector<Vec2> contested = {{51.0, 0.0}, {23.0, 0.5}};
  e = OurBreakaway(kP, ball, us, contested, Side::kLeft);
  EXPECT_EQ(e.controlling_opponent, 1);
  EXPECT_FALSE(e.breakaway());
  // nobody of ours on the ball: no breakaway
  const std::vector<Vec2> away = {{10.0, 0.0}};
  EXPECT_FALSE(OurBreakaway(kP, ball, away, goalie_only, Side::kLeft).breakaway());
  // their-breakaway: the same predicate with the roles and the direction swapped
  const std::vector<Vec2> our_keeper = {{-51.0, 0.0}};
  const std::vector<Vec2> them = {{-22.0, 0.0}};
  EXPECT_TRUE(OurBreakaway(kP, {-22.5, 0.0}, them, our_keeper, Side::kRight, 12.0).breakaway());
}

}  // namespace
}  // namespace imbbop::model
