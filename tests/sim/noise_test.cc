// The noise check: with noise on, the spread of the ball's and a player's velocity after kicks,
// dashes and free movement matches rcssserver's formulas (rcssserver.md "One cycle" / `_inc`,
// "Noise", "Kick", "Turn").
//
// Every sample is a fresh World (MakeWorld(params, seed_i), seeds fixed, so the test is
// reproducible) in play_on. The deviation is the velocity after one Step minus the velocity
// the same setup has with the noise rates set to 0. Expected means and variances are derived
// below from the formulas; they are never numbers copied from a run.
//
// Statistics: n = 20000 samples per case. A sample mean is checked against its expectation
// within 5 standard errors (SE = s/sqrt(n)); a sample variance within 5 standard errors of the
// variance estimate (SE = sqrt((m4 - s^4)/n), m4 the sample fourth central moment); a
// component covariance within 5 SE of 0 (SE = sqrt(E[x^2 y^2]/n)); each angle quadrant's share
// within 5 SE of 1/4 (SE = sqrt(p(1-p)/n)). For these distributions 5 SE on a variance is about
// 4-5 % of it, so the test tells polar noise (component variance R^2/6) from per-component
// noise (R^2/3) and a missing or mis-scaled kick noise (40 % of the variance in the kick case)
// by a wide margin.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

constexpr int kSamples = 20000;
constexpr double kSigmas = 5.0;

