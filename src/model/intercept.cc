#include "imbbop/model/intercept.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "imbbop/model/player.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::model {

double IdealPlayer::CyclesTo(const AgentEstimate& a, double body, Vec2 p, double reach,
                             Vec2* from) const {
  const Vec2 g = a.BestCaseToward(p, uncertainty_speed);
  if (from != nullptr) *from = g;
  const double dist = g.dist(p) - reach;
  if (dist <= 0.0) return 0.0;
  const double turn = bound == Bound::kDynamics ? NormalizeDeg((p - g).th_deg() - body) : 0.0;
  return MinSteps(bound, limits, dist, turn);
}

IdealPlayer IdealPlayerOf(const Params& params, Bound bound) {
  IdealPlayer ideal;
  ideal.bound = bound;
  ideal.limits = PlayerMover(params, params.effort_init);
  ideal.uncertainty_speed = params.player_speed_max;
  return ideal;
}

double CatchReach(const Params& params) {
  return std::hypot(params.catchable_area_l, 0.5 * params.catchable_area_w);
}

InterceptModel::InterceptModel(const Params& params, const InterceptOptions& options)
    : ideal_(IdealPlayerOf(params, options.bound)),
      ball_decay_(params.ball_decay),
      kick_reach_(options.kick_reach >= 0.0 ? options.kick_reach : params.kickable_area()),
      catch_reach_(options.catch_reach >= 0.0 ? options.catch_reach
                                              : std::max(CatchReach(params), kick_reach_)),
      horizon_(std::max(0, options.horizon)) {}

InterceptExplain InterceptModel::Explain(const InterceptPlayer& player, const BallState& ball,
                                         int limit) const {
  const AgentEstimate& a = player.estimate;
  if (!std::isfinite(a.pos.x) || !std::isfinite(a.pos.y) || !std::isfinite(ball.pos.x) ||
      !std::isfinite(ball.pos.y) || !std::isfinite(ball.vel.x) || !std::isfinite(ball.vel.y)) {
    throw std::invalid_argument("intercept: positions and velocity must be finite");
  }
  if (a.unseen_cycles < 0) throw std::invalid_argument("intercept: unseen_cycles must be >= 0");
  const int last = limit < 0 ? horizon_ : std::min(limit, horizon_);
  InterceptExplain e;
  e.reach = ReachOf(player);
  const double unc = a.Uncertainty(ideal_.uncertainty_speed);
  Vec2 p = ball.pos;
  Vec2 v = ball.vel;
  for (int k = 0; k <= last; ++k, rcss::InertiaStep(p, v, ball_decay_)) {
    // no mover covers more than speed_max a cycle: skip the exact bound when even that fails
    const double budget = e.reach + unc + k * ideal_.limits.speed_max;
    if (a.pos.dist2(p) > budget * budget) continue;
    Vec2 from;
    const double c = ideal_.CyclesTo(a, player.body, p, e.reach, &from);
    if (c <= k) {
      e.cycles = k;
      e.point = p;
      e.ball_vel = v;
      e.player = from;
      e.distance = std::max(0.0, from.dist(p) - e.reach);
      e.player_cycles = c;
      return e;
    }
  }
  // never within the horizon: the ball's position at the horizon stands for the point
  e.point = p;
  e.ball_vel = v;
  e.player = a.BestCaseToward(p, ideal_.uncertainty_speed);
  e.distance = std::max(0.0, e.player.dist(p) - e.reach);
  e.player_cycles = ideal_.CyclesTo(a, player.body, p, e.reach, nullptr);
  return e;
}

double InterceptModel::Cycles(const InterceptPlayer& player, const BallState& ball) const {
  return Explain(player, ball).cycles;
}

std::size_t InterceptModel::Rank(std::span<const InterceptPlayer> players, const BallState& ball,
                                 std::span<InterceptRank> out) const {
  if (out.size() < players.size()) throw std::invalid_argument("intercept: rank output too small");
  for (std::size_t i = 0; i < players.size(); ++i) {
    out[i] = {static_cast<int>(i), Cycles(players[i], ball)};
  }
  const auto n = static_cast<std::ptrdiff_t>(players.size());
  std::stable_sort(
      out.begin(), out.begin() + n,
      [](const InterceptRank& x, const InterceptRank& y) { return x.cycles < y.cycles; });
  return players.size();
}

InterceptRace InterceptModel::Race(std::span<const InterceptPlayer> teammates,
                                   std::span<const InterceptPlayer> opponents,
                                   const BallState& ball) const {
  InterceptRace race;
  // each side's fastest; a later player need only be looked at up to the best time so far
  auto fastest = [&](std::span<const InterceptPlayer> side, InterceptRank& best) {
    for (std::size_t i = 0; i < side.size(); ++i) {
      const int limit = best.cycles == kNever ? horizon_ : static_cast<int>(best.cycles) - 1;
      if (limit < 0) break;
      const double c = Explain(side[i], ball, limit).cycles;
      if (c < best.cycles) best = {static_cast<int>(i), c};
    }
  };
  fastest(teammates, race.teammate);
  fastest(opponents, race.opponent);
  return race;
}

InterceptExplain IdealIntercept(const Params& params, const InterceptPlayer& player,
                                const BallState& ball, const InterceptOptions& options) {
  return InterceptModel(params, options).Explain(player, ball);
}

}  // namespace imbbop::model
