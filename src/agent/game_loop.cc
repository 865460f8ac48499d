#include "imbbop/agent/game_loop.h"

namespace imbbop::agent {

Events PlayCycle(const Params& params, World& world, std::span<Seat> seats, Commands& commands) {
  // perceive, then decide: every seat sees the same world, before anyone's command acts
  for (Seat& s : seats) UpdateExactBelief(world, s.slot, s.belief);
  for (Seat& s : seats) commands[s.slot] = s.agent->Act(params, s.belief);
  return Step(params, world, commands);
}

}  // namespace imbbop::agent
