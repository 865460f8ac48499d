// CatchRef (rcssserver src/referee.cpp): a goalie's catch outside its penalty area (a catch
// fault), a catch of a teammate's kick (a back pass), the held ball leaving the area, and the
// stoppages these start until their free kick. Memory: CatchRefState.
#include <cmath>

#include "referee.h"

namespace imbbop::detail::catch_ref {
namespace {

// CatchRef::callCatchFault: the free kick goes to side's opponent, out of side's area
void CallCatchFault(const Params& params, World& w, Side side, Vec2 pos) {
  pos = MoveOutOfPenalty(side, TruncateToPitch(pos));
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kCatchFaultLeft, PlayMode::kCatchFaultRight),
            Opponent(side), pos);
  w.referee.catch_.catch_counter = 0;
}

// CatchRef::callBackPass: the indirect free kick goes to side's opponent, out of the goal area
void CallBackPass(const Params& params, World& w, Side side) {
  Vec2 pos = TruncateToPitch(w.ball.pos);
  const double s = side == Side::kLeft ? -1.0 : 1.0;
  const double goal_area_x = kHalfLength - Params::kGoalAreaLength;  // 47
  if (s * pos.x >= goal_area_x && std::fabs(pos.y) <= Params::kGoalAreaWidth * 0.5) {
    pos.x = s * (goal_area_x - kEps);
  }
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kBackPassLeft, PlayMode::kBackPassRight),
            Opponent(side), pos);
  CatchRefState& r = w.referee.catch_;
  r.catch_counter = 0;
  r.last_passer = r.before_passer = -1;
}

}  // namespace

void PlayModeChange(const Params&, World& w, PlayMode mode) {
  CatchRefState& r = w.referee.catch_;
  if (mode != PlayMode::kPlayOn) r.last_passer = r.before_passer = -1;
}

void BallTouched(const Params&, World& w, int slot) {
  CatchRefState& r = w.referee.catch_;
  r.touched[TeamIndex(w.players[slot].side)] = true;
  if (r.touched[0] && r.touched[1]) r.last_passer = r.before_passer = -1;
}

void KickTaken(const Params&, World& w, int slot, double /*accel*/) {
  CatchRefState& r = w.referee.catch_;
  r.touched[TeamIndex(w.players[slot].side)] = true;
  if (r.touched[0] && r.touched[1]) {
    r.last_passer = r.before_passer = -1;
  } else if (slot != r.last_passer) {
    r.before_passer = r.last_passer;
    r.last_passer = slot;
    r.last_pass_time = w.time;
  } else {
    r.last_pass_time = w.time;
  }
}

void BallCaught(const Params& params, World& w, int slot) {
  if (IsPenaltyShootOut(w.play_mode)) return;  // referee.cpp:2480
  CatchRefState& r = w.referee.catch_;
  const Player& g = w.players[slot];
  // the handling check, then the back-pass rule
  if (!IsAfterGoal(w.play_mode) && w.play_mode != PlayMode::kTimeOver &&
      !InPenaltyArea(params, g.side, w.ball.pos)) {
    CallCatchFault(params, w, g.side, w.ball.pos);
    return;
  }
  if (params.back_passes != 0.0 && r.last_passer >= 0 && w.players[r.last_passer].side == g.side) {
    const bool before_opponent = r.before_passer < 0 || w.players[r.before_passer].side != g.side;
    const bool own_after_opponent =
        r.last_passer == slot && r.before_passer >= 0 && w.players[r.before_passer].side != g.side;
    const bool same_cycle = w.time == r.last_pass_time && before_opponent;
    if (!own_after_opponent && !same_cycle) {
      CallBackPass(params, w, g.side);
      return;
    }
  }
  r.last_passer = r.before_passer = -1;
  AwardFreeKick(params, w, g.side, w.ball.pos);
}

void Analyse(const Params& params, World& w, Events&) {
  CatchRefState& r = w.referee.catch_;
  r.touched = {false, false};
  const PlayMode cm = w.play_mode;
  if (IsPenaltyShootOut(cm)) return;  // referee.cpp:2590
  if (cm == PlayMode::kBackPassLeft || cm == PlayMode::kBackPassRight ||
      cm == PlayMode::kCatchFaultLeft || cm == PlayMode::kCatchFaultRight) {
    const Side faulty = (cm == PlayMode::kBackPassLeft || cm == PlayMode::kCatchFaultLeft)
                            ? Side::kLeft
                            : Side::kRight;
    ++r.catch_counter;
    if (r.catch_counter > kClearPlayerTime) ClearPlayersFromBall(params, w, faulty);
    if (r.catch_counter > kAfterFaultWait) {
      const PlayMode next =
          (cm == PlayMode::kBackPassLeft || cm == PlayMode::kBackPassRight)
              ? ForSide(Opponent(faulty), PlayMode::kIndirectFreeKickLeft,
                        PlayMode::kIndirectFreeKickRight)
              : ForSide(Opponent(faulty), PlayMode::kFreeKickLeft, PlayMode::kFreeKickRight);
      PlaceBall(params, w, next, Opponent(faulty), w.ball.pos);
    }
  }
  // the held ball must stay in the goalie's area
  if (w.ball_catcher >= 0 && !IsAfterGoal(w.play_mode) && w.play_mode != PlayMode::kTimeOver) {
    const Player& g = w.players[w.ball_catcher];
    if (!InPenaltyArea(params, g.side, w.ball.pos)) CallCatchFault(params, w, g.side, w.ball.pos);
  }
}

}  // namespace imbbop::detail::catch_ref
