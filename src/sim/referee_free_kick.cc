// FreeKickRef (rcssserver src/referee.cpp): who takes a set play and whether the taker touches
// the ball again before anybody else (a free-kick fault), the goal kick's placement and end,
// a set play that nobody takes becoming a drop ball. Memory: FreeKickRefState.
#include <algorithm>
#include <cmath>

#include "referee.h"

namespace imbbop::detail::free_kick_ref {
namespace {

// FreeKickRef::callFreeKickFault: the free kick goes to side's opponent, out of side's area
void CallFreeKickFault(const Params& params, World& w, Side side) {
  const Vec2 pos = MoveOutOfPenalty(side, TruncateToPitch(w.ball.pos));
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kFreeKickFaultLeft, PlayMode::kFreeKickFaultRight),
            Opponent(side), pos);
  w.referee.free_kick.fault_counter = 0;
}

// FreeKickRef::placePlayersForGoalkick: opponents out of the kicker's penalty area
void PlacePlayersForGoalKick(const Params& params, World& w, Side kicker) {
  const double opp = Sign(kicker) == 1 ? -1.0 : 1.0;  // sign of the kicker's goal line
  // the rectangle in the frame where the area is on the +x side
  const double sz = params.player_size;
  const double x_in = kHalfLength - Params::kPenaltyAreaLength - sz;
  const double x_out = kHalfLength + sz;
  const double half_w = Params::kPenaltyAreaWidth * 0.5 + sz;
  for (Player& p : w.players) {
    if (!p.enabled || p.side == kicker) continue;
    const Vec2 q{opp * p.pos.x, p.pos.y};  // mirrored so that the area is at +x
    if (!(q.x >= x_in && q.x <= x_out && std::fabs(q.y) <= half_w)) continue;
    // RArea::nearestEdge of the rectangle
    const double dx = std::min(std::fabs(q.x - x_in), std::fabs(q.x - x_out));
    const double dy = std::min(std::fabs(q.y - half_w), std::fabs(q.y + half_w));
    Vec2 n = q;
    if (dx < dy) {
      n.x = std::fabs(q.x - x_in) < std::fabs(q.x - x_out) ? x_in : x_out;
    } else {
      n.y = std::fabs(q.y - half_w) < std::fabs(q.y + half_w) ? half_w : -half_w;
    }
    if (n.x >= kHalfLength) n.x = kHalfLength - Params::kPenaltyAreaLength - sz;
    p.pos = {opp * n.x, n.y};
  }
}

// play on after the set play: the taker touching the ball again after a dash is a fault,
// anybody else ends the taker's turn; false after a fault
bool CheckTaker(const Params& params, World& w, int slot) {
  FreeKickRefState& r = w.referee.free_kick;
  if (!r.kick_taken) return true;
  const Player& p = w.players[slot];
  if (slot == r.taker) {
    if (params.free_kick_faults != 0.0 && p.counts.dash > r.taker_dashes) {
      CallFreeKickFault(params, w, p.side);
      return false;
    }
  } else {
    r.kick_taken = false;
  }
  return true;
}

void TakeKick(World& w, int slot) {
  FreeKickRefState& r = w.referee.free_kick;
  r.kick_taken = true;
  r.taker = slot;
  r.taker_dashes = w.players[slot].counts.dash;
}

}  // namespace

void PlayModeChange(const Params& params, World& w, PlayMode mode) {
  FreeKickRefState& r = w.referee.free_kick;
  if (mode != PlayMode::kPlayOn) r.kick_taken = false;
  // the set play's opponents (everybody for a drop ball) step back from the ball
  const Side taker = SetPlaySide(mode);
  if (taker != Side::kNeutral) ClearPlayersFromBall(params, w, Opponent(taker));
  if (mode == PlayMode::kDropBall) ClearPlayersFromBall(params, w, Side::kNeutral);
  // consecutive goal kicks (proper_goal_kicks): counted until play goes on
  r.goal_kick_count = IsGoalKick(mode) ? r.goal_kick_count + 1 : 0;
  // the drop-ball timer
  if (IsGoalKick(mode) || IsFreeKickLike(mode)) {
    r.drop_timer = static_cast<int>(params.drop_ball_time);
  } else {
    r.drop_timer = -1;
  }
  if (mode == PlayMode::kFreeKickFaultLeft || mode == PlayMode::kFreeKickFaultRight) {
    w.ball_catcher = -1;
    r.fault_counter = 0;
  }
}

bool BallTouched(const Params& params, World& w, int slot) {
  const Side side = w.players[slot].side;
  if (IsGoalKick(w.play_mode) && side != SetPlaySide(w.play_mode)) {
    AwardGoalKick(params, w, Opponent(side));
    w.referee.free_kick.goal_kick_count = -1;
    w.referee.free_kick.kick_taken = false;
    return false;
  }
  return CheckTaker(params, w, slot);
}

