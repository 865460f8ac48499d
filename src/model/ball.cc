#include "imbbop/model/ball.h"

#include <algorithm>
#include <cmath>

namespace imbbop::model {

double BallDistance(const Params& params, double v, int n) {
  if (n <= 0) return 0.0;
  const double d = params.ball_decay;
  if (d >= 1.0) return v * n;
  return v * (1.0 - std::pow(d, n)) / (1.0 - d);
}

std::optional<int> BallCycles(const Params& params, double v, double dist) {
  if (dist <= 0.0) return 0;
  if (!(v > 0.0) || !std::isfinite(dist)) return std::nullopt;
  const double d = params.ball_decay;
  if (d >= 1.0) return static_cast<int>(std::ceil(dist / v - 1e-12));
  const double x = 1.0 - dist * (1.0 - d) / v;  // decay^n must fall to x
  if (x <= 0.0) return std::nullopt;
  int n = static_cast<int>(std::ceil(std::log(x) / std::log(d) - 1e-9));
  n = std::max(n, 1);
  // guard the rounding of the closed form on both sides
  while (n > 1 && BallDistance(params, v, n - 1) >= dist) --n;
  while (BallDistance(params, v, n) < dist - 1e-12) ++n;
  return n;
}

double MaxKickAccel(const Params& params, Vec2 player_pos, double body, Vec2 ball_pos) {
  const Vec2 rel = ball_pos - player_pos;
  const double area = params.kickable_area();
  if (rel.r2() > area * area) return 0.0;
  const double dir_diff = std::fabs(NormalizeRad(rel.th() - Deg2Rad(body)));
  const double dist_ball = std::max(0.0, rel.r() - params.player_size - params.ball_size);
  const double eff = params.maxpower * params.kick_power_rate *
                     (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / params.kickable_margin);
  return std::clamp(eff, 0.0, params.ball_accel_max);
}

namespace {

// fastest speed along unit u reachable by adding at most a to velocity v
double SpeedAlong(const Params& params, Vec2 v, double a, Vec2 u) {
  const double along = v.dot(u);
  const double side = v.cross(u);
  const double disc = a * a - side * side;
  if (disc < 0.0) return 0.0;
  const double s = along + std::sqrt(disc);
  return s <= 0.0 ? 0.0 : std::min(s, params.ball_speed_max);
}

}  // namespace

double OneKickSpeed(const Params& params, Vec2 player_pos, double body, Vec2 ball_pos,
                    Vec2 ball_vel, Vec2 dir) {
  const double a = MaxKickAccel(params, player_pos, body, ball_pos);
  if (a <= 0.0) return 0.0;
  return SpeedAlong(params, ball_vel, a, dir);
}

KickPlan IdealShot(const Params& params) {
  // one kick from the best spot: the ball touching the player, straight ahead
  const double one = std::min(
      {params.maxpower * params.kick_power_rate, params.ball_accel_max, params.ball_speed_max});
  KickPlan best{one, 1};
  if (one >= params.ball_speed_max) return best;
  // two kicks: a first kick that keeps the ball kickable (and off the player's body) and
  // moving along the shot, then the hardest kick from where it is; the player stands still
  // facing the shot (+x)
  const double inner = params.player_size + params.ball_size;
  const double outer = params.kickable_area();
  const Vec2 u{1.0, 0.0};
  constexpr int kRadii = 8, kAngles = 36, kPushes = 10;
  for (int ir = 0; ir < kRadii; ++ir) {
    const double r = inner + (outer - inner) * (ir + 0.5) / kRadii;
    for (int ia = 0; ia < kAngles; ++ia) {
      const Vec2 b0 = Vec2::FromPolar(r, 2.0 * kPi * ia / kAngles);
      const double a0 = MaxKickAccel(params, {}, 0.0, b0);
      for (int ip = 1; ip <= kPushes; ++ip) {
        for (int ja = 0; ja < kAngles; ++ja) {
          Vec2 a1 = Vec2::FromPolar(a0 * ip / kPushes, 2.0 * kPi * ja / kAngles);
          if (a1.r() > params.ball_speed_max) a1 = a1.with_length(params.ball_speed_max);
          const Vec2 b1 = b0 + a1;
          const double r1 = b1.r();
          if (r1 <= inner || r1 > outer) continue;
          const double s = OneKickSpeed(params, {}, 0.0, b1, a1 * params.ball_decay, u);
          if (s > best.speed) best = {s, 2};
        }
      }
    }
  }
  return best;
}

}  // namespace imbbop::model
