// The generic IMBBOP layer: predictions, thresholds and the two capability bounds.
#include "imbbop/model/imbbop.h"

#include <gtest/gtest.h>

#include "imbbop/sim/rng.h"

namespace imbbop::model {
namespace {

TEST(ImbbopTest, PapersWorkedNumbers) {
  // "T = 20, t = 5 ... a much worse shot than ... T = 12, t = 10"
  const Prediction long_shot{20, 5};
  const Prediction close_shot{12, 10};
  EXPECT_EQ(long_shot.margin(), 15);
  EXPECT_EQ(close_shot.margin(), 2);
  EXPECT_LT(close_shot.margin(), long_shot.margin());  // smaller margin = better shot
  // "if shot-margin < 0 the optimal goalie could not reach the ball in time"
  const Threshold unstoppable{0.0, Threshold::Rule::kBelow};
  EXPECT_TRUE(unstoppable.Holds({8, 9}));
  EXPECT_FALSE(unstoppable.Holds(close_shot));
  // CMUnited-99 shoots on a breakaway when shot-margin < 1
  const Threshold shoot{1.0, Threshold::Rule::kBelow};
  EXPECT_TRUE(shoot.Holds({10, 10}));
  EXPECT_FALSE(shoot.Holds({11, 10}));
  EXPECT_TRUE((Threshold{0.0, Threshold::Rule::kAbove}.Holds({10, 5})));
}

TEST(ImbbopTest, NeverIsHandled) {
  EXPECT_EQ((Prediction{kNever, 3}.margin()), kNever);
  EXPECT_EQ((Prediction{kNever, kNever}.margin()), 0.0);
  EXPECT_EQ(MinTimeBySpeed(5.0, 0.0), kNever);
  EXPECT_EQ(MinSteps(Bound::kSpeed, {}, kNever), kNever);
}

TEST(ImbbopTest, SpeedBoundIsDistanceOverSpeed) {
  // the paper's example: sqrt((x2-x1)^2 + (y2-y1)^2) / s
  EXPECT_DOUBLE_EQ(MinTimeBySpeed(5.0, 2.0), 2.5);
  EXPECT_EQ(MinTimeBySpeed(-1.0, 2.0), 0.0);
  MoverLimits m;
  m.speed_max = 1.05;
  EXPECT_EQ(MinSteps(Bound::kSpeed, m, 10.0), 10.0);  // 9.52 cycles -> 10
  EXPECT_EQ(MinSteps(Bound::kSpeed, m, 2.1), 2.0);    // exactly 2 cycles
  EXPECT_EQ(MinSteps(Bound::kSpeed, m, 0.0), 0.0);
}

TEST(ImbbopTest, DynamicsOfTheDefaultPlayer) {
  // rcss19 player from rest: dash 100 gives 0.6, then 0.84, 0.936, ... (decay 0.4)
  MoverLimits m{1.05, 0.6, 0.4, 180.0, 5.0, 0.0};
  EXPECT_EQ(MinSteps(Bound::kDynamics, m, 0.6), 1.0);
  EXPECT_EQ(MinSteps(Bound::kDynamics, m, 0.61), 2.0);
  EXPECT_EQ(MinSteps(Bound::kDynamics, m, 1.44), 2.0);
  EXPECT_EQ(MinSteps(Bound::kDynamics, m, 1.45), 3.0);
  // a turn of 90 deg at rest costs one cycle first
  EXPECT_EQ(MinSteps(Bound::kDynamics, m, 0.6, 90.0), 2.0);
  // a mover that can never get there
  MoverLimits stuck = m;
  stuck.accel_max = 0.0;
  EXPECT_EQ(MinSteps(Bound::kDynamics, stuck, 1.0), kNever);
}

TEST(ImbbopTest, DynamicsBoundIsNeverBelowTheSpeedBound) {
  // (b) >= (a) always: every step covers at most speed_max. 20000 random movers and tasks.
  Rng rng(12345);
  int strictly_tighter = 0;
  for (int i = 0; i < 20000; ++i) {
    MoverLimits m;
    m.speed_max = rng.Uniform(0.2, 2.0);
    m.accel_max = rng.Uniform(0.05, 2.0);
    m.decay = rng.Uniform(0.0, 0.95);
    m.turn_max = rng.Uniform(10.0, 180.0);
    m.inertia = rng.Uniform(0.0, 10.0);
    m.turn_tolerance = rng.Uniform(0.0, 20.0);
    const double dist = rng.Uniform(0.0, 40.0);
    const double turn = rng.Uniform(-180.0, 180.0);
    const double v0 = rng.Uniform(0.0, m.speed_max);
    const double a = MinSteps(Bound::kSpeed, m, dist, turn, v0, 100000);
    const double b = MinSteps(Bound::kDynamics, m, dist, turn, v0, 100000);
    ASSERT_GE(b, a) << "dist " << dist << " turn " << turn << " v0 " << v0;
    if (b > a) ++strictly_tighter;
  }
  // the bound is not trivially equal: most random tasks need extra cycles to turn or accelerate
  EXPECT_GT(strictly_tighter, 10000);
}

}  // namespace
}  // namespace imbbop::model
