#include "imbbop/io/trace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <utility>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "imbbop/io/escape.h"
#include "imbbop/io/input_file.h"
#include "imbbop/io/limits.h"
#include "imbbop/io/protocol.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/step.h"

namespace imbbop::io {
namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  // the path and what (which may quote the trace) escaped: one line, bounded
  throw TraceError(
      fmt::format("{}:{}: {}", Escaped(path), line, Escaped(what, limits::kMaxMessageChars)));
}

// j[key], or nullptr when j is not an object or has no key (a const operator[] on a missing key
// would read past the object)
const json* Field(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

// j[key], which must be present
const json& Need(const json& j, const char* key, const std::string& path, int line) {
  const json* f = Field(j, key);
  if (f == nullptr) Fail(path, line, fmt::format("missing '{}'", key));
  return *f;
}

double Num(const json& j, const char* key, const std::string& path, int line,
           const std::string& who = std::string()) {
  const json* f = Field(j, key);
  if (f == nullptr || !f->is_number())
    Fail(path, line, fmt::format("{}missing number '{}'", who, key));
  return f->get<double>();
}

// j as an int, which must be a whole number in lo..hi: checked before any conversion, so that
// 4294967297 does not wrap to 1, 1.5 is not truncated and 1e300 is not cast (undefined)
int Int(const json& j, const std::string& what, int lo, int hi, const std::string& path, int line) {
  bool ok = false;
  std::int64_t v = 0;
  if (j.is_number_unsigned()) {
    const std::uint64_t u = j.get<std::uint64_t>();
    ok = hi >= 0 && u <= static_cast<std::uint64_t>(hi);
    v = ok ? static_cast<std::int64_t>(u) : 0;
    ok = ok && v >= lo;
  } else if (j.is_number_integer()) {
    v = j.get<std::int64_t>();
    ok = v >= lo && v <= hi;
  } else if (j.is_number_float()) {
    const double d = j.get<double>();
    ok = d >= lo && d <= hi && d == std::floor(d);
    v = ok ? static_cast<std::int64_t>(d) : 0;
  }
  if (!ok) Fail(path, line, fmt::format("'{}' is not an integer in {}..{}", what, lo, hi));
  return static_cast<int>(v);
}

bool Bool(const json& j, const char* key, const std::string& path, int line,
          const std::string& who) {
  const json* f = Field(j, key);
  if (f == nullptr) return false;
  if (!f->is_boolean()) Fail(path, line, fmt::format("{}'{}' is not true or false", who, key));
  return f->get<bool>();
}

// a pair of numbers [x, y]; j may be nullptr (missing)
Vec2 Pair(const json* j, const std::string& path, int line, const std::string& what) {
  if (j == nullptr || !j->is_array() || j->size() < 2 || !(*j)[0].is_number() ||
      !(*j)[1].is_number()) {
    Fail(path, line, fmt::format("'{}' is missing or not a pair of numbers [x, y]", what));
  }
  return {(*j)[0].get<double>(), (*j)[1].get<double>()};
}

// x, y, vx, vy of the ball; j may be nullptr (missing)
std::array<double, 4> Ball(const json* j, const std::string& path, int line, const char* what) {
  if (j == nullptr || !j->is_array() || j->size() != 4 ||
      !std::all_of(j->begin(), j->end(), [](const json& v) { return v.is_number(); })) {
    Fail(path, line, fmt::format("'{}' is missing or not 4 numbers [x, y, vx, vy]", what));
  }
  return {(*j)[0].get<double>(), (*j)[1].get<double>(), (*j)[2].get<double>(),
          (*j)[3].get<double>()};
}

constexpr int kMaxInt = std::numeric_limits<int>::max();

TraceState ReadState(const json& j, const std::map<std::string, int>& slots,
                     const std::string& path, int line) {
  TraceState s;
  const json* pmode = Field(j, "pmode");
  if (pmode == nullptr || !pmode->is_string()) Fail(path, line, "missing 'pmode'");
  s.pmode_name = pmode->get<std::string>();
  const auto mode = ParsePlayMode(s.pmode_name);
  if (!mode) Fail(path, line, fmt::format("unknown play mode '{}'", s.pmode_name));
  s.pmode = *mode;
  if (const json* t = Field(j, "t_next")) {
    s.t = Int(*t, "t_next", 0, kMaxInt, path, line);
  } else if (const json* t0 = Field(j, "t")) {
    s.t = Int(*t0, "t", 0, kMaxInt, path, line);
  }
  if (const json* score = Field(j, "score")) {
    if (!score->is_array() || score->size() != 2) Fail(path, line, "'score' is not [left, right]");
    s.score = {Int((*score)[0], "score", 0, kMaxInt, path, line),
               Int((*score)[1], "score", 0, kMaxInt, path, line)};
  }
  const std::array<double, 4> b = Ball(Field(j, "ball"), path, line, "ball");
  s.ball_pos = {b[0], b[1]};
  s.ball_vel = {b[2], b[3]};
  const json* players = Field(j, "players");
  if (players == nullptr || !players->is_object()) Fail(path, line, "missing 'players'");
  for (const auto& [key, p] : players->items()) {
    const auto it = slots.find(key);
    if (it == slots.end()) Fail(path, line, fmt::format("player '{}' is not a client", key));
    const std::string who = fmt::format("player '{}': ", key);
    if (!p.is_object()) Fail(path, line, who + "not an object");
    TracePlayer tp;
    tp.slot = it->second;
    tp.pos = Pair(Field(p, "pos"), path, line, who + "pos");
    tp.vel = Pair(Field(p, "vel"), path, line, who + "vel");
    tp.body = Num(p, "body", path, line, who);
    tp.neck = Num(p, "neck", path, line, who);
    tp.stamina = Num(p, "stamina", path, line, who);
    tp.effort = Num(p, "effort", path, line, who);
    tp.recovery = Num(p, "recovery", path, line, who);
    tp.capacity = Num(p, "capacity", path, line, who);
    tp.goalie = Bool(p, "goalie", path, line, who);
    tp.kicked = Bool(p, "kicked", path, line, who);
    if (const json* counts = Field(p, "counts"); counts != nullptr) {
      if (!counts->is_object()) Fail(path, line, who + "'counts' is not an object");
      auto count = [&](const char* name) {
        const json* n = Field(*counts, name);
        if (n == nullptr) Fail(path, line, fmt::format("{}counts: missing '{}'", who, name));
        return Int(*n, who + "counts " + name, 0, kMaxInt, path, line);
      };
      tp.counts.kick = count("kick");
      tp.counts.dash = count("dash");
      tp.counts.turn = count("turn");
      tp.counts.catch_ = count("catch");
      tp.counts.move = count("move");
      tp.counts.turn_neck = count("turn_neck");
      tp.counts.change_view = count("change_view");
      tp.has_counts = true;
    }
    s.players.push_back(tp);
  }
  return s;
}

// one line as JSON, nested at most kMaxJsonDepth deep (checked while parsing, before anything
// recursive such as dump() or a copy can touch it)
json ParseRecord(std::string_view text, const std::string& path, int line) {
  try {
    return json::parse(text, [&](int depth, json::parse_event_t event, json&) {
      if ((event == json::parse_event_t::object_start ||
           event == json::parse_event_t::array_start) &&
          depth >= limits::kMaxJsonDepth) {
        Fail(path, line, fmt::format("JSON nested deeper than {} levels", limits::kMaxJsonDepth));
      }
      return true;
    });
  } catch (const json::exception& e) {
    // a syntax error, or a number beyond double (out_of_range 406)
    Fail(path, line, fmt::format("not a JSON line ({})", e.what()));
  }
}

}  // namespace

