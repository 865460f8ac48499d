// The referee, as rcssserver 19's referees (src/referee.cpp) run it with default settings: the
// Referee base class's placement helpers and awards, and the dispatch of every event to the
// sub-referees in the server's order (referee.h lists them and their files).
#include <algorithm>
#include <cmath>

#include "imbbop/sim/params.h"
#include "internal.h"
#include "referee.h"

namespace imbbop::detail {

bool IsFreeKickLike(PlayMode m) {
  switch (m) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickOffRight:
    case PlayMode::kKickInLeft:
    case PlayMode::kKickInRight:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kFreeKickRight:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kCornerKickRight:
    case PlayMode::kIndirectFreeKickLeft:
    case PlayMode::kIndirectFreeKickRight:
      return true;
    default:
      return false;
  }
}

Vec2 TruncateToPitch(Vec2 p) {
  return {std::clamp(p.x, -kHalfLength, kHalfLength), std::clamp(p.y, -kHalfWidth, kHalfWidth)};
}

// Referee::moveOutOfPenalty: a point in side's penalty area goes to the area's corner line
Vec2 MoveOutOfPenalty(Side side, Vec2 p) {
  const double line = kHalfLength - Params::kPenaltyAreaLength;  // 36
  const double half_w = Params::kPenaltyAreaWidth * 0.5;         // 20.16
  auto out = [&](double sign) {
    if (sign * p.x >= line && std::fabs(p.y) <= half_w) {
      p.x = sign * (line - kEps);
      p.y = p.y > 0.0 ? half_w + kEps : -half_w - kEps;
    }
  };
  if (side != Side::kRight) out(-1.0);
  if (side != Side::kLeft) out(+1.0);
  return p;
}

// Referee::inPenaltyArea: side's penalty area grown by the ball's radius
bool InPenaltyArea(const Params& params, Side side, Vec2 p) {
  const double line = kHalfLength - Params::kPenaltyAreaLength;
  const double half_w = Params::kPenaltyAreaWidth * 0.5 + params.ball_size;
  auto in = [&](double sign) {
    return sign * p.x >= line - params.ball_size && sign * p.x <= kHalfLength + params.ball_size &&
           std::fabs(p.y) <= half_w;
  };
  if (side == Side::kLeft) return in(-1.0);
  if (side == Side::kRight) return in(+1.0);
  return in(-1.0) || in(+1.0);
}

// Referee::crossGoalLine (referee.cpp:402), TouchRef's and PenaltyRef's: the ball went from prev
// to cur over side's goal line between the posts, in the server's arithmetic
bool CrossGoalLine(const Params& params, Side side, Vec2 prev, Vec2 cur) {
  const double line = kHalfLength + params.ball_size;
  if (prev.x == cur.x) return false;
  if (std::fabs(cur.x) <= line || std::fabs(prev.x) > line) return false;
  if (Sign(side) * cur.x >= 0.0) return false;
  const double post_y = params.goal_width * 0.5 + Params::kGoalPostRadius;
  if (std::fabs(prev.y) > post_y && std::fabs(prev.x) > kHalfLength) return false;
  const double gradient = (cur.y - prev.y) / (cur.x - prev.x);
  const double offset = prev.y - gradient * prev.x;
  const double x = line * -Sign(side);
  return std::fabs(gradient * x + offset) <= post_y;
}

