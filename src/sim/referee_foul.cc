// FoulRef (rcssserver src/referee.cpp: Referee::checkFoul, FoulRef; src/stadium.cpp:
// yellowCard, redCard, punishFoulPlay; src/player.cpp: setFoulCharged, yellowCard, redCard,
// disable): a tackle that takes the ball from an opponent who could kick it is a foul if the
// referee sees it (foul_detect_probability), intentional ones (tackle POWER on) freeze the
// fouled player; cards; the foul_charge stoppage and its free kick. Memory: FoulRefState.
#include <cmath>

#include "referee.h"

namespace imbbop::detail::foul_ref {
namespace {

inline constexpr int kAfterFoulWait = 30;  // FoulRef::AFTER_FOUL_WAIT

// Referee::moveOutOfGoalArea: a point in side's goal area (both for kNeutral) to its front line
Vec2 MoveOutOfGoalArea(Side side, Vec2 p) {
  const double line = kHalfLength - Params::kGoalAreaLength;  // 47
  const double half_w = Params::kGoalAreaWidth * 0.5;
  if (side != Side::kRight && p.x <= -line && std::fabs(p.y) <= half_w) p.x = -line + kEps;
  if (side != Side::kLeft && p.x >= line && std::fabs(p.y) <= half_w) p.x = line - kEps;
  return p;
}

// Player::disable after a red card: out of the game, off the pitch at rest
void SendOff(World& w, int slot) {
  Player& p = w.players[slot];
  if (p.goalie && w.ball_catcher == slot) w.ball_catcher = -1;
  p.enabled = false;
  p.yellow_card = false;
  p.red_card = true;
  p.pos = {-(p.unum * 3.0 * Sign(p.side)), -kHalfWidth - 3.0};
  p.vel = {};
  p.accel = {};
  p.dash_pending = false;
}

// FoulRef::callFoul: the stoppage at the tackler's place, for the fouled side's free kick
void CallFoul(const Params& params, World& w, int slot) {
  const Player& t = w.players[slot];
  Vec2 pos = MoveOutOfGoalArea(Side::kNeutral, TruncateToPitch(t.pos));
  w.ball_catcher = -1;
  if (t.side == Side::kLeft) {
    pos = MoveOutOfPenalty(Side::kRight, pos);
    PlaceBall(params, w, PlayMode::kFoulChargeLeft, Side::kRight, pos);
  } else {
    pos = MoveOutOfPenalty(Side::kLeft, pos);
    PlaceBall(params, w, PlayMode::kFoulChargeRight, Side::kLeft, pos);
  }
  ++w.players[slot].foul_count;  // Stadium::punishFoulPlay
  w.referee.foul.after_foul_time = 0;
}

}  // namespace

void TackleTaken(const Params& params, World& w, int slot, bool foul, const ForcedDraws* forced) {
  if (IsPenaltyShootOut(w.play_mode)) return;  // referee.cpp:2758
  // Referee::checkFoul
  const FoulCheck c = CheckFoul(params, w, slot, foul, forced);
  const bool charge = c.charge, yellow = c.yellow, red = c.red;
  // FoulRef::tackleTaken: callRedCard, callYellowCard or callFoul
  if (!charge && !yellow && !red) return;
  CallFoul(params, w, slot);
  Player& t = w.players[slot];
  if (!t.enabled) return;
  if (red) {
    SendOff(w, slot);  // Stadium::redCard
  } else if (yellow) {
    // Stadium::yellowCard / Player::yellowCard: a second yellow card is a red card
    if (t.yellow_card) {
      SendOff(w, slot);
    } else {
      t.yellow_card = true;
    }
  }
}

void Analyse(const Params& params, World& w, Events&) {
  const PlayMode pm = w.play_mode;
  if (IsPenaltyShootOut(pm)) return;  // referee.cpp:2793
  Side fouler = Side::kNeutral;
  if (pm == PlayMode::kFoulChargeLeft || pm == PlayMode::kFoulPushLeft) fouler = Side::kLeft;
  if (pm == PlayMode::kFoulChargeRight || pm == PlayMode::kFoulPushRight) fouler = Side::kRight;
  if (fouler == Side::kNeutral) return;
  int& time = w.referee.foul.after_foul_time;
  ++time;
  // the fouling side cleared from the ball in the last CLEAR_PLAYER_TIME (5) cycles
  if (time > kClearPlayerTime) ClearPlayersFromBall(params, w, fouler);
  if (time > kAfterFoulWait) {
    const Side fouled = Opponent(fouler);
    ChangePlayMode(
        params, w,
        InPenaltyArea(params, fouler, w.ball.pos)
            ? ForSide(fouled, PlayMode::kIndirectFreeKickLeft, PlayMode::kIndirectFreeKickRight)
            : ForSide(fouled, PlayMode::kFreeKickLeft, PlayMode::kFreeKickRight));
  }
}

void PlayModeChange(const Params&, World& w, PlayMode mode) {
  if (mode == PlayMode::kFoulChargeLeft || mode == PlayMode::kFoulChargeRight ||
      mode == PlayMode::kFoulPushLeft || mode == PlayMode::kFoulPushRight) {
    w.referee.foul.after_foul_time = 0;
  }
}

}  // namespace imbbop::detail::foul_ref

namespace imbbop::detail {

// Referee::checkFoul (referee.cpp:802), FoulRef's and PenaltyRef's (FoulRef returns early in the
// shoot-out): the fouled opponents are charged (setFoulCharged), and the draws
FoulCheck CheckFoul(const Params& params, World& w, int slot, bool foul,
                    const ForcedDraws* forced) {
  const int f_foul = forced != nullptr ? forced->foul : -1;
  const int f_red = forced != nullptr ? forced->red : -1;
  FoulCheck c;
  const Player& tackler = w.players[slot];
  const Vec2 ball = w.ball.pos;
  const double ball_dist2 = tackler.pos.dist2(ball);
  const double ball_angle = (ball - tackler.pos).th();
  const double kickable = params.kickable_area();
  for (Player& p : w.players) {
    if (!p.enabled || p.side == tackler.side) continue;
    if (p.pos.dist2(ball) > kickable * kickable) continue;  // Player::ballKickable
    bool pre_check = false;
    if (foul) {
      p.foul_cycles = static_cast<int>(params.foul_cycles);  // Player::setFoulCharged
      p.command_done = true;
      if (Draw(w.rng, params.foul_detect_probability, f_foul)) pre_check = c.charge = true;
    }
    if (p.dash_cycles < 0) continue;  // Player::dashed
    Vec2 rel = p.pos - tackler.pos;
    if (rel.r2() > ball_dist2) continue;
    rel = rel.rotated(-ball_angle);
    if (rel.x < 0.0 || std::fabs(rel.y) > 2.0 * params.player_size) continue;
    if (std::fabs(NormalizeRad(p.body_rad - ball_angle)) > kPi * 0.5) continue;
    if (foul) {
      if (pre_check) {
        c.yellow = true;
        if (Draw(w.rng, params.red_card_probability, f_red)) {
          c.yellow = false;
          c.red = true;
        }
      }
    } else if (Draw(w.rng, params.foul_detect_probability, f_foul)) {
      c.charge = true;
      if (Draw(w.rng, params.red_card_probability, f_red)) c.yellow = true;
    }
  }
  return c;
}

}  // namespace imbbop::detail
