// Conformance traces recorded from rcssserver 19 (tests/data/traces/FORMAT.md): loading them
// and replaying them through the simulator.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"

namespace imbbop::io {

// A trace that cannot be used: what() is "FILE:LINE: problem".
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One connected client of a trace.
struct TraceClient {
  std::string key;   // "l1", "r1", ...
  std::string team;  // team name ("L", "R")
  Side side = Side::kNeutral;
  int unum = 0;
  bool goalie = false;
  int slot = 0;  // SlotOf(side, unum)
};

// One player's state as the server printed it.
struct TracePlayer {
  int slot = 0;
  Vec2 pos, vel;                  // m, m/cycle
  double body = 0.0, neck = 0.0;  // deg (neck relative to the body)
  double stamina = 0.0, effort = 0.0, recovery = 0.0, capacity = 0.0;
  bool goalie = false;
  bool kicked = false;  // fullstate 'k' flag
  // The player's command counters as the server printed them (kick, dash, turn, catch, move,
  // turn_neck: the commands it accepted); has_counts is false for a record without them.
  CommandCounts counts;
  bool has_counts = false;
};

// A fullstate: the whole observable world at one moment.
struct TraceState {
  int t = 0;               // the server's time label
  std::string pmode_name;  // as printed (goalie_catch_ball_r, ...)
  PlayMode pmode = PlayMode::kNull;
  std::array<int, 2> score{};
  Vec2 ball_pos, ball_vel;
  std::vector<TracePlayer> players;
};

// One recorded cycle: trainer commands, then player commands, then the resulting state.
struct TraceCycle {
  int line = 0;  // line in the file
  int step = 0;
  int t = 0, t_next = 0;
  std::vector<std::string> trainer;                                // trainer commands, in order
  std::vector<std::pair<int, std::vector<std::string>>> commands;  // slot, datagrams, in order
  TraceState expected;
  std::vector<std::string> referee;
};

// A whole trace.
struct Trace {
  std::string path;
  int header_line = 0;   // line of the header record (server options are named by it)
  int initial_line = 0;  // line of the initial record (the setup commands are named by it)
  std::string scenario, description;
  std::vector<std::pair<std::string, std::string>> server_options;
  std::vector<TraceClient> clients;
  TraceState initial;
  std::vector<TraceCycle> cycles;
  // the untraced setup cycle that produced initial (FORMAT.md section 2), when recorded
  std::vector<std::string> setup;                 // trainer commands
  std::string before_setup_pmode;                 // mode before them
  std::vector<double> before_setup_ball;          // x, y, vx, vy before them
  std::vector<TracePlayer> before_setup_players;  // pos, vel, body before them
};

// Reads a JSON Lines trace; throws TraceError for a file that is missing, not JSON Lines, or
// lacks what a replay needs.
Trace LoadTrace(const std::string& path);

// The trace in contents (the text of a file, named path in messages), as LoadTrace reads it:
// at most limits::kMaxJsonDepth levels of JSON nesting, every number checked for type and
// range. Throws TraceError ("PATH:LINE: problem").
Trace ParseTrace(std::string_view contents, const std::string& path);

// rcss19 defaults plus the trace's server options; throws TraceError for a bad option.
Params TraceParams(const Trace& trace);

// The world at the trace's initial record (enabled clients, ball, modes, time, score). Where
// the trace records its setup cycle, the setup is replayed so that the state has the server's
// full precision rather than its 6 printed digits; every replayed value that disagrees with the
// printed one beyond print precision is replaced by the printed one.
World TraceInitialWorld(const Params& params, const Trace& trace);

// The largest error of one quantity over a replay, and where it happened.
struct WorstError {
  double error = 0.0;    // absolute error (m, m/cycle, deg or stamina units)
  double allowed = 0.0;  // the print tolerance at that point
  double ratio = 0.0;    // error / allowed (> 1: beyond tolerance)
  int step = 0;          // step of the record, 0 if none
  std::string where;     // e.g. "l1 pos.x", "ball vel.y"
};

// The outcome of replaying one trace.
struct ConformanceResult {
  std::string scenario;
  int steps = 0;
  WorstError pos, vel, angle, stamina;
  int mode_mismatches = 0;       // records whose play mode, score or time differ
  int first_mode_mismatch = 0;   // step of the first of them
  std::string mode_detail;       // what differed there
  int count_mismatches = 0;      // records where a player's accepted-command counters differ
  int first_count_mismatch = 0;  // step of the first of them
  std::string count_detail;      // what differed there
  // Whether every quantity is within tolerance and every mode, score and time matches.
  bool passed() const {
    return mode_mismatches == 0 && count_mismatches == 0 && pos.ratio <= 1.0 && vel.ratio <= 1.0 &&
           angle.ratio <= 1.0 && stamina.ratio <= 1.0;
  }
};

// Half a unit in the sixth significant digit of printed (how precisely the server printed
// it), never below an absolute floor of 1e-6.
double PrintTolerance(double printed);

// Replays trace through the simulator and measures the worst errors; with log, appends one line
// per record that is beyond tolerance (ours vs the server's). Throws TraceError for a command
// the simulator cannot parse.
ConformanceResult ReplayTrace(const Trace& trace, std::vector<std::string>* log = nullptr);

}  // namespace imbbop::io
