#include "imbbop/experiment/game.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "imbbop/agent/random_agent.h"
#include "imbbop/sim/step.h"

namespace imbbop::experiment {
namespace {

constexpr double kHalfLength = Params::kPitchLength * 0.5;
constexpr double kHalfWidth = Params::kPitchWidth * 0.5;
constexpr int kDefaultConnectWait = 300;  // rcssserver's connect_wait

std::string SideName(Side s) {
  return s == Side::kLeft ? "left" : "right";
}

// the connect_wait a server.conf gave (params.other), or rcssserver's default
int ConnectWaitOf(const Params& params) {
  for (const auto& [key, value] : params.other) {
    if (key != "server::connect_wait" && key != "connect_wait") continue;
    int v = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || ptr != value.data() + value.size()) {
      throw std::invalid_argument("game: connect_wait '" + value + "' is not a whole number");
    }
    return std::max(0, v);
  }
  return kDefaultConnectWait;
}

// which side a mode's _l / _r names (kNeutral for the others): the set plays' taking side
// (SetPlaySide), else the side the stoppage names
Side ModeSide(PlayMode m) {
  if (const Side s = SetPlaySide(m); s != Side::kNeutral) return s;
  switch (m) {
    case PlayMode::kAfterGoalLeft:
    case PlayMode::kOffsideLeft:
    case PlayMode::kBackPassLeft:
    case PlayMode::kFreeKickFaultLeft:
    case PlayMode::kCatchFaultLeft:
    case PlayMode::kFoulChargeLeft:
    case PlayMode::kFoulPushLeft:
    case PlayMode::kPenaltyMissLeft:
    case PlayMode::kPenaltyScoreLeft:
    case PlayMode::kIllegalDefenseLeft:
      return Side::kLeft;
    case PlayMode::kAfterGoalRight:
    case PlayMode::kOffsideRight:
    case PlayMode::kBackPassRight:
    case PlayMode::kFreeKickFaultRight:
    case PlayMode::kCatchFaultRight:
    case PlayMode::kFoulChargeRight:
    case PlayMode::kFoulPushRight:
    case PlayMode::kPenaltyMissRight:
    case PlayMode::kPenaltyScoreRight:
    case PlayMode::kIllegalDefenseRight:
      return Side::kRight;
    default:
      return Side::kNeutral;
  }
}

// the set plays: a taker kicks them off (FreeKickRef's drop-ball timer runs in them)
bool IsSetPlay(PlayMode m) {
  return SetPlaySide(m) != Side::kNeutral;
}

}  // namespace

std::string_view GameEventName(GameEventKind kind) {
  switch (kind) {
    case GameEventKind::kKickOff:
      return "kick_off";
    case GameEventKind::kGoal:
      return "goal";
    case GameEventKind::kOffside:
      return "offside";
    case GameEventKind::kFoul:
      return "foul";
    case GameEventKind::kYellowCard:
      return "yellow_card";
    case GameEventKind::kRedCard:
      return "red_card";
    case GameEventKind::kHalfTime:
      return "half_time";
    case GameEventKind::kTimeExtended:
      return "time_extended";
    case GameEventKind::kTimeOver:
      return "time_over";
    case GameEventKind::kKickIn:
      return "kick_in";
    case GameEventKind::kCornerKick:
      return "corner_kick";
    case GameEventKind::kGoalKick:
      return "goal_kick";
    case GameEventKind::kFreeKick:
      return "free_kick";
    case GameEventKind::kIndirectFreeKick:
      return "indirect_free_kick";
    case GameEventKind::kGoalieCatch:
      return "goalie_catch";
    case GameEventKind::kBackPass:
      return "back_pass";
    case GameEventKind::kFreeKickFault:
      return "free_kick_fault";
    case GameEventKind::kCatchFault:
      return "catch_fault";
    case GameEventKind::kDropBall:
      return "drop_ball";
    case GameEventKind::kPenaltyScore:
      return "penalty_score";
    case GameEventKind::kPenaltyMiss:
      return "penalty_miss";
    case GameEventKind::kIllegalDefence:
      return "illegal_defence";
  }
  return "?";
}

