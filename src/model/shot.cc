#include "imbbop/model/shot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "imbbop/model/ball.h"
#include "imbbop/model/player.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::model {
namespace {

// distance (m) from p to the segment from a to b
double PathDistance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double len = ab.r();
  const Vec2 u = len > 0.0 ? ab / len : Vec2{1.0, 0.0};
  return p.dist(a + u * std::clamp((p - a).dot(u), 0.0, len));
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
  const double x = rcss::AttackedGoal(o.attacking).x;
  const double y = std::max(0.0, params.goal_width * 0.5 - o.target_inset);
  return {Vec2{x, -y}, Vec2{x, y}};
}

ShotModel::ShotModel(const Params& params, const ShotOptions& options)
    : goal_line_(Params::kPitchLength * 0.5 + params.ball_size),
      options_(options),
      reach_(options.goalie_reach >= 0.0
                 ? options.goalie_reach
                 : std::sqrt(params.catchable_area_l * params.catchable_area_l +
                             0.25 * params.catchable_area_w * params.catchable_area_w)),
      player_speed_max_(params.player_speed_max),
      targets_(ShotTargets(params, options)),
      travel_(params.ball_decay) {
  goalie_ = PlayerMover(params, params.effort_init);
  if (options_.teammate_shot.speed <= 0.0) options_.teammate_shot = IdealShot(params);
}

double ShotModel::GoalieCycles(const ShotInput& in, Vec2 g, Vec2 p) const {
  const double dist = g.dist(p) - reach_;
  if (dist <= 0.0) return 0.0;
  const double turn =
      options_.bound == Bound::kDynamics ? NormalizeDeg((p - g).th_deg() - in.goalie_body) : 0.0;
  return MinSteps(options_.bound, goalie_, dist, turn);
}

ShotExplain ShotModel::ExplainAt(const ShotInput& in, Vec2 target) const {
  ShotExplain e;
  e.target = target;
  const Vec2 path = target - in.ball;
  const double len = path.r();
  const Vec2 u = len > 0.0 ? path / len : Vec2{1.0, 0.0};
  const double delay = in.kick_cycles - 1;
  // where along the path the ball is past the goal line (a goal, no longer stoppable); a
  // target short of the line (or a path along it) ends at the target
  double len_goal = len;
  if (std::fabs(u.x) > 1e-9 && std::fabs(target.x) >= goal_line_ - 1.0) {
    len_goal = std::max(len, (std::copysign(goal_line_, target.x) - in.ball.x) / u.x);
  }
  // distance from the goalie (as seen) to the segment ball -> target
  const double s_seen = std::clamp((in.goalie.pos - in.ball).dot(u), 0.0, len);
  e.path_distance = PathDistance(in.ball, target, in.goalie.pos);
  // the goal is scored in the step in which the ball passes len_goal
  const auto goal_cycle = travel_.Cycles(in.speed, std::nextafter(len_goal, 1e300));
  e.reaches_target = goal_cycle.has_value();
  // the last cycle at which the ball can still be stopped
  const int last = goal_cycle ? std::max(0, *goal_cycle - 1) : BallTravel::kTable;

  if (options_.rule == BlockingRule::kClosestPoint) {
    const auto n = travel_.Cycles(in.speed, s_seen);
    if (n && goal_cycle && *n > last) {
      // the nearest point is past the line by the time the ball is there: the last point
      // still in play stands in for it
      e.blocking_point = in.ball + u * std::min(travel_.Distance(in.speed, last), len_goal);
      e.ball_to_goalie_cycles = delay + last;
    } else {
      e.blocking_point = in.ball + u * s_seen;
      e.ball_to_goalie_cycles = n ? delay + *n : kNever;
    }
    e.goalie = in.goalie.BestCaseToward(e.blocking_point, player_speed_max_);
    e.goalie_to_ball_cycles = GoalieCycles(in, e.goalie, e.blocking_point);
    return e;
  }

  // kFirstReachable: walk the ball along its path, cycle by cycle, until the last stoppable one
  const double unc = in.goalie.Uncertainty(player_speed_max_);
  for (int k = 0; k <= last; ++k) {
    const double s = std::min(travel_.Distance(in.speed, k), len_goal);
    const Vec2 p = in.ball + u * s;
    // cheap rejection before the exact bound: farther than k cycles at full speed can cover
    const double budget = reach_ + unc + (delay + k) * player_speed_max_;
    if (k < last && in.goalie.pos.dist2(p) > budget * budget) continue;
    const Vec2 g = in.goalie.BestCaseToward(p, player_speed_max_);
    const double gc = GoalieCycles(in, g, p);
    if (gc <= delay + k) {
      e.blocking_point = p;
      e.goalie = g;
      e.ball_to_goalie_cycles = delay + k;
      e.goalie_to_ball_cycles = gc;
      return e;
    }
    if (k == last) {
      // no point of the path in play can be reached in time: the goalie is late even there
      e.blocking_point = p;
      e.goalie = g;
      e.ball_to_goalie_cycles = goal_cycle ? delay + k : kNever;
      e.goalie_to_ball_cycles = gc;
    }
  }
  return e;
}

