#include "imbbop/model/pass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace imbbop::model {
namespace {

bool Finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

}  // namespace

PassModel::PassModel(const Params& params, const PassOptions& options)
    : options_(options),
      ideal_(IdealPlayerOf(params, options.bound)),
      kick_reach_(options.kick_reach >= 0.0 ? options.kick_reach : params.kickable_area()),
      catch_reach_(options.catch_reach >= 0.0 ? options.catch_reach
                                              : std::max(CatchReach(params), kick_reach_)),
      travel_(params.ball_decay) {}

PassOpponentExplain PassModel::Opponent(const InterceptPlayer& opp, Vec2 ball, Vec2 u, double speed,
                                        double delay, double end_len, int last) const {
  const double reach = ReachOf(opp);
  PassOpponentExplain o;
  auto at = [&](double s, double ball_cycles) {
    o.blocking_point = ball + u * s;
    o.ball_cycles = ball_cycles;
    o.opponent_cycles =
        ideal_.CyclesTo(opp.estimate, opp.body, o.blocking_point, reach, &o.opponent);
    o.in_time = o.opponent_cycles <= o.ball_cycles;
  };
  if (options_.rule == BlockingRule::kClosestPoint) {
    const double s = std::clamp((opp.estimate.pos - ball).dot(u), 0.0, end_len);
    const auto k = travel_.Cycles(speed, s);
    at(s, delay + (k ? std::min(*k, last) : last));
    return o;
  }
  // kFirstReachable: the first cycle's point the opponent can reach in time; if there is none,
  // the point where it comes nearest to being in time (the least t - T)
  double best_lead = kNever;
  int best_k = last;
  const double unc = opp.estimate.Uncertainty(ideal_.uncertainty_speed);
  for (int k = 0; k <= last; ++k) {
    const double s = std::min(travel_.Distance(speed, k), end_len);
    const Vec2 p = ball + u * s;
    // no bound beats distance / speed_max: skip a point whose lead cannot be below the best
    const double budget = reach + unc + (best_lead + delay + k) * ideal_.limits.speed_max;
    if (best_lead != kNever && opp.estimate.pos.dist2(p) >= budget * budget) continue;
    const double t = ideal_.CyclesTo(opp.estimate, opp.body, p, reach, nullptr);
    const double lead = t - (delay + k);
    if (lead <= 0.0) {
      best_k = k;
      break;
    }
    if (lead < best_lead) {
      best_lead = lead;
      best_k = k;
    }
  }
  at(std::min(travel_.Distance(speed, best_k), end_len), delay + best_k);
  return o;
}

PassExplain PassModel::Explain(const PassInput& in) const {
  if (!Finite(in.ball) || !Finite(in.reception) || !Finite(in.receiver.estimate.pos)) {
    throw std::invalid_argument("pass: positions must be finite");
  }
  if (!(in.speed > 0.0) || !std::isfinite(in.speed)) {
    throw std::invalid_argument("pass: speed must be > 0 m/cycle");
  }
  if (in.kick_cycles < 1) throw std::invalid_argument("pass: kick_cycles must be >= 1");
  if (in.opponents.size() > kMaxPassOpponents) {
    throw std::invalid_argument("pass: at most 11 opponents");
  }
  for (const InterceptPlayer& o : in.opponents) {
    if (!Finite(o.estimate.pos)) throw std::invalid_argument("pass: positions must be finite");
    if (o.estimate.unseen_cycles < 0) throw std::invalid_argument("pass: unseen_cycles >= 0");
  }
  PassExplain e;
  e.reception = in.reception;
  e.threshold = options_.safe_threshold;
  const Vec2 path = in.reception - in.ball;
  const double len = path.r();
  const Vec2 u = len > 0.0 ? path / len : Vec2{1.0, 0.0};
  const double delay = in.kick_cycles - 1;
  // the path ends at the reception point, or where the ball stops (at the horizon) short of it
  const auto n = travel_.Cycles(in.speed, len);
  e.reaches_reception = n.has_value() && *n <= options_.horizon;
  const int last = e.reaches_reception ? *n : std::min(options_.horizon, BallTravel::kTable);
  const double end_len = e.reaches_reception ? len : travel_.Distance(in.speed, last);
  e.ball_cycles = e.reaches_reception ? delay + *n : kNever;
  e.receiver_cycles = ideal_.CyclesTo(in.receiver.estimate, in.receiver.body, in.reception,
                                      ReachOf(in.receiver), &e.receiver);
  e.count = in.opponents.size();
  for (std::size_t i = 0; i < e.count; ++i) {
    e.opponents[i] = Opponent(in.opponents[i], in.ball, u, in.speed, delay, end_len, last);
    const double lead = e.opponents[i].lead();
    if (e.worst < 0 || lead < e.pass_margin) {
      e.pass_margin = lead;
      e.worst = static_cast<int>(i);
    }
  }
  return e;
}

PassExplain PassMargin(const Params& params, const PassInput& input, const PassOptions& options) {
  return PassModel(params, options).Explain(input);
}

}  // namespace imbbop::model