Trace LoadTrace(const std::string& path) {
  // a regular file of at most kMaxTraceBytes, opened without blocking
  std::string contents;
  try {
    contents = ReadInputFile(path, limits::kMaxTraceBytes);
  } catch (const InputFileError& e) {
    throw TraceError(e.what());
  }
  return ParseTrace(contents, path);
}

Trace ParseTrace(std::string_view contents, const std::string& path) {
  Trace tr;
  tr.path = path;
  std::map<std::string, int> slots;
  int line = 0;
  bool have_header = false, have_initial = false;
  for (std::size_t at = 0; at < contents.size();) {
    std::size_t end = contents.find('\n', at);
    if (end == std::string_view::npos) end = contents.size();
    const std::string_view text = contents.substr(at, end - at);
    at = end + 1;
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const json j = ParseRecord(text, path, line);
    const json* kind_field = Field(j, "kind");
    if (kind_field == nullptr || !kind_field->is_string()) Fail(path, line, "record has no 'kind'");
    try {
      const std::string kind = kind_field->get<std::string>();
      if (kind == "header") {
        if (have_header) Fail(path, line, "a second header record");
        have_header = true;
        tr.header_line = line;
        tr.scenario = j.value("scenario", std::string());
        tr.description = j.value("description", std::string());
        if (const json* opts = Field(j, "server_options")) {
          if (!opts->is_object()) Fail(path, line, "'server_options' is not an object");
          for (const auto& [k, v] : opts->items()) {
            tr.server_options.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
          }
        }
        const json* clients = Field(j, "clients");
        if (clients == nullptr || !clients->is_array()) Fail(path, line, "no 'clients'");
        for (const json& c : *clients) {
          TraceClient tc;
          tc.key = c.at("key").get<std::string>();
          tc.team = c.at("team").get<std::string>();
          const std::string side = c.at("side").get<std::string>();
          if (side != "l" && side != "r") Fail(path, line, fmt::format("bad side '{}'", side));
          tc.side = side == "l" ? Side::kLeft : Side::kRight;
          tc.unum = Int(c.at("unum"), "unum", 1, kTeamSize, path, line);
          tc.goalie = Bool(c, "goalie", path, line, fmt::format("client '{}': ", tc.key));
          tc.slot = SlotOf(tc.side, tc.unum);
          if (slots.count(tc.key) != 0) {
            Fail(path, line, fmt::format("client '{}' is listed twice", tc.key));
          }
          for (const TraceClient& o : tr.clients) {
            if (o.slot == tc.slot) {
              Fail(path, line,
                   fmt::format("clients '{}' and '{}' are the same player {} {} (listed twice)",
                               o.key, tc.key, side, tc.unum));
            }
          }
          slots[tc.key] = tc.slot;
          tr.clients.push_back(tc);
        }
      } else if (kind == "initial") {
        if (!have_header) Fail(path, line, "'initial' before 'header'");
        if (have_initial) Fail(path, line, "a second initial record");
        have_initial = true;
        tr.initial_line = line;
        tr.initial = ReadState(j, slots, path, line);
        const json* setup = Field(j, "setup");
        const json* before = Field(j, "state_before_setup");
        if (setup != nullptr && setup->is_array() && before != nullptr) {
          for (const json& st : *setup) tr.setup.push_back(st.at("cmd").get<std::string>());
          const json& b = *before;
          if (!b.is_object()) Fail(path, line, "'state_before_setup' is not an object");
          tr.before_setup_pmode = b.value("pmode", std::string());
          const std::array<double, 4> ball =
              Ball(Field(b, "ball"), path, line, "state_before_setup ball");
          tr.before_setup_ball.assign(ball.begin(), ball.end());
          const json& players = Need(b, "players", path, line);
          if (!players.is_object())
            Fail(path, line, "'state_before_setup' players is not an object");
          for (const auto& [key, pj] : players.items()) {
            const auto it = slots.find(key);
            if (it == slots.end())
              Fail(path, line, fmt::format("player '{}' is not a client", key));
            const std::string who = fmt::format("state_before_setup player '{}': ", key);
            if (!pj.is_object()) Fail(path, line, who + "not an object");
            TracePlayer tp;
            tp.slot = it->second;
            tp.pos = Pair(Field(pj, "pos"), path, line, who + "pos");
            tp.vel = Pair(Field(pj, "vel"), path, line, who + "vel");
            tp.body = Field(pj, "body") != nullptr ? Num(pj, "body", path, line, who) : 0.0;
            tr.before_setup_players.push_back(tp);
          }
        }
      } else if (kind == "cycle") {
        if (!have_initial) Fail(path, line, "'cycle' before 'initial'");
        TraceCycle c;
        c.line = line;
        c.step = Int(Need(j, "step", path, line), "step", 0, kMaxInt, path, line);
        c.t = Int(Need(j, "t", path, line), "t", 0, kMaxInt, path, line);
        c.t_next = Int(Need(j, "t_next", path, line), "t_next", 0, kMaxInt, path, line);
        if (const json* trainer = Field(j, "trainer"); trainer != nullptr && trainer->is_array()) {
          for (const json& t : *trainer) {
            c.trainer.push_back(t.is_object() ? t.at("cmd").get<std::string>()
                                              : t.get<std::string>());
          }
        }
        // the clients' commands in the order the driver sent them
        std::vector<std::string> order;
        if (const json* o = Field(j, "command_order")) order = o->get<std::vector<std::string>>();
        for (std::size_t i = 0; i < order.size(); ++i) {
          if (std::find(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(i), order[i]) !=
              order.begin() + static_cast<std::ptrdiff_t>(i)) {
            Fail(path, line,
                 fmt::format("client '{}' is named twice in 'command_order'", order[i]));
          }
        }
        const json& cmds = Need(j, "commands", path, line);
        if (!cmds.is_object()) Fail(path, line, "'commands' is not an object");
        for (const auto& [key, list] : cmds.items()) {
          if (std::find(order.begin(), order.end(), key) == order.end()) order.push_back(key);
        }
        for (const std::string& key : order) {
          const auto it = slots.find(key);
          if (it == slots.end())
            Fail(path, line, fmt::format("commands of unknown client '{}'", key));
          const json* list = Field(cmds, key.c_str());
          if (list == nullptr) continue;
          c.commands.emplace_back(it->second, list->get<std::vector<std::string>>());
        }
        c.expected = ReadState(j, slots, path, line);
        if (const json* r = Field(j, "referee")) c.referee = r->get<std::vector<std::string>>();
        tr.cycles.push_back(std::move(c));
      } else {
        Fail(path, line, fmt::format("unknown record kind '{}'", kind));
      }
    } catch (const json::exception& e) {
      Fail(path, line, fmt::format("malformed record ({})", e.what()));
    }
  }
  if (!have_header) Fail(path, line, "no header record");
  if (!have_initial) Fail(path, line, "no initial record");
  return tr;
}

