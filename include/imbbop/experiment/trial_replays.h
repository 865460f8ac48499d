// Breakaway trials played again for the replay viewer (imbbop view TRIALS.jsonl|.csv): each
// trial of a --trials file re-simulated from its seed, its frames and the striker's reasoning
// recorded, and checked against its record.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <stdexcept>

#include "imbbop/experiment/breakaway.h"
#include "imbbop/io/replay.h"
#include "imbbop/sim/params.h"

namespace imbbop::experiment {

// A trials file that cannot be played again: what() is one line, "PATH:LINE: what".
class TrialsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One replay for the page: the frames, the annotations object (docs/viewer-format.md,
// ANNOTATIONS; null if none) and the trial object (TRIAL; null for a game log).
struct ViewReplay {
  io::Replay replay;
  nlohmann::json annotations;  // null or ANNOTATIONS
  nlohmann::json trial;        // null or TRIAL
};

// Whether text (the file's contents) looks like an `imbbop breakaway --trials` file (JSON Lines
// with the trial columns, or CSV with their header).
bool IsTrialsFile(const std::string& text);

// The trials of a --trials file (path for messages, text its contents) played again with
// params and setup: at most max_trials of them, taken round-robin over the (pairing, cause)
// groups in file order so that every group is represented; each with its frames, annotations
// and trial object. Throws TrialsFileError (one line naming path and the line) for a malformed
// file, an unknown strategy, or a trial whose replay ends otherwise than its record (the study ran
// with other parameters: the message says to pass its --profile/--conf/--set).
std::vector<ViewReplay> TrialsForView(const std::string& path, const std::string& text,
                                      const Params& params, const TrialSetup& setup,
                                      int max_trials);

}  // namespace imbbop::experiment