GameRunner::GameRunner(const Params& params, const GameTeam& left, const GameTeam& right,
                       const GameOptions& options)
    : params_(params) {
  params_.Validate();
  if (options.kick_off_wait < -1) {
    throw std::invalid_argument("game: kick_off_wait " + std::to_string(options.kick_off_wait) +
                                " is below -1 (-1: the parameters' kick_off_wait)");
  }
  if (options.connect_wait < -1) {
    throw std::invalid_argument("game: connect_wait " + std::to_string(options.connect_wait) +
                                " is below -1 (-1: the server's connect_wait)");
  }
  if (options.max_cycles == 0 || options.max_cycles < -1) {
    throw std::invalid_argument("game: max_cycles " + std::to_string(options.max_cycles) +
                                " must be positive (-1: the default cap)");
  }
  // the sides
  std::vector<std::pair<const agent::Agent*, std::string>> agents;  // agent, who plays it
  int n_players = 0;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const GameTeam& team = side == Side::kLeft ? left : right;
    const std::string who = "game: the " + SideName(side) + " team";
    if (team.players.empty()) throw std::invalid_argument(who + " has no players (1..11)");
    if (team.players.size() > static_cast<std::size_t>(kTeamSize)) {
      throw std::invalid_argument(who + " has " + std::to_string(team.players.size()) +
                                  " players (at most 11)");
    }
    std::array<bool, kTeamSize + 1> taken{};
    int goalie = 0;
    for (const GamePlayer& gp : team.players) {
      const std::string player = "game: " + SideName(side) + " player " + std::to_string(gp.unum);
      if (gp.unum < 1 || gp.unum > kTeamSize) {
        throw std::invalid_argument(player + ": a uniform number is 1..11");
      }
      if (taken[static_cast<std::size_t>(gp.unum)]) {
        throw std::invalid_argument(player + " is given twice");
      }
      taken[static_cast<std::size_t>(gp.unum)] = true;
      if (gp.goalie) {
        if (goalie != 0) {
          throw std::invalid_argument(who + " has two goalies (" + std::to_string(goalie) +
                                      " and " + std::to_string(gp.unum) + ")");
        }
        goalie = gp.unum;
      }
      if (gp.agent == nullptr) throw std::invalid_argument(player + " has no agent");
      if (!gp.agent->started()) {
        throw std::invalid_argument(player + "'s agent is not started (Agent::Start)");
      }
      const std::string label = SideName(side) + " " + std::to_string(gp.unum);
      for (const auto& [a, other] : agents) {
        if (a == gp.agent) {
          throw std::invalid_argument("game: one agent plays for " + other + " and " + label +
                                      " (an agent is one player)");
        }
      }
      agents.emplace_back(gp.agent, label);
      const Vec2 own = gp.start ? *gp.start : agent::KickOffSpot(gp.unum);
      if (!std::isfinite(own.x) || !std::isfinite(own.y) ||
          std::fabs(own.x) > kHalfLength + Params::kPitchMargin ||
          std::fabs(own.y) > kHalfWidth + Params::kPitchMargin) {
        throw std::invalid_argument(player + " starts at (" + std::to_string(own.x) + ", " +
                                    std::to_string(own.y) +
                                    "), outside the pitch and its 5 m margin");
      }
      ++n_players;
    }
  }
  // the world and the seats
  world_ = MakeWorld(params_, options.seed);
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const GameTeam& team = side == Side::kLeft ? left : right;
    const double s = Sign(side);
    for (const GamePlayer& gp : team.players) {
      const Vec2 own = gp.start ? *gp.start : agent::KickOffSpot(gp.unum);
      AddPlayer(params_, world_, side, gp.unum, gp.goalie, own * s,
                side == Side::kLeft ? 0.0 : 180.0);
      seats_.emplace_back(SlotOf(side, gp.unum), gp.agent);
      gp.agent->Reset();
    }
  }
  std::sort(seats_.begin(), seats_.end(),
            [](const agent::Seat& a, const agent::Seat& b) { return a.slot < b.slot; });
  full_teams_ = n_players == kMaxPlayers;
  // the auto mode's waits and the cap
  kick_off_wait_ = options.kick_off_wait >= 0
                       ? options.kick_off_wait
                       : std::max(0, static_cast<int>(params_.kick_off_wait));
  connect_wait_ = options.connect_wait >= 0 ? options.connect_wait : ConnectWaitOf(params_);
  kick_off_count_ = kick_off_wait_;
  connect_count_ = connect_wait_;
  if (options.max_cycles > 0) {
    max_cycles_ = options.max_cycles;
  } else {
    const std::int64_t halves = std::max(0, static_cast<int>(params_.nr_normal_halfs)) +
                                std::max(0, static_cast<int>(params_.nr_extra_halfs));
    const std::int64_t length = std::int64_t{std::max(0, params_.half_time_cycles())} *
                                    std::max(0, static_cast<int>(params_.nr_normal_halfs)) +
                                std::int64_t{std::max(0, params_.extra_half_time_cycles())} *
                                    std::max(0, static_cast<int>(params_.nr_extra_halfs)) +
                                2 * halves * std::max(kick_off_wait_, connect_wait_);
    max_cycles_ = std::max<std::int64_t>(10000, 10 * length);
  }
  See(world_.play_mode);
}

