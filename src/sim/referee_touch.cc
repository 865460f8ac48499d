// TouchRef (rcssserver src/referee.cpp): the last player to touch the ball, goals, and the
// ball over the goal line (corner or goal kick) or the touch line (kick-in or drop ball); the
// after-goal wait and the kick-off that ends it. Memory: TouchRefState.
#include <algorithm>
#include <cmath>

#include "referee.h"

namespace imbbop::detail::touch_ref {
namespace {

// TouchRef::checkGoal
bool CheckGoal(const Params& params, World& w, Events& ev) {
  if (IsAfterGoal(w.play_mode) || w.play_mode == PlayMode::kTimeOver) return false;
  // an indirect free kick's ball scores only after another player touched it
  if (w.referee.touch.indirect_mode) return false;
  if (std::fabs(w.ball.pos.x) <= kHalfLength + params.ball_size) return false;
  for (const Side conceding : {Side::kLeft, Side::kRight}) {
    const bool catcher_ok = w.ball_catcher < 0 || w.players[w.ball_catcher].side == conceding;
    if (!catcher_ok ||
        !CrossGoalLine(params, conceding, w.referee.touch.prev_ball_pos, w.ball.pos)) {
      continue;
    }
    const Side scorer = Opponent(conceding);
    // Stadium::score: a team with no player in the game gets no point (the goal still stands)
    const bool scorer_present =
        std::any_of(w.players.begin(), w.players.end(),
                    [&](const Player& p) { return p.enabled && p.side == scorer; });
    if (scorer_present) ++w.score[TeamIndex(scorer)];
    ev.goal = scorer;
    w.referee.touch.after_goal_time = 0;
    PlaceBall(params, w, PlayMode::kNull, conceding, w.ball.pos);
    ChangePlayMode(params, w, ForSide(scorer, PlayMode::kAfterGoalLeft, PlayMode::kAfterGoalRight));
    w.kick_off_side = conceding;
    return true;
  }
  return false;
}

// a touch of the ball by slot with push accel (m/cycle^2): within a cycle the strongest wins
void RecordTouch(const Params& params, World& w, int slot, double accel) {
  TouchRefState& r = w.referee.touch;
  if (std::fabs(w.ball.pos.x) > kHalfLength + params.ball_size) return;
  // a touch by anybody but the indirect free kick's kicker ends the indirect kick
  if (w.play_mode == PlayMode::kPlayOn && r.last_indirect_kicker >= 0 &&
      r.last_indirect_kicker != slot) {
    r.last_indirect_kicker = -1;
    r.indirect_mode = false;
  }
  if (r.indirect_mode) r.last_indirect_kicker = slot;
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

// TouchRef::analyseImpl
void AnalyseImpl(const Params& params, World& w, Events& ev) {
  if (IsPenaltyShootOut(w.play_mode)) return;  // referee.cpp:2097
  TouchRefState& r = w.referee.touch;
  if (w.play_mode == PlayMode::kAfterGoalLeft || w.play_mode == PlayMode::kAfterGoalRight) {
    if (++r.after_goal_time > kAfterGoalWait) {
      const Side kicker = w.play_mode == PlayMode::kAfterGoalLeft ? Side::kRight : Side::kLeft;
      PlaceBall(params, w, ForSide(kicker, PlayMode::kKickOffLeft, PlayMode::kKickOffRight), kicker,
                {0.0, 0.0});
      PlacePlayersInTheirField(params, w);
    }
    return;
  }
  if (CheckGoal(params, w, ev) || w.play_mode == PlayMode::kTimeOver) return;
  const Vec2 b = w.ball.pos;
  const int toucher = r.last_toucher;
  const Side side = toucher >= 0 ? w.players[toucher].side : Side::kNeutral;
  if (std::fabs(b.x) > kHalfLength + params.ball_size) {
    // over the goal line: the defender's touch gives a corner; a held ball is CatchRef's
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

}  // namespace

void Analyse(const Params& params, World& w, Events& ev) {
  AnalyseImpl(params, w, ev);
  w.referee.touch.prev_ball_pos = w.ball.pos;
}

void PlayModeChange(const Params&, World& w, PlayMode mode) {
  TouchRefState& r = w.referee.touch;
  // the toucher is forgotten, not the touch's time and push (TouchRef::playModeChange): a
  // weaker touch later in the same cycle does not become the last toucher
  if (mode != PlayMode::kPlayOn) r.last_toucher = -1;
  // an indirect free kick starts the indirect mode; any other stop but a drop ball ends it
  if (mode == PlayMode::kIndirectFreeKickLeft || mode == PlayMode::kIndirectFreeKickRight) {
    r.last_indirect_kicker = -1;
    r.indirect_mode = true;
  } else if (mode != PlayMode::kPlayOn && mode != PlayMode::kDropBall) {
    r.last_indirect_kicker = -1;
    r.indirect_mode = false;
  }
}

void KickTaken(const Params& params, World& w, int slot, double accel) {
  RecordTouch(params, w, slot, accel);
}

void BallTouched(const Params& params, World& w, int slot) {
  RecordTouch(params, w, slot, 0.0);
}

}  // namespace imbbop::detail::touch_ref
