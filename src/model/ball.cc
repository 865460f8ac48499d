#include "imbbop/model/ball.h"

#include <algorithm>
#include <cmath>

#include "imbbop/sim/formulas.h"

namespace imbbop::model {

double BallDistance(const Params& params, double v, int n) {
  return rcss::InertiaDistance(v, params.ball_decay, n);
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

BallTravel::BallTravel(double ball_decay) : decay_(ball_decay) {
  double f = 0.0, d = 1.0;
  for (int k = 0; k <= kTable; ++k) {
    unit_[k] = f;
    f += d;
    d *= decay_;
  }
}

double BallTravel::Distance(double v, int k) const {
  if (k <= kTable) return v * unit_[k];
  return v * rcss::InertiaFactor(decay_, k);
}

std::optional<int> BallTravel::Cycles(double v, double dist) const {
  if (dist <= 0.0) return 0;
  if (!(v > 0.0)) return std::nullopt;
  const double need = dist / v;  // in units of the table
  if (decay_ < 1.0 && need >= 1.0 / (1.0 - decay_)) return std::nullopt;
  if (need <= unit_[kTable]) {
    // the table is increasing: binary search for the first k with unit_[k] >= need
    const auto it = std::lower_bound(unit_.begin(), unit_.end(), need - 1e-12);
    return static_cast<int>(it - unit_.begin());
  }
  Params p;
  p.ball_decay = decay_;
  return BallCycles(p, v, dist);
}

double MaxKickAccel(const Params& params, Vec2 player_pos, double body, Vec2 ball_pos) {
  const Vec2 rel = ball_pos - player_pos;
  const double area = params.kickable_area();
  if (rel.r2() > area * area) return 0.0;
  const double dir_diff = rcss::KickDirDiff(rel, body);
  const double dist_ball = std::max(0.0, rcss::KickDistBall(params, rel.r()));
  return rcss::MaxKickAccel(params, dir_diff, dist_ball);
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
  const double one = std::min({rcss::KickAccel(params, params.maxpower, 0.0, 0.0),
                               params.ball_accel_max, params.ball_speed_max});
  KickPlan best{one, 1};
  if (one >= params.ball_speed_max) return best;
  // two kicks: a first kick that keeps the ball kickable (and off the player's body) and
  // moving along the shot, then the hardest kick from where it is; the player stands still
  // facing the shot (+x). A coarse grid over (start radius, start angle, push, push angle),
  // then a local refinement around the best point.
  const double inner = params.player_size + params.ball_size;
  const double outer = params.kickable_area();
  const Vec2 u{1.0, 0.0};
  auto speed = [&](double rf, double a0, double pf, double a1) {
    const double r = inner + (outer - inner) * std::clamp(rf, 0.0, 1.0);
    const Vec2 b0 = Vec2::FromPolar(r, a0);
    Vec2 push = Vec2::FromPolar(MaxKickAccel(params, {}, 0.0, b0) * std::clamp(pf, 0.0, 1.0), a1);
    if (push.r() > params.ball_speed_max) push = push.with_length(params.ball_speed_max);
    const Vec2 b1 = b0 + push;
    const double r1 = b1.r();
    if (r1 <= inner || r1 > outer) return 0.0;
    return OneKickSpeed(params, {}, 0.0, b1, push * params.ball_decay, u);
  };
  double x[4] = {0, 0, 0, 0};
  double best_s = 0.0;
  constexpr int kR = 4, kA = 12, kP = 4;
  for (int ir = 0; ir < kR; ++ir) {
    for (int ia = 0; ia < kA; ++ia) {
      for (int ip = 1; ip <= kP; ++ip) {
        for (int ja = 0; ja < kA; ++ja) {
          const double c[4] = {(ir + 0.5) / kR, 2.0 * kPi * ia / kA, double(ip) / kP,
                               2.0 * kPi * ja / kA};
          const double sp = speed(c[0], c[1], c[2], c[3]);
          if (sp > best_s) {
            best_s = sp;
            std::copy(c, c + 4, x);
            if (best_s >= params.ball_speed_max) return {best_s, 2};  // the cap: done
          }
        }
      }
    }
  }
  double step[4] = {0.5 / kR, kPi / kA, 0.5 / kP, kPi / kA};
  for (int level = 0; level < 8 && best_s > 0.0; ++level) {
    const double base[4] = {x[0], x[1], x[2], x[3]};
    for (int d0 = -1; d0 <= 1; ++d0) {
      for (int d1 = -1; d1 <= 1; ++d1) {
        for (int d2 = -1; d2 <= 1; ++d2) {
          for (int d3 = -1; d3 <= 1; ++d3) {
            const double c[4] = {base[0] + d0 * step[0], base[1] + d1 * step[1],
                                 base[2] + d2 * step[2], base[3] + d3 * step[3]};
            const double sp = speed(c[0], c[1], c[2], c[3]);
            if (sp > best_s) {
              best_s = sp;
              std::copy(c, c + 4, x);
            }
          }
        }
      }
    }
    for (double& st : step) st *= 0.5;
  }
  if (best_s > best.speed) best = {best_s, 2};
  return best;
}

}  // namespace imbbop::model