ShotEval ShotModel::Evaluate(const ShotInput& in) const {
  Check(in);
  ShotEval ev;
  for (int i = 0; i < 2; ++i) ev.candidates[i] = ExplainAt(in, targets_[i]);
  ev.chosen = ev.candidates[1].path_distance > ev.candidates[0].path_distance ? 1 : 0;
  return ev;
}

int ShotModel::ChooseTarget(Vec2 ball, Vec2 goalie) const {
  return PathDistance(ball, targets_[1], goalie) > PathDistance(ball, targets_[0], goalie) ? 1 : 0;
}

BetterShotExplain ShotModel::BetterFrom(const ShotEval& holder, Vec2 teammate_pos,
                                        const ShotInput& holder_in, double threshold) const {
  BetterShotExplain b;
  b.holder = holder;
  ShotInput mate = holder_in;
  mate.ball = teammate_pos;
  mate.speed = options_.teammate_shot.speed;
  mate.kick_cycles = options_.teammate_shot.kicks;
  b.teammate = Evaluate(mate);
  // from the teammate's perspective T is goalie-to-ball and t ball-to-goalie
  b.holder_advantage = -b.holder.shot_margin();
  b.teammate_advantage = -b.teammate.shot_margin();
  b.teammate_beats_goalie = b.teammate.best().reaches_target && b.teammate_advantage > 0.0;
  b.exceeds_threshold = b.teammate_advantage - b.holder_advantage > threshold;
  return b;
}

BetterShotExplain ShotModel::Better(const ShotInput& holder, Vec2 teammate_pos,
                                    double threshold) const {
  return BetterFrom(Evaluate(holder), teammate_pos, holder, threshold);
}

int ShotModel::BestPass(const ShotInput& holder, std::span<const Vec2> teammates,
                        double threshold) const {
  const ShotEval own = Evaluate(holder);
  int best = -1;
  double best_adv = -kNever;
  for (std::size_t i = 0; i < teammates.size(); ++i) {
    const BetterShotExplain b = BetterFrom(own, teammates[i], holder, threshold);
    if (b.better_shot() && b.teammate_advantage > best_adv) {
      best_adv = b.teammate_advantage;
      best = static_cast<int>(i);
    }
  }
  return best;
}

ShotExplain ExplainShotAt(const Params& params, const ShotInput& input, Vec2 target,
                          const ShotOptions& options) {
  ShotOptions o = options;
  if (o.teammate_shot.speed <= 0.0) o.teammate_shot = {1.0, 1};  // not used here
  return ShotModel(params, o).ExplainAt(input, target);
}

ShotEval EvaluateShot(const Params& params, const ShotInput& input, const ShotOptions& options) {
  ShotOptions o = options;
  if (o.teammate_shot.speed <= 0.0) o.teammate_shot = {1.0, 1};  // not used here
  return ShotModel(params, o).Evaluate(input);
}

BetterShotExplain BetterShot(const Params& params, const ShotInput& holder, Vec2 teammate_pos,
                             const ShotOptions& options, double threshold) {
  return ShotModel(params, options).Better(holder, teammate_pos, threshold);
}

int BestPassTarget(const Params& params, const ShotInput& holder, std::span<const Vec2> teammates,
                   const ShotOptions& options, double threshold) {
  return ShotModel(params, options).BestPass(holder, teammates, threshold);
}

}  // namespace imbbop::model