Params TraceParams(const Trace& trace) {
  Params p = Params::Rcss19();
  std::vector<std::string> warnings;
  try {
    for (const auto& [k, v] : trace.server_options) ApplyOption(k, v, trace.path, p, warnings);
    p.Validate();
  } catch (const std::exception& e) {
    throw TraceError(
        fmt::format("{}:{}: server options: {}", trace.path, trace.header_line, e.what()));
  }
  return p;
}

namespace {

// applies one trainer command; team names are resolved through the trace's clients
void ApplyTrainer(const Params& params, World& w, const Trace& trace, const std::string& text) {
  const TrainerCommand tc = ParseTrainerCommand(text);
  switch (tc.kind) {
    case TrainerCommand::Kind::kMoveBall:
      TrainerMoveBall(w, tc.pos, tc.has_vel ? tc.vel : Vec2{});
      break;
    case TrainerCommand::Kind::kMovePlayer: {
      const auto it = std::find_if(trace.clients.begin(), trace.clients.end(),
                                   [&](const TraceClient& c) { return c.team == tc.team; });
      if (it == trace.clients.end()) {
        throw ProtocolError(fmt::format("trainer moves a player of unknown team '{}'", tc.team));
      }
      TrainerMovePlayer(params, w, SlotOf(it->side, tc.unum), tc.pos,
                        tc.has_body ? &tc.body : nullptr, tc.has_vel ? &tc.vel : nullptr);
      break;
    }
    case TrainerCommand::Kind::kChangeMode:
      TrainerChangeMode(params, w, tc.mode);
      break;
    case TrainerCommand::Kind::kStart:
      TrainerStart(params, w);
      break;
    case TrainerCommand::Kind::kIgnored:
      break;
  }
}

// the replayed value where it agrees with the printed one, else the printed one
double Pick(double replayed, double printed, bool angle = false) {
  const double err =
      angle ? std::fabs(NormalizeDeg(replayed - printed)) : std::fabs(replayed - printed);
  return err <= PrintTolerance(printed) ? replayed : printed;
}

}  // namespace

