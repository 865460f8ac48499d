// Reading game logs back: rcssserver's text ULG5 and ULG6 logs (what rcssserver 19 and RcgWriter
// write) and its JSON game log, into an io::Replay; and ReplayRecorder, the same Replay built
// from Worlds as a simulation runs, frame for frame what RcgWriter would have written.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "imbbop/io/replay.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"

namespace imbbop::io {

// A game log that cannot be read: what() is one line, "PATH:LINE: what is wrong" (or
// "PATH: what is wrong" when no line is to blame), with any quoted input escaped and shortened.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses the game log text read from path (used in messages and as Replay::path; the title is
// its file name). Detects the format from its start: "ULG5" / "ULG6" text logs, or a JSON log
// ('['); older or unknown versions, binary logs, anything else, a truncated line, a value that is
// not a finite number within bounds, more than limits::kMaxReplayFrames shows or more than
// limits::kMaxReplayBytes bytes, and a log without any show throw ReplayError.
Replay ReadReplay(std::string_view text, const std::string& path);

// ReadReplay of the regular file at path (at most limits::kMaxReplayBytes bytes); a file that
// cannot be read throws ReplayError too.
Replay LoadReplay(const std::string& path);

// Builds a Replay from Worlds, one frame per Add, exactly as RcgWriter::Write would write that
// cycle and ReadReplay would read it back (the same rounding, state bits, parking spot of a
// disabled slot and mode names); log_format "imbbop-trial", path "".
class ReplayRecorder {
 public:
  // The field from params; team names as given ("" for none).
  explicit ReplayRecorder(const Params& params, std::string title, std::string team_left,
                          std::string team_right);

  // Appends w's cycle as one frame (its time in cycles, play mode, score, ball and 22 slots).
  void Add(const World& w);

  // The replay so far.
  Replay& replay() { return replay_; }

 private:
  Replay replay_;
  double stamina_max_ = 0.0;                     // what a disabled slot shows
  bool added_ = false;                           // a frame was added
  PlayMode last_mode_ = PlayMode::kNull;         // the previous frame's mode
  int mode_index_ = 0;                           // its index into replay_.modes
  std::array<int, kMaxPlayers> last_catches_{};  // catch counts at the previous frame
};

}  // namespace imbbop::io