void GameRunner::Mark(Before& b) const {
  const World& w = world_;
  b.mode = w.play_mode;
  b.score = w.score;
  b.ball_catcher = w.ball_catcher;
  b.last_toucher = w.referee.touch.last_toucher;
  b.last_touch_time = w.referee.touch.last_touch_time;
  b.last_passer = w.referee.catch_.last_passer;
  b.half_time_count = w.referee.time.half_time_count;
  b.stuck_cycles = w.referee.ball_stuck.cycles;
  b.drop_timer = w.referee.free_kick.drop_timer;
  b.penalty_points = w.referee.penalty.points;
  b.penalty_taken = w.referee.penalty.taken;
  b.penalty_taker = w.referee.penalty.last_taker;
  b.n_candidates = w.referee.offside.n_candidates;
  std::copy_n(w.referee.offside.candidates.begin(), b.n_candidates, b.candidates);
  for (int s = 0; s < kMaxPlayers; ++s) {
    const Player& p = w.players[s];
    PlayerMark& m = b.players[s];
    m.enabled = p.enabled;
    m.yellow = p.yellow_card;
    m.red = p.red_card;
    m.foul_count = p.foul_count;
    m.foul_cycles = p.foul_cycles;
    m.kicks = p.counts.kick;
    m.tackles = p.counts.tackle;
    m.catches = p.counts.catch_;
    m.y = p.pos.y;
  }
}

void GameRunner::Add(GameEventKind kind, Side side, int player, int other, PlayMode mode) {
  events_.push_back({kind, world_.time, world_.stoppage_time, side, player, other, mode});
}

