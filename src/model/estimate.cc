#include "imbbop/model/estimate.h"

namespace imbbop::model {

Vec2 AgentEstimate::BestCaseToward(Vec2 target, double speed_max) const {
  const double r = Uncertainty(speed_max);
  if (r <= 0.0) return pos;
  const Vec2 d = target - pos;
  const double len = d.r();
  if (len <= r) return target;
  return pos + d * (r / len);
}

}  // namespace imbbop::model
