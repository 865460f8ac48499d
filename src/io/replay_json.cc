#include "imbbop/io/replay_json.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace imbbop::io {
namespace {

using json = nlohmann::json;

double Rounded(double v, double scale) {
  return std::round(v * scale) / scale + 0.0;
}

}  // namespace

json ReplayToJson(const Replay& r, const json& annotations, const json& trial) {
  const std::size_t n = r.frames.size();
  std::vector<int> columns;  // slots in the game in at least one frame
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    for (const ReplayFrame& f : r.frames) {
      if (f.players[static_cast<std::size_t>(slot)].state != 0) {
        columns.push_back(slot);
        break;
      }
    }
  }
  const std::size_t np = columns.size();

  std::vector<int> time, mode, score, state;
  std::vector<double> ball, pos, body, neck, stamina;
  time.reserve(n);
  mode.reserve(n);
  score.reserve(2 * n);
  ball.reserve(4 * n);
  state.reserve(n * np);
  pos.reserve(2 * n * np);
  body.reserve(n * np);
  neck.reserve(n * np);
  stamina.reserve(n * np);
  for (const ReplayFrame& f : r.frames) {
    time.push_back(f.time);
    mode.push_back(f.mode);
    score.push_back(f.score[0]);
    score.push_back(f.score[1]);
    ball.push_back(Rounded(f.ball.x, 1e4));
    ball.push_back(Rounded(f.ball.y, 1e4));
    ball.push_back(Rounded(f.ball_vel.x, 1e4));
    ball.push_back(Rounded(f.ball_vel.y, 1e4));
    for (const int slot : columns) {
      const ReplayPlayer& p = f.players[static_cast<std::size_t>(slot)];
      state.push_back(static_cast<int>(p.state));
      pos.push_back(Rounded(p.pos.x, 1e4));
      pos.push_back(Rounded(p.pos.y, 1e4));
      body.push_back(Rounded(p.body, 1e3));
      neck.push_back(Rounded(p.neck, 1e3));
      stamina.push_back(p.stamina + 0.0);
    }
  }

  json players = json::array();
  for (const int slot : columns) {
    players.push_back(
        {{"side", SideOfSlot(slot) == Side::kLeft ? "l" : "r"}, {"unum", UnumOfSlot(slot)}});
  }
  json out = json::object();
  out["title"] = r.title;
  out["path"] = r.path;
  out["log_format"] = r.log_format;
  out["teams"] = json::array({r.teams[0], r.teams[1]});
  out["field"] = {{"goal_width", r.field.goal_width},
                  {"ball_size", r.field.ball_size},
                  {"player_size", r.field.player_size},
                  {"kickable_margin", r.field.kickable_margin},
                  {"catchable_area_l", r.field.catchable_area_l},
                  {"catchable_area_w", r.field.catchable_area_w}};
  out["modes"] = r.modes;
  out["n"] = n;
  out["time"] = std::move(time);
  out["mode"] = std::move(mode);
  out["score"] = std::move(score);
  out["ball"] = std::move(ball);
  out["players"] = std::move(players);
  out["state"] = std::move(state);
  out["pos"] = std::move(pos);
  out["body"] = std::move(body);
  out["neck"] = std::move(neck);
  out["stamina"] = std::move(stamina);
  out["annotations"] = annotations;
  out["trial"] = trial;
  return out;
}

}  // namespace imbbop::io
