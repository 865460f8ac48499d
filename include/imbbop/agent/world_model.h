// The world model: the one writer of an agent's Belief. Two inputs today: the exact full state
// (as rcssserver's fullstate message gives it, noise off), and sightings in global coordinates
// (what a see message gives once the agent has localised itself: far players without their
// number or team). rcssserver's see, sense_body and hear parsing are to feed this same unit.
#pragma once

#include <optional>
#include <span>

#include "imbbop/agent/belief.h"
#include "imbbop/sim/world.h"

namespace imbbop::agent {

// One player as seen this cycle, in global coordinates: what a see message can tell of it.
struct PlayerSighting {
  Side side = Side::kNeutral;  // kNeutral: its team was not seen
  int unum = 0;                // 1..11; 0: its number was not seen
  bool goalie = false;
  Vec2 pos;                    // m
  std::optional<Vec2> vel;     // m/cycle, if seen (close players only)
  std::optional<double> body;  // deg, if seen
};

// What the agent perceives in one cycle without the full state.
struct Sight {
  int time = 0;  // cycles, the time of the message
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  // the agent itself, localised (pos, vel, body) and from sense_body
  Vec2 self_pos;             // m
  Vec2 self_vel;             // m/cycle
  double self_body = 0.0;    // deg
  bool self_goalie = false;  // whether the agent is its side's goalie (from its init message)
  double stamina = 0.0;
  double effort = 1.0;
  int catch_ban = 0;  // cycles
  bool holding_ball = false;
  std::optional<BallBelief> ball;           // the ball, if seen (its age is ignored: 0)
  std::span<const PlayerSighting> players;  // the other players seen
};

// What one player knows, kept across cycles and brought up to date from each cycle's input.
class WorldModel {
 public:
  // The model of side's player unum (1..11), knowing nothing yet.
  WorldModel(Side side, int unum);
  // The model of the player in slot (0..21).
  explicit WorldModel(int slot) : WorldModel(SideOfSlot(slot), UnumOfSlot(slot)) {}

  // Forgets everything seen (a new trial or game): no player known, nothing unidentified, the
  // ball unseen, time 0; the player it models stays.
  void Forget();

  // The belief as of the last update.
  const Belief& belief() const { return belief_; }

  // Makes the belief the exact state of world (the full state: every enabled player identified,
  // age 0, nothing unidentified), touching only what changes from cycle to cycle (allocates
  // nothing).
  void UpdateFromFullState(const World& world);
  // The same for a world whose enabled players are exactly those in slots, when no other player
  // is known to the model (a full update after Forget made it so): touches only those slots, so
  // a game of three players does not pay for 22 (the environments' update every cycle).
  void UpdateFromFullState(const World& world, std::span<const int> slots);

  // Brings the belief to sight.time from what was seen: the agent itself as given; each
  // identified player seen (side and number known) at age 0, keeping its last velocity and body
  // where they were not seen; every identified player and the ball not seen keep their last
  // state and age by the cycles since the last update. The unidentified players become those
  // seen without a number this cycle (at most kMaxPlayers; more are dropped). Throws
  // std::invalid_argument for a time before the belief's, or a sighting of a number outside
  // 1..11 or of a number without its side.
  void UpdateFromSight(const Sight& sight);

 private:
  // the full state's time, mode, ball and the agent's own values
  void UpdateRest(const World& world);

  Belief belief_;
};

// The exact belief of the player in slot (0..21) of world: a fresh WorldModel's, after one
// full-state update.
Belief ExactBelief(const World& world, int slot);

}  // namespace imbbop::agent
