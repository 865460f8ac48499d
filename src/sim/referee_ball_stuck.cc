// BallStuckRef (rcssserver src/referee.cpp): a ball that stays within ball_stuck_area of one
// point for drop_ball_time cycles of play on becomes a drop ball. Memory: BallStuckRefState.
#include "referee.h"

namespace imbbop::detail::ball_stuck_ref {

void Analyse(const Params& params, World& w, Events&) {
  if (!(params.ball_stuck_area > 0.0 && params.drop_ball_time > 0.0)) return;
  BallStuckRefState& r = w.referee.ball_stuck;
  if (w.play_mode != PlayMode::kPlayOn) {
    r.anchor = w.ball.pos;
    r.cycles = 0;
  } else if (w.ball.pos.dist2(r.anchor) <= params.ball_stuck_area * params.ball_stuck_area) {
    if (++r.cycles >= static_cast<int>(params.drop_ball_time)) {
      r.anchor = w.ball.pos;
      r.cycles = 0;
      DropBall(params, w, w.ball.pos);
    }
  } else {
    r.anchor = w.ball.pos;
    r.cycles = 0;
  }
}

}  // namespace imbbop::detail::ball_stuck_ref
