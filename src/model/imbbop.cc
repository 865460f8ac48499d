#include "imbbop/model/imbbop.h"

#include <algorithm>
#include <cmath>

#include "imbbop/sim/formulas.h"

namespace imbbop::model {

double MinTimeBySpeed(double dist, double speed_max) {
  if (dist <= 0.0) return 0.0;
  if (!(speed_max > 0.0)) return kNever;
  return dist / speed_max;
}

double MinSteps(Bound bound, const MoverLimits& m, double dist, double turn_deg, double v0,
                int max_steps) {
  if (dist <= 0.0) return 0.0;
  if (!(m.speed_max > 0.0) || !std::isfinite(dist)) return kNever;
  if (bound == Bound::kSpeed) {
    // ceil, robust to dist being an exact multiple up to rounding
    const double q = dist / m.speed_max;
    const double c = std::ceil(q - 1e-12);
    return c > max_steps ? kNever : std::max(c, 1.0);
  }
  // kDynamics: turn in place (the velocity decays meanwhile), then dash every step
  double covered = 0.0;
  double v = std::clamp(v0, 0.0, m.speed_max);
  double left = std::fabs(turn_deg);
  int steps = 0;
  while (left > m.turn_tolerance && steps < max_steps) {
    left -= rcss::EffectiveTurn(m.turn_max, v, m.inertia);
    rcss::InertiaStep(covered, v, m.decay);  // drifting toward the target while turning counts
    ++steps;
    if (covered >= dist) return steps;
  }
  while (steps < max_steps) {
    v = std::min(v + m.accel_max, m.speed_max);
    rcss::InertiaStep(covered, v, m.decay);
    ++steps;
    if (covered >= dist - 1e-12) return steps;
  }
  return kNever;
}

}  // namespace imbbop::model
