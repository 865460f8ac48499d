#include "goalie.h"

#include <algorithm>
#include <cmath>

#include "imbbop/agent/skills.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::agent::detail {

using rcss::OwnGoal;

Vec2 Goalie::GuardPoint(const Belief& b) {
  const Vec2 g = OwnGoal(b.side());
  const Vec2 to_ball = b.ball().pos - g;
  const double r = std::clamp(0.15 * to_ball.r(), 1.5, 5.0);
  return g + to_ball.with_length(r);
}

bool Goalie::ShotAtGoal(const Params& params, const Belief& b) {
  const BallBelief& ball = b.ball();
  const double speed = ball.vel.r();
  if (speed < 1.2) return false;
  const Vec2 g = OwnGoal(b.side());
  // heading at the goal line, and reaching it between the posts widened by 3 m
  if (ball.vel.x * (g.x > 0 ? 1.0 : -1.0) <= 0.0) return false;
  const double t = (g.x - ball.pos.x) / ball.vel.x;
  const double y = ball.pos.y + ball.vel.y * t;
  if (std::fabs(y) > params.goal_width * 0.5 + 3.0) return false;
  // no opponent has the ball on its foot
  const double area = params.kickable_area();
  for (std::span<const PlayerBelief> list :
       {std::span<const PlayerBelief>(b.identified()), b.unidentified()}) {
    for (const PlayerBelief& p : list) {
      if (p.known && p.side != b.side() && p.pos.dist2(ball.pos) <= area * area) return false;
    }
  }
  return true;
}

PlayerCommands Goalie::Decide(const Belief& b) {
  PlayerCommands out;
  if (b.play_mode() != PlayMode::kPlayOn || b.holding_ball()) return out;
  const Params& params = this->params();
  out.body = CatchIfPossible(params, b);
  if (out.body.kind != BodyCommand::Kind::kNone) return out;
  if (!shot_seen_ && ShotAtGoal(params, b)) shot_seen_ = true;
  if (shot_seen_ || GoForBall(b)) gone_ = true;
  if (gone_) {
    out.body = Intercept(params, b, params.catchable_area_l * 0.8);
    return out;
  }
  out.body = GuardCommand(params, b);
  return out;
}

BodyCommand Goalie::GuardCommand(const Params& params, const Belief& b) {
  const Vec2 guard = GuardPoint(b);
  const PlayerBelief& me = b.me();
  if (me.pos.dist(guard) < 0.5) {
    // in place: face the ball
    const double diff = NormalizeDeg((b.ball().pos - me.pos).th_deg() - me.body);
    return std::fabs(diff) > 10.0 ? BodyCommand::Turn(diff) : BodyCommand::Turn(0.0);
  }
  return GoTo(params, me, guard, me.pos.dist(guard) > 2.0 ? 100.0 : 50.0, 15.0, 0.5);
}

}  // namespace imbbop::agent::detail