// Referee::clearPlayersFromBall: side's players (all for kNeutral) out of a circle around
// the ball, at rest
void ClearPlayersFromBall(const Params& params, World& w, Side side) {
  // illegal defence, a back pass's indirect free kick, and a foul in the fouling side's
  // penalty area clear to the goal area's length (referee.cpp:677); the indirect kicks and the
  // fouls let the defenders stand on their goal line
  const PlayMode pm = w.play_mode;
  const bool back_pass = pm == PlayMode::kBackPassLeft || pm == PlayMode::kBackPassRight;
  const bool illegal_defense =
      pm == PlayMode::kIllegalDefenseLeft || pm == PlayMode::kIllegalDefenseRight;
  const bool foul_l = pm == PlayMode::kFoulChargeLeft || pm == PlayMode::kFoulPushLeft;
  const bool foul_r = pm == PlayMode::kFoulChargeRight || pm == PlayMode::kFoulPushRight;
  const bool indirect = back_pass || foul_l || foul_r || pm == PlayMode::kIndirectFreeKickLeft ||
                        pm == PlayMode::kIndirectFreeKickRight;
  const bool near_goal = illegal_defense || back_pass ||
                         (foul_l && InPenaltyArea(params, Side::kLeft, w.ball.pos)) ||
                         (foul_r && InPenaltyArea(params, Side::kRight, w.ball.pos));
  const double clear = near_goal ? Params::kGoalAreaLength : Params::kKickOffClearDistance;
  const double max_x = kHalfLength + Params::kPitchMargin;
  const double max_y = kHalfWidth + Params::kPitchMargin;
  const Vec2 ball = w.ball.pos;
  const double r = clear + params.player_size;
  const bool ball_at_corner =
      std::fabs(ball.x) > max_x - clear && std::fabs(ball.y) > max_y - clear;
  for (int loop = 0; loop < 10; ++loop) {
    bool moved = false;
    for (Player& p : w.players) {
      if (!p.enabled || (side != Side::kNeutral && p.side != side)) continue;
      if (indirect && std::fabs(p.pos.x) >= kHalfLength) continue;
      if (p.pos.dist(ball) > r) continue;
      Vec2 d = p.pos - ball;
      if (d == Vec2{}) d = {kEps, kEps};  // CArea::nearestEdge's direction for the centre
      Vec2 np = ball + d.with_length(r + 1e-5);
      if (ball_at_corner && std::fabs(np.x) > kHalfLength && std::fabs(np.y) > kHalfWidth) {
        np = ball - (np - ball);
      }
      if (indirect && std::fabs(np.x) > kHalfLength) {
        // onto the goal line, along the line from the ball
        const double tangent = (np.y - ball.y) / (np.x - ball.x);
        np.x = np.x > 0.0 ? kHalfLength : -kHalfLength;
        np.y = ball.y + tangent * (np.x - ball.x);
      }
      if (std::fabs(np.x) > max_x) {
        const double dy = std::fabs(r * std::sin(std::acos((max_x - std::fabs(ball.x)) / r)));
        np = {std::copysign(max_x, np.x), ball.y + std::copysign(dy + 1e-5, np.y - ball.y)};
      }
      if (std::fabs(np.y) > max_y) {
        const double dx = std::fabs(r * std::sin(std::acos((max_y - std::fabs(ball.y)) / r)));
        np = {ball.x + std::copysign(dx + 1e-5, np.x - ball.x), std::copysign(max_y, np.y)};
      }
      if (std::fabs(np.x) > max_x || std::fabs(np.y) > max_y) np = ball - (np - ball);
      p.pos = np;
      p.vel = {};
      p.accel = {};
      moved = true;
    }
    if (!moved) break;
    Collisions(params, w);
  }
}

// Referee::placePlayersInTheirField: before kick-off every player in its own half, the
// non-kick-off team outside the centre circle (positions only)
void PlacePlayersInTheirField(const Params& params, World& w) {
  const bool kick_off_offside = params.forbid_kick_off_offside != 0.0 && IsKickOff(w.play_mode);
  for (Player& p : w.players) {
    if (!p.enabled) continue;
    const double s = Sign(p.side);
    if (s * p.pos.x > 0.0) {
      if (kick_off_offside) {
        p.pos.x = -s * params.player_size;
      } else {
        const double x = w.rng.Uniform(-kHalfLength, 0.0);
        const double y = w.rng.Uniform(-kHalfWidth, kHalfWidth);
        p.pos = {s * x, y};
      }
    }
    if (p.side != w.kick_off_side) {
      const double r = Params::kCenterCircleRadius + params.player_size;
      if (p.pos.r() <= r) {
        const Vec2 d = p.pos == Vec2{} ? Vec2{kEps, kEps} : p.pos;  // CArea::nearestEdge
        p.pos = d.with_length(r);
      }
    }
  }
}

