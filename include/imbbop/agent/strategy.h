// Strategies: agents that turn a Belief into commands, found by name in a registry and built
// from strings such as "imbbop(margin=1,steal=6)", "runout(at=24)" or the paper's aliases. Each
// strategy registers itself, its role and its aliases from its own file (src/agent/strategies.h,
// README "Adding a strategy").
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/agent/belief.h"
#include "imbbop/sim/commands.h"
#include "imbbop/sim/params.h"

namespace imbbop::agent {

// The role a strategy plays. Only kStriker and kGoalie have strategies today (the breakaway);
// kDefender, kMidfielder and kForward are the field roles of the teams to come, not yet used.
// New roles go at the end, with their name in RoleName.
enum class Role { kStriker, kGoalie, kDefender, kMidfielder, kForward };

// Every role, in enum order.
inline constexpr Role kRoles[] = {Role::kStriker, Role::kGoalie, Role::kDefender,
                                  Role::kMidfielder, Role::kForward};
// The role's name: "striker", "goalie", "defender", "midfielder", "forward".
std::string_view RoleName(Role role);
// The role a name (RoleName's) stands for, or nullopt.
std::optional<Role> ParseRole(std::string_view name);

// A strategy string that names nothing registered, or has a bad parameter: what() says which.
class StrategyError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// An agent: one player's decision maker. Strategies never read the World, only the Belief.
// It is built from its spec alone; the server's parameters reach it once, through Start, before
// it first acts (on the real server they arrive after connecting).
class Agent {
 public:
  virtual ~Agent() = default;
  // Gives the agent the server's parameters (kept as a copy); once, before the first Act.
  // Throws std::logic_error if called a second time.
  void Start(const Params& params);
  // Whether Start has been called.
  bool started() const { return started_; }
  // This cycle's commands for belief. Throws std::logic_error before Start.
  PlayerCommands Act(const Belief& belief) {
    if (!started_) NotStarted();
    return Decide(belief);
  }
  // Forget everything about the previous trial (the parameters stay).
  virtual void Reset() {}
  // The strategy's canonical spec, e.g. "imbbop(margin=1,steal=6)".
  virtual std::string Spec() const = 0;
  // (What a breakaway reports beyond commands: imbbop/agent/breakaway_report.h.)

 protected:
  // The parameters Start gave (only valid once started()).
  const Params& params() const { return params_; }
  // Called by Start once params() holds the parameters: builds what depends on them.
  virtual void OnStart() {}
  // This cycle's commands (Act's, once started).
  virtual PlayerCommands Decide(const Belief& belief) = 0;

 private:
  [[noreturn]] void NotStarted() const;

  Params params_;
  bool started_ = false;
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

// A short name for one strategy string of a registered strategy, e.g. the paper's "s1".
struct StrategyAlias {
  std::string alias;  // "s1"
  std::string spec;   // what it stands for, naming the strategy it is registered with
};

// A registered strategy.
struct StrategyInfo {
  std::string name;  // canonical name, unique over all roles
  Role role = Role::kStriker;     // the role it plays: ParseStrategy(text, role) finds it
  std::string doc;                // one line for --list
  std::vector<ParamSpec> params;  // in the order spec strings write them
  // Builds the agent of a spec of this strategy (not yet started: Agent::Start).
  std::unique_ptr<Agent> (*make)(const StrategySpec& spec) = nullptr;
  std::vector<StrategyAlias> aliases;  // the paper's aliases of this strategy ("all" picks them)
};

// Every registered strategy, by role (enum order), then in the build list's order.
const std::vector<StrategyInfo>& Strategies();
// Every registered alias (the paper's s1..s5, g1..g3) to its strategy string, in Strategies()
// order.
const std::vector<std::pair<std::string, std::string>>& Aliases();

// Parses "name", "name(k=v,...)" or an alias for role; throws
// StrategyError for an unknown name, a name of the other role, an unknown parameter, a
// parameter given twice, a value that is not a number or out of range, malformed syntax, or a
// range (LO:HI:STEP stands for several strategies: ParseStrategyList expands it).
StrategySpec ParseStrategy(std::string_view text, Role role);

// Parses a list of specs, one per item: "all" gives the paper's set for role (the aliases of
// the strategies of that role: s1..s5 or g1..g3), and a parameter value LO:HI:STEP is a sweep
// expanding to LO, LO+STEP, ... up to HI (included when on the grid), every combination of a
// spec's sweeps in the registry's parameter order, the last varying fastest, each value
// rounded to 12 significant digits and checked like a plain value. Throws StrategyError as
// ParseStrategy does, for STEP <= 0, LO > HI, more than 10,000 combinations in one spec, or one
// strategy given twice (by alias or in full).
std::vector<StrategySpec> ParseStrategyList(const std::vector<std::string>& items, Role role);

// Builds the agent a spec describes (ParseStrategy's output), not yet started: it gets the
// server's parameters by Agent::Start before it acts.
std::unique_ptr<Agent> MakeAgent(const StrategySpec& spec);
// MakeAgent(spec), then Start(params): for a simulation, where the parameters are known at once.
std::unique_ptr<Agent> MakeStartedAgent(const Params& params, const StrategySpec& spec);

}  // namespace imbbop::agent
