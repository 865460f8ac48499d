#include "imbbop/model/shot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "imbbop/model/ball.h"

namespace imbbop::model {
namespace {

double Reach(const Params& params, const ShotOptions& o) {
  if (o.goalie_reach >= 0.0) return o.goalie_reach;
  return std::hypot(params.catchable_area_l, params.catchable_area_w * 0.5);
}

MoverLimits GoalieLimits(const Params& params) {
  MoverLimits m;
  m.speed_max = params.player_speed_max;
  m.accel_max = params.dash_power_rate * params.max_dash_power * params.effort_init;
  m.decay = params.player_decay;
  m.turn_max = params.maxmoment;
  m.inertia = params.inertia_moment;
  m.turn_tolerance = 10.0;
  return m;
}

// cycles for the goalie at g (facing body) to get within reach of p
double GoalieCycles(const Params& params, const ShotOptions& o, const ShotInput& in, Vec2 g, Vec2 p,
                    double reach) {
  const double dist = g.dist(p) - reach;
  if (dist <= 0.0) return 0.0;
  const double turn =
      o.bound == Bound::kDynamics ? NormalizeDeg((p - g).th_deg() - in.goalie_body) : 0.0;
  return MinSteps(o.bound, GoalieLimits(params), dist, turn);
}

void Check(const ShotInput& in) {
  if (!std::isfinite(in.ball.x) || !std::isfinite(in.ball.y) || !std::isfinite(in.goalie.pos.x) ||
      !std::isfinite(in.goalie.pos.y)) {
    throw std::invalid_argument("shot: positions must be finite");
  }
  if (!(in.speed > 0.0) || !std::isfinite(in.speed)) {
    throw std::invalid_argument("shot: speed must be > 0 m/cycle");
  }
  if (in.kick_cycles < 1) throw std::invalid_argument("shot: kick_cycles must be >= 1");
  if (in.goalie.unseen_cycles < 0) throw std::invalid_argument("shot: unseen_cycles must be >= 0");
}

}  // namespace

std::array<Vec2, 2> ShotTargets(const Params& params, const ShotOptions& o) {
  const double x = Params::kPitchLength * 0.5 * (o.attacking == Side::kRight ? -1.0 : 1.0);
  const double y = std::max(0.0, params.goal_width * 0.5 - o.target_inset);
  return {Vec2{x, -y}, Vec2{x, y}};
}

ShotExplain ExplainShotAt(const Params& params, const ShotInput& in, Vec2 target,
                          const ShotOptions& o) {
  ShotExplain e;
  e.target = target;
  const double reach = Reach(params, o);
  const double vmax = params.player_speed_max;
  const Vec2 path = target - in.ball;
  const double len = path.r();
  const Vec2 u = len > 0.0 ? path / len : Vec2{1.0, 0.0};
  const double delay = in.kick_cycles - 1;
  // distance from the goalie (as seen) to the segment ball -> target
  const double s_seen = std::clamp((in.goalie.pos - in.ball).dot(u), 0.0, len);
  e.path_distance = in.goalie.pos.dist(in.ball + u * s_seen);
  const auto to_target = BallCycles(params, in.speed, len);
  e.reaches_target = to_target.has_value();

  if (o.rule == BlockingRule::kClosestPoint) {
    e.blocking_point = in.ball + u * s_seen;
    e.goalie = in.goalie.BestCaseToward(e.blocking_point, vmax);
    const auto n = BallCycles(params, in.speed, s_seen);
    e.ball_to_goalie_cycles = n ? delay + *n : kNever;
    e.goalie_to_ball_cycles = GoalieCycles(params, o, in, e.goalie, e.blocking_point, reach);
    return e;
  }

  // kFirstReachable: walk the ball along its path, cycle by cycle
  const int last = to_target ? *to_target : 200;
  double s = 0.0;
  for (int k = 0; k <= last; ++k) {
    s = std::min(BallDistance(params, in.speed, k), len);
    const Vec2 p = in.ball + u * s;
    const Vec2 g = in.goalie.BestCaseToward(p, vmax);
    const double gc = GoalieCycles(params, o, in, g, p, reach);
    if (gc <= delay + k) {
      e.blocking_point = p;
      e.goalie = g;
      e.ball_to_goalie_cycles = delay + k;
      e.goalie_to_ball_cycles = gc;
      return e;
    }
    if (k == last) {
      // no point of the path can be reached in time: the goalie is late even at the end
      e.blocking_point = p;
      e.goalie = g;
      e.ball_to_goalie_cycles = to_target ? delay + k : kNever;
      e.goalie_to_ball_cycles = gc;
    }
  }
  return e;
}

ShotEval EvaluateShot(const Params& params, const ShotInput& in, const ShotOptions& o) {
  Check(in);
  ShotEval ev;
  const auto targets = ShotTargets(params, o);
  for (int i = 0; i < 2; ++i) ev.candidates[i] = ExplainShotAt(params, in, targets[i], o);
  ev.chosen = ev.candidates[1].path_distance > ev.candidates[0].path_distance ? 1 : 0;
  return ev;
}

BetterShotExplain BetterShot(const Params& params, const ShotInput& holder, Vec2 teammate_pos,
                             const ShotOptions& o, double threshold) {
  BetterShotExplain b;
  b.holder = EvaluateShot(params, holder, o);
  ShotInput mate = holder;
  mate.ball = teammate_pos;
  const KickPlan plan = o.teammate_shot.speed > 0.0 ? o.teammate_shot : IdealShot(params);
  mate.speed = plan.speed;
  mate.kick_cycles = plan.kicks;
  b.teammate = EvaluateShot(params, mate, o);
  // from the teammate's perspective T is goalie-to-ball and t ball-to-goalie
  b.holder_advantage = -b.holder.shot_margin();
  b.teammate_advantage = -b.teammate.shot_margin();
  b.teammate_beats_goalie = b.teammate.best().reaches_target && b.teammate_advantage > 0.0;
  b.exceeds_threshold = b.teammate_advantage - b.holder_advantage > threshold;
  return b;
}

int BestPassTarget(const Params& params, const ShotInput& holder, std::span<const Vec2> teammates,
                   const ShotOptions& o, double threshold) {
  int best = -1;
  double best_adv = -kNever;
  for (std::size_t i = 0; i < teammates.size(); ++i) {
    const BetterShotExplain b = BetterShot(params, holder, teammates[i], o, threshold);
    if (b.better_shot() && b.teammate_advantage > best_adv) {
      best_adv = b.teammate_advantage;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace imbbop::model