// Referee::awardDropBall
void DropBall(const Params& params, World& w, Vec2 pos) {
  w.ball_catcher = -1;
  pos = MoveOutOfPenalty(Side::kNeutral, TruncateToPitch(pos));
  PlaceBall(params, w, PlayMode::kDropBall, Side::kNeutral, pos);
  PlacePlayersInField(w);
  // never play on in a penalty mode (referee.cpp:255)
  if (!IsPenaltyShootOut(w.play_mode)) ChangePlayMode(params, w, PlayMode::kPlayOn);
}

// Referee::awardFreeKick
void AwardFreeKick(const Params& params, World& w, Side side, Vec2 pos) {
  pos = MoveOutOfPenalty(Opponent(side), TruncateToPitch(pos));
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kFreeKickLeft, PlayMode::kFreeKickRight), side, pos);
}

// Referee::awardGoalKick
void AwardGoalKick(const Params& params, World& w, Side side) {
  const double y =
      w.ball.pos.y > 0.0 ? Params::kGoalAreaWidth * 0.5 : -Params::kGoalAreaWidth * 0.5;
  const double x = (kHalfLength - Params::kGoalAreaLength) * (side == Side::kLeft ? -1.0 : 1.0);
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kGoalKickLeft, PlayMode::kGoalKickRight), side,
            {x, y});
}

// Referee::awardCornerKick
void AwardCornerKick(const Params& params, World& w, Side side) {
  const double y =
      w.ball.pos.y > 0.0 ? kHalfWidth - params.ckick_margin : -(kHalfWidth - params.ckick_margin);
  const double x = (kHalfLength - params.ckick_margin) * (side == Side::kLeft ? 1.0 : -1.0);
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kCornerKickLeft, PlayMode::kCornerKickRight), side,
            {x, y});
}

// Referee::awardKickIn
void AwardKickIn(const Params& params, World& w, Side side) {
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kKickInLeft, PlayMode::kKickInRight), side,
            TruncateToPitch(w.ball.pos));
}

// --- Stadium: every event goes to the sub-referees in the server's order (TimeRef,
// BallStuckRef, OffsideRef, FreeKickRef, TouchRef, CatchRef, FoulRef, IllegalDefenseRef,
// PenaltyRef; docs/rcssserver-rules.md §4). A sub-referee that does not answer an event is
// left out of its list. ---

// Stadium::changePlayMode
void ChangePlayMode(const Params& params, World& w, PlayMode mode) {
  w.play_mode = mode;
  // TimeRef, BallStuckRef: nothing kept here depends on the mode change yet
  offside_ref::PlayModeChange(params, w, mode);
  free_kick_ref::PlayModeChange(params, w, mode);
  touch_ref::PlayModeChange(params, w, mode);
  catch_ref::PlayModeChange(params, w, mode);
  foul_ref::PlayModeChange(params, w, mode);
  illegal_defense_ref::PlayModeChange(params, w, mode);
  penalty_ref::PlayModeChange(params, w, mode);
  // who takes the next set play (illegal_defense_l/r: the other team, stadium.cpp:1448)
  const Side taker = SetPlaySide(mode);
  if (taker != Side::kNeutral) w.kick_off_side = taker;
  if (mode == PlayMode::kIllegalDefenseLeft) w.kick_off_side = Side::kRight;
  if (mode == PlayMode::kIllegalDefenseRight) w.kick_off_side = Side::kLeft;
  if (mode == PlayMode::kDropBall) w.kick_off_side = Side::kNeutral;
}

// Stadium::placeBall
void PlaceBall(const Params& params, World& w, PlayMode mode, Side side, Vec2 pos) {
  w.ball.pos = pos;
  w.ball.vel = {};
  w.ball.accel = {};
  w.kick_off_side = side;
  if (mode == PlayMode::kNull) return;
  // never play_on or drop_ball in a penalty mode (stadium.cpp:1362)
  if (IsPenaltyShootOut(w.play_mode) &&
      (mode == PlayMode::kPlayOn || mode == PlayMode::kDropBall)) {
    return;
  }
  ChangePlayMode(params, w, mode);
}

