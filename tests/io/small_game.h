// The small game the .rcg writer and reader tests write: a striker kicks off and runs, the
// goalie steps out, a second left player walks and turns its neck, the score changes.
#pragma once

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop::test {

// Plays the small game from its start, calling write(world) at every cycle to be logged (the
// first in before_kick_off); returns the world after its last cycle.
template <class Write>
World PlaySmallGame(const Params& params, Write&& write) {
  World w = MakeWorld(params, 7);
  AddPlayer(params, w, Side::kLeft, 1, false, {-0.5, 0.0}, 0.0);
  AddPlayer(params, w, Side::kLeft, 2, false, {-10.0, 5.0}, 45.0);
  AddPlayer(params, w, Side::kRight, 1, true, {40.0, 0.0}, 180.0);
  write(w);  // before_kick_off
  TrainerChangeMode(params, w, PlayMode::kKickOffLeft);
  write(w);
  ApplyBody(params, w, SlotOf(Side::kLeft, 1), BodyCommand::Kick(80.0, 10.0));
  Step(params, w);
  write(w);
  for (int i = 0; i < 8; ++i) {
    ApplyBody(params, w, SlotOf(Side::kLeft, 1), BodyCommand::Dash(100.0, 0.0));
    ApplyBody(params, w, SlotOf(Side::kLeft, 2), BodyCommand::Turn(-30.0));
    ApplyTurnNeck(params, w, SlotOf(Side::kLeft, 2), 20.0);
    ApplyBody(params, w, SlotOf(Side::kRight, 1), BodyCommand::Dash(60.0, 0.0));
    Step(params, w);
    if (i == 5) w.score[0] = 1;
    write(w);
  }
  return w;
}

}  // namespace imbbop::test