World TraceInitialWorld(const Params& params, const Trace& trace) {
  World w = MakeWorld(params, 0);
  for (const TraceClient& c : trace.clients) {
    AddPlayer(params, w, c.side, c.unum, c.goalie, {}, 0.0);
  }
  // replay the setup cycle from the state before it, for full precision
  World rep = w;
  bool replayed = false;
  if (!trace.setup.empty() && trace.before_setup_ball.size() == 4) {
    const auto mode = ParsePlayMode(trace.before_setup_pmode);
    rep.play_mode = mode ? *mode : PlayMode::kBeforeKickOff;
    rep.ball.pos = {trace.before_setup_ball[0], trace.before_setup_ball[1]};
    rep.ball.vel = {trace.before_setup_ball[2], trace.before_setup_ball[3]};
    for (const TracePlayer& tp : trace.before_setup_players) {
      Player& p = rep.players[tp.slot];
      p.pos = tp.pos;
      p.vel = tp.vel;
      p.body_rad = p.body_rad_next = Deg2Rad(tp.body);
      p.body = Rad2Deg(p.body_rad);
    }
    try {
      for (const std::string& t : trace.setup) ApplyTrainer(params, rep, trace, t);
    } catch (const ProtocolError& e) {
      throw TraceError(fmt::format("{}:{}: setup: {}", trace.path, trace.initial_line, e.what()));
    }
    Step(params, rep);
    replayed = true;
  }
  const TraceState& s = trace.initial;
  w.time = s.t;
  w.play_mode = s.pmode;
  w.score = s.score;
  auto pick = [&](double r, double printed, bool angle = false) {
    return replayed ? Pick(r, printed, angle) : printed;
  };
  w.ball.pos = {pick(rep.ball.pos.x, s.ball_pos.x), pick(rep.ball.pos.y, s.ball_pos.y)};
  w.ball.vel = {pick(rep.ball.vel.x, s.ball_vel.x), pick(rep.ball.vel.y, s.ball_vel.y)};
  for (const TracePlayer& tp : s.players) {
    Player& p = w.players[tp.slot];
    const Player& r = rep.players[tp.slot];
    p.pos = {pick(r.pos.x, tp.pos.x), pick(r.pos.y, tp.pos.y)};
    p.vel = {pick(r.vel.x, tp.vel.x), pick(r.vel.y, tp.vel.y)};
    const double body = pick(r.body, tp.body, true);
    p.body_rad = p.body_rad_next = body == r.body && replayed ? r.body_rad : Deg2Rad(body);
    p.body = Rad2Deg(p.body_rad);
    p.neck = p.neck_next = pick(r.neck, tp.neck, true);
    p.stamina = pick(r.stamina, tp.stamina);
    p.effort = pick(r.effort, tp.effort);
    p.recovery = pick(r.recovery, tp.recovery);
    p.capacity = pick(r.capacity, tp.capacity);
  }
  // the referee's memory starts as after a trainer placement: ball-stuck circle and
  // goal-line reference where the ball is
  w.referee.ball_stuck.anchor = w.ball.pos;
  w.referee.touch.prev_ball_pos = w.ball.pos;
  return w;
}

