#include "imbbop/io/trace.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "imbbop/io/protocol.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/step.h"

namespace imbbop::io {
namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw TraceError(fmt::format("{}:{}: {}", path, line, what));
}

double Num(const json& j, const char* key, const std::string& path, int line) {
  if (!j.contains(key) || !j[key].is_number())
    Fail(path, line, fmt::format("missing number '{}'", key));
  return j[key].get<double>();
}

Vec2 Pair(const json& j, const std::string& path, int line, const char* what) {
  if (!j.is_array() || j.size() < 2 || !j[0].is_number() || !j[1].is_number()) {
    Fail(path, line, fmt::format("'{}' is not a pair of numbers", what));
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

TraceState ReadState(const json& j, const std::map<std::string, int>& slots,
                     const std::string& path, int line) {
  TraceState s;
  if (!j.contains("pmode") || !j["pmode"].is_string()) Fail(path, line, "missing 'pmode'");
  s.pmode_name = j["pmode"].get<std::string>();
  const auto mode = ParsePlayMode(s.pmode_name);
  if (!mode) Fail(path, line, fmt::format("unknown play mode '{}'", s.pmode_name));
  s.pmode = *mode;
  if (j.contains("t_next")) {
    s.t = j["t_next"].get<int>();
  } else if (j.contains("t")) {
    s.t = j["t"].get<int>();
  }
  if (j.contains("score") && j["score"].is_array() && j["score"].size() == 2) {
    s.score = {j["score"][0].get<int>(), j["score"][1].get<int>()};
  }
  if (!j.contains("ball") || !j["ball"].is_array() || j["ball"].size() != 4) {
    Fail(path, line, "missing 'ball' [x, y, vx, vy]");
  }
  const json& b = j["ball"];
  s.ball_pos = {b[0].get<double>(), b[1].get<double>()};
  s.ball_vel = {b[2].get<double>(), b[3].get<double>()};
  if (!j.contains("players") || !j["players"].is_object()) Fail(path, line, "missing 'players'");
  for (const auto& [key, p] : j["players"].items()) {
    const auto it = slots.find(key);
    if (it == slots.end()) Fail(path, line, fmt::format("player '{}' is not a client", key));
    TracePlayer tp;
    tp.slot = it->second;
    tp.pos = Pair(p["pos"], path, line, "pos");
    tp.vel = Pair(p["vel"], path, line, "vel");
    tp.body = Num(p, "body", path, line);
    tp.neck = Num(p, "neck", path, line);
    tp.stamina = Num(p, "stamina", path, line);
    tp.effort = Num(p, "effort", path, line);
    tp.recovery = Num(p, "recovery", path, line);
    tp.capacity = Num(p, "capacity", path, line);
    tp.goalie = p.value("goalie", false);
    tp.kicked = p.value("kicked", false);
    s.players.push_back(tp);
  }
  return s;
}

}  // namespace

Trace LoadTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TraceError(fmt::format("cannot read {}", path));
  Trace tr;
  tr.path = path;
  std::map<std::string, int> slots;
  std::string text;
  int line = 0;
  bool have_header = false, have_initial = false;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(text);
    } catch (const json::parse_error& e) {
      Fail(path, line, fmt::format("not a JSON line ({})", e.what()));
    }
    if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string()) {
      Fail(path, line, "record has no 'kind'");
    }
    try {
      const std::string kind = j["kind"].get<std::string>();
      if (kind == "header") {
        have_header = true;
        tr.scenario = j.value("scenario", std::string());
        tr.description = j.value("description", std::string());
        if (j.contains("server_options")) {
          for (const auto& [k, v] : j["server_options"].items()) {
            tr.server_options.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
          }
        }
        if (!j.contains("clients") || !j["clients"].is_array()) Fail(path, line, "no 'clients'");
        for (const json& c : j["clients"]) {
          TraceClient tc;
          tc.key = c.at("key").get<std::string>();
          tc.team = c.at("team").get<std::string>();
          const std::string side = c.at("side").get<std::string>();
          if (side != "l" && side != "r") Fail(path, line, fmt::format("bad side '{}'", side));
          tc.side = side == "l" ? Side::kLeft : Side::kRight;
          tc.unum = c.at("unum").get<int>();
          if (tc.unum < 1 || tc.unum > kTeamSize) Fail(path, line, "uniform number not 1..11");
          tc.goalie = c.value("goalie", false);
          tc.slot = SlotOf(tc.side, tc.unum);
          slots[tc.key] = tc.slot;
          tr.clients.push_back(tc);
        }
      } else if (kind == "initial") {
        if (!have_header) Fail(path, line, "'initial' before 'header'");
        have_initial = true;
        tr.initial = ReadState(j, slots, path, line);
        if (j.contains("setup") && j["setup"].is_array() && j.contains("state_before_setup")) {
          for (const json& st : j["setup"]) tr.setup.push_back(st.at("cmd").get<std::string>());
          const json& b = j["state_before_setup"];
          tr.before_setup_pmode = b.value("pmode", std::string());
          tr.before_setup_ball = b.at("ball").get<std::vector<double>>();
          for (const auto& [key, pj] : b.at("players").items()) {
            const auto it = slots.find(key);
            if (it == slots.end())
              Fail(path, line, fmt::format("player '{}' is not a client", key));
            TracePlayer tp;
            tp.slot = it->second;
            tp.pos = Pair(pj.at("pos"), path, line, "pos");
            tp.vel = Pair(pj.at("vel"), path, line, "vel");
            tp.body = pj.value("body", 0.0);
            tr.before_setup_players.push_back(tp);
          }
        }
      } else if (kind == "cycle") {
        if (!have_initial) Fail(path, line, "'cycle' before 'initial'");
        TraceCycle c;
        c.line = line;
        c.step = j.at("step").get<int>();
        c.t = j.at("t").get<int>();
        c.t_next = j.at("t_next").get<int>();
        if (j.contains("trainer") && j["trainer"].is_array()) {
          for (const json& t : j["trainer"]) {
            c.trainer.push_back(t.is_object() ? t.at("cmd").get<std::string>()
                                              : t.get<std::string>());
          }
        }
        // the clients' commands in the order the driver sent them
        std::vector<std::string> order;
        if (j.contains("command_order")) order = j["command_order"].get<std::vector<std::string>>();
        const json& cmds = j.at("commands");
        for (const auto& [key, list] : cmds.items()) {
          if (std::find(order.begin(), order.end(), key) == order.end()) order.push_back(key);
        }
        for (const std::string& key : order) {
          const auto it = slots.find(key);
          if (it == slots.end())
            Fail(path, line, fmt::format("commands of unknown client '{}'", key));
          if (!cmds.contains(key)) continue;
          c.commands.emplace_back(it->second, cmds[key].get<std::vector<std::string>>());
        }
        c.expected = ReadState(j, slots, path, line);
        if (j.contains("referee")) c.referee = j["referee"].get<std::vector<std::string>>();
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
    throw TraceError(fmt::format("{}: server options: {}", trace.path, e.what()));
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
      p.body = p.body_next = tp.body;
    }
    try {
      for (const std::string& t : trace.setup) ApplyTrainer(params, rep, trace, t);
    } catch (const ProtocolError& e) {
      throw TraceError(fmt::format("{}: setup: {}", trace.path, e.what()));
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
    p.body = p.body_next = pick(r.body, tp.body, true);
    p.neck = p.neck_next = pick(r.neck, tp.neck, true);
    p.stamina = pick(r.stamina, tp.stamina);
    p.effort = pick(r.effort, tp.effort);
    p.recovery = pick(r.recovery, tp.recovery);
    p.capacity = pick(r.capacity, tp.capacity);
  }
  // the referee's memory starts as after a trainer placement: ball-stuck circle and
  // goal-line reference where the ball is
  w.referee.stuck_anchor = w.ball.pos;
  w.referee.prev_ball_pos = w.ball.pos;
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

ConformanceResult Replay(const Trace& trace, std::vector<std::string>* log) {
  const Params params = TraceParams(trace);
  World w = TraceInitialWorld(params, trace);
  ConformanceResult r;
  r.scenario = trace.scenario;
  for (const TraceCycle& c : trace.cycles) {
    try {
      for (const std::string& t : c.trainer) ApplyTrainer(params, w, trace, t);
      for (const auto& [slot, datagrams] : c.commands) {
        for (const std::string& d : datagrams) {
          for (const ClientCommand& cc : ParsePlayerCommands(d)) {
            if (cc.kind == ClientCommand::Kind::kBody) {
              ApplyBody(params, w, slot, cc.body);
            } else if (cc.kind == ClientCommand::Kind::kTurnNeck) {
              ApplyTurnNeck(params, w, slot, cc.neck_moment);
            }
          }
        }
      }
    } catch (const ProtocolError& e) {
      throw TraceError(fmt::format("{}:{}: {}", trace.path, c.line, e.what()));
    }
    Step(params, w);
    ++r.steps;

    // compare with what the server printed
    const TraceState& e = c.expected;
    const bool mode_ok = w.play_mode == e.pmode;
    const bool score_ok = w.score == e.score;
    const bool time_ok = w.time == e.t;
    if (!(mode_ok && score_ok && time_ok)) {
      if (r.mode_mismatches++ == 0) {
        r.first_mode_mismatch = c.step;
        r.mode_detail = fmt::format("mode {} (server {}), score {}-{} ({}-{}), time {} ({})",
                                    PlayModeName(w.play_mode), e.pmode_name, w.score[0], w.score[1],
                                    e.score[0], e.score[1], w.time, e.t);
      }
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
