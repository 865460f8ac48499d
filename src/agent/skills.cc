#include "imbbop/agent/skills.h"

#include <algorithm>
#include <cmath>

#include "imbbop/model/ball.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/model/player.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::agent {
namespace {

using model::kTurnTolerance;

// the kick-power rate at the ball's place relative to the player (rcssserver's kick formula)
double KickRate(const Params& p, const PlayerBelief& me, Vec2 ball) {
  const Vec2 rel = ball - me.pos;
  return rcss::KickPowerRate(p, rcss::KickDirDiff(rel, me.body),
                             std::max(0.0, rcss::KickDistBall(p, rel.r())));
}

// the kick giving the ball acceleration a (capped at maxpower)
BodyCommand KickFor(const Params& p, const PlayerBelief& me, Vec2 ball, Vec2 a) {
  const double rate = KickRate(p, me, ball);
  const double power = rate > 0.0 ? std::min(a.r() / rate, p.maxpower) : p.maxpower;
  return BodyCommand::Kick(power, NormalizeDeg(a.th_deg() - me.body));
}

}  // namespace

Vec2 PredictBall(const Params& params, const BallBelief& ball, int k) {
  return rcss::InertiaPoint(ball.pos, ball.vel, params.ball_decay, k);
}

BodyCommand GoTo(const Params& params, const PlayerBelief& me, Vec2 target, double power,
                 double tolerance, double stop_dist) {
  const Vec2 to = target - me.pos;
  if (to.r() <= stop_dist) return BodyCommand::Turn(0.0);
  const double diff = NormalizeDeg(to.th_deg() - me.body);
  if (std::fabs(diff) > tolerance) {
    // the moment that turns by diff at this speed (rcssserver divides by 1 + inertia |v|)
    const double moment = rcss::TurnMomentFor(diff, me.vel.r(), params.inertia_moment);
    return BodyCommand::Turn(std::clamp(moment, params.minmoment, params.maxmoment));
  }
  return BodyCommand::Dash(power);
}

Interception PredictInterception(const Params& params, const PlayerBelief& me,
                                 const BallBelief& ball, double reach, int max_cycles) {
  const model::MoverLimits m = model::PlayerMover(params, 1.0);
  const Vec2 body_u = Vec2::FromPolarDeg(1.0, me.body);
  static const double cos_tolerance = std::cos(Deg2Rad(kTurnTolerance));
  Interception best;
  Vec2 p = ball.pos;
  Vec2 v = ball.vel;
  for (int k = 0; k <= max_cycles; ++k) {
    const Vec2 to = p - me.pos;
    // the speed bound first: if even running at full speed from now cannot make it, the
    // dynamics cannot either (and this needs no square root or atan2)
    const double budget = reach + k * m.speed_max;
    if (to.r2() > budget * budget) {
      rcss::InertiaStep(p, v, params.ball_decay);
      continue;
    }
    const double r = to.r();
    const double dist = r - reach;
    if (dist <= 0.0) return {true, k, p};  // already within reach
    // facing within the turn tolerance needs no turn (and no atan2 to find out)
    const double turn =
        to.dot(body_u) >= cos_tolerance * r ? 0.0 : NormalizeDeg(to.th_deg() - me.body);
    const double v0 = std::max(0.0, me.vel.dot(to / r));
    const double need = model::MinSteps(model::Bound::kDynamics, m, dist, turn, v0, k + 1);
    if (need <= k) {
      best = {true, k, p};
      return best;
    }
    rcss::InertiaStep(p, v, params.ball_decay);
  }
  best.point = p;
  return best;
}

BodyCommand Intercept(const Params& params, const Belief& b, double reach) {
  const Interception i = PredictInterception(params, b.me(), b.ball(), reach);
  const Vec2 target = i.reachable ? i.point : b.ball().pos;
  // running: a few degrees off are cheaper than the cycle a turn costs, unless it is close
  const double tolerance = b.me().pos.dist(target) > 3.0 ? 20.0 : 10.0;
  return GoTo(params, b.me(), target, 100.0, tolerance, 0.0);
}

BodyCommand KickToward(const Params& params, const PlayerBelief& me, const BallBelief& ball,
                       Vec2 target, double speed, double* achieved) {
  const Vec2 u = (target - ball.pos).with_length(1.0);
  const double s_max = model::OneKickSpeed(params, me.pos, me.body, ball.pos, ball.vel, u);
  double s = std::min(speed, s_max);
  if (s <= 0.0) {
    // one kick cannot send it that way: push as hard as possible along the direction
    if (achieved != nullptr) *achieved = 0.0;
    return KickFor(params, me, ball.pos, u * params.ball_accel_max);
  }
  if (achieved != nullptr) *achieved = s;
  return KickFor(params, me, ball.pos, u * s - ball.vel);
}

