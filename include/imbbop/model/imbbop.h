// IMBBOP in general (no soccer here): an ideal capability bound gives the minimum time t in
// which another agent could achieve or prevent a goal G; T is the time by which G must happen;
// decisions threshold T - t (Stone, Riley & Veloso 2000, section "IMBBOP").
#pragma once

#include <limits>

namespace imbbop::model {

// "Never": a time that no finite bound reaches (e.g. a ball that stops short).
inline constexpr double kNever = std::numeric_limits<double>::infinity();

// One IMBBOP prediction for an action A.
struct Prediction {
  double T = 0.0;  // time by which G must be achieved (steps; kNever if never)
  double t = 0.0;  // minimum time in which the other agent could achieve or prevent G (steps)
  // T - t: the paper's margin (kNever - finite = kNever; both kNever gives 0).
  double margin() const { return T == t ? 0.0 : T - t; }
};

// A decision threshold on T - t.
struct Threshold {
  enum class Rule { kBelow, kAbove };
  double value = 0.0;        // steps
  Rule rule = Rule::kBelow;  // kBelow: holds when T - t < value; kAbove: when T - t > value
  // Whether the prediction passes the threshold.
  bool Holds(const Prediction& p) const {
    return rule == Rule::kBelow ? p.margin() < value : p.margin() > value;
  }
};

// Which ideal capability bound a minimum time is computed under.
enum class Bound {
  kSpeed,     // the paper's: distance / maximum speed (reacts at once, at full speed at once)
  kDynamics,  // the simulator's own: turn first if needed, then accelerate under decay and cap
};

// An agent's kinematic limits, in the form of a first-order mover that each step adds at most
// accel_max to its velocity, is capped at speed_max, moves, then keeps decay of its velocity,
// and turns at most turn_max / (1 + inertia * speed) per step while not accelerating.
struct MoverLimits {
  double speed_max = 1.0;       // distance per step
  double accel_max = 1.0;       // distance per step^2
  double decay = 0.0;           // share of velocity kept after each step, in [0, 1)
  double turn_max = 180.0;      // deg per step at rest
  double inertia = 0.0;         // turn slows with speed: turn_max / (1 + inertia * speed)
  double turn_tolerance = 0.0;  // deg: facing within this of the target needs no turn
};

// Minimum time (steps, not rounded) to cover dist at speed_max: the paper's bound. dist <= 0
// gives 0. Precondition: speed_max > 0 (else kNever).
double MinTimeBySpeed(double dist, double speed_max);

// Minimum whole steps to cover dist under the bound: for kSpeed ceil(dist / speed_max); for
// kDynamics the steps to turn by turn_deg (deg, any sign) and then dash from speed v0 (toward
// the target, distance per step, >= 0) until dist is covered. kDynamics >= kSpeed always.
// Returns kNever if the mover cannot cover dist within max_steps.
double MinSteps(Bound bound, const MoverLimits& limits, double dist, double turn_deg = 0.0,
                double v0 = 0.0, int max_steps = 1000);

}  // namespace imbbop::model
