// Environments for learning: the paper's breakaway trial (experiment/breakaway.h) with some of
// its players driven by actions from outside, one simulator cycle per step, in the shape
// Gymnasium and PettingZoo expect (the Python module wraps these: python/imbbop/envs.py).
// Features are in the simulator's units (m, m/cycle, cycles), global coordinates, the strikers
// attacking the goal at x = +52.5 m (docs in README "Python").
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/agent/game_loop.h"
#include "imbbop/agent/learner.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"

namespace imbbop::env {

// How learners act.
enum class ActionMode : std::uint8_t {
  kHigh,  // a choice: striker 0 dribble, 1 shoot, 2 pass, 3 move; goalie 0 guard, 1 intercept
  kLow,   // a command: kind 0 noop, 1 dash(power, dir), 2 turn(moment), 3 kick(power, dir),
          // 4 catch(dir) (the goalie only), rcssserver's units and ranges
};

// Every action is kActionWidth doubles: high: {choice, 0, 0}; low: {kind, a, b}.
inline constexpr int kActionWidth = 3;
// Low-level kinds.
inline constexpr int kNoop = 0, kDash = 1, kTurn = 2, kKick = 3, kCatch = 4;

// The bounds of one action component, for the spaces (inclusive).
struct ActionBound {
  double low = 0.0, high = 0.0;
};

// A breakaway environment: seats 0 .. strikers-1 are the strikers (left 9, 10; seat 0 starts
// with the ball), seat `strikers` the goalie (right 1). Each seat learns or plays a strategy.
struct EnvConfig {
  Params params = Params::Era1999();
  experiment::TrialSetup setup;  // the study's start; trial_cycle_limit is the truncation
  int strikers = 1;              // 1 or 2
  // the seats that learn (indices as above, ascending, at least one)
  std::vector<int> learners = {0};
  std::string striker = "s1";  // the striker strategy of scripted striker seats (a second
                               // scripted striker plays it through MakeSupportStriker)
  std::string goalie = "g2";   // the goalie strategy of a scripted goalie seat
  ActionMode mode = ActionMode::kHigh;
  // compute the model features (shot-margin, cycles-to-steal, better-shot; high mode needs
  // the striker's shot rating anyway); false: those features are 0 (faster)
  bool model_features = true;
  double teammate_offset = 10.0;  // m, the second striker starts this far beside the first
                                  // (toward the pitch's centre line y = 0, no random draw)
  double noise_z = 1.96;          // the learner strikers' aim (as striker strategies')
};

// Checks config (params.Validate too): throws std::invalid_argument / agent::StrategyError
// with one line naming what is wrong (bad seat, unknown strategy, wrong role, ...).
void ValidateConfig(const EnvConfig& config);

// The observation features of a seat, in order (name, unit). A striker's: self (x, y m,
// body_cos, body_sin, vx, vy m/cycle, stamina share), ball (x, y, vx, vy, kickable 0/1),
// goal_distance m (ball to the attacked goal's centre), the model block (shot_margin cycles,
// cycles_to_steal cycles, shot_speed m/cycle, shot_kicks, at_end 0/1, shooting 0/1), then per
// other seat in seat order (x, y, vx, vy, better_shot_gain cycles, open 0/1; the last two 0
// but for a striker's teammate). A goalie's: the same blocks, goal_distance to its own goal,
// the model block (shot_margin of the ball holder's ideal shot, cycles_to_steal of its own
// steal, 0, 0, 0, holding 0/1). Model values are clipped to [-kFeatureClip, kFeatureClip]
// (kFeatureClip where a model gives "never"), every feature to ObservationBounds.
// Names: "self_x", "self_y", "self_body_cos", "self_body_sin", "self_vx", "self_vy",
// "self_stamina", "ball_x", "ball_y", "ball_vx", "ball_vy", "ball_kickable", "goal_distance",
// then "shot_margin", "cycles_to_steal", "shot_speed", "shot_kicks", "at_end", "shooting" (a
// goalie's: "shot_margin", "cycles_to_steal", "model_2", "model_3", "model_4", "holding"), then
// "other<k>_x", "_y", "_vx", "_vy", "_better_shot_gain", "_open" (k = 0, 1: the other seats).
// A striker's model block is its LearnerStriker::Preview's (high-level learners) when it rates a
// shot (ball kickable, no shot under way); otherwise (no ball, a shot under way, or a low-level
// or scripted striker seat) shot_margin is kFeatureClip, cycles_to_steal model::CyclesToSteal of
// the goalie against it from its belief, shot_speed, shot_kicks, at_end 0; shooting is the
// Preview's (0 for other seats); better_shot_gain / open come from a rated Preview only. The
// goalie's holding flag is given even without model_features (it is not a model value).
std::vector<std::string> FeatureNames(const EnvConfig& config, int seat);
inline constexpr double kFeatureClip = 100.0;
// Features per seat (the same for every seat of a config).
int ObservationSize(const EnvConfig& config);
// The bounds of each feature (ObservationSize of them), for the spaces.
std::vector<ActionBound> ObservationBounds(const EnvConfig& config);
// The bounds of the kActionWidth components of seat's actions. High: {0, count - 1}, {0, 0},
// {0, 0} (components 1 and 2 are ignored: any finite value is accepted). Low: the kind {0,
// count - 1}; a and b each the hull of the ranges the kinds give them (a: dash power
// [min_dash_power, max_dash_power], turn moment [minmoment, maxmoment], kick power [0,
// maxpower], catch dir [min_catch_angle, max_catch_angle]; b: dash dir [min_dash_angle,
// max_dash_angle], kick dir [-180, 180]): Step accepts every action of a kind within that kind's
// ranges, all of which lie within these bounds (a box cannot be exact for several kinds).
std::vector<ActionBound> ActionBounds(const EnvConfig& config, int seat);
// The number of choices (high) or kinds (low) seat may take: striker high 2 (no teammate) or
// 4, goalie high 2; striker low 4, goalie low 5.
int ActionCount(const EnvConfig& config, int seat);

// What a step ends with.
struct StepOutcome {
  bool terminated = false;  // the trial ended (goal, catch, ball out of play)
  bool truncated = false;   // trial_cycle_limit cycles without an end
};

// One breakaway at a time (not thread-safe; one per thread). Allocates nothing per Step.
class BreakawayEnv {
 public:
  // Throws as ValidateConfig.
  explicit BreakawayEnv(const EnvConfig& config);
  ~BreakawayEnv();
  BreakawayEnv(const BreakawayEnv&) = delete;
  BreakawayEnv& operator=(const BreakawayEnv&) = delete;

