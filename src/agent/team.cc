// The team spec (ParseTeam, ToString, Label), the team's parameters and MakeTeam.
#include "imbbop/agent/team.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "spec_text.h"
#include "team_internal.h"

namespace imbbop::agent {

namespace {

constexpr auto& Num = detail::SpecNumber;
constexpr auto& ParseNumber = detail::ParseSpecNumber;
constexpr auto& Trim = detail::TrimSpec;

// the default breakaway strategy of kind (the paper: CMUnited-99's s1, CMUnited-98's s4)
const char* DefaultBreakaway(TeamKind kind) {
  return kind == TeamKind::kCmu99 ? "s1" : "s4";
}

}  // namespace

std::string_view TeamKindName(TeamKind kind) {
  switch (kind) {
    case TeamKind::kCmu99:
      return "cmu99";
    case TeamKind::kCmu98:
      return "cmu98";
  }
  return "?";
}

std::string_view TeamActionName(TeamAction action) {
  switch (action) {
    case TeamAction::kNone:
      return "none";
    case TeamAction::kMove:
      return "move";
    case TeamAction::kPosition:
      return "position";
    case TeamAction::kIntercept:
      return "intercept";
    case TeamAction::kDribble:
      return "dribble";
    case TeamAction::kPass:
      return "pass";
    case TeamAction::kShoot:
      return "shoot";
    case TeamAction::kBreakaway:
      return "breakaway";
    case TeamAction::kClear:
      return "clear";
    case TeamAction::kHold:
      return "hold";
    case TeamAction::kCatch:
      return "catch";
    case TeamAction::kTackle:
      return "tackle";
  }
  return "?";
}

// push_up is ours (the formation keeps the forwards at 8-10 m + half the ball's x): measured
// over 200 games cmu99 v cmu98 (seeds 101-300, both teams alike): push_up 0: 1.3 - 0.23 goals a
// game, 8: 2.1 - 0.5, 15: 3.4 - 0.8, 25: 4.3 - 1.7; cmu99 v cmu98(push_up=0): 2.9 - 0.36.
const std::vector<ParamSpec>& TeamParams(TeamKind kind) {
  static const std::vector<ParamSpec> cmu99 = {
      {"better_shot_diff", 5.0, 0.0, 50.0,
       "cycles, better-shot(k)'s threshold: pass when the teammate's shot is this much better"},
      {"shoot_margin", 1.0, -20.0, 50.0, "cycles, shoot when shot-margin < this"},
      {"shot_range", 30.0, 0.0, 120.0, "m, nobody shoots from farther from the goal centre"},
      {"kick_away", 3.0, 0.0, 20.0, "cycles, cycles-to-steal's T (cycles to kick the ball away)"},
      {"dribble_threshold", 1.0, -20.0, 20.0, "cycles, dribble only while T - t < this"},
      {"pass_threshold", 0.0, -20.0, 50.0, "cycles, pass only when pass_margin > this"},
      {"push_up", 15.0, 0.0, 60.0,
       "m, forwards push up to this far ahead of the ball, never beyond the offside line (ours)"},
  };
  static const std::vector<ParamSpec> cmu98 = {
      {"shot_distance", 17.0, 0.0, 120.0, "m, shoot within this of the goal centre"},
      {"far_shot_distance", 30.0, 0.0, 120.0,
       "m, also shoot within this when at most max_between opponents are between ball and goal"},
      {"max_between", 1.0, 0.0, 11.0, "opponents (integer) between ball and posts for a far shot"},
      {"dribble_clear", 5.0, 0.0, 50.0, "m, dribble while no opponent is within this"},
      {"shot_range", 30.0, 0.0, 120.0, "m, within this of the goal centre never pass"},
      {"push_up", 15.0, 0.0, 60.0,
       "m, forwards push up to this far ahead of the ball, never beyond the offside line (ours)"},
  };
  return kind == TeamKind::kCmu99 ? cmu99 : cmu98;
}

std::string TeamSpec::ToString() const {
  std::string args;
  const std::string b = breakaway.ToString();
  if (b != ParseStrategy(DefaultBreakaway(kind), Role::kStriker).ToString()) {
    args = "breakaway=" + b;
  }
  for (const ParamSpec& p : TeamParams(kind)) {
    const auto it = params.find(p.name);
    const double v = it == params.end() ? p.default_value : it->second;
    if (v == p.default_value) continue;
    args += (args.empty() ? "" : ",") + p.name + "=" + Num(v);
  }
  const std::string name(TeamKindName(kind));
  return args.empty() ? name : name + "(" + args + ")";
}

std::string TeamSpec::Label() const {
  const std::string b = breakaway.ToString();
  const bool default_break = b == ParseStrategy(DefaultBreakaway(kind), Role::kStriker).ToString();
  bool default_params = true;
  for (const ParamSpec& p : TeamParams(kind)) {
    const auto it = params.find(p.name);
    if (it != params.end() && it->second != p.default_value) default_params = false;
  }
  const std::string name(TeamKindName(kind));
  if (!default_params) return ToString();
  if (default_break) return name;
  if (!breakaway.alias.empty()) return name + "(" + breakaway.alias + ")";
  // the breakaway spelled in full: find its alias
  for (const auto& [alias, spec] : Aliases()) {
    if (spec == b) return name + "(" + alias + ")";
  }
  return ToString();
}

TeamSpec ParseTeam(std::string_view text) {
  const std::string quoted = "team '" + std::string(text) + "'";
  std::string_view t = Trim(text);
  const auto open = t.find('(');
  const std::string_view name = Trim(t.substr(0, open));
  TeamSpec spec;
  if (name == "cmu99") {
    spec.kind = TeamKind::kCmu99;
  } else if (name == "cmu98") {
    spec.kind = TeamKind::kCmu98;
  } else {
    throw StrategyError(quoted + ": unknown team '" + std::string(name) +
                        "' (known: cmu99, cmu98)");
  }
  const std::vector<ParamSpec>& specs = TeamParams(spec.kind);
  for (const ParamSpec& p : specs) spec.params[p.name] = p.default_value;
  std::string_view breakaway_text = DefaultBreakaway(spec.kind);
  if (open != std::string_view::npos) {
    if (t.back() != ')') throw StrategyError(quoted + ": missing ')' at the end");
    const std::string_view body = t.substr(open + 1, t.size() - open - 2);
    if (Trim(body).empty()) throw StrategyError(quoted + ": empty parameter list '()'");
    // split at the commas outside parentheses
    std::vector<std::string_view> items;
    int depth = 0;
    std::size_t start = 0;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const char c = body[i];
      if (c == '(') {
        ++depth;
      } else if (c == ')') {
        if (--depth < 0) throw StrategyError(quoted + ": unbalanced ')'");
      } else if (c == ',' && depth == 0) {
        items.push_back(body.substr(start, i - start));
        start = i + 1;
      }
    }
    if (depth != 0) throw StrategyError(quoted + ": unbalanced '('");
    items.push_back(body.substr(start));
    std::map<std::string, bool> seen;
    for (const std::string_view raw : items) {
      const std::string_view item = Trim(raw);
      const auto eq = item.find('=');
      if (item.empty()) throw StrategyError(quoted + ": empty parameter");
      if (eq == std::string_view::npos) {
        throw StrategyError(quoted + ": parameter '" + std::string(item) + "' has no '='");
      }
      const std::string key(Trim(item.substr(0, eq)));
      const std::string_view value = Trim(item.substr(eq + 1));
      if (seen[key]) throw StrategyError(quoted + ": parameter '" + key + "' given twice");
      seen[key] = true;
      if (key == "breakaway") {
        if (value.empty()) throw StrategyError(quoted + ": breakaway has no value");
        breakaway_text = value;
        continue;
      }
      const ParamSpec* ps = nullptr;
      for (const ParamSpec& p : specs) {
        if (p.name == key) ps = &p;
      }
      if (ps == nullptr) {
        std::string known = "breakaway";
        for (const ParamSpec& p : specs) known += ", " + p.name;
        throw StrategyError(quoted + ": unknown parameter '" + key + "' of " + std::string(name) +
                            " (known: " + known + ")");
      }
      double v = 0.0;
      if (!ParseNumber(value, v)) {
        throw StrategyError(quoted + ": " + key + "='" + std::string(value) + "' is not a number");
      }
      if (v < ps->min || v > ps->max) {
        throw StrategyError(quoted + ": " + key + "=" + Num(v) + " is out of range [" +
                            Num(ps->min) + ", " + Num(ps->max) + "]");
      }
      if (key == "max_between" && v != std::floor(v)) {
        throw StrategyError(quoted + ": max_between=" + Num(v) + " is not an integer");
      }
      spec.params[key] = v;
    }
  }
  try {
    spec.breakaway = ParseStrategy(breakaway_text, Role::kStriker);
  } catch (const StrategyError& e) {
    throw StrategyError(quoted + ": breakaway: " + e.what());
  }
  return spec;
}