double PrintTolerance(double printed) {
  const double a = std::fabs(printed);
  if (a < 1e-300) return 1e-6;
  const double unit = std::pow(10.0, std::floor(std::log10(a)) - 5.0);
  return std::max(0.5 * unit * (1.0 + 1e-6), 1e-6);
}

namespace {

void Track(WorstError& w, double ours, double printed, int step, const std::string& where,
           bool angle = false, std::vector<std::string>* log = nullptr) {
  double err = std::fabs(ours - printed);
  if (angle) err = std::fabs(NormalizeDeg(ours - printed));
  const double allowed = PrintTolerance(printed);
  const double ratio = err / allowed;
  if (log != nullptr && ratio > 1.0) {
    log->push_back(
        fmt::format("step {}: {} ours {:.9g} server {:.6g}", step, where, ours, printed));
  }
  if (ratio > w.ratio) w = {err, allowed, ratio, step, where};
}

std::string Key(const Trace& tr, int slot) {
  for (const TraceClient& c : tr.clients) {
    if (c.slot == slot) return c.key;
  }
  return fmt::format("slot{}", slot);
}

}  // namespace

namespace {

// applies one cycle's trainer and player commands, then steps; whether a tackle was sent
bool RunCycle(const Params& params, World& w, const Trace& trace, const TraceCycle& c,
              const ForcedDraws* forced) {
  bool tackle = false;
  try {
    for (const std::string& t : c.trainer) ApplyTrainer(params, w, trace, t);
    for (const auto& [slot, datagrams] : c.commands) {
      for (const std::string& d : datagrams) {
        for (const ClientCommand& cc : ParsePlayerCommands(d)) {
          if (cc.kind == ClientCommand::Kind::kBody) {
            tackle = tackle || cc.body.kind == BodyCommand::Kind::kTackle;
            ApplyBody(params, w, slot, cc.body, nullptr, forced);
          } else if (cc.kind == ClientCommand::Kind::kTurnNeck) {
            ApplyTurnNeck(params, w, slot, cc.neck_moment);
          } else if (cc.kind == ClientCommand::Kind::kChangeView) {
            ApplyChangeView(w, slot, cc.view_width, cc.view_quality);
          } else if (cc.kind == ClientCommand::Kind::kSynchSee) {
            ApplySynchSee(w, slot);
          }
        }
      }
    }
  } catch (const ProtocolError& e) {
    throw TraceError(fmt::format("{}:{}: {}", trace.path, c.line, e.what()));
  }
  Step(params, w);
  return tackle;
}

// How far w is from the record e: mode, score, time and who is on the pitch count 1e6 each,
// then the worst error over the ball and the players in units of the print tolerance.
double Distance(const World& w, const TraceState& e) {
  double d = 0.0;
  if (w.play_mode != e.pmode) d += 1e6;
  if (w.score != e.score) d += 1e6;
  if (w.time != e.t) d += 1e6;
  double worst = 0.0;
  auto err = [&](double ours, double printed) {
    worst = std::max(worst, std::fabs(ours - printed) / PrintTolerance(printed));
  };
  err(w.ball.pos.x, e.ball_pos.x);
  err(w.ball.pos.y, e.ball_pos.y);
  err(w.ball.vel.x, e.ball_vel.x);
  err(w.ball.vel.y, e.ball_vel.y);
  for (const TracePlayer& tp : e.players) {
    const Player& p = w.players[tp.slot];
    if (!p.enabled) d += 1e6;
    err(p.pos.x, tp.pos.x);
    err(p.pos.y, tp.pos.y);
    err(p.vel.x, tp.vel.x);
    err(p.vel.y, tp.vel.y);
  }
  return d + std::min(worst, 1e5);
}

}  // namespace

