// The rcssserver game log writer: text ULG6 (.rcg) that rcssmonitor and soccerwindow2 replay,
// in the style of rcssserver 19's own logs (../shared/rcss/rcg/breakaway-sample.rcg).
//
// Layout: "ULG6", one (server_param ...) with Params' values under rcssserver's names (every
// other key as rcssserver 19 writes it, or as Params::other holds it when read from a
// server.conf), one (player_param ...) and 18 (player_type ...) as rcssserver writes them with
// type 0 taken from Params; then per Write a (playmode T mode) when the mode changed, a (team T
// left right score_l score_r) when the score changed (both on the first Write) and one
// (show T ((b) x y vx vy) ((l 1) ...) ... ((r 11) ...)) with all 22 slots.
//
// Player entries: type (always 0), state (0 for a disabled slot, else 0x1 stand | 0x8 goalie |
// 0x2 kicked in the cycle just simulated | 0x10 caught: the goalie's catch count rose since the
// previous Write), position and velocity to 1e-4, body and neck (relative to the body) to 1e-3
// deg, (v h visible_angle), (fp 0 0), (s stamina effort recovery capacity) to 6 significant
// digits, (c kick dash turn catch move turn_neck change_view say tackle pointto attentionto
// change_focus) with the last six 0. A disabled slot is written at rcssserver's parking spot
// (-3 unum * side, -37) with fresh stamina. Rounded values are printed in their shortest form
// ("2.5768", "0"; never "-0", which rcssserver prints and the monitors read as 0).
#pragma once

#include <array>
#include <cstdio>
#include <string>

#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"

namespace imbbop::io {

// Writes one game log. The file appears at path only after a successful Close: until then it
// is path + ".tmp", which the destructor removes when Close was not called or failed.
class RcgWriter {
 public:
  // Opens path + ".tmp" and prepares the header. Team names are written as given ("null" when
  // empty); a name with whitespace, parentheses or quotes throws std::invalid_argument; a file
  // that cannot be created throws std::runtime_error naming the path.
  RcgWriter(const std::string& path, const Params& params, std::string team_left,
            std::string team_right);
  RcgWriter(const RcgWriter&) = delete;
  RcgWriter& operator=(const RcgWriter&) = delete;
  RcgWriter(RcgWriter&& other) noexcept;
  RcgWriter& operator=(RcgWriter&& other) noexcept;
  ~RcgWriter();

  // Appends w's cycle, labelled w.time, plus playmode/team lines when they changed (PlayMode::
  // kNull has no rcssserver name and writes no playmode line). Buffered and written to the file
  // in 1 MiB blocks; no allocation once the buffer has grown. Throws std::runtime_error naming
  // the path on an I/O error, std::logic_error after Close or a failure.
  void Write(const World& w);

  // Writes what is buffered, closes the file and renames it to path. Throws std::runtime_error
  // naming the path on any I/O failure (the .tmp file is then removed by the destructor). A
  // second Close after a successful one does nothing.
  void Close();

  // The final path.
  const std::string& path() const { return path_; }

 private:
  void Flush();             // writes buf_ to the file and empties it
  void Fail();              // closes the file after an error (the destructor removes it)
  void Discard() noexcept;  // closes the file and removes the .tmp unless committed
  void AppendHeader(const Params& params);

  std::string path_;
  std::string tmp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;  // Close succeeded: path holds the log, there is no .tmp
  std::string buf_;
  std::string team_left_, team_right_;
  // what a disabled slot is written with
  double stamina_max_ = 0.0, effort_init_ = 0.0, recover_init_ = 0.0, capacity_ = 0.0;
  double view_width_ = 0.0;  // deg, visible_angle (a normal view)
  // what the previous Write wrote
  bool wrote_ = false;
  PlayMode last_mode_ = PlayMode::kNull;
  std::array<int, 2> last_score_{};
  std::array<int, kMaxPlayers> last_catches_{};
};

}  // namespace imbbop::io