namespace detail {

TeamConfig ConfigOf(const TeamSpec& spec) {
  TeamConfig c;
  c.kind = spec.kind;
  c.breakaway = spec.breakaway;
  const auto get = [&](const char* name, double& out) {
    if (const auto it = spec.params.find(name); it != spec.params.end()) out = it->second;
  };
  get("better_shot_diff", c.better_shot_diff);
  get("shoot_margin", c.shoot_margin);
  get("shot_range", c.shot_range);
  get("kick_away", c.kick_away);
  get("dribble_threshold", c.dribble_threshold);
  get("pass_threshold", c.pass_threshold);
  get("shot_distance", c.shot_distance);
  get("far_shot_distance", c.far_shot_distance);
  double between = c.max_between;
  get("max_between", between);
  c.max_between = static_cast<int>(between);
  get("dribble_clear", c.dribble_clear);
  get("push_up", c.push_up);
  c.spec = spec.ToString();
  return c;
}

}  // namespace detail

std::vector<std::unique_ptr<Agent>> MakeTeam(const TeamSpec& spec, const Params& params) {
  // the breakaway must be a striker strategy (ParseStrategy refuses a goalie's by name)
  ParseStrategy(spec.breakaway.ToString(), Role::kStriker);
  detail::TeamConfig config = detail::ConfigOf(spec);
  config.memo = std::make_shared<detail::TeamMemo>(params);
  std::vector<std::unique_ptr<Agent>> team;
  team.reserve(11);
  team.push_back(detail::MakeTeamGoalie(config));
  for (int unum = 2; unum <= 11; ++unum) team.push_back(detail::MakeFieldPlayer(config, unum));
  for (auto& a : team) a->Start(params);
  return team;
}

}  // namespace imbbop::agent
