// The game loop every simulation of agents shares: each cycle every seat perceives (its world
// model brings its Belief up to date), decides (its Agent's commands), then the server steps —
// as rcssserver runs a cycle with its clients. Used by the breakaway protocol; matches and the
// UDP client to come.
#pragma once

#include <span>

#include "imbbop/agent/strategy.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {

// One agent in its player slot, with the world model its belief comes from (kept across
// cycles: updated in place).
struct Seat {
  // The agent (not owned, started) in slot.
  Seat(int player_slot, Agent* started_agent)
      : slot(player_slot), agent(started_agent), world_model(player_slot) {}
  int slot = -1;           // the player slot it plays in
  Agent* agent = nullptr;  // not owned; started (Agent::Start) before the first cycle
  WorldModel world_model;  // the only writer of the agent's Belief
};

// One cycle: every seat's world model is brought up to date from world (for now the exact full
// state), every seat's agent gives its commands, then Step applies them in the server's
// shuffled order and simulates the cycle. commands is scratch space (kept to allocate nothing).
// (Inline: it runs every cycle of every simulation.)
inline Events PlayCycle(const Params& params, World& world, std::span<Seat> seats,
                        Commands& commands) {
  // perceive, then decide: every seat sees the same world, before anyone's command acts
  for (Seat& s : seats) s.world_model.UpdateFromFullState(world);
  for (Seat& s : seats) commands[s.slot] = s.agent->Act(s.world_model.belief());
  return Step(params, world, commands);
}

}  // namespace imbbop::agent
