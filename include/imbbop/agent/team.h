// Teams of eleven: a CMUnited-99-like team (the paper's decisions with the ideal models) and a
// CMUnited-98-like team (the same skills, no ideal model in any decision), built from a spec
// such as "cmu99", "cmu99(breakaway=s2)", "cmu99(breakaway=imbbop(margin=1,steal=6))" or
// "cmu98". Each player is an Agent that reads only its Belief; the goalie is unum 1. Which
// behaviours come from the paper and which are ours: README.md, "Teams of eleven".
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/agent/strategy.h"
#include "imbbop/geom/vec2.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/params.h"

namespace imbbop::agent {

// The two teams.
enum class TeamKind : std::uint8_t {
  kCmu99,  // "cmu99": shot-margin, better-shot(k), cycles-to-steal, ideal interception and passes
  kCmu98,  // "cmu98": distance and opponent-count rules, never a pass near the opponent goal
};

// The kind's spec name: "cmu99", "cmu98".
std::string_view TeamKindName(TeamKind kind);

// A parsed team spec.
struct TeamSpec {
  TeamKind kind = TeamKind::kCmu99;
  // the striker strategy its ball holder plays on our-breakaway (any spec the breakaway study
  // accepts; cmu99's default s1, cmu98's s4)
  StrategySpec breakaway;
  std::map<std::string, double> params;  // every team parameter (TeamParams), defaults filled
  // The canonical string, e.g. "cmu99(breakaway=imbbop(margin=1,steal=6))" (parameters at
  // their defaults left out).
  std::string ToString() const;
  // A short label for tables: "cmu99(s2)", "cmu98", or ToString() when it has no alias.
  std::string Label() const;
};

// The numeric parameters of a team kind (name, default, range, doc), in spec order; "breakaway"
// is the one non-numeric parameter and is not listed.
const std::vector<ParamSpec>& TeamParams(TeamKind kind);

// Parses "cmu99", "cmu98" or "NAME(k=v,...)" where v is a number or, for breakaway, a striker
// spec (parentheses nest: "cmu99(breakaway=imbbop(margin=1,steal=6),better_shot_diff=4)").
// Throws StrategyError with a one-line message for an unknown team, parameter or strategy, a
// parameter given twice, a value out of range, or malformed syntax.
TeamSpec ParseTeam(std::string_view text);

// The eleven players of a team, index unum - 1 (unum 1 the goalie), started with params (they
// share what the team agrees before the game: formation, set plays, models). Throws
// StrategyError if the breakaway spec is not a striker strategy.
std::vector<std::unique_ptr<Agent>> MakeTeam(const TeamSpec& spec, const Params& params);

// What a team player did in a cycle.
enum class TeamAction : std::uint8_t {
  kNone,       // no body command (play not on for it, or nothing to do)
  kMove,       // a move command (before a kick-off, the goalie after a catch)
  kPosition,   // to (or at) its formation or set-play position
  kIntercept,  // going for the ball (its team's choice of who goes)
  kDribble,    // with the ball: a dribble kick or a run onto its own dribble
  kPass,       // a kick of a pass to receiver
  kShoot,      // a kick of a shot at the goal (outside a breakaway)
  kBreakaway,  // with the ball on our-breakaway: the breakaway strategy's dribble or shot
  kClear,      // a clearing kick (no pass, shot or dribble allowed)
  kHold,       // with the ball: kept it (a turn or a small kick) without moving on
  kCatch,      // the goalie's catch
  kTackle,     // a tackle
};

// The action's name: "none", "move", "position", "intercept", "dribble", "pass", "shoot",
// "breakaway", "clear", "hold", "catch", "tackle".
std::string_view TeamActionName(TeamAction action);

// One cycle's decision of a team player, with every model value it decided on (the per-cycle
// evidence: predicted against what then happens).
struct TeamDecision {
  int time = -1;                          // cycles, the belief's time (-1: never decided)
  TeamAction action = TeamAction::kNone;  // what it did
  bool kicked = false;                    // its body command is a kick
  bool release = false;                   // that kick is the one the ball leaves the kicker
                                          // with (the last kick of a pass, shot or clearance;
                                          // predicted from the belief: a contest can keep it)
  bool set_play = false;                  // it was taking its side's set play
  bool breakaway = false;                 // our-breakaway held for it as the ball holder
  bool breakaway_shot = false;            // kBreakaway: the kick is of the strategy's shot
  Vec2 target;                            // m, global: where the kick or the run aims
  int receiver = 0;                       // kPass: the receiver's unum (1..11), else 0
  double speed = 0.0;                     // m/cycle, the ball's speed as it leaves (kicks)
  // model values (model::kNever where not computed; cmu98 computes none of them):
  double shot_margin = model::kNever;       // cycles, T - t of the shot it would make (or made)
  double pass_margin = model::kNever;       // cycles, pass_margin of the pass it made
  double steal_margin = model::kNever;      // cycles, cycles-to-steal's T - t (nearest opponent)
  int better_shot = 0;                      // unum of the teammate better-shot(k) chose, 0 none
  double intercept_cycles = model::kNever;  // cycles, its ideal interception time (kIntercept)
};

// A team player's report: the trial protocol and the match statistics find it by dynamic_cast
// on the Agent (every player MakeTeam builds implements it).
class TeamMember {
 public:
  virtual ~TeamMember() = default;
  // The decision of its last Act (time -1 before its first).
  virtual const TeamDecision& last_decision() const = 0;
};

}  // namespace imbbop::agent