void GameRunner::Derive(const Before& b, const Events& ev) {
  const World& w = world_;
  const auto kicked = [&](int s) { return w.players[s].counts.kick > b.players[s].kicks; };
  const auto tackled = [&](int s) { return w.players[s].counts.tackle > b.players[s].tackles; };
  const auto caught = [&](int s) { return w.players[s].counts.catch_ > b.players[s].catches; };
  // side's goalie, preferring one that caught in this cycle; -1 if none
  const auto goalie_of = [&](Side side) {
    int any = -1;
    for (int s = SlotOf(side, 1); s < SlotOf(side, 1) + kTeamSize; ++s) {
      if (!w.players[s].goalie) continue;
      if (caught(s)) return s;
      if (any < 0) any = s;
    }
    return any;
  };

  // the set play in progress: its taker is the player FreeKickRef took the kick from, once
  // that player kicked (or, leaving the set play, tackled) in this cycle
  if (open_set_play_ >= 0 && events_[static_cast<std::size_t>(open_set_play_)].player < 0) {
    const int taker = w.referee.free_kick.taker;
    if (taker >= 0 && (kicked(taker) || (tackled(taker) && w.play_mode != b.mode))) {
      events_[static_cast<std::size_t>(open_set_play_)].player = taker;
    }
  }

  // a goal: the last toucher scored (this cycle's touch when there was one)
  if (ev.goal != Side::kNeutral) {
    int scorer = b.last_toucher;
    int kicker = -1, tackler = -1, bumper = -1;
    for (int s = 0; s < kMaxPlayers; ++s) {
      if (kicked(s) && kicker < 0) kicker = s;
      if (tackled(s) && tackler < 0) tackler = s;
      if (w.players[s].collided_ball && bumper < 0) bumper = s;
    }
    if (kicker >= 0) {
      scorer = kicker;
    } else if (tackler >= 0) {
      scorer = tackler;
    } else if (bumper >= 0) {
      scorer = bumper;
    }
    open_set_play_ = -1;
    Add(GameEventKind::kGoal, ev.goal, scorer, -1,
        ev.goal == Side::kLeft ? PlayMode::kAfterGoalLeft : PlayMode::kAfterGoalRight);
  }

  // fouls (FoulRef counts each called against the tackler), then cards
  bool foul_seen = false;
  for (int s = 0; s < kMaxPlayers; ++s) {
    if (w.players[s].foul_count <= b.players[s].foul_count) continue;
    const Side side = w.players[s].side;
    // an intentional foul froze the opponents at the ball for foul_cycles (one cycle of it
    // already spent by the step): the one it froze, if only one
    int victim = -1, frozen = 0;
    const int just_frozen = static_cast<int>(params_.foul_cycles) - 1;
    for (int o = SlotOf(Opponent(side), 1); o < SlotOf(Opponent(side), 1) + kTeamSize; ++o) {
      if (just_frozen >= 1 && w.players[o].foul_cycles == just_frozen) {
        victim = o;
        ++frozen;
      }
    }
    if (frozen != 1) victim = -1;
    open_set_play_ = -1;
    foul_seen = true;
    Add(GameEventKind::kFoul, side, s, victim,
        side == Side::kLeft ? PlayMode::kFoulChargeLeft : PlayMode::kFoulChargeRight);
  }
  for (int s = 0; s < kMaxPlayers; ++s) {
    const Player& p = w.players[s];
    if (p.red_card && !b.players[s].red) {
      Add(GameEventKind::kRedCard, p.side, s);
    } else if (p.yellow_card && !b.players[s].yellow) {
      Add(GameEventKind::kYellowCard, p.side, s);
    }
  }

  // a drop ball: Referee::awardDropBall puts the ball at rest and forgets the last toucher on
  // its way through drop_ball to play_on; nothing else leaves play_on so, except a ball that
  // has rested untouched since the last drop ball, which only BallStuckRef (its counter
  // restarting at drop_ball_time) or the touch line (out of play) drops again
  const TouchRefState& touch = w.referee.touch;
  if (w.play_mode == PlayMode::kPlayOn && touch.last_toucher < 0 && touch.last_touch_time < 0 &&
      w.ball.vel.x == 0.0 && w.ball.vel.y == 0.0) {
    const bool stuck = b.stuck_cycles + 1 >= static_cast<int>(params_.drop_ball_time) &&
                       w.referee.ball_stuck.cycles == 0;
    if (b.mode != PlayMode::kPlayOn || b.last_touch_time >= 0 || stuck || ev.out_of_play) {
      open_set_play_ = -1;
      Add(GameEventKind::kDropBall, Side::kNeutral, -1, -1, PlayMode::kDropBall);
      See(PlayMode::kDropBall);
    }
  }

  // the mode the cycle ended in, if new (or the same set play awarded again: its drop-ball
  // timer started again)
  // a shoot-out penalty decided: from PenaltyRef's counts, since the last one's score or miss
  // mode can pass within the cycle that ends the game
  const PenaltyRefState& pen = w.referee.penalty;
  for (const Side s : {Side::kLeft, Side::kRight}) {
    const std::size_t i = s == Side::kLeft ? 0 : 1;
    if (pen.taken[i] <= b.penalty_taken[i]) continue;
    const bool scored = pen.points[i] > b.penalty_points[i];
    const int taker = pen.last_taker >= 0 ? pen.last_taker : b.penalty_taker;
    Add(scored ? GameEventKind::kPenaltyScore : GameEventKind::kPenaltyMiss, s,
        taker >= 0 && w.players[taker].side == s ? taker : -1, -1,
        scored ? (i == 0 ? PlayMode::kPenaltyScoreLeft : PlayMode::kPenaltyScoreRight)
               : (i == 0 ? PlayMode::kPenaltyMissLeft : PlayMode::kPenaltyMissRight));
  }
  const PlayMode m = w.play_mode;
  const bool again = m == b.mode && IsSetPlay(m) && b.drop_timer >= 0 &&
                     w.referee.free_kick.drop_timer >= b.drop_timer;
  if (m == b.mode && !again) return;
  open_set_play_ = -1;
  const Side side = ModeSide(m);
  const auto set_play = [&](GameEventKind kind, int player = -1) {
    Add(kind, side, player, -1, m);
    open_set_play_ = static_cast<int>(events_.size()) - 1;
  };
  switch (m) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickOffRight:
      set_play(GameEventKind::kKickOff);
      break;
    case PlayMode::kKickInLeft:
    case PlayMode::kKickInRight:
      set_play(GameEventKind::kKickIn);
      break;
    case PlayMode::kCornerKickLeft:
    case PlayMode::kCornerKickRight:
      set_play(GameEventKind::kCornerKick);
      break;
    case PlayMode::kGoalKickLeft:
    case PlayMode::kGoalKickRight:
      set_play(GameEventKind::kGoalKick);
      break;
    case PlayMode::kFreeKickLeft:
    case PlayMode::kFreeKickRight:
      if (w.ball_catcher >= 0) {
        set_play(GameEventKind::kGoalieCatch, w.ball_catcher);
      } else {
        set_play(GameEventKind::kFreeKick);
      }
      break;
    case PlayMode::kIndirectFreeKickLeft:
    case PlayMode::kIndirectFreeKickRight:
      set_play(GameEventKind::kIndirectFreeKick);
      break;
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight: {
      // the marked player whose spot the call took; a player marked in this very cycle (a
      // team-mate's kick just before) by its y at the kick
      const Vec2 spot = w.referee.offside.offside_pos;
      int offender = -1;
      for (int i = 0; i < b.n_candidates && offender < 0; ++i) {
        if (b.candidates[i].pos == spot) offender = b.candidates[i].slot;
      }
      for (int s = SlotOf(side, 1); s < SlotOf(side, 1) + kTeamSize && offender < 0; ++s) {
        if (b.players[s].enabled && b.players[s].y == spot.y) offender = s;
      }
      Add(GameEventKind::kOffside, side, offender, -1, m);
      break;
    }
    case PlayMode::kBackPassLeft:
    case PlayMode::kBackPassRight:
      Add(GameEventKind::kBackPass, side, goalie_of(side), b.last_passer, m);
      break;
    case PlayMode::kFreeKickFaultLeft:
    case PlayMode::kFreeKickFaultRight:
      Add(GameEventKind::kFreeKickFault, side, w.referee.free_kick.taker, -1, m);
      break;
    case PlayMode::kCatchFaultLeft:
    case PlayMode::kCatchFaultRight: {
      const int g = b.ball_catcher >= 0 && w.players[b.ball_catcher].side == side ? b.ball_catcher
                                                                                  : goalie_of(side);
      Add(GameEventKind::kCatchFault, side, g, -1, m);
      break;
    }
    case PlayMode::kFoulChargeLeft:
    case PlayMode::kFoulChargeRight:
    case PlayMode::kFoulPushLeft:
    case PlayMode::kFoulPushRight:
      if (!foul_seen) Add(GameEventKind::kFoul, side, -1, -1, m);
      break;
    case PlayMode::kBeforeKickOff:
      if (w.referee.time.half_time_count > b.half_time_count) {
        const bool extra =
            w.referee.time.half_time_count >= static_cast<int>(params_.nr_normal_halfs);
        Add(extra ? GameEventKind::kTimeExtended : GameEventKind::kHalfTime, w.kick_off_side, -1,
            -1, m);
      }
      break;
    case PlayMode::kTimeOver:
      Add(GameEventKind::kTimeOver, Side::kNeutral, -1, -1, m);
      break;
    case PlayMode::kIllegalDefenseLeft:
    case PlayMode::kIllegalDefenseRight:
      Add(GameEventKind::kIllegalDefence, side, -1, -1, m);
      break;
    default:  // play_on; goal_l/r (the goal above); modes of referees the game does not run
      break;
  }
}

