// A match between two teams of eleven and its statistics (experiment/match.h): the recorder
// reads the world after each cycle, the runner's events and the players' decision reports.
#include "imbbop/experiment/match.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "imbbop/agent/formation.h"

namespace imbbop::experiment {
namespace {

constexpr double kHalfLength = Params::kPitchLength * 0.5;

std::size_t Index(Side s) {
  return s == Side::kLeft ? 0 : 1;
}

bool IsSetPlayEvent(GameEventKind k) {
  switch (k) {
    case GameEventKind::kKickOff:
    case GameEventKind::kKickIn:
    case GameEventKind::kCornerKick:
    case GameEventKind::kGoalKick:
    case GameEventKind::kFreeKick:
    case GameEventKind::kIndirectFreeKick:
    case GameEventKind::kGoalieCatch:
      return true;
    default:
      return false;
  }
}

bool IsOutOfPlayEvent(GameEventKind k) {
  return k == GameEventKind::kKickIn || k == GameEventKind::kCornerKick ||
         k == GameEventKind::kGoalKick;
}

std::string_view SideName(Side s) {
  return s == Side::kLeft ? "left" : s == Side::kRight ? "right" : "neutral";
}

nlohmann::json Margin(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

std::string_view BreakawayEndName(BreakawayEnd end) {
  switch (end) {
    case BreakawayEnd::kGoal:
      return "goal";
    case BreakawayEnd::kSaved:
      return "saved";
    case BreakawayEnd::kMissed:
      return "missed";
    case BreakawayEnd::kLost:
      return "lost";
    case BreakawayEnd::kOngoing:
      return "ongoing";
    case BreakawayEnd::kOther:
      return "other";
  }
  return "?";
}

int TeamStats::players_touched() const {
  return static_cast<int>(
      std::count_if(touches.begin(), touches.end(), [](int t) { return t > 0; }));
}

double MatchResult::ball_in_play() const {
  return play_cycles > 0 ? static_cast<double>(in_play_cycles) / static_cast<double>(play_cycles)
                         : 0.0;
}

bool ShotOnTarget(const Params& params, Vec2 pos, Vec2 vel, Side attacking) {
  if (attacking == Side::kNeutral) return false;
  const double s = Sign(attacking);
  // in the attacked goal's frame: the line at x = +kHalfLength, the ball wholly over it beyond
  // kHalfLength + ball_size (TouchRef's goal)
  const double x = pos.x * s, vx = vel.x * s, y = pos.y * s, vy = vel.y * s;
  const double over = kHalfLength + params.ball_size;
  if (x > over || vx <= 0.0 || !std::isfinite(x + vx + y + vy)) return false;
  const double decay = params.ball_decay;
  // the distance along x it still covers: vx (1 + decay + decay^2 + ...)
  if (decay < 1.0) {
    const double reach = vx / (1.0 - decay);
    if (x + reach < over) return false;
  }
  const double y_at_line = y + vy * (kHalfLength - x) / vx;
  return std::fabs(y_at_line) <= params.goal_width * 0.5 - params.ball_size;
}

MatchRecorder::MatchRecorder(const Params& params, const GameTeam& left, const GameTeam& right,
                             const World& start, bool keep_records, GameObserver* next,
                             bool annotate)
    : params_(params),
      kickable2_(params.kickable_area() * params.kickable_area()),
      keep_records_(keep_records),
      next_(next),
      annotate_(annotate) {
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const GameTeam& team = side == Side::kLeft ? left : right;
    for (const GamePlayer& gp : team.players) {
      if (gp.unum < 1 || gp.unum > kTeamSize || gp.agent == nullptr) continue;
      members_[static_cast<std::size_t>(SlotOf(side, gp.unum))] =
          dynamic_cast<const agent::TeamMember*>(gp.agent);
    }
  }
  prev_mode_ = start.play_mode;
  prev_time_ = start.time;
  last_time_ = start.time;
  prev_ball_ = start.ball.pos;
  prev_toucher_ = start.referee.touch.last_toucher;
  prev_touch_time_ = start.referee.touch.last_touch_time;
  for (std::size_t s = 0; s < kMaxPlayers; ++s) {
    prev_kicks_[s] = start.players[s].counts.kick;
    prev_tackles_[s] = start.players[s].counts.tackle;
    prev_catches_[s] = start.players[s].counts.catch_;
  }
  r_.score = start.score;
  if (keep_records_) {
    r_.shots.reserve(64);
    r_.passes.reserve(1024);
    r_.goals.reserve(16);
  }
}

void MatchRecorder::Annotate(const World& w, int slot, const agent::TeamDecision& d) {
  using agent::TeamAction;
  switch (d.action) {
    case TeamAction::kDribble:
    case TeamAction::kPass:
    case TeamAction::kShoot:
    case TeamAction::kBreakaway:
    case TeamAction::kClear:
    case TeamAction::kHold:
      break;
    default:
      return;  // not with the ball
  }
  const Player& p = w.players[static_cast<std::size_t>(slot)];
  const bool shot =
      d.action == TeamAction::kShoot || (d.action == TeamAction::kBreakaway && d.breakaway_shot);
  const Vec2 goal{Sign(p.side) * kHalfLength, 0.0};
  nlohmann::json c = {
      {"time", w.time},
      {"decided_on", prev_time_},
      {"holder", {{"side", p.side == Side::kLeft ? "l" : "r"}, {"unum", p.unum}}},
      {"decision", shot ? std::string("shoot") : std::string(agent::TeamActionName(d.action))},
      {"shot_margin", Margin(d.shot_margin)},
      {"pass_margin", Margin(d.pass_margin)},
      {"steal_margin", Margin(d.steal_margin)},
      {"goal_distance", (prev_ball_ - goal).r()},
      {"breakaway", d.breakaway},
      {"set_play", d.set_play},
      {"release", d.release}};
  if (d.kicked) {
    c["aim"] = {d.target.x, d.target.y};
    c["speed"] = d.speed;
  }
  if (d.action == TeamAction::kPass) c["receiver"] = d.receiver;
  if (d.better_shot > 0) c["better_shot"] = d.better_shot;
  annotation_cycles_.push_back(std::move(c));
}

void MatchRecorder::EndBreakaway(int side_index, BreakawayEnd end, int time) {
  Breakaway& b = breakaway_[static_cast<std::size_t>(side_index)];
  if (!b.open) return;
  if (keep_records_) {
    b.record.end = time;
    b.record.shot = b.shot;
    b.record.ending = end;
    r_.breakaways.push_back(b.record);
  }
  b = Breakaway{};
  ++r_.teams[static_cast<std::size_t>(side_index)].breakaway_ends[static_cast<std::size_t>(end)];
}

void MatchRecorder::OnCycle(const World& w, std::span<const GameEvent> events) {
  ++r_.cycles;
  const bool clock_ran = w.time > prev_time_;
  const bool play_on = w.play_mode == PlayMode::kPlayOn;
  const int toucher = w.referee.touch.last_toucher;
  if (clock_ran) {
    ++r_.play_cycles;
    if (play_on) {
      ++r_.in_play_cycles;
      if (toucher >= 0) ++r_.teams[Index(w.players[toucher].side)].possession_cycles;
    }
  }

  // who touched the ball in this cycle: a kick or a catch (the counters), the referee's new
  // last toucher (a tackle that took the ball, a collision, the strongest of several kicks)
  const int ref_touch = toucher >= 0 && (toucher != prev_toucher_ ||
                                         w.referee.touch.last_touch_time != prev_touch_time_)
                            ? toucher
                            : -1;
  std::array<bool, kMaxPlayers> touched{}, kicked{};
  for (int s = 0; s < kMaxPlayers; ++s) {
    const Player& p = w.players[static_cast<std::size_t>(s)];
    const auto i = static_cast<std::size_t>(s);
    kicked[i] = p.counts.kick > prev_kicks_[i];
    const bool caught = p.counts.catch_ > prev_catches_[i];
    const bool tackled = p.counts.tackle > prev_tackles_[i];
    touched[i] = kicked[i] || caught || s == ref_touch;
    if (kicked[i] || caught || (tackled && s == ref_touch)) {
      ++r_.teams[Index(p.side)].touches[static_cast<std::size_t>(p.unum - 1)];
    }
  }
  // the first player other than not_this to touch it (the referee's choice first), -1 if none
  const auto other_toucher = [&](int not_this) {
    if (ref_touch >= 0 && ref_touch != not_this) return ref_touch;
    for (int s = 0; s < kMaxPlayers; ++s) {
      if (s != not_this && touched[static_cast<std::size_t>(s)]) return s;
    }
    return -1;
  };

  // a shot or pass in flight ends at another player's touch
  const auto close_shot = [&](bool goal) {
    if (!shot_open_) return;
    if (goal) {
      shot_.goal = true;
      if (!shot_.on_target) {
        shot_.on_target = true;
        ++r_.teams[Index(shot_.side)].shots_on_target;
      }
    }
    if (shot_index_ >= 0) r_.shots[static_cast<std::size_t>(shot_index_)] = shot_;
    shot_open_ = false;
  };
  const auto close_pass = [&](bool completed) {
    if (!pass_open_) return;
    pass_.completed = completed;
    if (completed) ++r_.teams[Index(pass_.side)].passes_completed;
    if (pass_index_ >= 0) r_.passes[static_cast<std::size_t>(pass_index_)] = pass_;
    pass_open_ = false;
  };
  if (shot_open_ && other_toucher(shot_slot_) >= 0) close_shot(false);
  if (pass_open_) {
    const int t = other_toucher(pass_slot_);
    if (t >= 0) close_pass(w.players[static_cast<std::size_t>(t)].side == pass_.side);
  }

  // the decisions of this cycle: releases of shots and passes, breakaways reported
  std::array<bool, 2> breakaway_now{};
  std::array<int, 2> breakaway_holder{-1, -1};
  for (int s = 0; s < kMaxPlayers; ++s) {
    const agent::TeamMember* m = members_[static_cast<std::size_t>(s)];
    if (m == nullptr) continue;
    const agent::TeamDecision& d = m->last_decision();
    if (d.time != prev_time_) continue;  // not this cycle's (or never decided)
    const Player& p = w.players[static_cast<std::size_t>(s)];
    const std::size_t t = Index(p.side);
    if (d.breakaway && !breakaway_now[t]) {
      breakaway_now[t] = true;
      breakaway_holder[t] = s;
    }
    if (annotate_) Annotate(w, s, d);
    if (!d.release || !kicked[static_cast<std::size_t>(s)]) continue;
    // a release counts when the ball left with it: in play_on, still within the kicker's
    // kickable area after the cycle it did not (another player's kick or tackle in the same
    // cycle kept it, or the kick was too weak); nor does a kick of the shoot-out (its goal is
    // not the one the side attacks in play)
    if (play_on && w.ball.pos.dist2(p.pos) <= kickable2_) continue;
    if (IsPenaltyShootOut(prev_mode_)) continue;
    const bool is_shot = d.action == agent::TeamAction::kShoot ||
                         (d.action == agent::TeamAction::kBreakaway && d.breakaway_shot);
    if (is_shot) {
      close_shot(false);
      shot_ = MatchShot{};
      shot_.time = w.time;
      shot_.side = p.side;
      shot_.shooter = p.unum;
      shot_.breakaway = d.action == agent::TeamAction::kBreakaway;
      shot_.ball = prev_ball_;
      shot_.speed = d.speed;
      shot_.shot_margin = d.shot_margin;
      if (play_on) {
        shot_.on_target = ShotOnTarget(params_, w.ball.pos, w.ball.vel, p.side);
      } else {
        // the ball was placed (out of play in this very cycle): the decision's intended path
        const Vec2 dir = d.target - prev_ball_;
        const double len = dir.r();
        shot_.on_target =
            len > 0.0 && ShotOnTarget(params_, prev_ball_, dir * (d.speed / len), p.side);
      }
      TeamStats& ts = r_.teams[t];
      ++ts.shots;
      if (shot_.on_target) ++ts.shots_on_target;
      shot_open_ = true;
      shot_slot_ = s;
      shot_index_ = -1;
      if (keep_records_) {
        r_.shots.push_back(shot_);
        shot_index_ = static_cast<int>(r_.shots.size()) - 1;
      }
      if (breakaway_[t].open) breakaway_[t].shot = true;
    } else if (d.action == agent::TeamAction::kPass) {
      close_pass(false);
      pass_ = MatchPass{};
      pass_.time = w.time;
      pass_.side = p.side;
      pass_.passer = p.unum;
      pass_.receiver = d.receiver;
      pass_.pass_margin = d.pass_margin;
      ++r_.teams[t].passes;
      pass_open_ = true;
      pass_slot_ = s;
      pass_index_ = -1;
      if (keep_records_) {
        r_.passes.push_back(pass_);
        pass_index_ = static_cast<int>(r_.passes.size()) - 1;
      }
    }
  }

  // the events: goals, set plays, drop balls; what they end
  PlayMode mode_before = prev_mode_;
  for (const GameEvent& e : events) {
    if (e.kind == GameEventKind::kKickOff && mode_before == PlayMode::kBeforeKickOff) {
      mode_before = e.mode;  // the runner started it after the previous cycle
    }
    const std::size_t t = e.side == Side::kNeutral ? 0 : Index(e.side);
    switch (e.kind) {
      case GameEventKind::kGoal: {
        ++r_.score[t];
        ++r_.teams[t].goals;
        MatchGoal g;
        g.time = e.time;
        g.side = e.side;
        if (e.player >= 0) {
          const Player& p = w.players[static_cast<std::size_t>(e.player)];
          g.scorer = p.unum;
          g.own_goal = p.side != e.side;
        }
        if (g.own_goal) ++r_.teams[1 - t].own_goals;
        g.from_breakaway = breakaway_[t].open;
        if (keep_records_) r_.goals.push_back(g);
        close_shot(shot_open_ && shot_.side == e.side);
        close_pass(false);
        EndBreakaway(static_cast<int>(t), BreakawayEnd::kGoal, w.time);
        EndBreakaway(static_cast<int>(1 - t), BreakawayEnd::kOther, w.time);
        break;
      }
      case GameEventKind::kDropBall: {
        ++r_.drop_balls;
        const Side set_play = SetPlaySide(mode_before);
        if (set_play != Side::kNeutral) ++r_.teams[Index(set_play)].set_plays_dropped;
        close_shot(false);
        close_pass(false);
        EndBreakaway(0, BreakawayEnd::kOther, w.time);
        EndBreakaway(1, BreakawayEnd::kOther, w.time);
        break;
      }
      case GameEventKind::kTimeOver:
        close_shot(false);
        close_pass(false);
        EndBreakaway(0, BreakawayEnd::kOngoing, w.time);
        EndBreakaway(1, BreakawayEnd::kOngoing, w.time);
        break;
      case GameEventKind::kYellowCard:
      case GameEventKind::kRedCard:
        break;
      default:
        if (IsSetPlayEvent(e.kind)) ++r_.teams[t].set_plays;
        close_shot(false);
        close_pass(false);
        for (std::size_t b = 0; b < 2; ++b) {
          if (!breakaway_[b].open) continue;
          const Side own = b == 0 ? Side::kLeft : Side::kRight;
          BreakawayEnd end = BreakawayEnd::kOther;
          if (e.kind == GameEventKind::kGoalieCatch && e.side == Opponent(own)) {
            end = BreakawayEnd::kSaved;
          } else if (IsOutOfPlayEvent(e.kind) ||
                     (IsSetPlayEvent(e.kind) && e.side == Opponent(own) && breakaway_[b].shot)) {
            end = BreakawayEnd::kMissed;
          }
          EndBreakaway(static_cast<int>(b), end, w.time);
        }
        break;
    }
  }
  // a change of mode away from play_on ends what is in flight (the events name most)
  if (!play_on) {
    close_shot(false);
    close_pass(false);
  }

  // breakaways: an opponent's touch loses it, a team-mate's touch (not on breakaway) ends it;
  // a new one starts when the side reports it after a cycle it did not
  for (std::size_t b = 0; b < 2; ++b) {
    const Side own = b == 0 ? Side::kLeft : Side::kRight;
    Breakaway& br = breakaway_[b];
    if (br.open) {
      bool lost = false, other = false;
      int taker = -1;
      for (int s = 0; s < kMaxPlayers; ++s) {
        if (!touched[static_cast<std::size_t>(s)]) continue;
        if (w.players[static_cast<std::size_t>(s)].side != own) {
          lost = true;
          if (taker < 0 || s == ref_touch) taker = s;
        } else if (s != br.holder && s != breakaway_holder[b]) {
          other = true;
        }
      }
      if (lost) {
        const Player& p = w.players[static_cast<std::size_t>(taker)];
        br.record.lost_to = p.unum;
        br.record.to_goalie = p.goalie;
        EndBreakaway(static_cast<int>(b), p.goalie ? BreakawayEnd::kSaved : BreakawayEnd::kLost,
                     w.time);
      } else if (other) {
        EndBreakaway(static_cast<int>(b), BreakawayEnd::kOther, w.time);
      } else if (breakaway_holder[b] >= 0) {
        br.holder = breakaway_holder[b];
      }
    }
    if (breakaway_now[b] && !prev_breakaway_[b] && !br.open && play_on) {
      br = Breakaway{};
      br.open = true;
      br.holder = breakaway_holder[b];
      br.record.start = w.time;
      br.record.side = own;
      br.record.holder = w.players[static_cast<std::size_t>(br.holder)].unum;
      ++r_.teams[b].breakaways;
    }
    prev_breakaway_[b] = breakaway_now[b];
  }

  if (w.play_mode == PlayMode::kTimeOver) r_.time_over = true;
  // what the next cycle compares
  prev_mode_ = w.play_mode;
  prev_time_ = w.time;
  last_time_ = w.time;
  prev_ball_ = w.ball.pos;
  prev_toucher_ = toucher;
  prev_touch_time_ = w.referee.touch.last_touch_time;
  for (std::size_t s = 0; s < kMaxPlayers; ++s) {
    prev_kicks_[s] = w.players[s].counts.kick;
    prev_tackles_[s] = w.players[s].counts.tackle;
    prev_catches_[s] = w.players[s].counts.catch_;
  }
  if (next_ != nullptr) next_->OnCycle(w, events);
}

MatchResult MatchRecorder::Result() const {
  MatchResult r = r_;
  for (std::size_t b = 0; b < 2; ++b) {
    if (breakaway_[b].open && keep_records_) {
      MatchBreakaway m = breakaway_[b].record;
      m.end = last_time_;
      m.shot = breakaway_[b].shot;
      m.ending = BreakawayEnd::kOngoing;
      r.breakaways.push_back(m);
    }
  }
  if (annotate_) {
    r.annotations = {{"format", "imbbop-annotations"},
                     {"version", 1},
                     {"striker", ""},
                     {"goalie", ""},
                     {"thresholds", nlohmann::json::object()},
                     {"cycles", annotation_cycles_}};
  }
  for (std::size_t b = 0; b < 2; ++b) {
    if (breakaway_[b].open) {
      ++r.teams[b].breakaway_ends[static_cast<std::size_t>(BreakawayEnd::kOngoing)];
    }
  }
  return r;
}

nlohmann::json MatchResultJson(const MatchResult& r) {
  using nlohmann::json;
  json j;
  j["left"] = r.left;
  j["right"] = r.right;
  j["seed"] = r.seed;
  j["score"] = {r.score[0], r.score[1]};
  j["cycles"] = r.cycles;
  j["play_cycles"] = r.play_cycles;
  j["in_play_cycles"] = r.in_play_cycles;
  j["ball_in_play"] = r.ball_in_play();
  j["drop_balls"] = r.drop_balls;
  j["time_over"] = r.time_over;
  json teams = json::array();
  for (const TeamStats& t : r.teams) {
    json ends = json::object();
    for (std::size_t e = 0; e < t.breakaway_ends.size(); ++e) {
      ends[std::string(BreakawayEndName(static_cast<BreakawayEnd>(e)))] = t.breakaway_ends[e];
    }
    teams.push_back({{"goals", t.goals},
                     {"own_goals", t.own_goals},
                     {"shots", t.shots},
                     {"shots_on_target", t.shots_on_target},
                     {"passes", t.passes},
                     {"passes_completed", t.passes_completed},
                     {"breakaways", t.breakaways},
                     {"breakaway_ends", ends},
                     {"possession_cycles", t.possession_cycles},
                     {"touches", t.touches},
                     {"players_touched", t.players_touched()},
                     {"set_plays", t.set_plays},
                     {"set_plays_dropped", t.set_plays_dropped}});
  }
  j["teams"] = teams;
  json goals = json::array();
  for (const MatchGoal& g : r.goals) {
    goals.push_back({{"time", g.time},
                     {"side", SideName(g.side)},
                     {"scorer", g.scorer},
                     {"own_goal", g.own_goal},
                     {"from_breakaway", g.from_breakaway}});
  }
  j["goals"] = goals;
  json shots = json::array();
  for (const MatchShot& s : r.shots) {
    shots.push_back({{"time", s.time},
                     {"side", SideName(s.side)},
                     {"shooter", s.shooter},
                     {"breakaway", s.breakaway},
                     {"ball", {s.ball.x, s.ball.y}},
                     {"speed", s.speed},
                     {"shot_margin", Margin(s.shot_margin)},
                     {"on_target", s.on_target},
                     {"goal", s.goal}});
  }
  j["shots"] = shots;
  json passes = json::array();
  for (const MatchPass& p : r.passes) {
    passes.push_back({{"time", p.time},
                      {"side", SideName(p.side)},
                      {"passer", p.passer},
                      {"receiver", p.receiver},
                      {"pass_margin", Margin(p.pass_margin)},
                      {"completed", p.completed}});
  }
  j["passes"] = passes;
  json breakaways = json::array();
  for (const MatchBreakaway& b : r.breakaways) {
    breakaways.push_back({{"start", b.start},
                          {"end", b.end},
                          {"side", SideName(b.side)},
                          {"holder", b.holder},
                          {"shot", b.shot},
                          {"ending", BreakawayEndName(b.ending)},
                          {"lost_to", b.lost_to},
                          {"to_goalie", b.to_goalie}});
  }
  j["breakaways"] = breakaways;
  return j;
}

std::string MatchTeamName(const agent::TeamSpec& spec) {
  std::string out;
  for (const char c : spec.Label()) {
    if (c == ')') continue;
    out += c == '(' || c == ',' || c == '=' || c == ' ' ? '_' : c;
  }
  return out;
}

MatchResult PlayMatch(const Params& params, const agent::TeamSpec& left,
                      const agent::TeamSpec& right, const MatchOptions& options,
                      GameObserver* observer) {
  const std::vector<std::unique_ptr<agent::Agent>> left_agents = agent::MakeTeam(left, params);
  const std::vector<std::unique_ptr<agent::Agent>> right_agents = agent::MakeTeam(right, params);
  const agent::Formation formation = agent::Formation::CMUnitedLike();
  GameTeam teams[2] = {{MatchTeamName(left), {}}, {MatchTeamName(right), {}}};
  for (std::size_t t = 0; t < 2; ++t) {
    const auto& agents = t == 0 ? left_agents : right_agents;
    for (int unum = 1; unum <= kTeamSize && unum <= static_cast<int>(agents.size()); ++unum) {
      // the left side kicks off the first half
      teams[t].players.push_back({unum, unum == 1, agents[static_cast<std::size_t>(unum - 1)].get(),
                                  formation.KickOffPosition(unum, t == 0)});
    }
  }
  GameOptions game = options.game;
  game.seed = options.seed;
  GameRunner runner(params, teams[0], teams[1], game);
  MatchRecorder recorder(params, teams[0], teams[1], runner.world(), options.keep_records, observer,
                         options.annotate);
  runner.Run(&recorder);
  MatchResult r = recorder.Result();
  r.left = left.ToString();
  r.right = right.ToString();
  if (options.annotate) {
    r.annotations["teams"] = {{"left", r.left}, {"right", r.right}};
    r.annotations["seed"] = r.seed;
  }
  r.seed = options.seed;
  return r;
}

}  // namespace imbbop::experiment
