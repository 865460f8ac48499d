#include "imbbop/agent/strategy.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include "imbbop/io/escape.h"
#include "spec_text.h"
#include "strategies.h"

namespace imbbop::agent {
namespace {

std::string Trim(std::string_view s) {
  return std::string(detail::TrimSpec(s));
}

constexpr auto& Num = detail::SpecNumber;
constexpr auto& ParseNumber = detail::ParseSpecNumber;

// v rounded to 12 significant digits: LO + k*STEP without binary noise (0.3, not
// 0.30000000000000004)
double Round12(double v) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.12g", v);
  double r = v;
  ParseNumber(buf.data(), r);
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

// Most combinations one spec's ranges may expand to.
constexpr double kMaxCombinations = 10000;

const StrategyInfo* FindInfo(std::string_view name) {
  for (const StrategyInfo& i : Strategies()) {
    if (i.name == name) return &i;
  }
  return nullptr;
}

}  // namespace

// the registration functions of the build list (CMakeLists.txt IMBBOP_STRATEGIES)
namespace detail {
#define IMBBOP_STRATEGY(FILE) StrategyInfo IMBBOP_STRATEGY_FUNCTION(FILE)();
#include "strategy_list.inc"
#undef IMBBOP_STRATEGY
}  // namespace detail

std::string_view RoleName(Role role) {
  switch (role) {
    case Role::kStriker: return "striker";
    case Role::kGoalie: return "goalie";
    case Role::kDefender: return "defender";
    case Role::kMidfielder: return "midfielder";
    case Role::kForward: return "forward";
  }
  return "?";
}

std::optional<Role> ParseRole(std::string_view name) {
  for (const Role r : kRoles) {
    if (RoleName(r) == name) return r;
  }
  return std::nullopt;
}

const std::vector<StrategyInfo>& Strategies() {
  static const std::vector<StrategyInfo> kAll = [] {
    std::vector<StrategyInfo> v = {
#define IMBBOP_STRATEGY(FILE) detail::IMBBOP_STRATEGY_FUNCTION(FILE)(),
#include "strategy_list.inc"
#undef IMBBOP_STRATEGY
    };
    std::stable_sort(v.begin(), v.end(), [](const StrategyInfo& x, const StrategyInfo& y) {
      return x.role < y.role;
    });
    return v;
  }();
  return kAll;
}

const std::vector<std::pair<std::string, std::string>>& Aliases() {
  static const std::vector<std::pair<std::string, std::string>> kAliases = [] {
    std::vector<std::pair<std::string, std::string>> v;
    for (const StrategyInfo& i : Strategies()) {
      for (const StrategyAlias& a : i.aliases) v.emplace_back(a.alias, a.spec);
    }
    return v;
  }();
  return kAliases;
}

std::string StrategySpec::ToString() const {
  const StrategyInfo* info = FindInfo(name);
  std::string s = name;
  if (info == nullptr || info->params.empty()) return s;
  std::string args;
  for (const ParamSpec& p : info->params) {
    const double v = params.at(p.name);
    if (p.optional && v == p.default_value) continue;
    args += (args.empty() ? "" : ",") + p.name + "=" + Num(v);
  }
  return args.empty() ? s : s + "(" + args + ")";
}

std::string StrategySpec::Label() const {
  return alias.empty() ? ToString() : alias;
}

namespace {

// A parsed strategy string whose parameters may hold ranges: every value of each parameter,
// in the registry's parameter order.
struct ParsedSpec {
  const StrategyInfo* info = nullptr;
  std::string alias;
  std::vector<std::vector<double>> values;  // per info->params entry, at least one value
  bool has_range = false;
};

// the values of the range "LO:HI:STEP" (text) of parameter ps of strategy name
std::vector<double> ExpandRange(const std::string& name, const ParamSpec& ps,
                                const std::string& text) {
  std::vector<std::string> parts;
  std::size_t at = 0;
  for (;;) {
    const auto colon = text.find(':', at);
    parts.push_back(Trim(text.substr(at, colon == std::string::npos ? colon : colon - at)));
    if (colon == std::string::npos) break;
    at = colon + 1;
  }
  const std::string what = name + ": " + ps.name + " = " + io::Escaped(text);
  if (parts.size() != 3) throw StrategyError(what + ": a range is LO:HI:STEP, e.g. 2:12:2");
  double lo = 0.0, hi = 0.0, step = 0.0;
  const char* part_names[] = {"LO", "HI", "STEP"};
  double* part_values[] = {&lo, &hi, &step};
  for (int i = 0; i < 3; ++i) {
    if (!ParseNumber(parts[i], *part_values[i])) {
      throw StrategyError(what + ": " + part_names[i] + " '" + io::Escaped(parts[i]) +
                          "' is not a number");
    }
  }
  if (step <= 0.0) throw StrategyError(what + ": STEP must be > 0");
  if (lo > hi) throw StrategyError(what + ": LO must be <= HI");
  // HI is on the grid if it is within 1e-9 (relative) of LO + k*STEP
  const double q = (hi - lo) / step;
  const double last = std::floor(q + 1e-9 * std::max(1.0, q));
  if (!(last + 1 <= kMaxCombinations)) {
    throw StrategyError(what + ": " + Num(last + 1) + " values, more than the " +
                        Num(kMaxCombinations) + " a spec may expand to");
  }
  std::vector<double> out;
  for (int k = 0; k <= static_cast<int>(last); ++k) {
    const double v = Round12(lo + k * step);
    if (v < ps.min || v > ps.max) {
      throw StrategyError(what + ": " + Num(v) + " is out of range [" + Num(ps.min) + ", " +
                          Num(ps.max) + "] (" + ps.doc + ")");
    }
    out.push_back(v);
  }
  return out;
}

ParsedSpec ParseRanges(std::string_view text_in, Role role) {
  std::string text = Trim(text_in);
  ParsedSpec parsed;
  for (const auto& [a, full] : Aliases()) {
    if (text == a) {
      parsed.alias = a;
      text = full;
      break;
    }
  }
  const auto open = text.find('(');
  const std::string name = Trim(text.substr(0, open));
  const StrategyInfo* info = FindInfo(name);
  if (info == nullptr) {
    std::string known, aliases;
    for (const StrategyInfo& i : Strategies()) {
      if (i.role != role) continue;
      known += (known.empty() ? "" : ", ") + i.name;
      for (const StrategyAlias& a : i.aliases) aliases += (aliases.empty() ? "" : ", ") + a.alias;
    }
    throw StrategyError("unknown " + std::string(RoleName(role)) + " strategy '" +
                        io::Escaped(name) + "' (known: " + known +
                        (aliases.empty() ? "" : "; aliases " + aliases) + ")");
  }
  if (info->role != role) {
    throw StrategyError("'" + name + "' is a " + std::string(RoleName(info->role)) +
                        " strategy, not a " + std::string(RoleName(role)) + " one");
  }
  parsed.info = info;
  for (const ParamSpec& p : info->params) parsed.values.push_back({p.default_value});
  std::set<std::string> given;
  if (open != std::string::npos) {
    if (text.back() != ')') throw StrategyError("missing ')' in '" + io::Escaped(text) + "'");
    const std::string inner = text.substr(open + 1, text.size() - open - 2);
    std::size_t at = 0;
    while (at <= inner.size()) {
      const auto comma = inner.find(',', at);
      const std::string item =
          Trim(inner.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      at = comma == std::string::npos ? inner.size() + 1 : comma + 1;
      if (item.empty()) {
        if (inner.find_first_not_of(" \t") == std::string::npos) break;  // "name()"
        throw StrategyError("empty parameter in '" + io::Escaped(text) + "'");
      }
      const auto eq = item.find('=');
      if (eq == std::string::npos) {
        throw StrategyError("parameter '" + io::Escaped(item) + "' of " + name +
                            " is not key=value");
      }
      const std::string key = Trim(item.substr(0, eq));
      const std::string value = Trim(item.substr(eq + 1));
      std::size_t index = info->params.size();
      for (std::size_t i = 0; i < info->params.size(); ++i) {
        if (info->params[i].name == key) index = i;
      }
      if (index == info->params.size()) {
        std::string known;
        for (const ParamSpec& p : info->params) known += (known.empty() ? "" : ", ") + p.name;
        throw StrategyError("unknown parameter '" + io::Escaped(key) + "' of " + name +
                            (known.empty() ? " (it takes none)" : " (known: " + known + ")"));
      }
      if (!given.insert(key).second) {
        throw StrategyError(name + ": parameter " + key + " is given twice in '" +
                            io::Escaped(text) + "'");
      }
      const ParamSpec& ps = info->params[index];
      if (value.find(':') != std::string::npos) {
        parsed.values[index] = ExpandRange(name, ps, value);
        parsed.has_range = true;
        continue;
      }
      double v = 0.0;
      if (!ParseNumber(value, v)) {
        throw StrategyError(name + ": " + key + " = '" + io::Escaped(value) + "' is not a number");
      }
      if (v < ps.min || v > ps.max) {
        throw StrategyError(name + ": " + key + " = " + io::Escaped(value) + " is out of range [" +
                            Num(ps.min) +
                            ", " + Num(ps.max) + "] (" + ps.doc + ")");
      }
      parsed.values[index] = {v};
    }
  }
  double combinations = 1;
  for (const std::vector<double>& v : parsed.values) combinations *= static_cast<double>(v.size());
  if (combinations > kMaxCombinations) {
    throw StrategyError("'" + io::Escaped(text) + "' expands to " + Num(combinations) +
                        " combinations, more than the " + Num(kMaxCombinations) + " allowed");
  }
  return parsed;
}

// every combination of parsed's values, the last parameter varying fastest
std::vector<StrategySpec> Expand(const ParsedSpec& parsed) {
  const std::vector<ParamSpec>& ps = parsed.info->params;
  std::vector<StrategySpec> out;
  std::vector<std::size_t> k(ps.size(), 0);
  for (;;) {
    StrategySpec spec;
    spec.name = parsed.info->name;
    spec.alias = parsed.alias;
    for (std::size_t i = 0; i < ps.size(); ++i) spec.params[ps[i].name] = parsed.values[i][k[i]];
    out.push_back(std::move(spec));
    std::size_t i = ps.size();
    while (i > 0 && ++k[i - 1] == parsed.values[i - 1].size()) k[--i] = 0;
    if (i == 0) return out;
  }
}

}  // namespace

StrategySpec ParseStrategy(std::string_view text, Role role) {
  const ParsedSpec parsed = ParseRanges(text, role);
  if (parsed.has_range) {
    throw StrategyError("'" + io::Escaped(Trim(text)) +
                        "' has a range (LO:HI:STEP), which stands for several strategies: give "
                        "it as a list (ParseStrategyList, e.g. --striker)");
  }
  return Expand(parsed).front();
}

std::vector<StrategySpec> ParseStrategyList(const std::vector<std::string>& items, Role role) {
  std::vector<StrategySpec> out;
  for (const std::string& item : items) {
    if (Trim(item) == "all") {
      // the aliases registered with the strategies of this role
      for (const StrategyInfo& i : Strategies()) {
        if (i.role != role) continue;
        for (const StrategyAlias& a : i.aliases) out.push_back(ParseStrategy(a.alias, role));
      }
    } else {
      for (StrategySpec& s : Expand(ParseRanges(item, role))) out.push_back(std::move(s));
    }
  }
  // one strategy given twice (e.g. s1 and imbbop(margin=1,steal=6)) would be two rows alike
  std::map<std::string, std::string> seen;  // ToString() -> Label()
  for (const StrategySpec& s : out) {
    const auto [it, fresh] = seen.emplace(s.ToString(), s.Label());
    if (!fresh) {
      throw StrategyError(
          "'" + s.ToString() + "' is given twice" +
          (it->second == s.Label() ? "" : " (as " + it->second + " and " + s.Label() + ")"));
    }
  }
  return out;
}

void Agent::Start(const Params& params) {
  if (started_) throw std::logic_error("agent " + Spec() + ": Start called twice");
  params_ = params;
  started_ = true;
  OnStart();
}

void Agent::NotStarted() const {
  throw std::logic_error("agent " + Spec() + ": Act before Start (it has no parameters yet)");
}

std::unique_ptr<Agent> MakeAgent(const StrategySpec& spec) {
  const StrategyInfo* info = FindInfo(spec.name);
  if (info == nullptr) throw StrategyError("unknown strategy '" + spec.name + "'");
  return info->make(spec);
}

std::unique_ptr<Agent> MakeStartedAgent(const Params& params, const StrategySpec& spec) {
  std::unique_ptr<Agent> agent = MakeAgent(spec);
  agent->Start(params);
  return agent;
}

}  // namespace imbbop::agent
