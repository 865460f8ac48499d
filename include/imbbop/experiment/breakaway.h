// The paper's isolated breakaway test: a striker and the ball start 30 m from the goal, the
// goalie beside it; the striker tries to score, the goalie to stop it; trials follow each other
// within a cycle budget per pairing, so the number of attempts is an outcome (paper: 95 to 215
// per 10,000 cycles).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "imbbop/agent/strategy.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"

namespace imbbop::experiment {

// How each trial starts and ends.
struct TrialSetup {
  double start_distance = 30.0;        // m, ball to the goal centre
  double distance_jitter = 1.0;        // m, the start distance varies uniformly by +/- this
  double angle_jitter = 15.0;          // deg, the start's bearing from the goal varies by +/- this
  double goalie_depth = 1.0;           // m, the goalie starts this far in front of the goal centre
  int trial_cycle_limit = 300;         // cycles after which a trial ends as a timeout
  bool recover_stamina = true;         // the trainer restores stamina at every trial's start
  std::int64_t shard_cycles = 100000;  // a pairing's budget is simulated in shards this long
};

// Why a trial ended.
enum class Outcome : std::uint8_t {
  kGoal,     // the striker scored
  kCaught,   // the goalie caught the ball
  kMissed,   // the ball left the pitch without a goal (goal kick, corner, kick-in), or a fault
  kTimeout,  // trial_cycle_limit cycles without an end
};

// The totals of one striker-goalie pairing.
struct PairingResult {
  agent::StrategySpec striker, goalie;
  std::uint64_t seed = 0;   // the pairing's own seed
  std::int64_t cycles = 0;  // cycles simulated
  int attempts = 0;         // trials that ended within the budget
  int goals = 0, caught = 0, missed = 0, timeouts = 0;
  int shots = 0;                   // attempts in which the striker shot
  double shot_distance_sum = 0.0;  // m, sum over shots of the ball's distance to the goal
  // Adds another run's counts (e.g. a shard of the same pairing) to these.
  void Add(const PairingResult& o) {
    cycles += o.cycles;
    attempts += o.attempts;
    goals += o.goals;
    caught += o.caught;
    missed += o.missed;
    timeouts += o.timeouts;
    shots += o.shots;
    shot_distance_sum += o.shot_distance_sum;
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
  // Called when a trial ends.
  virtual void OnTrialEnd(Outcome) {}
};

// The world at the start of a trial: the striker (left 9) and the ball, the goalie (right 1),
// with the start drawn from the world's generator.
void StartTrial(const Params& params, const TrialSetup& setup, World& world);

// Runs one pairing for budget cycles from seed. Allocates nothing per cycle.
PairingResult RunPairing(const Params& params, const agent::StrategySpec& striker,
                         const agent::StrategySpec& goalie, std::int64_t budget, std::uint64_t seed,
                         const TrialSetup& setup = {}, CycleObserver* observer = nullptr);

// A whole study: every striker against every goalie.
struct StudyConfig {
  Params params = Params::Era1999();
  std::vector<agent::StrategySpec> strikers, goalies;
  std::int64_t cycles_per_pairing = 10000;
  std::uint64_t seed = 1;
  int threads = 1;
  TrialSetup setup;
  // Called now and then from the calling thread with (cycles done, cycles in all).
  std::function<void(std::int64_t, std::int64_t)> progress;
};

// The results, strikers x goalies, row-major (cells[i * goalies + j]).
struct StudyResult {
  std::vector<PairingResult> cells;
  double seconds = 0.0;  // wall time
};

// Runs the study. The results depend only on the config, never on threads: each pairing and
// each of its shards has a seed derived from (seed, striker, goalie, shard) by ShardSeed.
StudyResult RunStudy(const StudyConfig& config);

// The seed RunStudy gives shard k (the pairing's cycles from k * shard_cycles on) of cell
// (row-major: striker * goalies + goalie) in a study seeded study_seed: RunPairing from it with
// the shard's budget replays the shard, and with a smaller budget the shard's first cycles.
std::uint64_t ShardSeed(std::uint64_t study_seed, std::size_t cell, std::uint64_t shard);

}  // namespace imbbop::experiment
