// What an agent knows of another agent's position, and the best case the paper prescribes for
// what it does not know.
#pragma once

#include "imbbop/geom/vec2.h"

namespace imbbop::model {

// Another agent's position as last seen.
struct AgentEstimate {
  Vec2 pos;               // m, where it was seen
  int unseen_cycles = 0;  // cycles since; 0 = exact

  // A known position.
  static AgentEstimate Exact(Vec2 p) { return {p, 0}; }
  // The radius (m) within which the agent may be now: unseen_cycles * speed_max (m/cycle).
  double Uncertainty(double speed_max) const { return unseen_cycles * speed_max; }
  // The point of that disc nearest to target: the best case for an agent heading there.
  Vec2 BestCaseToward(Vec2 target, double speed_max) const;
};

}  // namespace imbbop::model
