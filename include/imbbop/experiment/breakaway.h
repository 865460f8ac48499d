// The paper's isolated breakaway test: a striker and the ball start 30 m from the goal, the
// goalie beside it; the striker tries to score, the goalie to stop it; trials follow each other
// within a cycle budget per pairing, so the number of attempts is an outcome (paper: 95 to 215
// per 10,000 cycles).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop::experiment {

// How each trial starts and ends.
struct TrialSetup {
  double start_distance = 30.0;        // m, ball to the goal centre
  double distance_jitter = 1.0;        // m, the start distance varies uniformly by +/- this
  double angle_jitter = 15.0;          // deg, the start's bearing from the goal varies by +/- this
  double goalie_depth = 1.0;           // m, the goalie starts this far in front of the goal centre
  int trial_cycle_limit = 300;         // cycles after which a trial ends as a timeout
  int reset_cycles = 0;                // cycles of pause (nothing moves) between two trials
  std::int64_t shard_cycles = 100000;  // a pairing's budget is simulated in shards this long
};

// Why a trial ended.
enum class Outcome : std::uint8_t {
  kGoal,     // the striker scored
  kCaught,   // the goalie caught the ball
  kMissed,   // the ball left the pitch without a goal (goal kick, corner, kick-in), or a fault
  kTimeout,  // trial_cycle_limit cycles without an end
};

// Why a trial ended, in detail (each refines one Outcome).
enum class Cause : std::uint8_t {
  kGoal,                // kGoal
  kCaughtBeforeShot,    // kCaught: the goalie took the ball before the striker shot
  kCaughtFromShot,      // kCaught: caught from the shot, no touch or post in between
  kCaughtAfterRebound,  // kCaught: caught after the shot hit a post or bounced off a player
  kWide,                // kMissed: the shot crossed the goal line outside the goal
  kPost,                // kMissed: the shot hit a post, then left the pitch
  kOutOfPlay,           // kMissed: any other end of play (touchline, before a shot, a fault)
  kTimeout,             // kTimeout
};
inline constexpr int kCauseCount = 8;

// "goal", "caught_before_shot", "caught_from_shot", "caught_after_rebound", "wide", "post",
// "out_of_play", "timeout".
std::string_view CauseName(Cause c);
// The Outcome a Cause refines.
Outcome OutcomeOf(Cause c);
// "goal", "caught", "missed", "timeout".
std::string_view OutcomeName(Outcome o);

// Calibration bins of the shot-margin at the decision (cycles): bin 0 holds margins <=
// kMarginBinMin, then one bin per whole cycle up to >= kMarginBinMax; the last bin holds
// decisions without a finite margin (no goalie, or the ball never reaches the goal).
inline constexpr int kMarginBinMin = -5;
inline constexpr int kMarginBinMax = 10;
inline constexpr int kMarginBins = kMarginBinMax - kMarginBinMin + 2;
// The calibration bin of a shot-margin (cycles; non-finite: the last bin).
int MarginBin(double shot_margin);

// One trial, as --trials writes it: everything needed to audit the model's decision.
struct TrialRecord {
  std::uint32_t cell = 0;         // the pairing (row-major: striker * goalies + goalie)
  std::uint32_t shard = 0;        // the budget shard it ran in
  std::uint32_t index = 0;        // the trial's index within its shard
  std::uint64_t seed = 0;         // the world's seed at the trial's start (replays the trial)
  int start_time = 0;             // cycle of the pairing's clock at the start (its place in a log)
  double start_x = 0.0;           // m, the ball's start
  double start_y = 0.0;           // m
  Cause cause = Cause::kTimeout;  // how it ended
  int cycles = 0;                 // cycles from the start to the end
  bool shot = false;              // the striker decided to shoot
  int decision_cycle = -1;        // cycles from the start to the decision (-1: no shot)
  double decision_distance = 0;   // m, ball to the goal centre at the decision
  double shot_margin = 0;         // cycles, the model's shot-margin at the decision (inf: none)
  double cycles_to_steal = 0;     // cycles, the goalie's cycles-to-steal at the decision
  double model_shot_speed = 0;    // m/cycle, the speed the shot plan predicts
  int model_kicks = 0;            // kicks the shot plan takes
  double shot_speed = 0;          // m/cycle, the ball's speed as the final kick left it (0: none)
  int kicks = 0;                  // kick commands from the decision to the ball leaving
  double goalie_x = 0.0;          // m, where the goalie got the ball (caught; else 0)
  double goalie_y = 0.0;          // m
};

// One trial's accounting, cycle by cycle, as the study judges it: a goal by the left, a catch
// by the goalie (right 1), the end of play_on, or trial_cycle_limit cycles.
class TrialJudge {
 public:
  // Starts a trial seeded seed whose start is w (record() is reset).
  void Begin(const World& w, std::uint64_t seed);
  // After each step (w after it, ev its events) with the striker's shot report (nullopt: none
  // so far, or a striker that reports none): true once the trial is over (record() holds it).
  bool Observe(const Params& params, const TrialSetup& setup, const World& w, const Events& ev,
               const std::optional<agent::ShotRecord>& shot);
  // The record so far (cycles counted; cause and shot complete once Observe said over).
  const TrialRecord& record() const { return rec_; }

 private:
  TrialRecord rec_;
  bool released_ = false, rebound_ = false, post_ = false;
  int shot_time_ = -1;
  int trial_start_ = 0;  // the world's clock at the trial's start
};