model::KickState KickStateOf(const Belief& b) {
  const PlayerBelief& me = b.me();
  return {me.pos, me.vel, me.body, b.ball().pos, b.ball().vel};
}

BodyCommand HardShot(const model::KickPlanner& planner, const Belief& b, Vec2 target, int max_kicks,
                     model::ShotPlan* plan) {
  const model::ShotPlan p = planner.Plan(KickStateOf(b), target, max_kicks);
  if (plan != nullptr) *plan = p;
  if (!p.valid) return {};
  return BodyCommand::Kick(p.first_power, p.first_dir);
}

BodyCommand FollowShot(const model::KickPlanner& planner, const Belief& b,
                       const model::ShotPlan& committed, int kicks_done, Vec2 target,
                       model::ShotPlan* plan, bool* replanned) {
  model::ShotPlan p = planner.Follow(KickStateOf(b), committed, kicks_done, target);
  *replanned = !p.valid;
  if (!p.valid) p = planner.Plan(KickStateOf(b), target, committed.kicks - kicks_done);
  *plan = p;
  if (!p.valid) return {};
  return BodyCommand::Kick(p.first_power, p.first_dir);
}

BodyCommand Dribble(const Params& params, const Belief& b, Vec2 target, double speed) {
  const PlayerBelief& me = b.me();
  const BallBelief& ball = b.ball();
  const double area = params.kickable_area();
  if (ball.pos.dist2(me.pos) > area * area) return Intercept(params, b, area * 0.6);
  Vec2 dir = (target - ball.pos).with_length(1.0);
  // keep the ball away from the nearest opponent when it is close to the dribbling line
  if (const PlayerBelief* opp = b.NearestOpponent(ball.pos); opp != nullptr) {
    const Vec2 to_opp = opp->pos - ball.pos;
    const double dist = to_opp.r();
    const double off = NormalizeDeg(to_opp.th_deg() - dir.th_deg());
    if (dist < 8.0 && std::fabs(off) < 30.0) {
      const double turn = (off >= 0.0 ? -1.0 : 1.0) * 20.0 * (1.0 - dist / 8.0);
      dir = Vec2::FromPolarDeg(1.0, dir.th_deg() + turn);
    }
  }
  // the speed that keeps the ball about 0.7 m ahead after this kick and two dashes (a 1-D
  // look-ahead of the player along dir with rcssserver's dash and decay), at most speed
  const double accel = rcss::PlayerLimitsOf(params, b.effort()).accel_max;
  double best_s = 0.3, best_err = 1e9;
  for (double s = 0.3; s <= speed + 1e-9; s += 0.05) {
    double p = 0.0, v = std::max(0.0, me.vel.dot(dir));
    double q = (ball.pos - me.pos).dot(dir), w = s;
    rcss::InertiaStep(p, v, params.player_decay);  // the kick cycle: no dash
    rcss::InertiaStep(q, w, params.ball_decay);
    for (int k = 0; k < 2; ++k) {
      v = std::min(v + accel, params.player_speed_max);
      rcss::InertiaStep(p, v, params.player_decay);
      rcss::InertiaStep(q, w, params.ball_decay);
    }
    const double err = std::fabs(q - p - 0.7);
    if (err < best_err) {
      best_err = err;
      best_s = s;
    }
  }
  return KickToward(params, me, ball, ball.pos + dir * 10.0, best_s);
}

BodyCommand CatchIfPossible(const Params& params, const Belief& b) {
  const PlayerBelief& me = b.me();
  if (!me.goalie || b.catch_ban() > 0 || b.play_mode() != PlayMode::kPlayOn || b.holding_ball()) {
    return {};
  }
  // only inside the own penalty area (a catch outside is a catch fault)
  const double s = rcss::OwnGoal(me.side).x > 0.0 ? 1.0 : -1.0;
  const Vec2 ball = b.ball().pos;
  if (s * ball.x < Params::kPitchLength * 0.5 - Params::kPenaltyAreaLength ||
      std::fabs(ball.y) > Params::kPenaltyAreaWidth * 0.5) {
    return {};
  }
  const Vec2 rel = ball - me.pos;
  // beyond the rectangle's far corner no catch direction can reach it (no trigonometry)
  const double far2 = params.catchable_area_l * params.catchable_area_l +
                      0.25 * params.catchable_area_w * params.catchable_area_w;
  if (rel.r2() > far2) return {};
  const double dir = std::clamp(NormalizeDeg(rel.th_deg() - me.body), params.min_catch_angle,
                                params.max_catch_angle);
  const Vec2 local = rel.rotated(-Deg2Rad(me.body + dir));
  if (local.x < 0.0 || local.x > params.catchable_area_l ||
      std::fabs(local.y) > params.catchable_area_w * 0.5) {
    return {};
  }
  return BodyCommand::Catch(dir);
}

}  // namespace imbbop::agent
