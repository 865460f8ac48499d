// OffsideRef (rcssserver src/referee.cpp), the part that is simulated: before and at a
// kick-off every player is kept in its own half (forbid_kick_off_offside). The offside rule
// itself (the marks at a kick, the call, its stoppage and free kick) is issue 11's; its memory
// will be an OffsideRefState in RefereeState, after ball_stuck.
#include "referee.h"

namespace imbbop::detail::offside_ref {

void Analyse(const Params& params, World& w, Events&) {
  if ((w.play_mode == PlayMode::kBeforeKickOff || IsKickOff(w.play_mode)) &&
      params.forbid_kick_off_offside != 0.0) {
    PlacePlayersInTheirField(params, w);
  }
}

}  // namespace imbbop::detail::offside_ref
