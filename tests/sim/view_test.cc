// change_view and synch_see as rcssserver 19 takes them (Player::change_view, both forms, and
// Player::synch_see).
#include <gtest/gtest.h>

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

struct ViewTest : ::testing::Test {
  Params p = Params::Rcss19();
  World w = MakeWorld(p, 1);
  int slot = SlotOf(Side::kLeft, 7);
  void SetUp() override { AddPlayer(p, w, Side::kLeft, 7, false, {0.0, 0.0}, 0.0); }
  Player& me() { return w.players[slot]; }
};

TEST_F(ViewTest, APlayerStartsWithANormalHighQualityView) {
  EXPECT_EQ(me().view_width, ViewWidth::kNormal);
  EXPECT_TRUE(me().view_high);
  EXPECT_EQ(VisibleAngle(p.visible_angle, me()), 90.0);
}

TEST_F(ViewTest, EachWidthSetsTheVisibleAngleAndIsCounted) {
  ASSERT_TRUE(ApplyChangeView(w, slot, ViewWidth::kNarrow, 1));
  EXPECT_EQ(VisibleAngle(p.visible_angle, me()), 45.0);
  ASSERT_TRUE(ApplyChangeView(w, slot, ViewWidth::kWide, -1));
  EXPECT_EQ(VisibleAngle(p.visible_angle, me()), 180.0);
  EXPECT_FALSE(me().view_high);
  // the one-word form means high quality; no limit per cycle: three changes, three counts
  ASSERT_TRUE(ApplyChangeView(w, slot, ViewWidth::kNormal, 0));
  EXPECT_TRUE(me().view_high);
  EXPECT_EQ(me().counts.change_view, 3);
}

TEST_F(ViewTest, ASynchSeePlayerHasLowQualityRefusedAndSynchronousAngles) {
  ApplySynchSee(w, slot);
  EXPECT_TRUE(me().synch_see);
  EXPECT_EQ(VisibleAngle(p.visible_angle, me()), 90.0 * 4.0 / 3.0);
  EXPECT_FALSE(ApplyChangeView(w, slot, ViewWidth::kNarrow, -1));
  EXPECT_EQ(me().view_width, ViewWidth::kNormal);  // nothing changed, nothing counted
  EXPECT_EQ(me().counts.change_view, 0);
  ASSERT_TRUE(ApplyChangeView(w, slot, ViewWidth::kNarrow, 1));
  EXPECT_EQ(VisibleAngle(p.visible_angle, me()), 90.0 * 2.0 / 3.0);
  ASSERT_TRUE(ApplyChangeView(w, slot, ViewWidth::kWide, 0));
  EXPECT_EQ(VisibleAngle(p.visible_angle, me()), 180.0);
}

TEST_F(ViewTest, ADisabledSlotTakesNoViewChange) {
  EXPECT_FALSE(ApplyChangeView(w, SlotOf(Side::kRight, 2), ViewWidth::kWide, 1));
  EXPECT_EQ(w.players[SlotOf(Side::kRight, 2)].counts.change_view, 0);
}

TEST_F(ViewTest, StepAppliesAChangeViewSentWithTheCycle) {
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  Commands cmds{};
  cmds[slot].change_view = true;
  cmds[slot].view_width = ViewWidth::kWide;
  cmds[slot].view_quality = -1;
  cmds[slot].body = BodyCommand::Dash(50.0);
  Step(p, w, cmds);
  EXPECT_EQ(me().view_width, ViewWidth::kWide);
  EXPECT_FALSE(me().view_high);
  EXPECT_EQ(me().counts.change_view, 1);
  EXPECT_EQ(me().counts.dash, 1);  // the view is not a body command
}

}  // namespace
}  // namespace imbbop
