#include "imbbop/agent/belief.h"

namespace imbbop::agent {

int Belief::OpponentGoalie() const {
  const Side opp = Opponent(side());
  int nearest = -1;
  double best = 1e300;
  for (int s = 0; s < kMaxPlayers; ++s) {
    const PlayerBelief& p = players[s];
    if (!p.known || p.side != opp) continue;
    if (p.goalie) return s;
    const double d = p.pos.dist2(me().pos);
    if (d < best) {
      best = d;
      nearest = s;
    }
  }
  return nearest;
}

int Belief::NearestOpponent(Vec2 q) const {
  const Side opp = Opponent(side());
  int nearest = -1;
  double best = 1e300;
  for (int s = 0; s < kMaxPlayers; ++s) {
    const PlayerBelief& p = players[s];
    if (!p.known || p.side != opp) continue;
    const double d = p.pos.dist2(q);
    if (d < best) {
      best = d;
      nearest = s;
    }
  }
  return nearest;
}

void UpdateExactBelief(const World& w, int self, Belief& b) {
  b.self = self;
  b.time = w.time;
  b.play_mode = w.play_mode;
  b.ball = {w.ball.pos, w.ball.vel, 0};
  for (int s = 0; s < kMaxPlayers; ++s) {
    const Player& p = w.players[s];
    PlayerBelief& q = b.players[s];
    q.known = p.enabled;
    if (!p.enabled) continue;
    q.side = p.side;
    q.unum = p.unum;
    q.goalie = p.goalie;
    q.pos = p.pos;
    q.vel = p.vel;
    q.body = p.body;
    q.unseen_cycles = 0;
  }
  const Player& me = w.players[self];
  b.stamina = me.stamina;
  b.effort = me.effort;
  b.catch_ban = me.catch_ban;
  b.holding_ball = w.ball_catcher == self;
}

Belief ExactBelief(const World& w, int self) {
  Belief b;
  UpdateExactBelief(w, self, b);
  return b;
}

}  // namespace imbbop::agent
