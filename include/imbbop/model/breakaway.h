// The breakaway predicates: controlling-teammate / -opponent, the breakaway cone,
// opponents/teammates-in-breakaway-cone, our-breakaway / their-breakaway (the paper's
// "Breakaways", Figure 1).
#pragma once

#include <span>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"

namespace imbbop::model {

// The breakaway cone: vertex at the ball holder, opening toward the goal it attacks.
struct BreakawayCone {
  Vec2 vertex;          // m, the ball holder
  Vec2 goal;            // m, centre of the attacked goal
  double half_width;    // m, half the cone's width at the goal (default: to the posts)
  double min_distance;  // m: nearer than this, the cone opens as if at this distance
  // Half the opening angle (rad): atan(half_width / min(distance to goal, min_distance)).
  double half_angle() const;
  // Whether p lies inside the cone and not beyond the goal.
  bool Contains(Vec2 p) const;
};

// The cone from vertex toward the goal that side attacks. CMUnited-99 widened it close to the
// goal: min_distance 18 m judging our breakaway, 12 m judging theirs.
BreakawayCone MakeCone(const Params& params, Vec2 vertex, Side attacking,
                       double min_distance = 18.0);

// The index of the player (of players) controlling the ball (within its kickable area; the
// nearest if several), or -1: controlling-teammate / controlling-opponent.
int ControllingPlayer(const Params& params, Vec2 ball, std::span<const Vec2> players);

// How many of players lie inside cone: opponents-in-breakaway-cone (or teammates-).
int PlayersInCone(const BreakawayCone& cone, std::span<const Vec2> players);

// Everything our-breakaway is decided from.
struct BreakawayExplain {
  int controlling_teammate = -1;  // index into teammates, or -1
  int controlling_opponent = -1;  // index into opponents, or -1
  int opponents_in_cone = 0;
  // our-breakaway = teammate controls, no opponent controls, at most one opponent in the cone
  bool breakaway() const {
    return controlling_teammate >= 0 && controlling_opponent < 0 && opponents_in_cone <= 1;
  }
};

// our-breakaway for the team attacking as `attacking` (their-breakaway: swap the lists, the
// side, and use min_distance 12).
BreakawayExplain OurBreakaway(const Params& params, Vec2 ball, std::span<const Vec2> teammates,
                              std::span<const Vec2> opponents, Side attacking,
                              double min_distance = 18.0);

}  // namespace imbbop::model
