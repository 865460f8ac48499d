// rcssserver's formulas, written once: the step (step.cc), the ideal models (model/) and the
// agents' skills (agent/) all compute kicks, ball travel, turns, dashes, goals and a player's
// movement limits with these. Pure functions of their arguments (no state, no noise); each is
// checked against the step in tests/sim/formulas_test.cc. The expressions keep the server's
// order of operations, so that every caller gets the same bits.
#pragma once

#include <algorithm>
#include <cmath>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"

namespace imbbop::rcss {

// --- kick (Player::kick) ---

// The angle (rad, in [0, pi]) between the body direction body_rad (rad) and the ball at rel
// (m, ball minus player): the kick's dir_diff.
inline double KickDirDiffRad(Vec2 rel, double body_rad) {
  return std::fabs(NormalizeRad(rel.th() - body_rad));
}
// KickDirDiffRad with the body direction body in deg.
inline double KickDirDiff(Vec2 rel, double body) {
  return KickDirDiffRad(rel, Deg2Rad(body));
}

// The kick's dist_ball (m): the gap between the ball at distance r (m) from the player's centre
// and the player's body, r - player_size - ball_size (negative when they overlap; the server
// does not clamp it, the models clamp it at 0).
inline double KickDistBall(const Params& params, double r) {
  return r - params.player_size - params.ball_size;
}

// The kick's position factor (1): 1 - 0.25 dir_diff / pi - 0.25 dist_ball / kickable_margin,
// for dir_diff (rad) and dist_ball (m).
inline double KickRateFactor(const Params& params, double dir_diff, double dist_ball) {
  return 1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / params.kickable_margin;
}

// The effective kick power rate (m/cycle^2 per unit of power) at dir_diff (rad) and dist_ball
// (m): kick_power_rate times the position factor.
inline double KickPowerRate(const Params& params, double dir_diff, double dist_ball) {
  return params.kick_power_rate * KickRateFactor(params, dir_diff, dist_ball);
}

// The acceleration (m/cycle^2, before ball_accel_max and noise) of a kick with power (clipped
// power, 1) at dir_diff (rad) and dist_ball (m): power * kick_power_rate * factor, the step's.
inline double KickAccel(const Params& params, double power, double dir_diff, double dist_ball) {
  return power * params.kick_power_rate * KickRateFactor(params, dir_diff, dist_ball);
}

// The largest acceleration (m/cycle^2) one kick at maxpower gives at dir_diff (rad) and dist_ball
// (m), within [0, ball_accel_max].
inline double MaxKickAccel(const Params& params, double dir_diff, double dist_ball) {
  return std::clamp(KickAccel(params, params.maxpower, dir_diff, dist_ball), 0.0,
                    params.ball_accel_max);
}

// --- inertia (MPObject::_inc without acceleration, noise or posts) ---

// The distance (m) a free object covers in n cycles per m/cycle of its speed now: the series
// 1 + decay + ... + decay^(n-1) = (1 - decay^n) / (1 - decay), or n for decay >= 1 (1).
inline double InertiaFactor(double decay, int n) {
  return decay >= 1.0 ? n : (1.0 - std::pow(decay, n)) / (1.0 - decay);
}

// The distance (m) an object moving at speed (m/cycle) covers in n cycles with decay; 0 for
// n <= 0.
inline double InertiaDistance(double speed, double decay, int n) {
  if (n <= 0) return 0.0;
  return speed * InertiaFactor(decay, n);
}

// Where (m) an object at pos (m) moving at vel (m/cycle) is after n >= 0 cycles with decay.
inline Vec2 InertiaPoint(Vec2 pos, Vec2 vel, double decay, int n) {
  return pos + vel * InertiaFactor(decay, n);
}

// One cycle of inertia, in place: pos (m) moves by vel (m/cycle), then vel keeps decay of
// itself (Vec2 or, along a line, double).
template <class T>
void InertiaStep(T& pos, T& vel, double decay) {
  pos += vel;
  vel *= decay;
}

// --- turn (Player::turn) ---

// The turn (deg or rad, as the moment) a clipped moment gives a player moving at speed (m/cycle)
// with inertia_moment (1): moment / (1 + inertia_moment * speed), noise not included.
inline double EffectiveTurn(double moment, double speed, double inertia_moment) {
  return moment / (1.0 + inertia_moment * speed);
}

// The moment (deg, before clipping) whose effective turn at speed (m/cycle) is turn (deg).
inline double TurnMomentFor(double turn, double speed, double inertia_moment) {
  return turn * (1.0 + inertia_moment * speed);
}

// --- dash (Player::dash, Leg::dash) ---

// The omni-dash direction rate (1, in [0, 1]) of a dash at dir (deg, clipped and stepped):
// side_dash_rate at 90 deg, back_dash_rate at 180, linear in between.
inline double DashDirRate(const Params& params, double dir) {
  const double raw = std::fabs(dir);
  const double rate =
      std::fabs(dir) > 90.0
          ? params.back_dash_rate -
                (params.back_dash_rate - params.side_dash_rate) * (1.0 - (raw - 90.0) / 90.0)
          : params.side_dash_rate + (1.0 - params.side_dash_rate) * (1.0 - raw / 90.0);
  return std::min(std::max(rate, 0.0), 1.0);
}

// The size (m/cycle^2, before player_accel_max and slowness) of the acceleration a dash of
// power (clipped power, 1) gives with effort (1) and direction rate dir_rate (1):
// |effort * power * dir_rate * dash_power_rate|.
inline double DashAccel(const Params& params, double power, double effort, double dir_rate = 1.0) {
  return std::fabs(effort * power * dir_rate * params.dash_power_rate);
}

// --- goals ---

// The centre (m) of the goal side defends: x = -52.5 for kLeft, +52.5 for kRight (and kNeutral).
inline Vec2 OwnGoal(Side side) {
  return {(side == Side::kLeft ? -1.0 : 1.0) * Params::kPitchLength * 0.5, 0.0};
}

// The centre (m) of the goal side attacks: x = +52.5 for kLeft (and kNeutral), -52.5 for kRight.
inline Vec2 AttackedGoal(Side side) {
  return {(side == Side::kRight ? -1.0 : 1.0) * Params::kPitchLength * 0.5, 0.0};
}

// --- a player's movement limits ---

// What bounds a player's motion per cycle (the default player type's).
struct PlayerLimits {
  double speed_max = 0.0;  // m/cycle: player_speed_max
  double accel_max = 0.0;  // m/cycle^2: a full forward dash's, DashAccel(max_dash_power, effort)
  double decay = 0.0;      // 1: player_decay, the share of velocity kept each cycle
  double turn_max = 0.0;   // deg per cycle at rest: maxmoment
  double inertia = 0.0;    // 1: inertia_moment (EffectiveTurn)
};

// The movement limits of a player with effort (1) under params.
inline PlayerLimits PlayerLimitsOf(const Params& params, double effort) {
  PlayerLimits l;
  l.speed_max = params.player_speed_max;
  l.accel_max = DashAccel(params, params.max_dash_power, effort);
  l.decay = params.player_decay;
  l.turn_max = params.maxmoment;
  l.inertia = params.inertia_moment;
  return l;
}

}  // namespace imbbop::rcss
