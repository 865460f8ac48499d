// Ideal models of the ball and of kicking it, in simulator cycles, from Params.
#pragma once

#include <array>
#include <optional>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"

namespace imbbop::model {

// Distance (m) a ball moving at speed v (m/cycle, just after the kick) covers in n cycles with
// ball_decay: v (1 - decay^n) / (1 - decay).
double BallDistance(const Params& params, double v, int n);

// Cycles for a ball moving at v (m/cycle) to cover dist (m); nullopt if it stops short
// (dist >= v / (1 - decay)). dist <= 0 gives 0.
std::optional<int> BallCycles(const Params& params, double v, double dist);

// BallDistance and BallCycles with the decay's powers tabulated once (no pow or log within the
// table's cycles): what a model asking for ball travel many times per cycle should use.
class BallTravel {
 public:
  static constexpr int kTable = 256;  // cycles of the table
  // Tabulates (1 - decay^k) / (1 - decay) for k = 0..kTable.
  explicit BallTravel(double ball_decay);
  // As BallDistance (m covered in k cycles by a ball leaving at v m/cycle).
  double Distance(double v, int k) const;
  // As BallCycles (cycles to cover dist m at v m/cycle; nullopt if it stops short).
  std::optional<int> Cycles(double v, double dist) const;

 private:
  double decay_;
  std::array<double, kTable + 1> unit_;  // (1 - decay^k) / (1 - decay)
};

// Largest acceleration (m/cycle^2) one kick can give a ball at ball_pos by a player at
// player_pos facing body (deg), with maxpower, after ball_accel_max; 0 if not kickable.
double MaxKickAccel(const Params& params, Vec2 player_pos, double body, Vec2 ball_pos);

// The fastest speed (m/cycle, after ball_speed_max) the ball can leave with along direction
// dir (unit vector) after one kick, given its velocity ball_vel (m/cycle); 0 if the kick
// cannot send it that way (not kickable, or the needed sideways correction is too large).
double OneKickSpeed(const Params& params, Vec2 player_pos, double body, Vec2 ball_pos,
                    Vec2 ball_vel, Vec2 dir);

// The fastest shot the world model allows: the speed (m/cycle) and the kicks (cycles) it takes.
struct KickPlan {
  double speed = 0.0;  // m/cycle as the ball leaves
  int kicks = 1;       // kick commands, one per cycle
};

// The ideal kicker's fastest shot from a ball at rest: one kick from the best spot (dir_diff 0,
// dist 0), or, when one kick cannot reach ball_speed_max (era1999), the best of two kicks with
// the ball kept kickable in between (found by a search over first kicks; constant per Params).
KickPlan IdealShot(const Params& params);

}  // namespace imbbop::model
