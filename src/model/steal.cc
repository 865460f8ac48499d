#include "imbbop/model/steal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "imbbop/model/player.h"

namespace imbbop::model {

StealExplain CyclesToSteal(const Params& params, Vec2 ball, Vec2 holder,
                           const AgentEstimate& opponent, const StealOptions& o) {
  for (const Vec2 p : {ball, holder, opponent.pos}) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("cycles-to-steal: positions must be finite");
    }
  }
  StealExplain e;
  const double vmax = params.player_speed_max;
  e.opponent = opponent.BestCaseToward(ball, vmax);
  const Vec2 to_opp = e.opponent - ball;
  const double d = to_opp.r();
  const double area = params.kickable_area();
  // the opponent only has to get the ball within its own kickable area
  e.steal_point = d > area ? ball + to_opp * (area / d) : e.opponent;
  e.distance = std::max(0.0, d - area);
  // is the holder in the way (within 2 player_size of the opponent's straight path to the
  // ball, which the holder shields)?
  const Vec2 seg = ball - e.opponent;
  const double seg_len2 = seg.r2();
  if (seg_len2 > 0.0) {
    const double s = (holder - e.opponent).dot(seg) / seg_len2;
    if (s > 0.0 && s < 1.0) {
      const Vec2 closest = e.opponent + seg * s;
      e.holder_in_way = holder.dist(closest) < 2.0 * params.player_size;
    }
  }
  MoverLimits m = PlayerMover(params, params.effort_init, 0.0);
  m.speed_max = vmax;
  e.run_cycles = MinSteps(o.bound, m, e.distance);
  e.cycles_to_steal = e.run_cycles + (e.holder_in_way ? o.detour_cycles : 0);
  e.kick_away_cycles = o.kick_away_cycles;
  e.can_dribble = e.margin() < o.dribble_threshold;
  return e;
}

}  // namespace imbbop::model
