#include "imbbop/agent/world_model.h"

#include <stdexcept>
#include <string>

namespace imbbop::agent {

WorldModel::WorldModel(Side side, int unum) {
  belief_.side_ = side;
  belief_.unum_ = unum;
}

void WorldModel::Forget() {
  Belief& b = belief_;
  for (PlayerBelief& q : b.identified_) q.known = false;
  b.unidentified_count_ = 0;
  b.ball_ = {};
  b.time_ = 0;
  b.play_mode_ = PlayMode::kBeforeKickOff;
}

namespace {

// one enabled player's exact belief
void Identify(const Player& p, PlayerBelief& q) {
  q.known = true;
  q.side = p.side;
  q.unum = p.unum;
  q.goalie = p.goalie;
  q.pos = p.pos;
  q.vel = p.vel;
  q.body = p.body;
  q.age = 0;
}

}  // namespace

void WorldModel::UpdateFromFullState(const World& w) {
  Belief& b = belief_;
  for (int s = 0; s < kMaxPlayers; ++s) {
    const Player& p = w.players[s];
    if (p.enabled) {
      Identify(p, b.identified_[s]);
    } else {
      b.identified_[s].known = false;
    }
  }
  UpdateRest(w);
}

void WorldModel::UpdateFromFullState(const World& w, std::span<const int> slots) {
  for (const int s : slots) Identify(w.players[s], belief_.identified_[s]);
  UpdateRest(w);
}

void WorldModel::UpdateRest(const World& w) {
  Belief& b = belief_;
  b.time_ = w.time;
  b.play_mode_ = w.play_mode;
  b.ball_ = {w.ball.pos, w.ball.vel, 0};
  b.unidentified_count_ = 0;  // the full state names everyone
  const int self = SlotOf(b.side_, b.unum_);
  const Player& me = w.players[self];
  b.stamina_ = me.stamina;
  b.effort_ = me.effort;
  b.catch_ban_ = me.catch_ban;
  b.holding_ball_ = w.ball_catcher == self;
}

void WorldModel::UpdateFromSight(const Sight& sight) {
  Belief& b = belief_;
  if (sight.time < b.time_) {
    throw std::invalid_argument("sight at cycle " + std::to_string(sight.time) +
                                " is older than the belief (cycle " + std::to_string(b.time_) +
                                ")");
  }
  for (const PlayerSighting& p : sight.players) {
    if (p.unum < 0 || p.unum > kTeamSize || (p.unum > 0 && p.side == Side::kNeutral)) {
      throw std::invalid_argument("sighting of player " + std::to_string(p.unum) +
                                  (p.side == Side::kNeutral ? " of no side" : "") +
                                  ": a number is 1..11 and needs its side");
    }
  }
  const int dt = sight.time - b.time_;
  b.time_ = sight.time;
  b.play_mode_ = sight.play_mode;
  if (sight.ball) {
    b.ball_ = *sight.ball;
    b.ball_.age = 0;
  } else {
    b.ball_.age += dt;
  }
  for (PlayerBelief& q : b.identified_) q.age += dt;
  b.unidentified_count_ = 0;
  for (const PlayerSighting& p : sight.players) {
    PlayerBelief* q = nullptr;
    if (p.unum > 0) {
      q = &b.identified_[SlotOf(p.side, p.unum)];
    } else if (b.unidentified_count_ < kMaxPlayers) {
      q = &b.unidentified_[b.unidentified_count_++];
      *q = PlayerBelief{};
    } else {
      continue;
    }
    q->known = true;
    q->side = p.side;
    q->unum = p.unum;
    q->goalie = p.goalie;
    q->pos = p.pos;
    if (p.vel) q->vel = *p.vel;
    if (p.body) q->body = *p.body;
    q->age = 0;
  }
  PlayerBelief& me = b.identified_[SlotOf(b.side_, b.unum_)];
  me.known = true;
  me.side = b.side_;
  me.unum = b.unum_;
  me.goalie = sight.self_goalie;
  me.pos = sight.self_pos;
  me.vel = sight.self_vel;
  me.body = sight.self_body;
  me.age = 0;
  b.stamina_ = sight.stamina;
  b.effort_ = sight.effort;
  b.catch_ban_ = sight.catch_ban;
  b.holding_ball_ = sight.holding_ball;
}

Belief ExactBelief(const World& world, int slot) {
  WorldModel m(slot);
  m.UpdateFromFullState(world);
  return m.belief();
}

}  // namespace imbbop::agent
