// What one agent knows of the world, and the only thing strategies act on (never the World).
// For now built from the exact full state; noisy rcssserver-style vision is a later issue.
#pragma once

#include <array>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/estimate.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/world.h"

namespace imbbop::agent {

// The ball as the agent believes it.
struct BallBelief {
  Vec2 pos;               // m
  Vec2 vel;               // m/cycle
  int unseen_cycles = 0;  // cycles since it was seen (0: exact)
};

// Another player (or the agent itself) as the agent believes it.
struct PlayerBelief {
  bool known = false;  // in the game and seen at least once
  Side side = Side::kNeutral;
  int unum = 0;
  bool goalie = false;
  Vec2 pos;               // m
  Vec2 vel;               // m/cycle
  double body = 0.0;      // deg
  int unseen_cycles = 0;  // cycles since it was seen (0: exact)
  // This player's position as an estimate for the models (best case filled in by them).
  model::AgentEstimate estimate() const { return {pos, unseen_cycles}; }
};

// Everything an agent acts on.
struct Belief {
  int self = -1;  // the agent's slot
  int time = 0;   // cycles
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  BallBelief ball;
  std::array<PlayerBelief, kMaxPlayers> players;
  // the agent's own body state (known exactly from sense_body)
  double stamina = 0.0;
  double effort = 1.0;
  int catch_ban = 0;          // cycles
  bool holding_ball = false;  // a goalie holding the ball

  // The agent itself.
  const PlayerBelief& me() const { return players[self]; }
  // The agent's side.
  Side side() const { return players[self].side; }
  // The slot of the known opponent goalie, or of the nearest known opponent if no goalie, or -1.
  int OpponentGoalie() const;
  // The slot of the known opponent nearest to p, or -1.
  int NearestOpponent(Vec2 p) const;
};

// The exact belief of the player in slot self: the full state, as fullstate gives it.
Belief ExactBelief(const World& world, int self);

// Makes b the exact belief of slot self, touching only what changes from cycle to cycle (the
// fast form for a simulation loop that keeps one Belief per agent).
void UpdateExactBelief(const World& world, int self, Belief& b);

}  // namespace imbbop::agent
