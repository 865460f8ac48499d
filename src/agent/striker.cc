#include "striker.h"

#include <cmath>

#include "imbbop/agent/skills.h"

namespace imbbop::agent::detail {

namespace {

model::ShotOptions Options(const model::KickPlan& ideal, Side attacking) {
  model::ShotOptions o;
  o.attacking = attacking;
  o.teammate_shot = ideal;
  return o;
}

}  // namespace

Striker::Striker(const Params& params)
    : ideal_(model::IdealShot(params)),
      left_(params, Options(ideal_, Side::kLeft)),
      right_(params, Options(ideal_, Side::kRight)) {}

void Striker::Reset() {
  shooting_ = false;
  across_y_ = 0.0;
  shot_.reset();
}

PlayerCommands Striker::Act(const Params& params, const Belief& b) {
  PlayerCommands out;
  if (b.play_mode != PlayMode::kPlayOn) return out;
  const PlayerBelief& me = b.me();
  const double area = params.kickable_area();
  const bool kickable = b.ball.pos.dist2(me.pos) <= area * area;
  const double sign = me.side == Side::kLeft ? 1.0 : -1.0;
  const Vec2 goal{sign * Params::kPitchLength * 0.5, 0.0};

  // finishing a shot that needed a set-up kick
  if (shooting_) {
    if (kickable) {
      bool final_kick = true;
      out.body = ShootAt(params, b, target_, &final_kick, /*allow_setup=*/false);
      shooting_ = false;
      return out;
    }
    shooting_ = false;
  }
  if (!kickable) {
    out.body = Intercept(params, b, area * 0.6);
    return out;
  }

  ShotContext c;
  c.goal_distance = b.ball.pos.dist(goal);
  c.shot_margin = model::kNever;
  c.cycles_to_steal = model::kNever;
  const model::ShotModel& shots = me.side == Side::kLeft ? left_ : right_;
  c.shot_target = shots.targets()[b.ball.pos.y > 0.0 ? 0 : 1];
  const int g = b.OpponentGoalie();
  if (g >= 0) {
    model::ShotInput in;
    in.ball = b.ball.pos;
    in.speed = ideal_.speed;
    in.kick_cycles = ideal_.kicks;
    in.goalie = b.players[g].estimate();
    in.goalie_body = b.players[g].body;
    const model::ShotEval e = shots.Evaluate(in);
    c.shot_margin = e.shot_margin();
    c.shot_target = e.best().target;
    c.cycles_to_steal =
        model::CyclesToSteal(params, b.ball.pos, me.pos, b.players[g].estimate()).cycles_to_steal;
  }
  // dribble toward a point slightly across the front of the goal, on the side away from where
  // the breakaway started (chosen once, so the target does not flip as the ball crosses y = 0);
  // at it, shoot regardless
  if (across_y_ == 0.0) across_y_ = b.ball.pos.y > 0.0 ? -4.0 : 4.0;
  const Vec2 across{goal.x - sign * 6.0, across_y_};
  const bool at_end = b.ball.pos.dist(across) < 2.0 || sign * b.ball.pos.x > goal.x * sign - 3.0;
  if (ShouldShoot(c) || at_end) {
    if (!shot_) shot_ = ShotRecord{b.time, c.goal_distance, c.shot_margin, c.cycles_to_steal};
    target_ = c.shot_target;
    bool final_kick = true;
    out.body = ShootAt(params, b, target_, &final_kick);
    shooting_ = !final_kick;
    return out;
  }
  out.body = Dribble(params, b, across, 1.2);
  return out;
}

std::string FormatSpec(const StrategySpec& spec) {
  return spec.ToString();
}

}  // namespace imbbop::agent::detail
