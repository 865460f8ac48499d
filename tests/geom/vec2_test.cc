#include "imbbop/geom/vec2.h"

#include <gtest/gtest.h>

namespace imbbop {
namespace {

TEST(Vec2Test, PolarRoundTrip) {
  const Vec2 v = Vec2::FromPolarDeg(2.0, 30.0);
  EXPECT_NEAR(v.x, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(v.y, 1.0, 1e-12);
  EXPECT_NEAR(v.r(), 2.0, 1e-12);
  EXPECT_NEAR(v.th_deg(), 30.0, 1e-12);
}

TEST(Vec2Test, ZeroVectorHasDirectionZeroAndKeepsLength) {
  EXPECT_EQ(Vec2{}.th(), 0.0);
  EXPECT_EQ(Vec2{}.with_length(3.0), Vec2{});
  EXPECT_NEAR(Vec2(3.0, 4.0).with_length(10.0).x, 6.0, 1e-12);
}

TEST(Vec2Test, RotationKeepsLength) {
  const Vec2 v = Vec2{1.0, 0.0}.rotated(Deg2Rad(90.0));
  EXPECT_NEAR(v.x, 0.0, 1e-12);
  EXPECT_NEAR(v.y, 1.0, 1e-12);
}

TEST(AngleTest, NormalizeIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(NormalizeDeg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(NormalizeDeg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(NormalizeDeg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(NormalizeDeg(720.0 + 45.0), 45.0);
  EXPECT_NEAR(NormalizeRad(3.0 * kPi), kPi, 1e-12);
  EXPECT_EQ(NormalizeDeg(std::nan("")), 0.0);
}

}  // namespace
}  // namespace imbbop
