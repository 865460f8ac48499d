// The referee, as rcssserver 19's referees (src/referee.cpp) run it with default settings:
// goals, the ball out of play, set plays and their faults, catches, back passes, a stuck ball,
// players kept on the pitch and in their half before kick-off. Offside, fouls, halves and
// penalties are a later issue; their play modes already exist.
#include <algorithm>
#include <cmath>

#include "imbbop/sim/params.h"
#include "internal.h"

namespace imbbop::detail {
namespace {

constexpr double kHalfLength = Params::kPitchLength * 0.5;  // 52.5
constexpr double kHalfWidth = Params::kPitchWidth * 0.5;    // 34
constexpr int kAfterGoalWait = 50;    // cycles of goal_l/r before the kick-off
constexpr int kAfterFaultWait = 30;   // cycles of a fault's stoppage before the free kick
constexpr int kClearPlayerTime = 25;  // from this cycle of a stoppage, players are cleared

int TeamIndex(Side s) {
  return s == Side::kLeft ? 0 : 1;
}

PlayMode ForSide(Side s, PlayMode left, PlayMode right) {
  return s == Side::kLeft ? left : right;
}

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

bool IsGoalKick(PlayMode m) {
  return m == PlayMode::kGoalKickLeft || m == PlayMode::kGoalKickRight;
}
bool IsAfterGoal(PlayMode m) {
  return m == PlayMode::kAfterGoalLeft || m == PlayMode::kAfterGoalRight;
}
bool IsKickOff(PlayMode m) {
  return m == PlayMode::kKickOffLeft || m == PlayMode::kKickOffRight;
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

// Referee::clearPlayersFromBall: side's players (all for kNeutral) out of a circle around
// the ball, at rest
void ClearPlayersFromBall(const Params& params, World& w, Side side) {
  const double clear = Params::kKickOffClearDistance;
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
      if (p.pos.dist(ball) > r) continue;
      Vec2 d = p.pos - ball;
      if (d == Vec2{}) d = Vec2::FromPolar(1.0, w.rng.Uniform(-kPi, kPi));
      Vec2 np = ball + d.with_length(r + 1e-5);
      if (ball_at_corner && std::fabs(np.x) > kHalfLength && std::fabs(np.y) > kHalfWidth) {
        np = ball - (np - ball);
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
        Vec2 d = p.pos == Vec2{} ? Vec2{-s, 0.0} : p.pos;
        p.pos = d.with_length(r);
      }
    }
  }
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

void DropBall(const Params& params, World& w, Vec2 pos) {
  w.ball_catcher = -1;
  pos = MoveOutOfPenalty(Side::kNeutral, TruncateToPitch(pos));
  PlaceBall(params, w, PlayMode::kDropBall, Side::kNeutral, pos);
  PlacePlayersInField(w);
  ChangePlayMode(params, w, PlayMode::kPlayOn);
}

void AwardFreeKick(const Params& params, World& w, Side side, Vec2 pos) {
  pos = MoveOutOfPenalty(Opponent(side), TruncateToPitch(pos));
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kFreeKickLeft, PlayMode::kFreeKickRight), side, pos);
}

void CallCatchFault(const Params& params, World& w, Side side, Vec2 pos) {
  pos = MoveOutOfPenalty(side, TruncateToPitch(pos));
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kCatchFaultLeft, PlayMode::kCatchFaultRight),
            Opponent(side), pos);
  w.referee.catch_counter = 0;
}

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
  w.referee.catch_counter = 0;
  w.referee.last_passer = w.referee.before_passer = -1;
}

void CallFreeKickFault(const Params& params, World& w, Side side) {
  const Vec2 pos = MoveOutOfPenalty(side, TruncateToPitch(w.ball.pos));
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kFreeKickFaultLeft, PlayMode::kFreeKickFaultRight),
            Opponent(side), pos);
  w.referee.fault_counter = 0;
}

void AwardGoalKick(const Params& params, World& w, Side side) {
  const double y =
      w.ball.pos.y > 0.0 ? Params::kGoalAreaWidth * 0.5 : -Params::kGoalAreaWidth * 0.5;
  const double x = (kHalfLength - Params::kGoalAreaLength) * (side == Side::kLeft ? -1.0 : 1.0);
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kGoalKickLeft, PlayMode::kGoalKickRight), side,
            {x, y});
}

void AwardCornerKick(const Params& params, World& w, Side side) {
  const double y =
      w.ball.pos.y > 0.0 ? kHalfWidth - params.ckick_margin : -(kHalfWidth - params.ckick_margin);
  const double x = (kHalfLength - params.ckick_margin) * (side == Side::kLeft ? 1.0 : -1.0);
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kCornerKickLeft, PlayMode::kCornerKickRight), side,
            {x, y});
}

