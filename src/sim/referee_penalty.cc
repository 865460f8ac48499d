// PenaltyRef (rcssserver src/referee.cpp:3094-4140, PenaltyRef): the penalty shoot-out after a
// final draw with penalty_shoot_outs on. A drawn goal (pen_side) and a drawn first taker; each
// penalty runs penalty_setup -> penalty_ready -> penalty_taken -> penalty_miss / penalty_score
// on timers (pen_setup_wait, pen_ready_wait, pen_taken_wait, pen_before_setup_wait), the teams
// alternating; pen_nr_kicks each, then sudden death up to pen_max_extra_kicks; the referee
// places badly placed players (pen_coach_moves_players) or calls a foul (the taker's team's
// foul is a miss, the other team's a goal). Memory: PenaltyRefState (the shoot-out score is
// the teams' penalty points, kept apart from World::score as the server's Team keeps them).
#include <cmath>
#include <limits>

#include "referee.h"

namespace imbbop::detail {
namespace penalty_ref {
namespace {

constexpr int kMaxPlayer = 11;  // MAX_PLAYER: a full set of takers starts again

bool IsSetup(PlayMode m) {
  return m == PlayMode::kPenaltySetupLeft || m == PlayMode::kPenaltySetupRight;
}
bool IsReady(PlayMode m) {
  return m == PlayMode::kPenaltyReadyLeft || m == PlayMode::kPenaltyReadyRight;
}
bool IsTaken(PlayMode m) {
  return m == PlayMode::kPenaltyTakenLeft || m == PlayMode::kPenaltyTakenRight;
}
bool IsOver(PlayMode m) {  // penalty_miss_l/r, penalty_score_l/r
  return m == PlayMode::kPenaltyMissLeft || m == PlayMode::kPenaltyMissRight ||
         m == PlayMode::kPenaltyScoreLeft || m == PlayMode::kPenaltyScoreRight;
}

bool HasTaken(const PenaltyRefState& r, Side side, int unum) {
  return (r.taken_by[TeamIndex(side)] >> unum & 1U) != 0;
}

// CArea::nearestEdge (object.cpp:154): p onto the circle (c, radius)
Vec2 NearestEdge(Vec2 c, double radius, Vec2 p) {
  Vec2 d = p - c;
  if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
  return c + d.with_length(radius);
}

// CArea::inArea (object.h:339)
bool InCircle(Vec2 c, double radius, Vec2 p) {
  return c.dist(p) <= radius;
}

// the centre circle a non-taker must stay in (KICK_OFF_CLEAR_DISTANCE - size, referee.cpp:3871)
double CenterRadius(const Params& params) {
  return Params::kKickOffClearDistance - params.player_size;
}

void CheckScore(const Params& params, World& w);

// PenaltyRef::penalty_init (referee.cpp:3644): the other team's turn, the ball on the spot
void Init(const Params& params, World& w) {
  PenaltyRefState& r = w.referee.penalty;
  r.taker_side = Opponent(r.taker_side);
  const double x = -Sign(r.pen_side) * (kHalfLength - params.pen_dist_x);
  PlaceBall(params, w,
            ForSide(r.taker_side, PlayMode::kPenaltySetupLeft, PlayMode::kPenaltySetupRight),
            Side::kNeutral, {x, 0.0});
}

// PenaltyRef::penalty_score (referee.cpp:3666)
void Score(const Params& params, World& w, Side side) {
  PenaltyRefState& r = w.referee.penalty;
  ChangePlayMode(params, w,
                 ForSide(side, PlayMode::kPenaltyScoreLeft, PlayMode::kPenaltyScoreRight));
  ++r.points[TeamIndex(side)];  // Team::setPenaltyScore
  ++r.taken[TeamIndex(side)];
  ++r.nr_taken;
  CheckScore(params, w);
}

// PenaltyRef::penalty_miss (referee.cpp:3685)
void Miss(const Params& params, World& w, Side side) {
  PenaltyRefState& r = w.referee.penalty;
  ChangePlayMode(params, w, ForSide(side, PlayMode::kPenaltyMissLeft, PlayMode::kPenaltyMissRight));
  ++r.nr_taken;
  ++r.taken[TeamIndex(side)];  // Team::setPenaltyMiss
  CheckScore(params, w);
}

// PenaltyRef::penalty_foul (referee.cpp:3705): the taker's team's foul is a miss, the other
// team's a goal for the taker's team
void Foul(const Params& params, World& w, Side side) {
  const Side taker = w.referee.penalty.taker_side;
  if (side == taker) {
    Miss(params, w, taker);
  } else {
    Score(params, w, Opponent(side));
  }
}

// PenaltyRef::penalty_check_score (referee.cpp:3731)
void CheckScore(const Params& params, World& w) {
  PenaltyRefState& r = w.referee.penalty;
  const int nr_kicks = static_cast<int>(params.pen_nr_kicks);
  const int max_extra = static_cast<int>(params.pen_max_extra_kicks);
  const int left = r.points[0];
  const int right = r.points[1];
  if (r.nr_taken > 2 * (max_extra + nr_kicks)) {
    // every kick taken (one more than both teams' share: the server's count): over; a coin
    // toss under pen_random_winner (referee.cpp:3745)
    if (params.pen_random_winner != 0.0) {
      r.coin_toss_winner = w.rng.Uniform() < 0.5 ? Side::kLeft : Side::kRight;
    }
    r.time_over = true;
  } else if (r.nr_taken > 2 * nr_kicks) {
    // sudden death: decided after each pair of kicks (referee.cpp:3767)
    if (r.nr_taken % 2 == 0 && left != right) r.time_over = true;
  } else {
    // the normal kicks: over once one team cannot catch up (referee.cpp:3790)
    const int pen_left = nr_kicks - r.nr_taken / 2;
    int max_left = left + pen_left;
    int max_right = right + pen_left;
    if (r.nr_taken % 2 == 1) {
      if (r.taker_side == Side::kLeft) {
        --max_left;
      } else if (r.taker_side == Side::kRight) {
        --max_right;
      }
    }
    if (max_left < right) {
      ChangePlayMode(params, w, PlayMode::kTimeOver);  // at once for right (referee.cpp:3815)
    } else if (max_right < left) {
      r.time_over = true;  // at the next analysis for left (referee.cpp:3825)
    }
  }
}

// PenaltyRef::getCandidateTaker (referee.cpp:4105): the taker team's player nearest the ball
// that has not taken a penalty yet, else its goalie (if it has not), else none
int CandidateTaker(const World& w) {
  const PenaltyRefState& r = w.referee.penalty;
  int candidate = -1;
  int goalie = -1;
  double min_dist2 = std::numeric_limits<double>::max();
  for (int i = 0; i < kMaxPlayers; ++i) {
    const Player& p = w.players[i];
    if (!p.enabled || p.side != r.taker_side) continue;
    if (HasTaken(r, p.side, p.unum)) continue;
    if (p.goalie) {
      goalie = i;
      continue;
    }
    const double d2 = p.pos.dist2(w.ball.pos);
    if (d2 < min_dist2) {
      min_dist2 = d2;
      candidate = i;
    }
  }
  return candidate >= 0 ? candidate : goalie;
}

// PenaltyRef::placeTakerTeamPlayers (referee.cpp:3991): the taker within 2 m of the ball
// (before the kick), the goalie within 2 m of its waiting place behind the goal line, the
// others in the centre circle (positions only, as Player::moveTo)
void PlaceTakerTeam(const Params& params, World& w) {
  const PenaltyRefState& r = w.referee.penalty;
  const bool taken = IsTaken(w.play_mode);
  const int taker = r.last_taker >= 0 ? r.last_taker : CandidateTaker(w);
  const double wait_x = -Sign(r.pen_side) * (kHalfLength + 2.0);
  for (int i = 0; i < kMaxPlayers; ++i) {
    Player& p = w.players[i];
    if (!p.enabled || p.side != r.taker_side) continue;
    if (i == taker) {
      if (!taken && p.pos.dist(w.ball.pos) > 2.0) p.pos = NearestEdge(w.ball.pos, 2.0, p.pos);
    } else if (p.goalie) {
      const Vec2 wait{wait_x, p.pos.y > 0.0 ? 25.0 : -25.0};
      if (!InCircle(wait, 2.0, p.pos)) p.pos = NearestEdge(wait, 2.0, p.pos);
    } else if (!InCircle({}, CenterRadius(params), p.pos)) {
      p.pos = NearestEdge({}, CenterRadius(params), p.pos);
    }
  }
}

// PenaltyRef::placeOtherTeamPlayers (referee.cpp:4051): the goalie back to 1.5 m behind the
// pen_max_goalie_dist_x line (before the kick), the others into the centre circle
void PlaceOtherTeam(const Params& params, World& w) {
  const PenaltyRefState& r = w.referee.penalty;
  const bool taken = IsTaken(w.play_mode);
  const double line = r.pen_side == Side::kLeft ? -kHalfLength + params.pen_max_goalie_dist_x
                                                : kHalfLength - params.pen_max_goalie_dist_x;
  for (Player& p : w.players) {
    if (!p.enabled || p.side == r.taker_side) continue;
    if (p.goalie) {
      if (taken) continue;
      if (r.pen_side == Side::kLeft) {
        if (p.pos.x - line > 0.0) p.pos = {line - 1.5, 0.0};
      } else if (p.pos.x - line < 0.0) {
        p.pos = {line + 1.5, 0.0};
      }
    } else if (!InCircle({}, CenterRadius(params), p.pos)) {
      p.pos = NearestEdge({}, CenterRadius(params), p.pos);
    }
  }
}

// PenaltyRef::penalty_place_all_players (referee.cpp:3978)
void PlaceAll(const Params& params, World& w, Side side) {
  if (side == w.referee.penalty.taker_side) {
    PlaceTakerTeam(params, w);
  } else {
    PlaceOtherTeam(params, w);
  }
}

// PenaltyRef::penalty_check_players (referee.cpp:3833): whether side's players stand where the
// current mode wants them
bool CheckPlayers(const Params& params, const World& w, Side side) {
  const PenaltyRefState& r = w.referee.penalty;
  const PlayMode pm = w.play_mode;
  if (IsOver(pm)) return true;
  int outside = 0;
  int outside_slot = -1;
  int goalie = -1;
  for (int i = 0; i < kMaxPlayers; ++i) {
    const Player& p = w.players[i];
    if (!p.enabled || p.side != side) continue;
    if (p.goalie) {
      goalie = i;  // the last one, as the server's loop keeps it
      continue;
    }
    if (!InCircle({}, CenterRadius(params), p.pos)) {
      ++outside;
      outside_slot = i;
    }
  }
  if (goalie < 0) return false;
  const Vec2 g = w.players[goalie].pos;
  bool ok = true;
  if (side == r.taker_side) {
    if (outside == 0) {
      // the goalie takes the penalty: in setup it must be within 2 m of the ball
      if (IsSetup(pm) && g.dist(w.ball.pos) <= 2.0) outside_slot = goalie;
    } else if (std::fabs(g.x) < kHalfLength - 1.5 ||
               std::fabs(g.y) < Params::kPenaltyAreaWidth / 2.0 - 1.5) {
      ok = false;  // the taker team's goalie must wait off the pitch, beside the goal
    } else if (outside > 1) {
      ok = false;  // only the taker may leave the centre circle
    } else if (IsSetup(pm) && outside == 1 && outside_slot >= 0 &&
               w.players[outside_slot].pos.dist(w.ball.pos) > 2.0) {
      ok = false;  // in setup the taker stands within 2 m of the ball
    }
  } else {
    // the defending goalie on its goal line (within pen_max_goalie_dist_x, between the
    // posts) until the kick; everybody else in the centre circle
    if (!IsTaken(pm) && (std::fabs(g.x) < kHalfLength - params.pen_max_goalie_dist_x ||
                         std::fabs(g.y) > params.goal_width * 0.5)) {
      ok = false;
    }
    if (outside != 0) ok = false;
  }
  // in setup a player who has taken a penalty cannot take another (until all have)
  if (ok && outside_slot >= 0) {
    const Player& o = w.players[outside_slot];
    if (((side == Side::kLeft && pm == PlayMode::kPenaltySetupLeft) ||
         (side == Side::kRight && pm == PlayMode::kPenaltySetupRight)) &&
        HasTaken(r, side, o.unum)) {
      ok = false;
    }
  }
  return ok;
}

// PenaltyRef::handleTimeout (referee.cpp:3239)
void HandleTimeout(const Params& params, World& w, bool left_ok, bool right_ok) {
  PenaltyRefState& r = w.referee.penalty;
  const PlayMode pm = w.play_mode;
  // the end of setup: badly placed players are placed, and ready follows
  if (params.pen_coach_moves_players != 0.0 && IsSetup(pm)) {
    if (!left_ok) PlaceAll(params, w, Side::kLeft);
    if (!right_ok) PlaceAll(params, w, Side::kRight);
    left_ok = right_ok = true;
  }
  if (IsOver(pm)) {
    Init(params, w);
  } else if (left_ok && right_ok) {
    if (pm == PlayMode::kPenaltySetupLeft) {
      ChangePlayMode(params, w, PlayMode::kPenaltyReadyLeft);
    } else if (pm == PlayMode::kPenaltySetupRight) {
      ChangePlayMode(params, w, PlayMode::kPenaltyReadyRight);
    } else if (pm == PlayMode::kPenaltyTakenLeft || pm == PlayMode::kPenaltyReadyLeft) {
      Miss(params, w, Side::kLeft);  // time up: missed
    } else if (pm == PlayMode::kPenaltyTakenRight || pm == PlayMode::kPenaltyReadyRight) {
      Miss(params, w, Side::kRight);
    }
  } else if (r.taker_side == Side::kLeft) {
    Foul(params, w, !left_ok ? Side::kLeft : Side::kRight);
  } else if (r.taker_side == Side::kRight) {
    Foul(params, w, !right_ok ? Side::kRight : Side::kLeft);
  }
}

// PenaltyRef::handleTimer (referee.cpp:3310)
void HandleTimer(const Params& params, World& w, bool left_ok, bool right_ok) {
  PenaltyRefState& r = w.referee.penalty;
  const PlayMode pm = w.play_mode;
  --r.timer;
  if (IsOver(pm)) {
    PlaceBall(params, w, PlayMode::kNull, r.taker_side, w.ball.pos);  // the ball frozen
    return;
  }
  if (left_ok && right_ok) {
    if (CrossGoalLine(params, r.pen_side, r.prev_ball_pos, w.ball.pos)) {
      if (pm == PlayMode::kPenaltyTakenLeft) {
        Score(params, w, Side::kLeft);
      } else if (pm == PlayMode::kPenaltyTakenRight) {
        Score(params, w, Side::kRight);
      }
      PlaceBall(params, w, PlayMode::kNull, r.pen_side, w.ball.pos);
    } else if (std::fabs(w.ball.pos.x) > kHalfLength + params.ball_size ||
               std::fabs(w.ball.pos.y) > kHalfWidth + params.ball_size) {
      PlaceBall(params, w, PlayMode::kNull, r.pen_side, w.ball.pos);
      if (pm == PlayMode::kPenaltyTakenLeft) {
        Miss(params, w, Side::kLeft);
      } else if (pm == PlayMode::kPenaltyTakenRight) {
        Miss(params, w, Side::kRight);
      }
    }
  } else if (IsReady(pm) || IsTaken(pm)) {
    // a misplaced player after setup: placed again, or a foul without the coach's moves
    if (params.pen_coach_moves_players != 0.0) {
      if (!left_ok) PlaceAll(params, w, Side::kLeft);
      if (!right_ok) PlaceAll(params, w, Side::kRight);
    } else if (r.taker_side == Side::kLeft) {
      Foul(params, w, !left_ok ? Side::kLeft : Side::kRight);
    } else if (r.taker_side == Side::kRight) {
      Foul(params, w, !right_ok ? Side::kRight : Side::kLeft);
    }
  }
}

// PenaltyRef::startPenaltyShootout (referee.cpp:3117): once, when normal and extra time are
// over with the match score level (or at once with no halves at all)
void Start(const Params& params, World& w) {
  PenaltyRefState& r = w.referee.penalty;
  if (r.started || params.penalty_shoot_outs == 0.0 || w.play_mode == PlayMode::kBeforeKickOff ||
      w.score[0] != w.score[1]) {
    return;
  }
  const int half = params.half_time_cycles();
  const int normal_halves = static_cast<int>(params.nr_normal_halfs);
  const int extra_halves = static_cast<int>(params.nr_extra_halfs);
  const bool over =
      half < 0 ? normal_halves + extra_halves == 0
               : w.time >= half * normal_halves + params.extra_half_time_cycles() * extra_halves;
  if (!over) return;
  r.pen_side = w.rng.Uniform() < 0.5 ? Side::kLeft : Side::kRight;  // the goal
  w.ball_catcher = -1;
  // the first taker: drawn, then switched by Init (referee.cpp:3146)
  r.taker_side = w.rng.Uniform() < 0.5 ? Side::kLeft : Side::kRight;
  // the goalie of the team whose goal is at the other end goes near the shoot-out's goal
  const Side far_side = Opponent(r.pen_side);
  for (Player& p : w.players) {
    if (p.enabled && p.side == far_side && p.goalie) {
      p.pos = {-Sign(r.pen_side) * (kHalfLength - 10.0), 10.0};
    }
  }
  Init(params, w);
  r.started = true;
}

// PenaltyRef::analyseImpl (referee.cpp:3175)
void AnalyseImpl(const Params& params, World& w) {
  PenaltyRefState& r = w.referee.penalty;
  if (!IsPenaltyShootOut(w.play_mode)) return;
  if (r.time_over) {
    ChangePlayMode(params, w, PlayMode::kTimeOver);
    return;
  }
  const PlayMode pm = w.play_mode;
  bool left_ok = CheckPlayers(params, w, Side::kLeft);
  bool right_ok = CheckPlayers(params, w, Side::kRight);
  // ready and taken: the referee keeps everybody placed
  if (params.pen_coach_moves_players != 0.0 && (IsReady(pm) || IsTaken(pm))) {
    if (!left_ok) PlaceAll(params, w, Side::kLeft);
    if (!right_ok) PlaceAll(params, w, Side::kRight);
    left_ok = right_ok = true;
  }
  if (r.timer < 0) return;  // "timer cannot be negative?" (negative waits are refused)
  if (r.timer == 0) {
    HandleTimeout(params, w, left_ok, right_ok);
  } else {
    HandleTimer(params, w, left_ok, right_ok);
  }
}

}  // namespace

void Analyse(const Params& params, World& w, Events&) {
  Start(params, w);
  AnalyseImpl(params, w);
  w.referee.penalty.prev_ball_pos = w.ball.pos;
}

void PlayModeChange(const Params& params, World& w, PlayMode mode) {
  // PenaltyRef::playModeChange (referee.cpp:3608): each penalty mode starts its timer
  if (!IsPenaltyShootOut(mode)) return;
  PenaltyRefState& r = w.referee.penalty;
  if (IsSetup(mode)) {
    r.last_taker = -1;
    r.timer = static_cast<int>(params.pen_setup_wait);
  } else if (IsReady(mode)) {
    r.last_taker = -1;
    r.timer = static_cast<int>(params.pen_ready_wait);
  } else if (IsTaken(mode)) {
    r.timer = static_cast<int>(params.pen_taken_wait);
  } else {
    r.last_taker = -1;
    r.timer = static_cast<int>(params.pen_before_setup_wait);
  }
}

void KickTaken(const Params& params, World& w, int slot, double /*accel*/) {
  // PenaltyRef::kickTaken (referee.cpp:3468)
  if (!IsPenaltyShootOut(w.play_mode)) return;
  PenaltyRefState& r = w.referee.penalty;
  const Player& k = w.players[slot];
  const Side taker = r.taker_side;
  if (w.ball_catcher >= 0) {
    // a kick and a catch in one cycle (the server logs it; Stadium::kickTaken has already
    // cleared the catcher, so this does not happen)
  } else if (IsSetup(w.play_mode)) {
    Foul(params, w, k.side);  // no kick in setup
  } else if (params.pen_allow_mult_kicks == 0.0 && IsTaken(w.play_mode) && k.side == taker) {
    Foul(params, w, taker);  // a second kick by the taker's team
  } else if (IsReady(w.play_mode) || IsTaken(w.play_mode)) {
    if (IsReady(w.play_mode) && k.side == taker && HasTaken(r, taker, k.unum)) {
      Foul(params, w, taker);  // this player has taken a penalty already
    } else if (r.last_taker >= 0 && w.players[r.last_taker].side == taker && r.last_taker != slot) {
      Foul(params, w, taker);  // another player of the taker's team kicked
    } else if (k.side != taker && !k.goalie) {
      Foul(params, w, Opponent(taker));  // a defending field player kicked
    } else {
      r.last_taker = slot;
    }
  }
  // the kick in ready starts the penalty; a kick that was not allowed does not move the ball
  if (w.play_mode == PlayMode::kPenaltyReadyLeft || w.play_mode == PlayMode::kPenaltyReadyRight) {
    const Side s = w.play_mode == PlayMode::kPenaltyReadyLeft ? Side::kLeft : Side::kRight;
    std::uint16_t& set = r.taken_by[TeamIndex(s)];
    set = static_cast<std::uint16_t>(set | (1U << k.unum));
    int n = 0;
    for (unsigned b = set; b != 0; b &= b - 1) ++n;
    if (n == kMaxPlayer) set = 0;
    ChangePlayMode(params, w,
                   ForSide(s, PlayMode::kPenaltyTakenLeft, PlayMode::kPenaltyTakenRight));
  } else if (!IsTaken(w.play_mode)) {
    PlaceBall(params, w, PlayMode::kNull, r.pen_side, w.ball.pos);
  }
}

void TackleTaken(const Params& params, World& w, int slot, double accel, bool foul,
                 const ForcedDraws* forced) {
  // PenaltyRef::tackleTaken (referee.cpp:3562): a foul the referee sees is a penalty foul,
  // any other tackle a kick
  if (!IsPenaltyShootOut(w.play_mode) || IsOver(w.play_mode)) return;
  const FoulCheck c = CheckFoul(params, w, slot, foul, forced);
  if (c.charge || c.yellow || c.red) {
    const Side taker = w.referee.penalty.taker_side;
    Foul(params, w, w.players[slot].side == taker ? taker : Opponent(taker));
  } else {
    KickTaken(params, w, slot, accel);
  }
}

void BallCaught(const Params& params, World& w, int slot) {
  // PenaltyRef::ballCaught (referee.cpp:3402); ballPunched is the same
  if (!IsPenaltyShootOut(w.play_mode)) return;
  const Player& g = w.players[slot];
  const PenaltyRefState& r = w.referee.penalty;
  if (IsTaken(w.play_mode)) {
    if (g.side == r.taker_side) {
      Foul(params, w, r.taker_side);  // the taker team's goalie caught it
    } else if (!InPenaltyArea(params, r.pen_side, w.ball.pos)) {
      Foul(params, w, Opponent(r.taker_side));  // caught outside the penalty area
    } else {
      Miss(params, w, r.taker_side);  // a save
    }
  } else if (IsReady(w.play_mode)) {
    Foul(params, w, g.side);
  }
  PlaceBall(params, w, PlayMode::kNull, Side::kNeutral, w.ball.pos);  // the ball frozen
}

}  // namespace penalty_ref

}  // namespace imbbop::detail