void GameRunner::StartKickOffIfDue() {
  // Stadium::checkAutoMode: counted after each step while the world waits before a kick-off
  // and the game is not over
  World& w = world_;
  const std::int64_t maximum =
      std::int64_t{params_.half_time_cycles()} * static_cast<int>(params_.nr_normal_halfs) +
      std::int64_t{params_.extra_half_time_cycles()} * static_cast<int>(params_.nr_extra_halfs);
  if (w.play_mode != PlayMode::kBeforeKickOff || w.time >= maximum) {
    kick_off_count_ = kick_off_wait_;
    connect_count_ = connect_wait_;
    return;
  }
  int enabled = 0;
  for (const Player& p : w.players) enabled += p.enabled ? 1 : 0;
  if (enabled == kMaxPlayers || w.time > 0) {
    if (kick_off_count_ > 0) --kick_off_count_;
  } else if (connect_count_ > 0) {
    --connect_count_;
  }
  if (kick_off_count_ > 0 && connect_count_ > 0) return;
  TrainerStart(params_, w);  // Stadium::kickOff
  if (w.play_mode == PlayMode::kKickOffLeft || w.play_mode == PlayMode::kKickOffRight) {
    See(w.play_mode);
    Add(GameEventKind::kKickOff, ModeSide(w.play_mode), -1, -1, w.play_mode);
    open_set_play_ = static_cast<int>(events_.size()) - 1;
  }
}