void AwardKickIn(const Params& params, World& w, Side side) {
  w.ball_catcher = -1;
  PlaceBall(params, w, ForSide(side, PlayMode::kKickInLeft, PlayMode::kKickInRight), side,
            TruncateToPitch(w.ball.pos));
}

// TouchRef::crossGoalLine: the ball entered side's goal between the posts in this step
bool CrossGoalLine(const Params& params, Side side, Vec2 prev, Vec2 cur) {
  const double line = kHalfLength + params.ball_size;
  if (prev.x == cur.x) return false;
  if (std::fabs(cur.x) <= line || std::fabs(prev.x) > line) return false;
  if (Sign(side) * cur.x >= 0.0) return false;
  const double post_y = params.goal_width * 0.5 + Params::kGoalPostRadius;
  if (std::fabs(prev.y) > post_y && std::fabs(prev.x) > kHalfLength) return false;
  const double x = line * -Sign(side);
  const double y = prev.y + (cur.y - prev.y) * (x - prev.x) / (cur.x - prev.x);
  return std::fabs(y) <= post_y;
}

// TouchRef::checkGoal
bool CheckGoal(const Params& params, World& w, Events& ev) {
  if (IsAfterGoal(w.play_mode) || w.play_mode == PlayMode::kTimeOver) return false;
  if (std::fabs(w.ball.pos.x) <= kHalfLength + params.ball_size) return false;
  for (const Side conceding : {Side::kLeft, Side::kRight}) {
    const bool catcher_ok = w.ball_catcher < 0 || w.players[w.ball_catcher].side == conceding;
    if (!catcher_ok || !CrossGoalLine(params, conceding, w.referee.prev_ball_pos, w.ball.pos)) {
      continue;
    }
    const Side scorer = Opponent(conceding);
    // Stadium::score: a team with no player in the game gets no point (the goal still stands)
    const bool scorer_present =
        std::any_of(w.players.begin(), w.players.end(),
                    [&](const Player& p) { return p.enabled && p.side == scorer; });
    if (scorer_present) ++w.score[TeamIndex(scorer)];
    ev.goal = scorer;
    w.referee.after_goal_time = 0;
    PlaceBall(params, w, PlayMode::kNull, conceding, w.ball.pos);
    ChangePlayMode(params, w, ForSide(scorer, PlayMode::kAfterGoalLeft, PlayMode::kAfterGoalRight));
    w.kick_off_side = conceding;
    return true;
  }
  return false;
}

// a touch of the ball by slot with push accel (TouchRef, FreeKickRef, CatchRef bookkeeping)
void RecordTouch(const Params& params, World& w, int slot, double accel) {
  RefereeState& r = w.referee;
  if (std::fabs(w.ball.pos.x) > kHalfLength + params.ball_size) return;
  if (r.last_touch_time == w.time) {
    if (r.last_touch_accel <= accel) {
      r.last_toucher = slot;
      r.last_touch_accel = accel;
    }
  } else {
    r.last_toucher = slot;
    r.last_touch_time = w.time;
    r.last_touch_accel = accel;
  }
}

void MarkTeamTouched(World& w, int slot) {
  RefereeState& r = w.referee;
  r.touched[TeamIndex(w.players[slot].side)] = true;
  if (r.touched[0] && r.touched[1]) r.last_passer = r.before_passer = -1;
}

}  // namespace

void ChangePlayMode(const Params& params, World& w, PlayMode mode) {
  w.play_mode = mode;
  RefereeState& r = w.referee;
  // FreeKickRef::playModeChange: set-play clearing and the drop-ball timer
  if (mode != PlayMode::kPlayOn) r.kick_taken = false;
  const Side taker = SetPlaySide(mode);
  if (taker != Side::kNeutral) ClearPlayersFromBall(params, w, Opponent(taker));
  if (mode == PlayMode::kDropBall) ClearPlayersFromBall(params, w, Side::kNeutral);
  if (IsGoalKick(mode) || IsFreeKickLike(mode)) {
    r.drop_timer = static_cast<int>(params.drop_ball_time);
  } else {
    r.drop_timer = -1;
  }
  if (mode == PlayMode::kFreeKickFaultLeft || mode == PlayMode::kFreeKickFaultRight) {
    w.ball_catcher = -1;
    r.fault_counter = 0;
  }
  // TouchRef: a new set play forgets the last toucher
  if (mode != PlayMode::kPlayOn) {
    r.last_toucher = -1;
    r.last_touch_time = -1;
  }
  // CatchRef: the back-pass memory ends with any stop
  if (mode != PlayMode::kPlayOn) r.last_passer = r.before_passer = -1;
  // Stadium::changePlayMode: who takes the next set play
  if (taker != Side::kNeutral) w.kick_off_side = taker;
  if (mode == PlayMode::kDropBall) w.kick_off_side = Side::kNeutral;
}

