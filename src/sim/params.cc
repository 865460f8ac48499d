#include "imbbop/sim/params.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "imbbop/sim/server_real.h"

namespace imbbop {
namespace {

// the profiles Profile accepts, in the order ProfileNames lists them
constexpr std::array<std::string_view, 2> kProfileNames = {"rcss19", "era1999"};

// shortest text that reads back as exactly v (as fmt's "{}" prints it)
std::string FormatNumber(double v) {
  std::array<char, 64> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc()) return "?";
  return std::string(buf.data(), end);
}

std::string Describe(std::string_view name, double value) {
  std::string s(name);
  s += " = ";
  s += FormatNumber(value);
  return s;
}

// a relation lo <= hi that Validate enforces (by member, so the names stay with the values)
struct Relation {
  std::string_view lo_name;
  double Params::*lo;
  std::string_view hi_name;
  double Params::*hi;
};

#define IMBBOP_REL(a, b)           \
  Relation {                       \
#a, &Params::a, #b, &Params::b \
  }
constexpr std::array<Relation, 9> kRelations = {
    IMBBOP_REL(minpower, maxpower),
    IMBBOP_REL(min_dash_power, max_dash_power),
    IMBBOP_REL(min_dash_angle, max_dash_angle),
    IMBBOP_REL(minmoment, maxmoment),
    IMBBOP_REL(minneckmoment, maxneckmoment),
    IMBBOP_REL(minneckang, maxneckang),
    IMBBOP_REL(min_catch_angle, max_catch_angle),
    IMBBOP_REL(effort_min, effort_init),
    IMBBOP_REL(recover_min, recover_init),
};
#undef IMBBOP_REL

}  // namespace

std::string_view UnsimulatedReason(std::string_view name) {
  for (const UnsimulatedParam& u : kUnsimulatedParams) {
    if (u.name == name) return u.reason;
  }
  return {};
}

std::string_view DescribeCheck(ParamCheck check) {
  switch (check) {
    case ParamCheck::kAny:
      return "must be a finite number";
    case ParamCheck::kPositive:
      return "must be > 0";
    case ParamCheck::kNonNegative:
      return "must be >= 0";
    case ParamCheck::kUnitInterval:
      return "must be in [0, 1]";
    case ParamCheck::kInteger:
      return "must be an integer";
    case ParamCheck::kBool:
      return "must be true or false (1 or 0)";
  }
  return "must be valid";
}

bool SatisfiesCheck(ParamCheck check, double value) {
  if (!std::isfinite(value)) return false;
  switch (check) {
    case ParamCheck::kAny:
      return true;
    case ParamCheck::kPositive:
      return value > 0.0;
    case ParamCheck::kNonNegative:
      return value >= 0.0;
    case ParamCheck::kUnitInterval:
      return value >= 0.0 && value <= 1.0;
    case ParamCheck::kInteger:
      return value == std::trunc(value);
    case ParamCheck::kBool:
      return value == 0.0 || value == 1.0;
  }
  return false;
}

namespace {

// p's values as rcssserver runs with them: written to its server.conf and read back by its
// configuration parser (ServerConfRoundTrip: player_size 0.3 becomes 0.30000000000000004; see
// include/imbbop/sim/server_real.h and docs/rcssserver-rules.md §0.1)
Params AsTheServerReadsThem(Params p) {
  for (const ParamInfo& info : Params::Table()) {
    p.*(info.member) = ServerConfRoundTrip(p.*(info.member));
  }
  return p;
}

}  // namespace

Params Params::Rcss19() {
  return AsTheServerReadsThem(Params{});
}

Params Params::Era1999() {
  Params p;
  p.ball_speed_max = 2.7;
  p.ball_accel_max = 1.6;
  p.player_speed_max = 1.0;
  p.kick_power_rate = 0.016;
  p.kick_rand = 0.0;
  p.catchable_area_l = 2.0;
  p.stamina_max = 3500.0;
  p.stamina_inc_max = 35.0;
  p.min_dash_power = -100.0;  // backward dashes allowed (at twice the stamina cost)
  p.extra_stamina = 0.0;      // no dashing below zero stamina
  p.stamina_capacity = -1.0;  // no capacity limit
  // rcssserver 5/6 had no penalty shoot-outs (penalty_shoot_outs and the pen_* options came in
  // version 9) and no illegal defence (version 16): a final draw after the extra halves is
  // time over, and illegal_defense_number stays 0 (off)
  p.penalty_shoot_outs = 0.0;
  p.illegal_defense_number = 0.0;
  p.noise_model = NoiseModel::kPerComponent;
  p.omni_dash = false;
  p.profile = "era1999";
  return AsTheServerReadsThem(p);
}

Params Params::Profile(std::string_view name) {
  if (name == "rcss19") return Rcss19();
  if (name == "era1999") return Era1999();
  std::string msg = "unknown profile '";
  msg += name;
  msg += "' (known: ";
  for (std::size_t i = 0; i < kProfileNames.size(); ++i) {
    if (i > 0) msg += ", ";
    msg += kProfileNames[i];
  }
  msg += ")";
  throw std::invalid_argument(msg);
}

std::vector<std::string> Params::ProfileNames() {
  return {kProfileNames.begin(), kProfileNames.end()};
}

const std::vector<ParamInfo>& Params::Table() {
#define IMBBOP_PARAM_INFO(name, def, check, doc) \
  ParamInfo{#name, &Params::name, def, ParamCheck::check, doc},
  static const std::vector<ParamInfo> table = {IMBBOP_SERVER_PARAMS(IMBBOP_PARAM_INFO)};
#undef IMBBOP_PARAM_INFO
  return table;
}

const ParamInfo* Params::Find(std::string_view name) {
  for (const ParamInfo& info : Table()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

void Params::Validate() const {
  // each value against its own check
  for (const ParamInfo& info : Table()) {
    const double v = this->*info.member;
    if (!std::isfinite(v)) {
      throw std::invalid_argument(Describe(info.name, v) + ": must be finite");
    }
    if (!SatisfiesCheck(info.check, v)) {
      throw std::invalid_argument(Describe(info.name, v) + ": " +
                                  std::string(DescribeCheck(info.check)));
    }
  }
  // the combinations the simulator does not simulate
  if (keepaway != 0.0) {
    throw std::invalid_argument(
        "keepaway = 1: keepaway mode (rcssserver's KeepawayRef) is not simulated; use 0");
  }
  const std::pair<std::string_view, double> waits[] = {
      {"pen_before_setup_wait", pen_before_setup_wait},
      {"pen_setup_wait", pen_setup_wait},
      {"pen_ready_wait", pen_ready_wait},
      {"pen_taken_wait", pen_taken_wait}};
  for (const auto& [name, v] : waits) {
    if (v < 0.0) {
      throw std::invalid_argument(Describe(name, v) +
                                  ": must be >= 0 (rcssserver's PenaltyRef stalls on a negative "
                                  "timer; not simulated)");
    }
  }
  // relations between values
  for (const Relation& r : kRelations) {
    const double lo = this->*r.lo;
    const double hi = this->*r.hi;
    if (lo > hi) {
      throw std::invalid_argument(Describe(r.lo_name, lo) +
                                  ": must be <= " + Describe(r.hi_name, hi));
    }
  }
}

}  // namespace imbbop
