// The per-trial evidence of a breakaway study (imbbop breakaway --trials): one row per trial,
// as CSV or JSON Lines, with what the striker's model said at its decision and what happened.
#pragma once

#include <string>
#include <vector>

#include "imbbop/experiment/breakaway.h"

namespace imbbop::experiment {

// The CSV columns, in order: pairing, striker, goalie, trial_index, shard, seed, start_time,
// start_x, start_y, outcome, cause, cycles, shot, decision_cycle, decision_distance, shot_margin,
// cycles_to_steal, model_shot_speed, model_kicks, shot_speed, kicks, goalie_x, goalie_y.
const std::vector<std::string>& TrialColumns();

// Every trial as CSV with a header row (trials ordered as RunStudy returns them; trial_index
// counts a pairing's trials from 0). Fields that do not apply (no shot, no catch) are empty; a
// margin the model could not give is "inf". Units: m, m/cycle, cycles.
std::string TrialsCsv(const StudyConfig& config, const std::vector<TrialRecord>& trials);

// The same as JSON Lines: one object per trial with the CSV's names (null where empty).
std::string TrialsJsonl(const StudyConfig& config, const std::vector<TrialRecord>& trials);

}  // namespace imbbop::experiment
