// Result files of a breakaway study: JSON (the source of truth), CSV, and writing any file
// atomically (a temporary file renamed into place, so nothing is left half-written).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/stats.h"

namespace imbbop::experiment {

// What a study's files record besides the results.
struct StudyMeta {
  std::string version;  // imbbop's version
  std::string profile;  // parameter profile name, or the conf file it came from
  std::string command;  // the command line that produced it
};

// The study as JSON text: meta, seed, cycles per pairing, setup, every parameter, and per
// cell striker, goalie, cycles, attempts, goals, caught, missed, timeouts, shots, mean shot
// distance, goal rate with its Wilson 95% interval, attempts by cause ("causes", CauseName
// keys), the calibration table ("calibration", CalibrationOf) and the trial fingerprint
// ("trial_hash", TrialHashHex); the calibration per goalie over all strikers
// ("calibration_by_goalie"); plus pairwise tests between strikers against each goalie
// (two-proportion z and Fisher exact p-values, Holm-adjusted).
std::string StudyJson(const StudyConfig& config, const StudyResult& result, const StudyMeta& meta);

// One pairwise test: strikers a and b (indices into StudyConfig::strikers, a < b) against one
// goalie, as StudyJson's "comparisons" lists them.
struct StrikerComparison {
  std::size_t goalie = 0;             // index into StudyConfig::goalies
  std::size_t a = 0, b = 0;           // indices into StudyConfig::strikers
  double rate_a = 0.0, rate_b = 0.0;  // goal rates (goals / attempts; 0 without attempts)
  double z = 0.0;                     // pooled two-proportion z (TwoProportionZ), a minus b
  double p_z = 1.0;                   // its two-sided p-value
  double p_fisher = 1.0;              // two-sided Fisher exact p-value
  double p_holm = 1.0;                // p_fisher Holm-adjusted within the goalie's family of pairs
};

// Every pair of strikers (a < b) against every goalie, goalie by goalie: goalies * C(strikers,
// 2) entries. result.cells must be config.strikers x config.goalies (else std::invalid_argument).
std::vector<StrikerComparison> CompareStrikers(const StudyConfig& config,
                                               const StudyResult& result);

// One CSV row per cell with a header row: striker,goalie,cycles,attempts,goals,caught,missed,
// timeouts,goal_rate,wilson_lo,wilson_hi,mean_shot_distance_m, then one column of attempts per
// Cause named by CauseName (goal,caught_before_shot,...,timeout).
std::string StudyCsv(const StudyResult& result);

// A calibration bin's label: "<=-5", "-4", ..., "9", ">=10" (cycles of shot-margin), "none".
std::string MarginBinLabel(int bin);

// One row of a calibration table: shots decided at one shot-margin bin and their goals.
struct CalibrationRow {
  int bin = 0;        // MarginBin index, 0..kMarginBins-1
  std::string label;  // MarginBinLabel(bin)
  int shots = 0;      // shots decided at this shot-margin (cycles)
  int goals = 0;      // of those, goals
  double rate = 0.0;  // goals / shots (0 without shots)
  Interval wilson;    // Wilson 95% interval of rate
};

// The calibration table of one cell: every bin, kMarginBins rows.
std::vector<CalibrationRow> CalibrationOf(const PairingResult& cell);

// One goalie's calibration over all strikers of a study (shot-margin at the decision vs goal
// rate, summed over the goalie's column).
struct GoalieCalibration {
  agent::StrategySpec goalie;        // the goalie
  std::vector<CalibrationRow> rows;  // every bin, kMarginBins rows
};

// The calibration per goalie (config.goalies order); throws std::invalid_argument on a shape
// mismatch.
std::vector<GoalieCalibration> CalibrationByGoalie(const StudyConfig& config,
                                                   const StudyResult& result);

// A trial fingerprint as 16 lower-case hex digits.
std::string TrialHashHex(std::uint64_t hash);

// The outcome breakdown as aligned text: a row per cell (striker, goalie, attempts, then the
// attempts per Cause by CauseName), for printing after StudyTable.
std::string CauseTable(const StudyConfig& config, const StudyResult& result);

// The calibration per goalie as aligned text: margin bins down (only bins with shots), per
// goalie "goals/shots pct%" across.
std::string CalibrationTable(const StudyConfig& config, const StudyResult& result);

// One cell as "goals/attempts pct% [lo-hi]" (Wilson 95% interval, in %).
std::string CellText(const PairingResult& cell);

// The study as an aligned text table, strikers down, goalies across, one CellText per cell.
std::string StudyTable(const StudyConfig& config, const StudyResult& result);

// Writes text to path through a temporary file of its own (path.RANDOM.tmp, made with O_EXCL,
// never through a link) and a rename; throws std::runtime_error naming the path if it cannot
// (the temporary file is removed). For a set of files published together see ResultSet.
void WriteFileAtomic(const std::string& path, std::string_view text);

}  // namespace imbbop::experiment
