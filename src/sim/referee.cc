// The referee: goals, ball out of play, set plays, catches, faults, field clamping.
#include <algorithm>
#include <cmath>

#include "imbbop/sim/params.h"
#include "internal.h"

namespace imbbop::detail {

void ChangePlayMode(const Params& /*params*/, World& w, PlayMode mode) {
  w.play_mode = mode;
  const Side s = SetPlaySide(mode);
  if (s != Side::kNeutral) w.kick_off_side = s;
  if (mode == PlayMode::kDropBall) w.kick_off_side = Side::kNeutral;
  w.referee.set_play_cycles = 0;
  w.referee.stoppage_cycles = 0;
  w.referee.set_play_taker = -1;
}

void PlaceBall(const Params& params, World& w, PlayMode mode, Side side, Vec2 pos) {
  w.ball.pos = pos;
  w.ball.vel = {};
  w.ball.accel = {};
  w.kick_off_side = side;
  if (mode != PlayMode::kNull) ChangePlayMode(params, w, mode);
}

void RefereeBallTouched(const Params&, World& w, int slot) {
  w.referee.last_toucher = slot;
  w.referee.last_touch_side = w.players[slot].side;
}

void RefereeKickTaken(const Params& params, World& w, int slot, Events*) {
  RefereeBallTouched(params, w, slot);
  if (w.play_mode != PlayMode::kPlayOn && SetPlaySide(w.play_mode) != Side::kNeutral) {
    ChangePlayMode(params, w, PlayMode::kPlayOn);
  }
}

void RefereeFailedKick(const Params&, World&, int) {}

void RefereeBallCaught(const Params& params, World& w, int slot, Events* events) {
  if (events != nullptr) events->caught = true;
  Collisions(params, w);
  RefereeBallTouched(params, w, slot);
  const Player& g = w.players[slot];
  ChangePlayMode(params, w,
                 g.side == Side::kLeft ? PlayMode::kFreeKickLeft : PlayMode::kFreeKickRight);
  w.ball_catcher = slot;
}

void RefereePlayerMoved(const Params&, World&, int) {}

void RefereeAnalyse(const Params& params, World& w, Events& events) {
  (void)params;
  (void)events;
  PlacePlayersInField(w);
}

}  // namespace imbbop::detail