// The noise-free twin of params: the same physics with every noise rate 0.
Params Quiet(Params p) {
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

// --- sample statistics ---

struct Stats {
  double n = 0.0;
  double mean_x = 0.0, mean_y = 0.0;
  double var_x = 0.0, var_y = 0.0;  // sample variances (divided by n - 1)
  double m4_x = 0.0, m4_y = 0.0;    // fourth central moments
  double cov = 0.0;                 // covariance of the components
  double m22 = 0.0;                 // E[(x - mx)^2 (y - my)^2], for the covariance's SE
  double max_r = 0.0;               // largest |d|
  double max_abs_x = 0.0, max_abs_y = 0.0;
  std::array<double, 4> quadrant{};  // share of samples in each angle quadrant
};

Stats Compute(const std::vector<Vec2>& d) {
  Stats s;
  s.n = static_cast<double>(d.size());
  for (const Vec2& v : d) {
    s.mean_x += v.x;
    s.mean_y += v.y;
  }
  s.mean_x /= s.n;
  s.mean_y /= s.n;
  double sxx = 0.0, syy = 0.0;
  for (const Vec2& v : d) {
    const double dx = v.x - s.mean_x;
    const double dy = v.y - s.mean_y;
    sxx += dx * dx;
    syy += dy * dy;
    s.m4_x += dx * dx * dx * dx;
    s.m4_y += dy * dy * dy * dy;
    s.cov += dx * dy;
    s.m22 += dx * dx * dy * dy;
    s.max_r = std::max(s.max_r, v.r());
    s.max_abs_x = std::max(s.max_abs_x, std::fabs(v.x));
    s.max_abs_y = std::max(s.max_abs_y, std::fabs(v.y));
    const int q = (v.x >= 0.0 ? 0 : 1) + (v.y >= 0.0 ? 0 : 2);
    s.quadrant[q] += 1.0;
  }
  s.var_x = sxx / (s.n - 1.0);
  s.var_y = syy / (s.n - 1.0);
  s.m4_x /= s.n;
  s.m4_y /= s.n;
  s.cov /= s.n - 1.0;
  s.m22 /= s.n;
  for (double& q : s.quadrant) q /= s.n;
  return s;
}

// Checks deviations whose components have mean 0 and variance var_expected each, are
// uncorrelated, and fall in every angle quadrant equally often (no directional bias).
void ExpectCenteredNoise(const std::vector<Vec2>& d, double var_expected) {
  const Stats s = Compute(d);
  const double n = s.n;
  EXPECT_NEAR(s.mean_x, 0.0, kSigmas * std::sqrt(s.var_x / n)) << "x is biased";
  EXPECT_NEAR(s.mean_y, 0.0, kSigmas * std::sqrt(s.var_y / n)) << "y is biased";
  EXPECT_NEAR(s.var_x, var_expected, kSigmas * std::sqrt((s.m4_x - s.var_x * s.var_x) / n))
      << "x variance";
  EXPECT_NEAR(s.var_y, var_expected, kSigmas * std::sqrt((s.m4_y - s.var_y * s.var_y) / n))
      << "y variance";
  EXPECT_NEAR(s.cov, 0.0, kSigmas * std::sqrt(s.m22 / n)) << "components correlated";
  for (int q = 0; q < 4; ++q) {
    EXPECT_NEAR(s.quadrant[q], 0.25, kSigmas * std::sqrt(0.25 * 0.75 / n)) << "quadrant " << q;
  }
}

// The deviations of measure(world) after one Step of setup(world): noisy worlds (seed
// seed0 + i) minus the noise-free twin's value.
std::vector<Vec2> Deviations(const Params& noisy, std::uint64_t seed0,
                             const std::function<void(const Params&, World&)>& setup,
                             const std::function<Vec2(const World&)>& measure,
                             Vec2* quiet_value = nullptr) {
  const Params quiet = Quiet(noisy);
  World ref = MakeWorld(quiet, seed0);
  TrainerChangeMode(quiet, ref, PlayMode::kPlayOn);
  setup(quiet, ref);
  Step(quiet, ref);
  const Vec2 base = measure(ref);
  if (quiet_value != nullptr) *quiet_value = base;
  std::vector<Vec2> out;
  out.reserve(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    World w = MakeWorld(noisy, seed0 + static_cast<std::uint64_t>(i));
    TrainerChangeMode(noisy, w, PlayMode::kPlayOn);
    setup(noisy, w);
    Step(noisy, w);
    out.push_back(measure(w) - base);
  }
  return out;
}

// --- the kick ---

constexpr Vec2 kKickerPos{-10.0, 5.0};
constexpr double kKickerBody = 20.0;  // deg

// A kick by a player at kKickerPos facing kKickerBody, the ball at ball_rel in the body's
// frame with velocity ball_vel.
struct KickCase {
  Vec2 ball_rel;
  Vec2 ball_vel;
  double power;
  double dir;  // deg, relative to the body
};

void SetUpKick(const Params& p, World& w, const KickCase& k) {
  AddPlayer(p, w, Side::kLeft, 2, false, kKickerPos, kKickerBody);
  TrainerMoveBall(w, kKickerPos + k.ball_rel.rotated(Deg2Rad(kKickerBody)), k.ball_vel);
  ASSERT_TRUE(Kickable(p, w, SlotOf(Side::kLeft, 2)));
  ASSERT_TRUE(ApplyBody(p, w, SlotOf(Side::kLeft, 2), BodyCommand::Kick(k.power, k.dir)));
}

// rcssserver.md "Kick": the noise-free acceleration
Vec2 KickAccel(const Params& p, const KickCase& k) {
  const double dir_diff = std::fabs(k.ball_rel.th());  // angle to the ball minus the body
  const double dist = k.ball_rel.r() - p.player_size - p.ball_size;
  const double eff =
      k.power * p.kick_power_rate * (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist / p.kickable_margin);
  return Vec2::FromPolar(eff, Deg2Rad(kKickerBody + k.dir));
}

// rcssserver.md "Kick noise": the radius R of the noise polar(U(0, R), U(-pi, pi)) on the
// acceleration
double KickNoiseRadius(const Params& p, const KickCase& k) {
  const double dir_diff = std::fabs(k.ball_rel.th());
  const double dist = k.ball_rel.r() - p.player_size - p.ball_size;
  const double pos_rate = 0.5 + 0.25 * (dir_diff / kPi + dist / p.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * k.ball_vel.r() / (p.ball_speed_max * p.ball_decay);
  return p.kick_rand * (k.power / p.maxpower) * (pos_rate + speed_rate);
}

// Deviation of the ball's velocity after the kick's step (polar model). With u the noise-free
// velocity before noise (ball vel + kick accel), n1 the kick noise (radius U(0, K)) and n2 the
// movement noise (radius U(0, ball_rand*|u + n1|)), both at uniform angles:
//   d = decay * (n1 + n2);  E[d] = 0 (E[n1] = 0, E[n2 | n1] = 0);
//   per component Var = decay^2 * (K^2/6 + ball_rand^2 * E|u + n1|^2 / 6),
//   E|u + n1|^2 = |u|^2 + K^2/3  (for r ~ U(0, a): E[r^2] = a^2/3, half of it per component).
double PolarKickVariance(const Params& p, const KickCase& k) {
  const Vec2 u = k.ball_vel + KickAccel(p, k);
  const double kr = KickNoiseRadius(p, k);
  const double ev2 = u.r2() + kr * kr / 3.0;
  return p.ball_decay * p.ball_decay * (kr * kr / 6.0 + p.ball_rand * p.ball_rand * ev2 / 6.0);
}

std::vector<Vec2> KickDeviations(const Params& p, const KickCase& k, std::uint64_t seed0) {
  Vec2 quiet_vel;
  auto d = Deviations(
      p, seed0, [&](const Params& pp, World& w) { SetUpKick(pp, w, k); },
      [](const World& w) { return w.ball.vel; }, &quiet_vel);
  // the noise-free twin follows the kick formula: vel = decay * (ball vel + accel)
  const Vec2 expect = (k.ball_vel + KickAccel(p, k)) * p.ball_decay;
  EXPECT_NEAR(quiet_vel.x, expect.x, 1e-9);
  EXPECT_NEAR(quiet_vel.y, expect.y, 1e-9);
  return d;
}

// (kick 50 0), the ball 0.5 m straight ahead at rest
const KickCase kKickAhead{{0.5, 0.0}, {0.0, 0.0}, 50.0, 0.0};
// a kick that exercises every term of the noise rate: the ball 0.8 m to the side (dir_diff
// pi/2, dist 0.415), already moving (speed_rate > 0.5), kicked at 30 deg
const KickCase kKickSideMoving{{0.0, 0.8}, {0.5, 0.2}, 80.0, 30.0};

TEST(NoiseTest, Rcss19KickAheadSpreadMatchesKickAndMovementNoise) {
  const Params p = Params::Rcss19();
  const auto d = KickDeviations(p, kKickAhead, 1000);
  ExpectCenteredNoise(d, PolarKickVariance(p, kKickAhead));
  // polar noise is bounded: |d| <= decay * (K + ball_rand * (|u| + K))
  const double kr = KickNoiseRadius(p, kKickAhead);
  const double u = (kKickAhead.ball_vel + KickAccel(p, kKickAhead)).r();
  EXPECT_LE(Compute(d).max_r, p.ball_decay * (kr + p.ball_rand * (u + kr)) * (1.0 + 1e-9));
}

TEST(NoiseTest, Rcss19KickFromTheSideOnAMovingBallSpreadMatchesFormula) {
  const Params p = Params::Rcss19();
  const auto d = KickDeviations(p, kKickSideMoving, 2000000);
  ExpectCenteredNoise(d, PolarKickVariance(p, kKickSideMoving));
}

TEST(NoiseTest, Rcss19KickNoiseAloneHasRadiusMaxRand) {
  // ball_rand 0 isolates the kick noise: d = decay * n1, |n1| ~ U(0, K)
  Params p = Params::Rcss19();
  p.ball_rand = 0.0;
  for (const KickCase& k : {kKickAhead, kKickSideMoving}) {
    const auto d = KickDeviations(p, k, 3000000);
    const double kr = KickNoiseRadius(p, k);
    ExpectCenteredNoise(d, p.ball_decay * p.ball_decay * kr * kr / 6.0);
    // the radius reaches K: P(no sample with r > 0.99 K) = 0.99^20000 ~ e^-200
    const Stats s = Compute(d);
    EXPECT_LE(s.max_r, p.ball_decay * kr * (1.0 + 1e-9));
    EXPECT_GE(s.max_r, 0.99 * p.ball_decay * kr);
  }
}

TEST(NoiseTest, Era1999KickHasOnlyPerComponentMovementNoise) {
  // era1999: kick_rand 0, movement noise U(-R, R) per component with R = ball_rand * |u|
  // (|u| is fixed here), so d = decay * n with Var = decay^2 R^2 / 3 per component
  const Params p = Params::Era1999();
  ASSERT_EQ(p.kick_rand, 0.0);
  const auto d = KickDeviations(p, kKickAhead, 4000000);
  const double r = p.ball_rand * (kKickAhead.ball_vel + KickAccel(p, kKickAhead)).r();
  ExpectCenteredNoise(d, p.ball_decay * p.ball_decay * r * r / 3.0);
  const Stats s = Compute(d);
  EXPECT_LE(s.max_abs_x, p.ball_decay * r * (1.0 + 1e-9));
  EXPECT_LE(s.max_abs_y, p.ball_decay * r * (1.0 + 1e-9));
}

// --- free movement (no kick: only the movement noise, of a fixed radius) ---

// The share of deviations outside the circle of radius bound: 0 for polar noise of radius
// <= bound, 1 - pi/4 for uniform noise on the square [-bound, bound]^2.
double ShareOutsideCircle(const std::vector<Vec2>& d, double bound) {
  double out = 0.0;
  for (const Vec2& v : d) {
    if (v.r() > bound * (1.0 + 1e-9)) out += 1.0;
  }
  return out / static_cast<double>(d.size());
}

constexpr Vec2 kRollVel{2.0, -1.0};

std::vector<Vec2> RollDeviations(const Params& p, std::uint64_t seed0) {
  return Deviations(
      p, seed0,
      [](const Params&, World& w) {
        TrainerMoveBall(w, {-30.0, -10.0}, kRollVel);
      },
      [](const World& w) { return w.ball.vel; });
}

TEST(NoiseTest, Rcss19RollingBallNoiseIsPolar) {
  // d = decay * polar(U(0, R), U(-pi, pi)), R = ball_rand * |v|: Var = decay^2 R^2 / 6
  const Params p = Params::Rcss19();
  const auto d = RollDeviations(p, 5000000);
  const double r = p.ball_rand * kRollVel.r();
  ExpectCenteredNoise(d, p.ball_decay * p.ball_decay * r * r / 6.0);
  EXPECT_EQ(ShareOutsideCircle(d, p.ball_decay * r), 0.0);
}

TEST(NoiseTest, Era1999RollingBallNoiseIsPerComponent) {
  // d = decay * (U(-R, R), U(-R, R)): Var = decay^2 R^2 / 3; a square, so 1 - pi/4 of the
  // samples lie outside the inscribed circle (5 SE = 5 sqrt(p(1-p)/n) ~ 0.015)
  const Params p = Params::Era1999();
  const auto d = RollDeviations(p, 6000000);
  const double r = p.ball_rand * kRollVel.r();
  ExpectCenteredNoise(d, p.ball_decay * p.ball_decay * r * r / 3.0);
  const double share = 1.0 - kPi / 4.0;
  EXPECT_NEAR(ShareOutsideCircle(d, p.ball_decay * r), share,
              kSigmas * std::sqrt(share * (1.0 - share) / kSamples));
  const Stats s = Compute(d);
  EXPECT_LE(s.max_abs_x, p.ball_decay * r * (1.0 + 1e-9));
  EXPECT_LE(s.max_abs_y, p.ball_decay * r * (1.0 + 1e-9));
}

// --- the dash ---

constexpr Vec2 kDasherPos{5.0, 12.0};
constexpr double kDasherBody = -35.0;  // deg

void SetUpDash(const Params& p, World& w) {
  AddPlayer(p, w, Side::kLeft, 3, false, kDasherPos, kDasherBody);
  TrainerMoveBall(w, {-30.0, -20.0});  // far away, at rest
  ASSERT_TRUE(ApplyBody(p, w, SlotOf(Side::kLeft, 3), BodyCommand::Dash(100.0)));
}

// A dash 100 from rest at full effort: accel = power * dash_power_rate along the body (both
// profiles), the velocity before noise; its noise radius is player_rand * |accel|.
Vec2 DashVelBeforeNoise(const Params& p) {
  return Vec2::FromPolarDeg(100.0 * p.dash_power_rate * p.effort_init, kDasherBody);
}

// Checks the deviations of the dasher's velocity and position; returns the velocity's.
std::vector<Vec2> DashDeviations(const Params& p, std::uint64_t seed0) {
  Vec2 quiet_vel;
  const auto d = Deviations(
      p, seed0, SetUpDash, [](const World& w) { return w.players[SlotOf(Side::kLeft, 3)].vel; },
      &quiet_vel);
  const Vec2 expect = DashVelBeforeNoise(p) * p.player_decay;
  EXPECT_NEAR(quiet_vel.x, expect.x, 1e-12);
  EXPECT_NEAR(quiet_vel.y, expect.y, 1e-12);
  // the noise is added before the move: the position deviates by d / player_decay
  const auto dpos = Deviations(
      p, seed0, SetUpDash, [](const World& w) { return w.players[SlotOf(Side::kLeft, 3)].pos; });
  int mismatches = 0;
  for (int i = 0; i < kSamples; ++i) {
    if (std::fabs(dpos[i].x * p.player_decay - d[i].x) > 1e-12 ||
        std::fabs(dpos[i].y * p.player_decay - d[i].y) > 1e-12) {
      ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0) << "velocity deviation != player_decay * position deviation";
  return d;
}

TEST(NoiseTest, Rcss19DashSpreadIsPolar) {
  // d = player_decay * polar(U(0, R), U(-pi, pi)), R = player_rand * 0.6: Var = decay^2 R^2/6
  const Params p = Params::Rcss19();
  const auto d = DashDeviations(p, 7000000);
  const double r = p.player_rand * DashVelBeforeNoise(p).r();
  ExpectCenteredNoise(d, p.player_decay * p.player_decay * r * r / 6.0);
  EXPECT_EQ(ShareOutsideCircle(d, p.player_decay * r), 0.0);
  // the radius reaches R (P(no r > 0.99 R) = 0.99^20000)
  EXPECT_GE(Compute(d).max_r, 0.99 * p.player_decay * r);
}

TEST(NoiseTest, Era1999DashSpreadIsPerComponent) {
  // d = player_decay * (U(-R, R), U(-R, R)): Var = decay^2 R^2 / 3 per component
  const Params p = Params::Era1999();
  const auto d = DashDeviations(p, 8000000);
  const double r = p.player_rand * DashVelBeforeNoise(p).r();
  ExpectCenteredNoise(d, p.player_decay * p.player_decay * r * r / 3.0);
  const double share = 1.0 - kPi / 4.0;
  EXPECT_NEAR(ShareOutsideCircle(d, p.player_decay * r), share,
              kSigmas * std::sqrt(share * (1.0 - share) / kSamples));
}

// --- the turn ---

TEST(NoiseTest, TurnNoiseIsUniformInPlayerRand) {
  // rcssserver.md "Turn": from rest, the body turns (1 + U(-player_rand, player_rand)) * moment:
  // mean moment, variance (player_rand * moment)^2 / 3, range moment * (1 -/+ player_rand)
  for (const Params& p : {Params::Rcss19(), Params::Era1999()}) {
    const double moment = 60.0;
    std::vector<double> turned;
    turned.reserve(kSamples);
    for (int i = 0; i < kSamples; ++i) {
      World w = MakeWorld(p, 9000000 + static_cast<std::uint64_t>(i));
      TrainerChangeMode(p, w, PlayMode::kPlayOn);
      AddPlayer(p, w, Side::kRight, 4, false, {10.0, -3.0}, 0.0);
      ASSERT_TRUE(ApplyBody(p, w, SlotOf(Side::kRight, 4), BodyCommand::Turn(moment)));
      Step(p, w);
      turned.push_back(w.players[SlotOf(Side::kRight, 4)].body);
    }
    double mean = 0.0;
    for (const double t : turned) mean += t;
    mean /= kSamples;
    double var = 0.0, m4 = 0.0, lo = 1e9, hi = -1e9;
    for (const double t : turned) {
      var += (t - mean) * (t - mean);
      m4 += std::pow(t - mean, 4);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    var /= kSamples - 1;
    m4 /= kSamples;
    const double a = p.player_rand * moment;
    EXPECT_NEAR(mean, moment, kSigmas * std::sqrt(var / kSamples)) << p.profile;
    EXPECT_NEAR(var, a * a / 3.0, kSigmas * std::sqrt((m4 - var * var) / kSamples)) << p.profile;
    EXPECT_GE(lo, moment - a - 1e-9) << p.profile;
    EXPECT_LE(hi, moment + a + 1e-9) << p.profile;
  }
}

}  // namespace
}  // namespace imbbop