// The totals of one striker-goalie pairing.
struct PairingResult {
  agent::StrategySpec striker, goalie;
  std::uint64_t seed = 0;   // the pairing's own seed
  std::int64_t cycles = 0;  // cycles simulated
  int attempts = 0;         // trials that ended within the budget
  int goals = 0, caught = 0, missed = 0, timeouts = 0;
  int shots = 0;                          // attempts in which the striker shot
  double shot_distance_sum = 0.0;         // m, sum over shots of the ball's distance to the goal
  std::array<int, kCauseCount> causes{};  // attempts by Cause
  std::array<int, kMarginBins> margin_shots{};  // shots by the shot-margin at the decision
  std::array<int, kMarginBins> margin_goals{};  // of those, goals
  std::uint64_t trial_hash = 0;  // a fingerprint of every trial (equal: identical trials)
  // Adds another run's counts (e.g. the next shard of the same pairing) to these; the
  // fingerprint depends on the order of the runs added.
  void Add(const PairingResult& o) {
    cycles += o.cycles;
    attempts += o.attempts;
    goals += o.goals;
    caught += o.caught;
    missed += o.missed;
    timeouts += o.timeouts;
    shots += o.shots;
    shot_distance_sum += o.shot_distance_sum;
    for (int k = 0; k < kCauseCount; ++k) causes[k] += o.causes[k];
    for (int k = 0; k < kMarginBins; ++k) {
      margin_shots[k] += o.margin_shots[k];
      margin_goals[k] += o.margin_goals[k];
    }
    trial_hash = CombineHash(trial_hash, o.trial_hash);
  }
  // The fingerprint of h followed by v.
  static std::uint64_t CombineHash(std::uint64_t h, std::uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h * 0xff51afd7ed558ccdULL;
  }
  // Goals per attempt (0 without attempts).
  double goal_rate() const { return attempts > 0 ? static_cast<double>(goals) / attempts : 0.0; }
  // Mean distance (m) from which the striker shot.
  double mean_shot_distance() const { return shots > 0 ? shot_distance_sum / shots : 0.0; }
};

// Sees every simulated cycle of a pairing (e.g. to write a game log).
class CycleObserver {
 public:
  virtual ~CycleObserver() = default;
  // Called after every step with the world.
  virtual void OnCycle(const World& world) = 0;
  // Called when a trial ends, with its record.
  virtual void OnTrialEnd(const TrialRecord&) {}
  // Whether it wants the striker's decisions (OnDecision); asked at each trial's start. Only
  // then does the striker record them (and rate its shot every cycle); the play is the same.
  virtual bool WantsDecisions() const { return false; }
  // Called after OnCycle in every cycle the striker had the ball and decided, with the world it
  // decided on (before the step) and the world OnCycle just had (after it), both on the
  // pairing's clock and score, and the striker's own record of the decision (its time is the
  // trial world's clock, without the pairing's offset).
  virtual void OnDecision(const World& /*decided_on*/, const World& /*shown*/,
                          const agent::DecisionRecord& /*decision*/) {}
};

// The world at the start of a trial, by trainer commands only: the striker (left 9) and the
// ball, the goalie (right 1), play on, stamina recovered, the start drawn from the world's
// generator.
void StartTrial(const Params& params, const TrialSetup& setup, World& world);

// Runs one pairing for budget cycles from seed: trials one after another, each in a fresh world
// seeded from (seed, trial index), with setup.reset_cycles of pause after each; a trial the
// budget cuts off is not counted. trials, if given, receives every counted trial's record.
// Allocates nothing per cycle (trials aside).
PairingResult RunPairing(const Params& params, const agent::StrategySpec& striker,
                         const agent::StrategySpec& goalie, std::int64_t budget, std::uint64_t seed,
                         const TrialSetup& setup = {}, CycleObserver* observer = nullptr,
                         std::vector<TrialRecord>* trials = nullptr);

// Plays one trial again from its record's seed (start_time places it on an observer's clock):
// the same record results.
TrialRecord ReplayTrial(const Params& params, const agent::StrategySpec& striker,
                        const agent::StrategySpec& goalie, std::uint64_t trial_seed, int start_time,
                        const TrialSetup& setup = {}, CycleObserver* observer = nullptr);

// A whole study: every striker against every goalie.
struct StudyConfig {
  Params params = Params::Era1999();
  std::vector<agent::StrategySpec> strikers, goalies;
  std::int64_t cycles_per_pairing = 10000;
  std::uint64_t seed = 1;
  int threads = 1;
  TrialSetup setup;
  bool keep_trials = false;  // StudyResult::trials gets one record per trial
  // Called now and then from the calling thread with (cycles done, cycles in all).
  std::function<void(std::int64_t, std::int64_t)> progress;
};

// The results, strikers x goalies, row-major (cells[i * goalies + j]).
struct StudyResult {
  std::vector<PairingResult> cells;
  std::vector<TrialRecord> trials;  // with keep_trials: by cell, then shard, then index
  double seconds = 0.0;             // wall time
};

// Runs the study. The results depend only on the config, never on threads: each pairing and
// each of its shards has a seed derived from (seed, striker, goalie, shard) by ShardSeed.
StudyResult RunStudy(const StudyConfig& config);

// Runs worker on threads threads, the calling thread among them, and returns when all are done;
// with report, the calling thread instead calls report every 200 ms until it returns false. A
// thread the system cannot create is done without (the workers share the work).
void RunWorkers(int threads, const std::function<void()>& worker,
                const std::function<bool()>& report = {});

// The seed RunStudy gives shard k (the pairing's cycles from k * shard_cycles on) of cell
// (row-major: striker * goalies + goalie) in a study seeded study_seed: RunPairing from it with
// the shard's budget replays the shard, and with a smaller budget the shard's first cycles.
std::uint64_t ShardSeed(std::uint64_t study_seed, std::size_t cell, std::uint64_t shard);

}  // namespace imbbop::experiment