// Stadium::collisions' and ballCaught's referee call. imbbop, not the server: when FreeKickRef
// calls a fault or re-awards a goal kick, the sub-referees after it are not told of the touch
// (the server tells all; issue 11 checks whether a trace can see it). Kept for bit-identity.
void RefereeBallTouched(const Params& params, World& w, int slot) {
  offside_ref::BallTouched(params, w, slot);
  if (!free_kick_ref::BallTouched(params, w, slot)) return;
  touch_ref::BallTouched(params, w, slot);
  catch_ref::BallTouched(params, w, slot);
}

// Stadium::kickTaken's referee call; the same early end as RefereeBallTouched.
// IllegalDefenseRef is always told (as in the server): it reads and writes only its own memory,
// so telling it first is telling it at its place.
void RefereeKickTaken(const Params& params, World& w, int slot, Events*) {
  const double accel = w.ball.accel.r();
  illegal_defense_ref::KickTaken(params, w, slot, accel);
  offside_ref::KickTaken(params, w, slot, accel);
  if (!free_kick_ref::KickTaken(params, w, slot, accel)) return;  // never in a penalty mode
  touch_ref::KickTaken(params, w, slot, accel);
  catch_ref::KickTaken(params, w, slot, accel);
  // FoulRef: a kick is no foul
  penalty_ref::KickTaken(params, w, slot, accel);
}

// Stadium::tackleTaken's referee call: every sub-referee but FoulRef answers it as a kick; all
// are told, as in the server (no early end: nothing older depends on it)
void RefereeTackleTaken(const Params& params, World& w, int slot, double accel, bool foul,
                        const ForcedDraws* forced) {
  offside_ref::KickTaken(params, w, slot, accel);
  free_kick_ref::KickTaken(params, w, slot, accel);
  touch_ref::KickTaken(params, w, slot, accel);
  catch_ref::KickTaken(params, w, slot, accel);
  foul_ref::TackleTaken(params, w, slot, foul, forced);
  illegal_defense_ref::KickTaken(params, w, slot, accel);
  penalty_ref::TackleTaken(params, w, slot, accel, foul, forced);
}

bool Draw(Rng& rng, double p, int forced) {
  if (forced >= 0 && p > 0.0 && p < 1.0) return forced != 0;
  return rng.Bernoulli(p);
}

// Stadium::failedKickTaken: only OffsideRef answers it
void RefereeFailedKickTaken(const Params& params, World& w, int slot) {
  offside_ref::FailedKickTaken(params, w, slot);
}

// Stadium::ballCaught
void RefereeBallCaught(const Params& params, World& w, int slot, Events* events) {
  if (events != nullptr) events->caught = true;
  Collisions(params, w);
  RefereeBallTouched(params, w, slot);
  catch_ref::BallCaught(params, w, slot);
  penalty_ref::BallCaught(params, w, slot);
  if (w.play_mode == PlayMode::kFreeKickLeft || w.play_mode == PlayMode::kFreeKickRight) {
    w.ball_catcher = slot;
  }
}

// Stadium::ballPunched's referee call: the touch, then PenaltyRef's ballPunched (= ballCaught).
// CatchRef::ballPunched (referee.cpp:2534: the handling and back-pass checks of a punch) is
// not simulated yet; the default catch_probability 1 never punches.
void RefereeBallPunched(const Params& params, World& w, int slot) {
  RefereeBallTouched(params, w, slot);
  penalty_ref::BallCaught(params, w, slot);
}

// Stadium::step's "all referees analyse"
void RefereeAnalyse(const Params& params, World& w, Events& ev) {
  time_ref::Analyse(params, w, ev);
  ball_stuck_ref::Analyse(params, w, ev);
  offside_ref::Analyse(params, w, ev);
  free_kick_ref::Analyse(params, w, ev);
  touch_ref::Analyse(params, w, ev);
  catch_ref::Analyse(params, w, ev);
  foul_ref::Analyse(params, w, ev);
  illegal_defense_ref::Analyse(params, w, ev);
  // KeepawayRef: keepaway is refused (Params::Validate)
  penalty_ref::Analyse(params, w, ev);
  ev.mode_after = w.play_mode;
}

}  // namespace imbbop::detail
