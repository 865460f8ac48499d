// IllegalDefenseRef (rcssserver src/referee.cpp:1395-1575): off when illegal_defense_number is
// 0 (the default; ServerParam::useIllegalDefense). When on: in play_on, after a kick by the
// other team with the ball in its half, a team with illegal_defense_number or more players
// within illegal_defense_dist_x of its goal line and illegal_defense_width / 2 of the axis for
// illegal_defense_duration analyses in a row is called: the ball to 11 m in front of its goal,
// illegal_defense_l/r (a stoppage), its players cleared to the goal area's length in the last
// 5 of 30 cycles, then a free kick for the other team. Memory: IllegalDefenseRefState.
#include <cmath>

#include "referee.h"

namespace imbbop::detail::illegal_defense_ref {
namespace {

constexpr int kAfterIllegalDefenseWait = 30;  // AFTER_ILLEGAL_DEFENSE_WAIT (referee.cpp:1399)

// IllegalDefenseRef::calculateFreeKickPositon (referee.cpp:1567): (-41.5, 0) for left
Vec2 FreeKickPosition(Side side) {
  return {side == Side::kRight ? 41.5 : -41.5, 0.0};
}

}  // namespace

void KickTaken(const Params& params, World& w, int slot, double /*accel*/) {
  // IllegalDefenseRef::kickTaken (referee.cpp:1401); tackleTaken is the same
  if (params.illegal_defense_number == 0.0) return;
  IllegalDefenseRefState& r = w.referee.illegal_defense;
  const Side side = w.players[slot].side;
  if (r.last_kick_time == w.time &&
      (side != r.last_kicker_side || r.last_kicker_side == Side::kNeutral)) {
    r.last_kicker_side = Side::kNeutral;  // both teams kicked in this cycle
    return;
  }
  r.last_kick_time = w.time;
  r.last_kicker_side = side;
}

void PlayModeChange(const Params&, World& w, PlayMode mode) {
  // IllegalDefenseRef::playModeChange (referee.cpp:1558)
  if (mode == PlayMode::kIllegalDefenseLeft || mode == PlayMode::kIllegalDefenseRight) {
    w.referee.illegal_defense.after_time = 0;
  }
}

void Analyse(const Params& params, World& w, Events&) {
  // IllegalDefenseRef::analyse (referee.cpp:1425)
  if (params.illegal_defense_number == 0.0) return;
  const PlayMode pm = w.play_mode;
  if (IsPenaltyShootOut(pm)) return;
  if (pm != PlayMode::kPlayOn && pm != PlayMode::kIllegalDefenseLeft &&
      pm != PlayMode::kIllegalDefenseRight) {
    return;
  }
  IllegalDefenseRefState& r = w.referee.illegal_defense;
  if (pm != PlayMode::kPlayOn) {
    // the stoppage: the offending team cleared (to GOAL_AREA_LENGTH, ClearPlayersFromBall) in
    // its last CLEAR_PLAYER_TIME cycles, then the other team's free kick at the ball
    const Side offender = pm == PlayMode::kIllegalDefenseLeft ? Side::kLeft : Side::kRight;
    ++r.after_time;
    if (r.after_time > kAfterIllegalDefenseWait - 5) ClearPlayersFromBall(params, w, offender);
    if (r.after_time > kAfterIllegalDefenseWait) {
      ChangePlayMode(params, w,
                     ForSide(offender, PlayMode::kFreeKickRight, PlayMode::kFreeKickLeft));
    }
    return;
  }
  // the count (referee.cpp:1485): the players in their own area after the other team's kick,
  // with the ball in their half
  const double left_x = -kHalfLength + params.illegal_defense_dist_x;
  const double right_x = kHalfLength - params.illegal_defense_dist_x;
  const double half_width = params.illegal_defense_width * 0.5;
  int left = 0;
  int right = 0;
  for (const Player& p : w.players) {
    if (!p.enabled) continue;
    if (p.side == Side::kLeft && r.last_kicker_side == Side::kRight && w.ball.pos.x < 0.0 &&
        p.pos.x < left_x && std::fabs(p.pos.y) < half_width) {
      ++left;
    } else if (p.side == Side::kRight && r.last_kicker_side == Side::kLeft && w.ball.pos.x > 0.0 &&
               p.pos.x > right_x && std::fabs(p.pos.y) < half_width) {
      ++right;
    }
  }
  const int number = static_cast<int>(params.illegal_defense_number);
  r.counter[0] = left >= number ? r.counter[0] + 1 : 0;
  r.counter[1] = right >= number ? r.counter[1] + 1 : 0;
  // called after illegal_defense_duration analyses in a row (referee.cpp:1535); the ball to
  // the free kick's place, the kick-off side the other team's (Stadium::changePlayMode)
  const int duration = static_cast<int>(params.illegal_defense_duration);
  if (r.counter[0] >= duration) {
    w.ball_catcher = -1;
    PlaceBall(params, w, PlayMode::kIllegalDefenseLeft, Side::kRight,
              FreeKickPosition(Side::kLeft));
    r.counter[0] = 0;
    r.after_time = 0;
  }
  if (r.counter[1] >= duration) {
    w.ball_catcher = -1;
    PlaceBall(params, w, PlayMode::kIllegalDefenseRight, Side::kLeft,
              FreeKickPosition(Side::kRight));
    r.counter[1] = 0;
    r.after_time = 0;
  }
}

}  // namespace imbbop::detail::illegal_defense_ref
