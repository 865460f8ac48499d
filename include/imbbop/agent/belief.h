// What one agent knows of the world, and the only thing strategies act on (never the World).
// Players are known by what sight can tell: identified ones by (side, uniform number), and
// players seen without their number (or team) in a list of their own, each with its age. Only
// the world model (imbbop/agent/world_model.h) writes a Belief; strategies read it.
#pragma once

#include <array>
#include <span>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/estimate.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/slot.h"

namespace imbbop::agent {

class WorldModel;

// The ball as the agent believes it.
struct BallBelief {
  Vec2 pos;     // m
  Vec2 vel;     // m/cycle
  int age = 0;  // cycles since it was last seen (0: seen this cycle, or exact)
};

// A player (another, or the agent itself) as the agent believes it.
struct PlayerBelief {
  bool known = false;          // seen at least once (an identified slot not seen: false)
  Side side = Side::kNeutral;  // kNeutral: seen without its team
  int unum = 0;                // 1..11; 0: seen without its number
  bool goalie = false;
  Vec2 pos;           // m
  Vec2 vel;           // m/cycle
  double body = 0.0;  // deg
  int age = 0;        // cycles since it was last seen (0: seen this cycle, or exact)
  // This player's position as an estimate for the models (best case filled in by them).
  model::AgentEstimate estimate() const { return {pos, age}; }
};

// Everything an agent acts on. Read-only but for the world model, its only writer.
class Belief {
 public:
  // The agent's side.
  Side side() const { return side_; }
  // The agent's uniform number (1..11).
  int unum() const { return unum_; }
  // cycles, the time the belief is of.
  int time() const { return time_; }
  // The play mode.
  PlayMode play_mode() const { return play_mode_; }
  // The ball.
  const BallBelief& ball() const { return ball_; }
  // The agent itself.
  const PlayerBelief& me() const { return player(side_, unum_); }
  // The identified player side's unum (1..11; known is false if never identified).
  const PlayerBelief& player(Side side, int unum) const { return identified_[SlotOf(side, unum)]; }
  // Every identified player slot (left 1..11, then right 1..11; known says which hold one).
  std::span<const PlayerBelief, kMaxPlayers> identified() const { return identified_; }
  // The players seen without their number (side kNeutral if without their team too).
  std::span<const PlayerBelief> unidentified() const {
    return std::span<const PlayerBelief>(unidentified_.data(), unidentified_count_);
  }
  // The agent's own stamina, effort and catch ban (known exactly from sense_body).
  double stamina() const { return stamina_; }
  double effort() const { return effort_; }
  int catch_ban() const { return catch_ban_; }  // cycles
  // Whether the agent is a goalie holding the ball.
  bool holding_ball() const { return holding_ball_; }

  // The known opponent goalie, or the nearest known opponent (to the agent) if no goalie is
  // known, or nullptr. Identified players first; an unidentified player counts if its side is
  // known to be the opponent's.
  const PlayerBelief* OpponentGoalie() const;
  // The known opponent nearest to p (identified, or unidentified of the opponent's side), or
  // nullptr.
  const PlayerBelief* NearestOpponent(Vec2 p) const;

 private:
  friend class WorldModel;

  Side side_ = Side::kNeutral;
  int unum_ = 1;
  int time_ = 0;
  PlayMode play_mode_ = PlayMode::kBeforeKickOff;
  BallBelief ball_;
  std::array<PlayerBelief, kMaxPlayers> identified_;
  std::array<PlayerBelief, kMaxPlayers> unidentified_;  // the first unidentified_count_
  int unidentified_count_ = 0;
  double stamina_ = 0.0;
  double effort_ = 1.0;
  int catch_ban_ = 0;
  bool holding_ball_ = false;
};

}  // namespace imbbop::agent
