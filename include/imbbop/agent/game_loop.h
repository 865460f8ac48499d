// The game loop every simulation of agents shares: each cycle every seat perceives (its Belief
// from the world), decides (its Agent's commands), then the server steps — as rcssserver runs a
// cycle with its clients. Used by the breakaway protocol; matches and the UDP client to come.
#pragma once

#include <span>

#include "imbbop/agent/belief.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {

// One agent in its player slot, with the belief it acts on (kept across cycles: updated in
// place).
struct Seat {
  int slot = -1;           // the player slot it plays in
  Agent* agent = nullptr;  // not owned
  Belief belief;
};

// One cycle: every seat's belief is brought up to date from world (for now the exact full
// state), every seat's agent gives its commands, then Step applies them in the server's
// shuffled order and simulates the cycle. commands is scratch space (kept to allocate nothing).
// (Inline: it runs every cycle of every simulation.)
inline Events PlayCycle(const Params& params, World& world, std::span<Seat> seats,
                        Commands& commands) {
  // perceive, then decide: every seat sees the same world, before anyone's command acts
  for (Seat& s : seats) UpdateExactBelief(world, s.slot, s.belief);
  for (Seat& s : seats) commands[s.slot] = s.agent->Act(params, s.belief);
  return Step(params, world, commands);
}

}  // namespace imbbop::agent
