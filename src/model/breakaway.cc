#include "imbbop/model/breakaway.h"

#include <algorithm>
#include <cmath>

#include "imbbop/sim/formulas.h"

namespace imbbop::model {

double BreakawayCone::half_angle() const {
  const double d = std::max(vertex.dist(goal), 1e-9);
  return std::atan(half_width / std::min(d, min_distance));
}

bool BreakawayCone::Contains(Vec2 p) const {
  const Vec2 axis = goal - vertex;
  const double d = axis.r();
  if (d <= 0.0) return false;
  const Vec2 u = axis / d;
  const Vec2 v = p - vertex;
  const double along = v.dot(u);
  if (along <= 0.0 || along > d + 1e-9) return false;
  const double side = std::fabs(v.cross(u));
  // tan(half_angle) without the trigonometry
  return side <= along * (half_width / std::min(d, min_distance));
}

BreakawayCone MakeCone(const Params& params, Vec2 vertex, Side attacking, double min_distance) {
  BreakawayCone c;
  c.vertex = vertex;
  c.goal = rcss::AttackedGoal(attacking);
  c.half_width = params.goal_width * 0.5;
  c.min_distance = min_distance;
  return c;
}

int ControllingPlayer(const Params& params, Vec2 ball, std::span<const Vec2> players) {
  const double area2 = params.kickable_area() * params.kickable_area();
  int best = -1;
  double best_d2 = area2;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const double d2 = players[i].dist2(ball);
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int PlayersInCone(const BreakawayCone& cone, std::span<const Vec2> players) {
  return static_cast<int>(
      std::count_if(players.begin(), players.end(), [&](Vec2 p) { return cone.Contains(p); }));
}

BreakawayExplain OurBreakaway(const Params& params, Vec2 ball, std::span<const Vec2> teammates,
                              std::span<const Vec2> opponents, Side attacking,
                              double min_distance) {
  BreakawayExplain e;
  e.controlling_teammate = ControllingPlayer(params, ball, teammates);
  e.controlling_opponent = ControllingPlayer(params, ball, opponents);
  if (e.controlling_teammate >= 0) {
    const BreakawayCone cone =
        MakeCone(params, teammates[e.controlling_teammate], attacking, min_distance);
    e.opponents_in_cone = PlayersInCone(cone, opponents);
  }
  return e;
}

}  // namespace imbbop::model