  // Starts a trial in a fresh world seeded seed, as the study's TrialRunner does (the same seed
  // gives the same start, and with the learners replaying the study's agents the same trial).
  void Reset(std::uint64_t seed);
  // One cycle: learner i's action is actions[i * kActionWidth ...] (learners in config order);
  // scripted seats decide themselves, then the server steps. Throws std::invalid_argument
  // naming the learner and the component for an action outside ActionBounds, a non-integer
  // choice or kind, a pass without a teammate, a catch by a striker, or a step after the end
  // (before Reset). rewards: per learner: a striker +1 on a goal; the goalie +1 on a catch,
  // -1 on a goal; else 0.
  StepOutcome Step(std::span<const double> actions);
  // Seat i's features (ObservationSize of them) into out.
  void Observe(int seat, std::span<double> out) const;
  // Learner i's reward of the last Step.
  double reward(int learner) const { return rewards_[learner]; }
  // Whether the trial has ended (terminated or truncated) and awaits Reset.
  bool done() const { return done_; }
  // The trial's record so far (complete once done): the study's TrialRecord (cause judged as
  // the study does; a low-level striker reports no shot, so its catches are
  // caught_before_shot and its misses out_of_play).
  const experiment::TrialRecord& record() const { return record_; }
  // Cycles stepped in this trial.
  int cycles() const { return record_.cycles; }
  // The world (for rendering, logs, tests).
  const World& world() const { return world_; }
  // The player slot of seat i.
  int slot(int seat) const;
  // The config.
  const EnvConfig& config() const { return config_; }
  // The seed of the trial under way.
  std::uint64_t seed() const { return record_.seed; }

 private:
  friend class VectorEnv;
  // As BreakawayEnv(config), sharing with share (if not null; of the same config) what is built
  // from the parameters: the ideal shot, the learner strikers' planner and models.
  BreakawayEnv(const EnvConfig& config, const BreakawayEnv* share);

  struct Impl;
  EnvConfig config_;
  World world_;
  experiment::TrialRecord record_;
  std::vector<double> rewards_;
  bool done_ = true;
  std::unique_ptr<Impl> impl_;
};

// N breakaway environments stepped together (numpy in, numpy out in the Python module). Each
// sub-environment i draws its trials' seeds from its own stream of the reset seed (Rng's
// ForStream(seed, i)), so results do not depend on how many are stepped per call or on
// threads. Autoreset is Gymnasium's next-step mode: the step after one that ended a
// sub-environment's trial resets it (its actions are ignored) and returns the new trial's
// first observation with reward 0, not terminated, not truncated.
class VectorEnv {
 public:
  // n >= 1 copies of config (throws as ValidateConfig, or std::invalid_argument for n < 1).
  VectorEnv(const EnvConfig& config, int n);
  // Resets every sub-environment from seed; obs receives n * learners * ObservationSize.
  void Reset(std::uint64_t seed, std::span<double> obs);
  // One step of all: actions n * learners * kActionWidth; obs n * learners * ObservationSize;
  // rewards n * learners; terminated, truncated n. Throws as BreakawayEnv::Step, naming the
  // sub-environment; a throw leaves the sub-environments before it stepped.
  void Step(std::span<const double> actions, std::span<double> obs, std::span<double> rewards,
            std::span<std::uint8_t> terminated, std::span<std::uint8_t> truncated);
  // Sub-environment i.
  const BreakawayEnv& env(int i) const { return *envs_[i]; }
  // The number of sub-environments.
  int size() const { return static_cast<int>(envs_.size()); }

 private:
  std::vector<std::unique_ptr<BreakawayEnv>> envs_;
  std::vector<Rng> seeds_;                // per sub-environment: its trials' seeds
  std::vector<std::uint8_t> reset_next_;  // ended in the last step: reset in this one
};

}  // namespace imbbop::env
