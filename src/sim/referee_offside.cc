// OffsideRef (rcssserver 19 src/referee.cpp, OffsideRef::*; rules in docs/rcssserver-rules.md,
// "Offside"). At every kick or touch the kicker's team-mates beyond the offside line (the
// second-last opponent or the ball, whichever is nearer the opponent goal, and never behind the
// halfway line) are marked with their offside spot; a marked player who then kicks or touches
// the ball, or misses a kick within offside_active_area_size of it, is offside: offside_l/r at
// the spot, 30 cycles of stoppage (the offside team cleared from the ball and kept
// offside_kick_margin behind the spot), then a free kick to the other team. Before and at
// kick-off every player is kept in its own half (forbid_kick_off_offside). Memory:
// OffsideRefState. Penalty shoot-outs (which skip all of this) are not simulated.
#include <algorithm>
#include <cmath>

#include "referee.h"

namespace imbbop::detail::offside_ref {
namespace {

// cycles of offside_l/r before the free kick (kClearPlayerTime is 30 - 5 for it too)
constexpr int kAfterOffsideWait = 30;
static_assert(kAfterOffsideWait == kAfterFaultWait);
// m, the offside team is kept this far from the spot (a constant in the server, not
// offside_active_area_size)
constexpr double kOffsideClearRadius = 2.5;

// OffsideRef::callOffside: the stoppage at r.offside_pos for the last kicker's opponents.
void CallOffside(const Params& params, World& w) {
  if (IsPenaltyShootOut(w.play_mode)) return;  // referee.cpp:1269
  OffsideRefState& r = w.referee.offside;
  if (r.last_kicker_side == Side::kNeutral) return;
  const Vec2 spot = r.offside_pos;
  // the free kick's place: a spot in or behind a goal area goes to the area's corner on the
  // spot's side; a spot outside the pitch shrunk by ckick_margin to that area's nearest edge
  const double ga_x = kHalfLength - Params::kGoalAreaLength;  // 47
  const double ga_y = Params::kGoalAreaWidth * 0.5;           // 9.16
  const bool in_goal_area_y = std::fabs(spot.y) <= ga_y;
  const double pt_x = (Params::kPitchLength - 2.0 * params.ckick_margin) * 0.5;
  const double pt_y = (Params::kPitchWidth - 2.0 * params.ckick_margin) * 0.5;
  Vec2 pos = spot;
  if (spot.x > kHalfLength || (spot.x >= ga_x && spot.x <= kHalfLength && in_goal_area_y)) {
    pos = {ga_x, spot.y > 0.0 ? ga_y : -ga_y};
  } else if (spot.x < -kHalfLength ||
             (spot.x <= -ga_x && spot.x >= -kHalfLength && in_goal_area_y)) {
    pos = {-ga_x, spot.y > 0.0 ? ga_y : -ga_y};
  } else if (std::fabs(spot.x) > pt_x || std::fabs(spot.y) > pt_y) {
    // RArea::nearestEdge: the nearer of the vertical and horizontal edges (ties: horizontal)
    const double dx = std::min(std::fabs(spot.x + pt_x), std::fabs(spot.x - pt_x));
    const double dy = std::min(std::fabs(spot.y + pt_y), std::fabs(spot.y - pt_y));
    if (dx < dy) {
      pos = {std::fabs(spot.x + pt_x) < std::fabs(spot.x - pt_x) ? -pt_x : pt_x,
             std::clamp(spot.y, -pt_y, pt_y)};
    } else {
      pos = {std::clamp(spot.x, -pt_x, pt_x),
             std::fabs(spot.y + pt_y) < std::fabs(spot.y - pt_y) ? -pt_y : pt_y};
    }
  }
  const Side offender = r.last_kicker_side;
  PlaceBall(params, w, ForSide(offender, PlayMode::kOffsideLeft, PlayMode::kOffsideRight),
            Opponent(offender), pos);
  w.ball_catcher = -1;
  r.n_candidates = 0;
  PlacePlayersInField(w);
  r.after_offside_time = 0;
}

// OffsideRef::checkPlayerAfterOffside: the offside team out of a 2.5 m circle around the spot,
// then back to offside_kick_margin behind it (positions only; velocities are kept).
void CheckPlayerAfterOffside(const Params& params, World& w) {
  const OffsideRefState& r = w.referee.offside;
  const Vec2 spot = r.offside_pos;
  const bool right = w.play_mode == PlayMode::kOffsideRight;
  const Side offender = right ? Side::kRight : Side::kLeft;
  // the offender's field: from the spot back to its own goal line, the pitch's width
  const double quarter = Params::kPitchLength / 4.0;
  const double center_x = right ? quarter + spot.x / 2.0 : -quarter + spot.x / 2.0;
  const double size_x = right ? kHalfLength - spot.x : kHalfLength + spot.x;
  const double left = center_x - size_x * 0.5;
  const double rightx = center_x + size_x * 0.5;
  const double top = -Params::kPitchWidth * 0.5;
  const double bottom = Params::kPitchWidth * 0.5;
  for (Player& p : w.players) {
    if (!p.enabled || p.side != offender) continue;
    if (spot.dist(p.pos) <= kOffsideClearRadius) {
      Vec2 d = p.pos - spot;
      if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
      const double k = kOffsideClearRadius / std::max(d.r(), kEps);
      p.pos = spot + Vec2{d.x * k, d.y * k};
    }
    if (!(p.pos.x >= left && p.pos.x <= rightx && p.pos.y >= top && p.pos.y <= bottom)) {
      // RArea::nearestVEdge, then offside_kick_margin further into the offender's field
      Vec2 edge{std::fabs(p.pos.x - left) < std::fabs(p.pos.x - rightx) ? left : rightx,
                std::clamp(p.pos.y, top, bottom)};
      edge.x += right ? params.offside_kick_margin : -params.offside_kick_margin;
      p.pos = edge;
    }
  }
}

// OffsideRef::setOffsideMark: a kick (accel > 0) or touch (accel 0) by slot.
void SetOffsideMark(const Params& params, World& w, int slot, double accel) {
  if (params.use_offside == 0.0) return;
  OffsideRefState& r = w.referee.offside;
  // a second kick or touch in the same cycle: nobody's kick, nobody offside
  if (r.last_kick_time == w.time && r.last_kick_stoppage_time == w.stoppage_time) {
    r.last_kicker_side = Side::kNeutral;
    r.n_candidates = 0;
    return;
  }
  if (r.last_kick_time != w.time) r.last_kick_accel = 0.0;
  r.last_kick_time = w.time;
  r.last_kick_stoppage_time = w.stoppage_time;
  const Player& kicker = w.players[slot];
  if (r.last_kick_accel < accel) {  // a touch (0) keeps the last kicker's side
    r.last_kicker_side = kicker.side;
    r.last_kick_accel = accel;
  }
  for (int i = 0; i < r.n_candidates; ++i) {
    if (r.candidates[i].slot == slot) {
      r.offside_pos = r.candidates[i].pos;
      CallOffside(params, w);
      return;
    }
  }
  r.n_candidates = 0;
  const PlayMode m = w.play_mode;
  if (IsGoalKick(m) || m == PlayMode::kKickInLeft || m == PlayMode::kKickInRight ||
      m == PlayMode::kCornerKickLeft || m == PlayMode::kCornerKickRight) {
    return;  // no offside from a goal kick, kick-in or corner kick
  }
  // in the kicker's attacking direction (s * x): the second-last opponent, never behind the
  // halfway line, or the ball if it is further forward
  const double s = Sign(kicker.side);
  // a candidate is beyond the line, and the line is never behind the ball: with no team-mate
  // beyond the ball (a breakaway's lone striker) there is none, and no line to find
  const double ball_x = s * w.ball.pos.x;
  const int mates = SlotOf(kicker.side, 1), opponents = SlotOf(Opponent(kicker.side), 1);
  bool any_beyond_ball = false;
  for (int i = mates; i < mates + kTeamSize && !any_beyond_ball; ++i) {
    const Player& p = w.players[i];
    any_beyond_ball = p.enabled && i != slot && s * p.pos.x > ball_x;
  }
  if (!any_beyond_ball) return;
  double first = 0.0;
  double second = 0.0;
  for (int i = opponents; i < opponents + kTeamSize; ++i) {
    const Player& p = w.players[i];
    if (!p.enabled) continue;
    const double x = s * p.pos.x;
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, ball_x);
  for (int i = mates; i < mates + kTeamSize; ++i) {
    const Player& p = w.players[i];
    if (!p.enabled || i == slot) continue;
    if (s * p.pos.x > line && r.n_candidates < kTeamSize) {
      r.candidates[r.n_candidates++] = {i, {s * line, p.pos.y}};
    }
  }
}

}  // namespace

void Analyse(const Params& params, World& w, Events&) {
  if (params.use_offside == 0.0) return;
  if (IsPenaltyShootOut(w.play_mode)) return;  // referee.cpp:1026
  const PlayMode m = w.play_mode;
  if (m == PlayMode::kBeforeKickOff || IsKickOff(m)) {
    if (params.forbid_kick_off_offside != 0.0) PlacePlayersInTheirField(params, w);
    return;
  }
  OffsideRefState& r = w.referee.offside;
  if (m == PlayMode::kOffsideLeft || m == PlayMode::kOffsideRight) {
    const Side offender = m == PlayMode::kOffsideLeft ? Side::kLeft : Side::kRight;
    ++r.after_offside_time;
    if (r.after_offside_time > kClearPlayerTime) {  // the last 5 of the 30 cycles
      ClearPlayersFromBall(params, w, offender);
    }
    CheckPlayerAfterOffside(params, w);
    if (r.after_offside_time > kAfterOffsideWait) {
      ChangePlayMode(params, w,
                     ForSide(offender, PlayMode::kFreeKickRight, PlayMode::kFreeKickLeft));
    }
    return;
  }
  if (m != PlayMode::kPlayOn) r.n_candidates = 0;
}

void PlayModeChange(const Params&, World& w, PlayMode mode) {
  if (mode != PlayMode::kPlayOn) w.referee.offside.n_candidates = 0;
}

void KickTaken(const Params& params, World& w, int slot, double accel) {
  SetOffsideMark(params, w, slot, accel);
}

// OffsideRef::checkIntentionalAction
void FailedKickTaken(const Params& params, World& w, int slot) {
  if (params.use_offside == 0.0) return;
  OffsideRefState& r = w.referee.offside;
  const double area = params.offside_active_area_size;
  for (int i = 0; i < r.n_candidates; ++i) {
    if (r.candidates[i].slot == slot && w.players[slot].pos.dist2(w.ball.pos) < area * area) {
      r.offside_pos = r.candidates[i].pos;
      CallOffside(params, w);
      return;
    }
  }
}

void BallTouched(const Params& params, World& w, int slot) {
  SetOffsideMark(params, w, slot, 0.0);
}

}  // namespace imbbop::detail::offside_ref
