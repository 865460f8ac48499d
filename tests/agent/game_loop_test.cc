// The shared game loop: every seat perceives, then decides, then the server steps.
#include "imbbop/agent/game_loop.h"

#include <gtest/gtest.h>

#include <array>

namespace imbbop::agent {
namespace {

World TwoPlayers(const Params& p, std::uint64_t seed) {
  World w = MakeWorld(p, seed);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(p, w, Side::kLeft, 9, false, {25.0, 3.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 1, true, {51.0, 0.0}, 180.0);
  TrainerMoveBall(w, {25.6, 3.0});
  return w;
}

TEST(GameLoopTest, PlayCycleIsPerceiveAllThenDecideAllThenStep) {
  const Params p = Params::Rcss19();
  const int ks = SlotOf(Side::kLeft, 9), kg = SlotOf(Side::kRight, 1);
  auto s1 = MakeStartedAgent(p, ParseStrategy("s1", Role::kStriker));
  auto g1 = MakeStartedAgent(p, ParseStrategy("g3", Role::kGoalie));
  auto s2 = MakeStartedAgent(p, ParseStrategy("s1", Role::kStriker));
  auto g2 = MakeStartedAgent(p, ParseStrategy("g3", Role::kGoalie));
  World a = TwoPlayers(p, 5), b = TwoPlayers(p, 5);
  std::array<Seat, 2> seats{Seat(ks, s1.get()), Seat(kg, g1.get())};
  Commands ca{}, cb{};
  int moved = 0;
  for (int c = 0; c < 200; ++c) {
    PlayCycle(p, a, seats, ca);
    // by hand: both beliefs from the same world, both decisions, then one step
    const Belief bs = ExactBelief(b, ks), bg = ExactBelief(b, kg);
    cb[ks] = s2->Act(bs);
    cb[kg] = g2->Act(bg);
    Step(p, b, cb);
    ASSERT_EQ(Hash(a), Hash(b)) << "cycle " << c;
    moved += a.ball.vel.r() > 0.0;
    if (a.play_mode != PlayMode::kPlayOn) break;
  }
  EXPECT_GT(moved, 5);
  // the seats' beliefs are the agents' view of the world before the last step
  const Belief& bs = seats[0].world_model.belief();
  EXPECT_EQ(bs.side(), Side::kLeft);
  EXPECT_EQ(bs.unum(), 9);
  EXPECT_EQ(seats[1].world_model.belief().unum(), 1);
  EXPECT_EQ(bs.time(), a.time - 1);
}

}  // namespace
}  // namespace imbbop::agent
