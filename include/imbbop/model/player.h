// The simulator's player as the ideal models' mover (MoverLimits from rcss::PlayerLimits).
#pragma once

#include "imbbop/model/imbbop.h"
#include "imbbop/sim/formulas.h"
#include "imbbop/sim/params.h"

namespace imbbop::model {

// deg: a player facing within this of its target needs no turn (the interception model's, the
// goalie's in ShotModel and the agents' in PredictInterception)
inline constexpr double kTurnTolerance = 10.0;

// The mover with a player's limits (rcss::PlayerLimitsOf with effort, 1) and turn_tolerance
// (deg).
inline MoverLimits PlayerMover(const Params& params, double effort,
                               double turn_tolerance = kTurnTolerance) {
  const rcss::PlayerLimits l = rcss::PlayerLimitsOf(params, effort);
  MoverLimits m;
  m.speed_max = l.speed_max;
  m.accel_max = l.accel_max;
  m.decay = l.decay;
  m.turn_max = l.turn_max;
  m.inertia = l.inertia;
  m.turn_tolerance = turn_tolerance;
  return m;
}

}  // namespace imbbop::model
