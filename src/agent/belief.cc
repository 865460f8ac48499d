#include "imbbop/agent/belief.h"

namespace imbbop::agent {

const PlayerBelief* Belief::OpponentGoalie() const {
  const Side opp = Opponent(side_);
  const PlayerBelief* nearest = nullptr;
  double best = 1e300;
  const Vec2 me_pos = me().pos;
  for (std::span<const PlayerBelief> list :
       {std::span<const PlayerBelief>(identified_), unidentified()}) {
    for (const PlayerBelief& p : list) {
      if (!p.known || p.side != opp) continue;
      if (p.goalie) return &p;
      const double d = p.pos.dist2(me_pos);
      if (d < best) {
        best = d;
        nearest = &p;
      }
    }
  }
  return nearest;
}

const PlayerBelief* Belief::NearestOpponent(Vec2 q) const {
  const Side opp = Opponent(side_);
  const PlayerBelief* nearest = nullptr;
  double best = 1e300;
  for (std::span<const PlayerBelief> list :
       {std::span<const PlayerBelief>(identified_), unidentified()}) {
    for (const PlayerBelief& p : list) {
      if (!p.known || p.side != opp) continue;
      const double d = p.pos.dist2(q);
      if (d < best) {
        best = d;
        nearest = &p;
      }
    }
  }
  return nearest;
}

}  // namespace imbbop::agent