bool KickTaken(const Params& params, World& w, int slot, double /*accel*/) {
  if (IsPenaltyShootOut(w.play_mode)) return true;  // referee.cpp:1588
  FreeKickRefState& r = w.referee.free_kick;
  const Player& p = w.players[slot];
  const PlayMode m = w.play_mode;
  if (IsGoalKick(m)) {
    if (p.side != SetPlaySide(m)) {
      AwardGoalKick(params, w, Opponent(p.side));
      r.goal_kick_count = -1;
      r.kick_taken = false;
      return false;
    }
    if (r.kick_taken) {
      const Side taker_side = w.players[r.taker].side;
      if (slot != r.taker) {
        // the ball touched by another player before it left the area
        if (params.proper_goal_kicks != 0.0) AwardGoalKick(params, w, taker_side);
      } else if (p.counts.dash != r.taker_dashes) {
        // the same taker kicking again after a dash; without one it is a compound kick
        if (params.free_kick_faults != 0.0) {
          CallFreeKickFault(params, w, p.side);
          return false;
        }
        if (params.proper_goal_kicks != 0.0) AwardGoalKick(params, w, taker_side);
      }
    }
    TakeKick(w, slot);  // the mode stays goal_kick until the ball leaves the area
    return true;
  }
  if (m == PlayMode::kOffsideLeft || m == PlayMode::kOffsideRight) {
    return true;  // kicks do not restart play during an offside stoppage
  }
  if (m != PlayMode::kPlayOn) {
    TakeKick(w, slot);
    ChangePlayMode(params, w, PlayMode::kPlayOn);
    return true;
  }
  return CheckTaker(params, w, slot);
}

void Analyse(const Params& params, World& w, Events&) {
  FreeKickRefState& r = w.referee.free_kick;
  const PlayMode pm = w.play_mode;
  if (IsPenaltyShootOut(pm)) return;  // referee.cpp:1732
  if (pm == PlayMode::kFreeKickFaultLeft || pm == PlayMode::kFreeKickFaultRight) {
    const Side faulty = pm == PlayMode::kFreeKickFaultLeft ? Side::kLeft : Side::kRight;
    ++r.fault_counter;
    if (r.fault_counter > kClearPlayerTime) ClearPlayersFromBall(params, w, faulty);
    if (r.fault_counter > kAfterFaultWait) AwardFreeKick(params, w, Opponent(faulty), w.ball.pos);
    return;
  }
  if (pm == PlayMode::kBackPassLeft || pm == PlayMode::kBackPassRight ||
      pm == PlayMode::kCatchFaultLeft || pm == PlayMode::kCatchFaultRight) {
    return;  // CatchRef's
  }
  if (IsGoalKick(pm)) {
    PlacePlayersForGoalKick(params, w, SetPlaySide(pm));
    PlacePlayersInField(w);
    if (!InPenaltyArea(params, Side::kNeutral, w.ball.pos)) {
      ChangePlayMode(params, w, PlayMode::kPlayOn);
    } else if (r.kick_taken && params.proper_goal_kicks != 0.0) {
      // the kick stopped inside the area: taken again, or after max_goal_kicks in a row a free
      // kick to the other side where the ball is
      if (w.ball.vel.r() < params.stopped_ball_vel) {
        const Side taker_side = w.players[r.taker].side;
        if (r.goal_kick_count >= static_cast<int>(params.max_goal_kicks)) {
          AwardFreeKick(params, w, Opponent(taker_side), w.ball.pos);
        } else {
          AwardGoalKick(params, w, taker_side);
        }
      }
    } else if (r.drop_timer > -1 && --r.drop_timer <= 0) {
      DropBall(params, w, w.ball.pos);
    }
    return;
  }
  // a set play whose ball was moved (collision, noise) goes on as play on
  if (pm != PlayMode::kPlayOn && pm != PlayMode::kBeforeKickOff && pm != PlayMode::kTimeOver &&
      !IsAfterGoal(pm) && !IsStoppage(pm) && (w.ball.vel.x != 0.0 || w.ball.vel.y != 0.0)) {
    ChangePlayMode(params, w, PlayMode::kPlayOn);
  }
  PlacePlayersInField(w);
  // the kick-off side's opponents kept clear of the ball in every set play, before kick-off and
  // in goal_l/r (where the kick-off side is the team that conceded: the scorers are held on the
  // circle every cycle); not in the other stoppages
  if (pm != PlayMode::kPlayOn && pm != PlayMode::kTimeOver && !IsGoalKick(pm) &&
      (!IsStoppage(pm) || IsAfterGoal(pm))) {
    ClearPlayersFromBall(params, w, Opponent(w.kick_off_side));
  }
  if (IsFreeKickLike(pm) && r.drop_timer > -1 && --r.drop_timer <= 0) {
    DropBall(params, w, w.ball.pos);
  }
}

}  // namespace imbbop::detail::free_kick_ref
