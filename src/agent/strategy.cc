#include "imbbop/agent/strategy.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "strategies.h"

namespace imbbop::agent {
namespace {

std::string Trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

std::string Num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

const StrategyInfo* FindInfo(std::string_view name) {
  for (const StrategyInfo& i : Strategies()) {
    if (i.name == name) return &i;
  }
  return nullptr;
}

}  // namespace

const std::vector<StrategyInfo>& Strategies() {
  static const std::vector<StrategyInfo> kAll = [] {
    std::vector<StrategyInfo> v;
    v.push_back({"imbbop",
                 "striker",
                 "both models (paper's strategy 1): shoot when shot-margin < margin or the "
                 "goalie's cycles-to-steal < steal",
                 {{"margin", 1.0, -50.0, 50.0, "cycles, shot-margin threshold"},
                  {"steal", 6.0, 0.0, 50.0, "cycles, cycles-to-steal threshold"}},
                 &detail::MakeImbbopStriker});
    v.push_back({"steal",
                 "striker",
                 "stealing model only (strategy 2): shoot when cycles-to-steal < steal",
                 {{"steal", 6.0, 0.0, 50.0, "cycles, cycles-to-steal threshold"}},
                 &detail::MakeStealStriker});
    v.push_back({"margin",
                 "striker",
                 "shot-margin model only (strategy 3): shoot when shot-margin < margin",
                 {{"margin", 1.0, -50.0, 50.0, "cycles, shot-margin threshold"}},
                 &detail::MakeMarginStriker});
    v.push_back({"distance",
                 "striker",
                 "no model (strategies 4, 5): shoot once the ball is within d of the goal",
                 {{"d", 17.0, 0.0, 120.0, "m, distance from the goal centre"}},
                 &detail::MakeDistanceStriker});
    v.push_back({"wait",
                 "goalie",
                 "strategy 1: stay on the ball-goal line, go for the ball once it is shot",
                 {},
                 &detail::MakeWaitGoalie});
    v.push_back({"runout",
                 "goalie",
                 "strategies 2, 3: run out to take the ball once it is within at of the goal",
                 {{"at", 24.0, 0.0, 120.0, "m, distance from the goal centre"}},
                 &detail::MakeRunoutGoalie});
    return v;
  }();
  return kAll;
}

const std::vector<std::pair<std::string, std::string>>& Aliases() {
  static const std::vector<std::pair<std::string, std::string>> kAliases = {
      {"s1", "imbbop(margin=1,steal=6)"},
      {"s2", "steal(steal=6)"},
      {"s3", "margin(margin=1)"},
      {"s4", "distance(d=17)"},
      {"s5", "distance(d=25)"},
      {"g1", "wait"},
      {"g2", "runout(at=24)"},
      {"g3", "runout(at=35)"},
  };
  return kAliases;
}

std::string StrategySpec::ToString() const {
  const StrategyInfo* info = FindInfo(name);
  std::string s = name;
  if (info == nullptr || info->params.empty()) return s;
  s += '(';
  for (std::size_t i = 0; i < info->params.size(); ++i) {
    if (i > 0) s += ',';
    const std::string& k = info->params[i].name;
    s += k + "=" + Num(params.at(k));
  }
  return s + ')';
}

std::string StrategySpec::Label() const {
  return alias.empty() ? ToString() : alias;
}

StrategySpec ParseStrategy(std::string_view text_in, std::string_view role) {
  std::string text = Trim(text_in);
  std::string alias;
  for (const auto& [a, full] : Aliases()) {
    if (text == a) {
      alias = a;
      text = full;
      break;
    }
  }
  const auto open = text.find('(');
  const std::string name = Trim(text.substr(0, open));
  const StrategyInfo* info = FindInfo(name);
  if (info == nullptr) {
    std::string known;
    for (const StrategyInfo& i : Strategies()) {
      if (i.role == role) known += (known.empty() ? "" : ", ") + i.name;
    }
    throw StrategyError("unknown " + std::string(role) + " strategy '" + name + "' (known: " +
                        known + "; aliases " + (role == "striker" ? "s1..s5" : "g1..g3") + ")");
  }
  if (info->role != role) {
    throw StrategyError("'" + name + "' is a " + info->role + " strategy, not a " +
                        std::string(role) + " one");
  }
  StrategySpec spec;
  spec.name = name;
  spec.alias = alias;
  for (const ParamSpec& p : info->params) spec.params[p.name] = p.default_value;
  if (open != std::string::npos) {
    if (text.back() != ')') throw StrategyError("missing ')' in '" + text + "'");
    const std::string inner = text.substr(open + 1, text.size() - open - 2);
    std::size_t at = 0;
    while (at <= inner.size()) {
      const auto comma = inner.find(',', at);
      const std::string item =
          Trim(inner.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      at = comma == std::string::npos ? inner.size() + 1 : comma + 1;
      if (item.empty()) {
        if (inner.find_first_not_of(" \t") == std::string::npos) break;  // "name()"
        throw StrategyError("empty parameter in '" + text + "'");
      }
      const auto eq = item.find('=');
      if (eq == std::string::npos) {
        throw StrategyError("parameter '" + item + "' of " + name + " is not key=value");
      }
      const std::string key = Trim(item.substr(0, eq));
      const std::string value = Trim(item.substr(eq + 1));
      const ParamSpec* ps = nullptr;
      for (const ParamSpec& p : info->params) {
        if (p.name == key) ps = &p;
      }
      if (ps == nullptr) {
        std::string known;
        for (const ParamSpec& p : info->params) known += (known.empty() ? "" : ", ") + p.name;
        throw StrategyError("unknown parameter '" + key + "' of " + name +
                            (known.empty() ? " (it takes none)" : " (known: " + known + ")"));
      }
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
      if (ec != std::errc() || ptr != value.data() + value.size() || !std::isfinite(v)) {
        throw StrategyError(name + ": " + key + " = '" + value + "' is not a number");
      }
      if (v < ps->min || v > ps->max) {
        throw StrategyError(name + ": " + key + " = " + value + " is out of range [" +
                            Num(ps->min) + ", " + Num(ps->max) + "] (" + ps->doc + ")");
      }
      spec.params[key] = v;
    }
  }
  return spec;
}

std::vector<StrategySpec> ParseStrategyList(const std::vector<std::string>& items,
                                            std::string_view role) {
  std::vector<StrategySpec> out;
  for (const std::string& item : items) {
    if (Trim(item) == "all") {
      for (const auto& [a, full] : Aliases()) {
        if ((role == "striker" && a[0] == 's') || (role == "goalie" && a[0] == 'g')) {
          out.push_back(ParseStrategy(a, role));
        }
      }
    } else {
      out.push_back(ParseStrategy(item, role));
    }
  }
  return out;
}

std::unique_ptr<Agent> MakeAgent(const Params& params, const StrategySpec& spec) {
  const StrategyInfo* info = FindInfo(spec.name);
  if (info == nullptr) throw StrategyError("unknown strategy '" + spec.name + "'");
  return info->make(params, spec);
}

}  // namespace imbbop::agent
