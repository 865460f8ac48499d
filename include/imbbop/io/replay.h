// A game log read back for watching: every cycle's ball and players as a monitor shows them,
// from an rcssserver game log (text ULG5/ULG6 or JSON) or from a breakaway trial played again.
// The viewer's page data (docs/viewer-format.md) is made from it (io/replay_json.h).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/slot.h"

namespace imbbop::io {

// Player state bits as rcssserver writes them in a show's player entry.
inline constexpr std::uint32_t kStateStand = 0x1;      // in the game
inline constexpr std::uint32_t kStateKick = 0x2;       // kicked in the cycle just simulated
inline constexpr std::uint32_t kStateGoalie = 0x8;     // the goalie
inline constexpr std::uint32_t kStateCatch = 0x10;     // caught the ball
inline constexpr std::uint32_t kStateTackle = 0x1000;  // tackled (rcssserver's TACKLE)

// One player slot in one cycle (state 0: not in the game; the rest then means nothing).
struct ReplayPlayer {
  std::uint32_t state = 0;  // rcssserver's state bits
  int type = 0;             // heterogeneous player type
  Vec2 pos;                 // m
  Vec2 vel;                 // m/cycle
  double body = 0.0;        // deg, global
  double neck = 0.0;        // deg, relative to the body
  double stamina = 0.0;
};

// One cycle as the log shows it.
struct ReplayFrame {
  int time = 0;                                   // cycles, the show's time
  int mode = 0;                                   // index into Replay::modes
  std::array<int, 2> score{};                     // left, right
  Vec2 ball;                                      // m
  Vec2 ball_vel;                                  // m/cycle
  std::array<ReplayPlayer, kMaxPlayers> players;  // by slot (left 1..11, right 1..11)
};

// The field and player sizes the picture needs (from the log's server_param / player_param).
struct ReplayField {
  double goal_width = 14.02;      // m
  double ball_size = 0.085;       // m
  double player_size = 0.3;       // m
  double kickable_margin = 0.7;   // m
  double catchable_area_l = 1.2;  // m
  double catchable_area_w = 1.0;  // m
};

// A whole log.
struct Replay {
  std::string title;                 // shown in the page: the file name, or the trial's label
  std::string path;                  // where it was read from ("" for a trial played again)
  std::string log_format;            // "ULG5", "ULG6", "JSON" or "imbbop-trial"
  std::array<std::string, 2> teams;  // left, right ("" until a team line names them)
  ReplayField field;
  std::vector<std::string> modes;   // play mode names as rcssserver writes them, first use order
  std::vector<ReplayFrame> frames;  // in log order
};

}  // namespace imbbop::io