void PlaceBall(const Params& params, World& w, PlayMode mode, Side side, Vec2 pos) {
  w.ball.pos = pos;
  w.ball.vel = {};
  w.ball.accel = {};
  w.kick_off_side = side;
  if (mode != PlayMode::kNull) ChangePlayMode(params, w, mode);
}

void RefereeBallTouched(const Params& params, World& w, int slot) {
  RefereeState& r = w.referee;
  const Player& p = w.players[slot];
  // FreeKickRef::ballTouched
  if (IsGoalKick(w.play_mode) && p.side != SetPlaySide(w.play_mode)) {
    AwardGoalKick(params, w, Opponent(p.side));
    return;
  }
  if (r.kick_taken) {
    if (slot == r.taker) {
      if (params.free_kick_faults != 0.0 && p.counts.dash > r.taker_dashes) {
        CallFreeKickFault(params, w, p.side);
        return;
      }
    } else {
      r.kick_taken = false;
    }
  }
  RecordTouch(params, w, slot, 0.0);
  MarkTeamTouched(w, slot);
}

void RefereeKickTaken(const Params& params, World& w, int slot, Events*) {
  RefereeState& r = w.referee;
  const Player& p = w.players[slot];
  const double accel = w.ball.accel.r();
  // FreeKickRef::kickTaken
  const PlayMode m = w.play_mode;
  if (IsGoalKick(m)) {
    if (p.side != SetPlaySide(m)) {
      AwardGoalKick(params, w, Opponent(p.side));
      return;
    }
    if (r.kick_taken && slot == r.taker && p.counts.dash != r.taker_dashes &&
        params.free_kick_faults != 0.0) {
      CallFreeKickFault(params, w, p.side);
      return;
    }
    r.kick_taken = true;
    r.taker = slot;
    r.taker_dashes = p.counts.dash;
  } else if (m == PlayMode::kOffsideLeft || m == PlayMode::kOffsideRight) {
    // nothing: kicks do not restart play during an offside stoppage
  } else if (m != PlayMode::kPlayOn) {
    r.kick_taken = true;
    r.taker = slot;
    r.taker_dashes = p.counts.dash;
    ChangePlayMode(params, w, PlayMode::kPlayOn);
  } else if (r.kick_taken) {
    if (slot == r.taker) {
      if (params.free_kick_faults != 0.0 && p.counts.dash > r.taker_dashes) {
        CallFreeKickFault(params, w, p.side);
        return;
      }
    } else {
      r.kick_taken = false;
    }
  }
  // TouchRef: the kicker is the last toucher
  RecordTouch(params, w, slot, accel);
  // CatchRef: back-pass memory
  r.touched[TeamIndex(p.side)] = true;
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

void RefereeBallCaught(const Params& params, World& w, int slot, Events* events) {
  if (events != nullptr) events->caught = true;
  Collisions(params, w);
  RefereeBallTouched(params, w, slot);
  RefereeState& r = w.referee;
  const Player& g = w.players[slot];
  // CatchRef::ballCaught: the handling check, then the back-pass rule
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
  if (w.play_mode == PlayMode::kFreeKickLeft || w.play_mode == PlayMode::kFreeKickRight) {
    w.ball_catcher = slot;
  }
}

void RefereeAnalyse(const Params& params, World& w, Events& ev) {
  RefereeState& r = w.referee;
  // BallStuckRef
  if (params.ball_stuck_area > 0.0 && params.drop_ball_time > 0.0) {
    if (w.play_mode != PlayMode::kPlayOn) {
      r.stuck_anchor = w.ball.pos;
      r.stuck_cycles = 0;
    } else if (w.ball.pos.dist2(r.stuck_anchor) <=
               params.ball_stuck_area * params.ball_stuck_area) {
      if (++r.stuck_cycles >= static_cast<int>(params.drop_ball_time)) {
        r.stuck_anchor = w.ball.pos;
        r.stuck_cycles = 0;
        DropBall(params, w, w.ball.pos);
      }
    } else {
      r.stuck_anchor = w.ball.pos;
      r.stuck_cycles = 0;
    }
  }
  // OffsideRef's part that is here: before a kick-off everyone in their own half
  if ((w.play_mode == PlayMode::kBeforeKickOff || IsKickOff(w.play_mode)) &&
      params.forbid_kick_off_offside != 0.0) {
    PlacePlayersInTheirField(params, w);
  }
  // FreeKickRef::analyse
  const PlayMode pm = w.play_mode;
  bool freekick_done = false;
  if (pm == PlayMode::kFreeKickFaultLeft || pm == PlayMode::kFreeKickFaultRight) {
    const Side faulty = pm == PlayMode::kFreeKickFaultLeft ? Side::kLeft : Side::kRight;
    ++r.fault_counter;
    if (r.fault_counter > kClearPlayerTime) ClearPlayersFromBall(params, w, faulty);
    if (r.fault_counter > kAfterFaultWait) AwardFreeKick(params, w, Opponent(faulty), w.ball.pos);
    freekick_done = true;
  } else if (pm == PlayMode::kBackPassLeft || pm == PlayMode::kBackPassRight ||
             pm == PlayMode::kCatchFaultLeft || pm == PlayMode::kCatchFaultRight) {
    freekick_done = true;
  } else if (IsGoalKick(pm)) {
    PlacePlayersForGoalKick(params, w, SetPlaySide(pm));
    PlacePlayersInField(w);
    if (!InPenaltyArea(params, Side::kNeutral, w.ball.pos)) {
      ChangePlayMode(params, w, PlayMode::kPlayOn);
    } else if (r.drop_timer > -1 && --r.drop_timer <= 0) {
      DropBall(params, w, w.ball.pos);
    }
    freekick_done = true;
  }
  if (!freekick_done) {
    if (pm != PlayMode::kPlayOn && pm != PlayMode::kBeforeKickOff && !IsAfterGoal(pm) &&
        !IsStoppage(pm) && (w.ball.vel.x != 0.0 || w.ball.vel.y != 0.0)) {
      ChangePlayMode(params, w, PlayMode::kPlayOn);
    }
    PlacePlayersInField(w);
    if (pm != PlayMode::kPlayOn && !IsStoppage(pm) && !IsGoalKick(pm)) {
      ClearPlayersFromBall(params, w, Opponent(w.kick_off_side));
    }
    if (IsFreeKickLike(pm) && r.drop_timer > -1 && --r.drop_timer <= 0) {
      DropBall(params, w, w.ball.pos);
    }
  }
  // TouchRef::analyse
  if (w.play_mode == PlayMode::kAfterGoalLeft || w.play_mode == PlayMode::kAfterGoalRight) {
    if (++r.after_goal_time > kAfterGoalWait) {
      const Side kicker = w.play_mode == PlayMode::kAfterGoalLeft ? Side::kRight : Side::kLeft;
      PlaceBall(params, w, ForSide(kicker, PlayMode::kKickOffLeft, PlayMode::kKickOffRight), kicker,
                {0.0, 0.0});
      PlacePlayersInTheirField(params, w);
    }
  } else if (!CheckGoal(params, w, ev) && w.play_mode != PlayMode::kTimeOver) {
    const Vec2 b = w.ball.pos;
    const int toucher = r.last_toucher;
    const Side side = toucher >= 0 ? w.players[toucher].side : Side::kNeutral;
    if (std::fabs(b.x) > kHalfLength + params.ball_size) {
      const Side defender = b.x > 0.0 ? Side::kRight : Side::kLeft;
      if (side == defender) {
        AwardCornerKick(params, w, Opponent(defender));
        ev.out_of_play = true;
      } else if (w.ball_catcher < 0) {
        AwardGoalKick(params, w, defender);
        ev.out_of_play = true;
      }
    } else if (std::fabs(b.y) > kHalfWidth + params.ball_size) {
      ev.out_of_play = true;
      if (toucher < 0) {
        DropBall(params, w, b);
      } else {
        AwardKickIn(params, w, Opponent(side));
      }
    }
  }
  r.prev_ball_pos = w.ball.pos;
  // CatchRef::analyse
  r.touched = {false, false};
  const PlayMode cm = w.play_mode;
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
  if (w.ball_catcher >= 0 && !IsAfterGoal(w.play_mode) && w.play_mode != PlayMode::kTimeOver) {
    const Player& g = w.players[w.ball_catcher];
    if (!InPenaltyArea(params, g.side, w.ball.pos)) CallCatchFault(params, w, g.side, w.ball.pos);
  }
  ev.mode_after = w.play_mode;
}

}  // namespace imbbop::detail
