// Strategies: agents that turn a Belief into commands, found by name in a registry and built
// from strings such as "imbbop(margin=1,steal=6)", "runout(at=24)" or the paper's aliases.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/agent/belief.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {

// A strategy string that names nothing registered, or has a bad parameter: what() says which.
class StrategyError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// What a striker's shot looked like, for tests and analysis.
struct ShotRecord {
  int time = 0;                  // cycle of the decision
  double goal_distance = 0.0;    // m, ball to the goal centre when it decided
  double shot_margin = 0.0;      // cycles, the model's shot-margin then (kNever if not computed)
  double cycles_to_steal = 0.0;  // cycles, the goalie's then
  double model_speed = 0.0;      // m/cycle, the speed the shot plan rated by the model predicts
  int model_kicks = 0;           // kicks that plan takes
  int kicks = 0;                 // kick commands sent for the shot so far
  int release_time = -1;         // cycle of the final kick (-1: not yet, or the shot was lost)
};

// An agent: one player's decision maker. Strategies never read the World, only the Belief.
class Agent {
 public:
  virtual ~Agent() = default;
  // This cycle's commands.
  virtual PlayerCommands Act(const Params& params, const Belief& belief) = 0;
  // Forget everything about the previous trial.
  virtual void Reset() {}
  // The strategy's canonical spec, e.g. "imbbop(margin=1,steal=6)".
  virtual std::string Spec() const = 0;
  // A striker's shot decision in the current trial, if it has shot.
  virtual std::optional<ShotRecord> shot() const { return std::nullopt; }
  // A goalie: whether it has left its line (run out or gone for the ball) in this trial.
  virtual bool left_line() const { return false; }
};

// A parsed strategy string: its registered name and parameter values.
struct StrategySpec {
  std::string name;                      // canonical name ("imbbop", "runout", ...)
  std::map<std::string, double> params;  // every parameter, defaults filled in
  std::string alias;                     // the alias it was given by ("s1"), if any
  // The canonical string, e.g. "runout(at=24)".
  std::string ToString() const;
  // A short label for tables: the alias if any, else ToString().
  std::string Label() const;
};

// One parameter of a strategy.
struct ParamSpec {
  std::string name;
  double default_value;
  double min, max;        // allowed range, inclusive
  std::string doc;        // unit and meaning
  bool optional = false;  // written in a spec string only when it differs from its default
};

// A registered strategy.
struct StrategyInfo {
  std::string name;
  std::string role;  // "striker" or "goalie"
  std::string doc;
  std::vector<ParamSpec> params;
  std::unique_ptr<Agent> (*make)(const Params& params, const StrategySpec& spec);
};

// Every registered strategy, strikers then goalies.
const std::vector<StrategyInfo>& Strategies();
// The paper's aliases: s1..s5, g1..g3, to their strategy strings.
const std::vector<std::pair<std::string, std::string>>& Aliases();

// Parses "name", "name(k=v,...)" or an alias for role ("striker"/"goalie"); throws
// StrategyError for an unknown name, a name of the other role, an unknown parameter, a
// parameter given twice, a value that is not a number or out of range, malformed syntax, or a
// range (LO:HI:STEP stands for several strategies: ParseStrategyList expands it).
StrategySpec ParseStrategy(std::string_view text, std::string_view role);

// Parses a list of specs, one per item: "all" gives the paper's set for role (the aliases that
// name a strategy of that role: s1..s5 or g1..g3), and a parameter value LO:HI:STEP is a sweep
// expanding to LO, LO+STEP, ... up to HI (included when on the grid), every combination of a
// spec's sweeps in the registry's parameter order, the last varying fastest, each value
// rounded to 12 significant digits and checked like a plain value. Throws StrategyError as
// ParseStrategy does, for STEP <= 0, LO > HI, more than 10,000 combinations in one spec, or one
// strategy given twice (by alias or in full).
std::vector<StrategySpec> ParseStrategyList(const std::vector<std::string>& items,
                                            std::string_view role);

// Builds the agent a spec describes (ParseStrategy's output).
std::unique_ptr<Agent> MakeAgent(const Params& params, const StrategySpec& spec);

}  // namespace imbbop::agent