ConformanceResult ReplayTrace(const Trace& trace, std::vector<std::string>* log) {
  const Params params = TraceParams(trace);
  World w = TraceInitialWorld(params, trace);
  ConformanceResult r;
  r.scenario = trace.scenario;
  for (const TraceCycle& c : trace.cycles) {
    const World before = w;
    if (RunCycle(params, w, trace, c, nullptr)) {
      // a tackle's success and the referee's foul and card draws are random in the server even
      // with noise off: the outcome is the one that gives the recorded state (the first of
      // equals, success and detection first)
      double best = std::numeric_limits<double>::infinity();
      World best_world = w;
      for (int bits = 0; bits < 8; ++bits) {
        const ForcedDraws forced{(bits & 1) == 0 ? 1 : 0, (bits & 2) == 0 ? 1 : 0,
                                 (bits & 4) == 0 ? 1 : 0};
        World trial = before;
        RunCycle(params, trial, trace, c, &forced);
        const double d = Distance(trial, c.expected);
        if (d < best) {
          best = d;
          best_world = trial;
        }
      }
      w = best_world;
    }
    ++r.steps;

    // compare with what the server printed
    const TraceState& e = c.expected;
    const bool mode_ok = w.play_mode == e.pmode;
    const bool score_ok = w.score == e.score;
    const bool time_ok = w.time == e.t;
    bool on_ok = true;  // every client the record shows is on the pitch, and only those
    for (const TraceClient& tc : trace.clients) {
      const bool shown = std::any_of(e.players.begin(), e.players.end(),
                                     [&](const TracePlayer& tp) { return tp.slot == tc.slot; });
      if (shown != w.players[tc.slot].enabled) on_ok = false;
    }
    if (!on_ok && r.mode_mismatches++ == 0) {
      r.first_mode_mismatch = c.step;
      r.mode_detail = "the players on the pitch differ (a red card?)";
    }
    if (!(mode_ok && score_ok && time_ok)) {
      if (r.mode_mismatches++ == 0) {
        r.first_mode_mismatch = c.step;
        r.mode_detail = fmt::format("mode {} (server {}), score {}-{} ({}-{}), time {} ({})",
                                    PlayModeName(w.play_mode), e.pmode_name, w.score[0], w.score[1],
                                    e.score[0], e.score[1], w.time, e.t);
      }
    }
    // the commands the server accepted: its counters against ours
    for (const TracePlayer& tp : e.players) {
      if (!tp.has_counts) continue;
      const CommandCounts& o = w.players[tp.slot].counts;
      const CommandCounts& s = tp.counts;
      if (o.kick == s.kick && o.dash == s.dash && o.turn == s.turn && o.catch_ == s.catch_ &&
          o.move == s.move && o.turn_neck == s.turn_neck && o.change_view == s.change_view) {
        continue;
      }
      if (r.count_mismatches++ == 0) {
        r.first_count_mismatch = c.step;
        r.count_detail = fmt::format(
            "{} kick/dash/turn/catch/move/turn_neck/change_view {}/{}/{}/{}/{}/{}/{} (server "
            "{}/{}/{}/{}/{}/{}/{})",
            Key(trace, tp.slot), o.kick, o.dash, o.turn, o.catch_, o.move, o.turn_neck,
            o.change_view, s.kick, s.dash, s.turn, s.catch_, s.move, s.turn_neck, s.change_view);
      }
      break;
    }
    Track(r.pos, w.ball.pos.x, e.ball_pos.x, c.step, "ball pos.x", false, log);
    Track(r.pos, w.ball.pos.y, e.ball_pos.y, c.step, "ball pos.y", false, log);
    Track(r.vel, w.ball.vel.x, e.ball_vel.x, c.step, "ball vel.x", false, log);
    Track(r.vel, w.ball.vel.y, e.ball_vel.y, c.step, "ball vel.y", false, log);
    for (const TracePlayer& tp : e.players) {
      const Player& p = w.players[tp.slot];
      const std::string k = Key(trace, tp.slot);
      Track(r.pos, p.pos.x, tp.pos.x, c.step, k + " pos.x", false, log);
      Track(r.pos, p.pos.y, tp.pos.y, c.step, k + " pos.y", false, log);
      Track(r.vel, p.vel.x, tp.vel.x, c.step, k + " vel.x", false, log);
      Track(r.vel, p.vel.y, tp.vel.y, c.step, k + " vel.y", false, log);
      Track(r.angle, p.body, tp.body, c.step, k + " body", true, log);
      Track(r.angle, p.neck, tp.neck, c.step, k + " neck", true, log);
      Track(r.stamina, p.stamina, tp.stamina, c.step, k + " stamina", false, log);
      Track(r.stamina, p.effort, tp.effort, c.step, k + " effort", false, log);
      Track(r.stamina, p.recovery, tp.recovery, c.step, k + " recovery", false, log);
      Track(r.stamina, p.capacity, tp.capacity, c.step, k + " capacity", false, log);
    }
  }
  return r;
}

}  // namespace imbbop::io
