// Helpers shared by the interception and pass tests: a noise-free profile and the two simulated
// chasers (a scripted player with the simulator's own turn and dash commands, and the ideal
// player realised by trainer moves at player_speed_max).
#pragma once

#include <algorithm>
#include <cmath>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop::test {

// params with every noise rate (ball_rand, player_rand, kick_rand) 0.
inline Params NoNoise(Params p) {
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

// The scripted chaser's command toward target (m): turn when it is more than 10 deg off the
// body, else a full-power dash (in rcss19 aimed at it).
inline BodyCommand ChaseCommand(const Params& p, const Player& pl, Vec2 target) {
  const Vec2 to = target - pl.pos;
  const double off = NormalizeDeg(to.th_deg() - pl.body);
  if (std::fabs(off) > 10.0) {
    return BodyCommand::Turn(off * (1.0 + p.inertia_moment * pl.vel.r()));
  }
  return BodyCommand::Dash(p.max_dash_power, p.omni_dash ? off : 0.0);
}

// The ideal chaser's velocity (m/cycle): straight at target at up to player_speed_max, stopping
// reach (m) short of it.
inline Vec2 IdealChaseVelocity(const Params& p, Vec2 pos, Vec2 target, double reach) {
  const Vec2 to = target - pos;
  const double d = to.r();
  return d > reach ? to.with_length(std::min(p.player_speed_max, d - reach)) : Vec2{};
}

}  // namespace imbbop::test