bool GameRunner::Cycle(GameObserver* observer) {
  if (over_) return false;
  Before b;
  Mark(b);
  const Events ev = agent::PlayCycle(params_, world_, seats_, commands_);
  ++cycles_;
  Derive(b, ev);
  See(world_.play_mode);
  if (world_.play_mode == PlayMode::kTimeOver) over_ = time_over_ = true;
  if (observer != nullptr) {
    observer->OnCycle(world_, std::span<const GameEvent>(events_).subspan(observed_));
  }
  observed_ = events_.size();
  if (!over_) StartKickOffIfDue();
  if (cycles_ >= max_cycles_) over_ = true;
  return true;
}

void GameRunner::Run(GameObserver* observer) {
  while (Cycle(observer)) {
  }
}

GameResult GameRunner::Result() const {
  GameResult r;
  r.world = world_;
  r.events = events_;
  r.cycles = cycles_;
  r.time_over = time_over_;
  r.modes_seen = modes_seen_;
  return r;
}

GameResult PlayGame(const Params& params, const GameTeam& left, const GameTeam& right,
                    const GameOptions& options, GameObserver* observer) {
  GameRunner game(params, left, right, options);
  game.Run(observer);
  return game.Result();
}

void GameRcgLog::OnCycle(const World& world, std::span<const GameEvent>) {
  // Logger::writeGameLog: nothing in before_kick_off, the time_over cycle once
  if (world.play_mode == PlayMode::kBeforeKickOff) return;
  if (world.play_mode == PlayMode::kTimeOver) {
    if (wrote_time_over_) return;
    wrote_time_over_ = true;
  }
  writer_.Write(world);
  ++shows_;
}

}  // namespace imbbop::experiment
