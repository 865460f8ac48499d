// cycles-to-steal: whether an opponent could take the ball from its holder before the holder
// could kick it away (the paper's "Cycles to Steal"). Times in simulator cycles.
#pragma once

#include "imbbop/geom/vec2.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/params.h"

namespace imbbop::model {

// How cycles-to-steal is computed (defaults: CMUnited-99's).
struct StealOptions {
  Bound bound = Bound::kSpeed;
  double kick_away_cycles = 3.0;   // T: cycles to position the ball and kick it away
  int detour_cycles = 3;           // extra cycles (2 turns, 1 dash) to get around the holder
  double dribble_threshold = 1.0;  // dribble only while T - t < this
};

// Every intermediate value of one cycles-to-steal estimate.
struct StealExplain {
  Vec2 opponent;                  // m, the best-case opponent position used
  Vec2 steal_point;               // m, the ball pulled toward the opponent by its kickable area
  double distance = 0.0;          // m, opponent to steal point
  bool holder_in_way = false;     // the holder stands within 2 player_size of the opponent's path
  double run_cycles = 0.0;        // cycles to run to the steal point
  double cycles_to_steal = 0.0;   // t: run_cycles plus the detour if the holder is in the way
  double kick_away_cycles = 0.0;  // T
  double margin() const { return Prediction{kick_away_cycles, cycles_to_steal}.margin(); }
  bool can_dribble = false;  // T - t < dribble_threshold
};

// cycles-to-steal for the opponent (possibly unseen for a while) against the holder at
// holder_pos with the ball at ball_pos. Precondition: finite positions (std::invalid_argument).
StealExplain CyclesToSteal(const Params& params, Vec2 ball_pos, Vec2 holder_pos,
                           const AgentEstimate& opponent, const StealOptions& options = {});

}  // namespace imbbop::model
