// cycles-to-steal: the opponent's ideal time to the ball against the holder's 3 kick cycles.
#include "imbbop/model/steal.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace imbbop::model {
namespace {

const Params kP = Params::Rcss19();

TEST(StealTest, CmunitedDefaults) {
  const StealOptions o;
  EXPECT_EQ(o.kick_away_cycles, 3.0);   // "an agent can ... kick it with high power in 3 cycles"
  EXPECT_EQ(o.dribble_threshold, 1.0);  // "players only dribble when T - t < 1"
  EXPECT_EQ(o.detour_cycles, 3);        // 2 turns and a dash around the holder
}

TEST(StealTest, DistanceIsToTheKickableArea) {
  // opponent 10.085 m from the ball: it must cover 10.085 - 1.085 = 9 m: 9 / 1.05 -> 9 cycles
  const StealExplain e = CyclesToSteal(kP, {0, 0}, {-0.5, 0}, AgentEstimate::Exact({10.085, 0}));
  EXPECT_NEAR(e.distance, 9.0, 1e-9);
  EXPECT_NEAR(e.steal_point.x, kP.kickable_area(), 1e-12);
  EXPECT_FALSE(e.holder_in_way);
  EXPECT_EQ(e.cycles_to_steal, 9.0);
  EXPECT_EQ(e.margin(), 3.0 - 9.0);
  EXPECT_TRUE(e.can_dribble);
}

TEST(StealTest, CloseOpponentForbidsDribbling) {
  const StealExplain e = CyclesToSteal(kP, {0, 0}, {-0.5, 0}, AgentEstimate::Exact({2.0, 0}));
  EXPECT_EQ(e.cycles_to_steal, 1.0);
  EXPECT_EQ(e.margin(), 2.0);
  EXPECT_FALSE(e.can_dribble);
  // an opponent already within its kickable area needs no time at all
  EXPECT_EQ(CyclesToSteal(kP, {0, 0}, {-0.5, 0}, AgentEstimate::Exact({0.8, 0})).cycles_to_steal,
            0.0);
}

TEST(StealTest, HolderInTheWayAddsTheDetour) {
  // the holder stands between the opponent and the ball
  const StealExplain behind =
      CyclesToSteal(kP, {0, 0}, {-0.6, 0.0}, AgentEstimate::Exact({-6.0, 0.0}));
  EXPECT_TRUE(behind.holder_in_way);
  EXPECT_EQ(behind.cycles_to_steal, behind.run_cycles + 3);
  // the same opponent on the open side has no detour
  const StealExplain open =
      CyclesToSteal(kP, {0, 0}, {-0.6, 0.0}, AgentEstimate::Exact({6.0, 0.0}));
  EXPECT_FALSE(open.holder_in_way);
  EXPECT_EQ(open.run_cycles, behind.run_cycles);
  EXPECT_EQ(open.cycles_to_steal + 3, behind.cycles_to_steal);
  // off to the side by more than 2 player_size: no detour
  EXPECT_FALSE(
      CyclesToSteal(kP, {0, 0}, {-0.6, 0.7}, AgentEstimate::Exact({-6.0, 0.0})).holder_in_way);
}

TEST(StealTest, UnseenOpponentIsAssumedCloser) {
  const AgentEstimate seen = AgentEstimate::Exact({10.085, 0});
  AgentEstimate unseen = seen;
  unseen.unseen_cycles = 3;
  const StealExplain a = CyclesToSteal(kP, {0, 0}, {-0.5, 0}, seen);
  const StealExplain b = CyclesToSteal(kP, {0, 0}, {-0.5, 0}, unseen);
  EXPECT_NEAR(a.distance - b.distance, 3 * kP.player_speed_max, 1e-9);
  EXPECT_LT(b.cycles_to_steal, a.cycles_to_steal);
}

TEST(StealTest, DynamicsBoundIsSlower) {
  StealOptions dyn;
  dyn.bound = Bound::kDynamics;
  const AgentEstimate opp = AgentEstimate::Exact({12, 3});
  EXPECT_GE(CyclesToSteal(kP, {0, 0}, {-0.5, 0}, opp, dyn).cycles_to_steal,
            CyclesToSteal(kP, {0, 0}, {-0.5, 0}, opp).cycles_to_steal);
}

TEST(StealTest, RejectsNonFinite) {
  EXPECT_THROW(CyclesToSteal(kP, {std::nan(""), 0}, {0, 0}, AgentEstimate::Exact({1, 1})),
               std::invalid_argument);
}

}  // namespace
}  // namespace imbbop::model
