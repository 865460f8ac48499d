// A team's formation: a home position per role that shifts with the ball, and the kick-off
// positions, all in the team's own frame (attacking +x; the right team's frame is the global
// one mirrored, x -> -x and y -> -y, as rcssserver's move command reads it).
//
// Source of the numbers (cmunited-teams.md): CMUnited-98/99 played a 4-3-3 with a home position
// per role (United-2002's default formation "433"), roles 1 = goalie, then defenders,
// midfielders, forwards. Nothing public gives their coordinates or shift rule, so every number
// below is ours: the home positions, the shift fractions (0.5 of the ball's x and 0.3 of its y
// for midfielders and forwards; 0.15 / 0.15 for the defenders, who so hold their line rather
// than drop to the goal line with the ball in our third, a full-back being the field player
// nearest a ball on its wing level with our penalty area; 0.05 / 0.15 for the
// goalie), the ranges per line (defenders within x in [-44, -2] m, the goalie within x in
// [-51, -47] m and |y| <= 6 m) and the kick-off
// positions (field players at least 10 m from the centre when the opponents kick off, more
// than the 9.15 m + player size rcssserver's placement demands; the taker 0.5 m behind the
// ball). The pitch limits (105 m x 68 m) and the 9.15 m circle are rcssserver's.
#pragma once

#include <array>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/play_mode.h"

namespace imbbop::agent {

// The line a role plays in, from back to front.
enum class Line { kGoalie, kDefense, kMidfield, kForward };

// The name of a line ("goalie", "defender", "midfielder", "forward").
const char* LineName(Line line);

// One role: its home, how it shifts with the ball, and its kick-off positions (own frame, m).
struct HomeRole {
  Line line = Line::kMidfield;  // the line the role belongs to
  Vec2 home;                    // m, the position with the ball at the centre spot
  Vec2 shift;                   // fractions (0..1) of the ball's x and y added to home
  double min_x = -52.5;         // m, the role's range in x (the shifted home is clamped to it)
  double max_x = 52.5;          // m
  double min_y = -34.0;         // m, the role's range in y
  double max_y = 34.0;          // m
  Vec2 kick_off_attack;         // m, position when we kick off
  Vec2 kick_off_defend;         // m, position when the opponents kick off
};

// Eleven roles; role unum (1..11) is played by the player of that uniform number, 1 = goalie.
class Formation {
 public:
  // Distance (m) from the centre spot a field player keeps when the opponents kick off.
  static constexpr double kKickOffMinDistance = 10.0;

  // The formation from roles[0..10] (unums 1..11). Throws std::invalid_argument naming the role
  // for a home, range or kick-off position off the pitch (|x| <= 52.5, |y| <= 34 m), a kick-off
  // position in the opponents' half (x > 0) or, defending, within kKickOffMinDistance of the
  // centre, an empty range or a home outside it, a shift fraction outside [0, 1], or a goalie
  // that is not role 1. Lines are not checked to stay ordered (CMUnitedLike()'s are, tested).
  explicit Formation(const std::array<HomeRole, 11>& roles);

  // A 4-3-3 with the default shift rule, ranges and kick-off positions of CMUnitedLike() but
  // the given home positions (own frame, m) for unums 1..11, each line's range widened to hold
  // its home; validated as the constructor.
  static Formation FromHomes(const std::array<Vec2, 11>& homes);

  // The default: a CMUnited-like 4-3-3 (numbers: see the file comment).
  static Formation CMUnitedLike();

  // The role of unum (1..11); throws std::out_of_range otherwise.
  const HomeRole& role(int unum) const;

  // unum's position (own frame, m) for the ball at ball (own frame, m): home + shift * ball,
  // clamped to the role's range (which lies on the pitch); a ball off the pitch counts as on
  // its edge.
  Vec2 Position(int unum, Vec2 ball) const;

  // unum's kick-off position (own frame, m): in our half, and kKickOffMinDistance or more from
  // the centre unless we_kick_off (in CMUnitedLike(), unum 10 then stands 0.5 m behind the ball).
  Vec2 KickOffPosition(int unum, bool we_kick_off) const;

 private:
  std::array<HomeRole, 11> roles_;
};

// A point of side's own frame in global coordinates (m): mirrored for the right side.
constexpr Vec2 OwnToGlobal(Side side, Vec2 own) {
  return side == Side::kRight ? Vec2{-own.x, -own.y} : own;
}
// A global point in side's own frame (m): mirrored for the right side.
constexpr Vec2 GlobalToOwn(Side side, Vec2 global) {
  return side == Side::kRight ? Vec2{-global.x, -global.y} : global;
}

}  // namespace imbbop::agent
