#include "imbbop/experiment/annotate.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace imbbop::experiment {
namespace {

using json = nlohmann::json;

// a model time or margin: null when there is none (kNever) or it is huge
json Num(double v) {
  return std::isfinite(v) && std::fabs(v) < 1e9 ? json(v) : json(nullptr);
}

json Point(Vec2 p) {
  return json::array({p.x, p.y});
}

json PlayerJson(Side side, int unum) {
  return json{{"side", side == Side::kLeft ? "l" : "r"}, {"unum", unum}};
}

}  // namespace

json StrikerThresholds(const agent::StrategySpec& striker) {
  json t = json::object();
  for (const char* key : {"margin", "steal", "d"}) {
    if (const auto it = striker.params.find(key); it != striker.params.end()) t[key] = it->second;
  }
  return t;
}

AnnotationBuilder::AnnotationBuilder(const Params& params, agent::StrategySpec striker,
                                     agent::StrategySpec goalie)
    : params_(params), striker_(std::move(striker)), goalie_(std::move(goalie)) {}

void AnnotationBuilder::Add(const World& w, int show_time, const agent::DecisionRecord& d) {
  AnnotatedCycle c;
  c.time = show_time;
  c.decided_on = w.time;
  c.decision = d;
  const Player& holder = w.player(d.side, d.unum);
  c.cone = model::MakeCone(params_, holder.pos, d.side);
  std::array<Vec2, kTeamSize> mates{}, opponents{};
  std::size_t nm = 0, no = 0;
  for (const Player& p : w.players) {
    if (!p.enabled) continue;
    if (p.side == d.side) {
      mates[nm++] = p.pos;
    } else {
      opponents[no++] = p.pos;
      if (c.cone.Contains(p.pos)) c.in_cone[c.in_cone_count++] = p.unum;
    }
  }
  c.breakaway = model::OurBreakaway(params_, w.ball.pos, std::span<const Vec2>(mates.data(), nm),
                                    std::span<const Vec2>(opponents.data(), no), d.side)
                    .breakaway();
  cycles_.push_back(c);
}

json CycleJson(const AnnotatedCycle& c) {
  const agent::DecisionRecord& d = c.decision;
  json in_cone = json::array();
  const Side them = Opponent(d.side);
  for (int k = 0; k < c.in_cone_count; ++k) in_cone.push_back(PlayerJson(them, c.in_cone[k]));
  return json{{"time", c.time},
              {"decided_on", c.decided_on},
              {"holder", PlayerJson(d.side, d.unum)},
              {"targets", json::array({Point(d.targets[0]), Point(d.targets[1])})},
              {"chosen", d.chosen},
              {"aim", Point(d.aim)},
              {"blocking_point", d.has_blocking_point ? Point(d.blocking_point) : json(nullptr)},
              {"T", d.has_blocking_point ? Num(d.T) : json(nullptr)},
              {"t", d.has_blocking_point ? Num(d.t) : json(nullptr)},
              {"shot_margin", Num(d.shot_margin)},
              {"cycles_to_steal", Num(d.cycles_to_steal)},
              {"goal_distance", d.goal_distance},
              {"cone",
               {{"vertex", Point(c.cone.vertex)},
                {"goal", Point(c.cone.goal)},
                {"half_angle_deg", c.cone.half_angle() * 180.0 / std::numbers::pi},
                {"min_distance", c.cone.min_distance}}},
              {"in_cone", std::move(in_cone)},
              {"breakaway", c.breakaway},
              {"decision", d.shoot ? "shoot" : "dribble"}};
}

namespace {

// the ANNOTATIONS object without its cycles
json Head(const agent::StrategySpec& striker, const agent::StrategySpec& goalie) {
  return json{{"format", "imbbop-annotations"},
              {"version", 1},
              {"striker", striker.ToString()},
              {"goalie", goalie.ToString()},
              {"thresholds", StrikerThresholds(striker)}};
}

}  // namespace

json AnnotationBuilder::Json() const {
  json cycles = json::array();
  for (const AnnotatedCycle& c : cycles_) cycles.push_back(CycleJson(c));
  json a = Head(striker_, goalie_);
  a["cycles"] = std::move(cycles);
  return a;
}

std::string AnnotationBuilder::Dump() const {
  // json objects keep their keys sorted: "cycles" comes first
  std::string out = "{\"cycles\":[";
  for (std::size_t i = 0; i < cycles_.size(); ++i) {
    if (i > 0) out += ',';
    out += CycleJson(cycles_[i]).dump();
  }
  out += "],";
  out += Head(striker_, goalie_).dump().substr(1);
  return out;
}

void AnnotatingObserver::OnDecision(const World& decided_on, const World& shown,
                                    const agent::DecisionRecord& d) {
  builder_.Add(decided_on, shown.time, d);
  if (next_ != nullptr && next_->WantsDecisions()) next_->OnDecision(decided_on, shown, d);
}

}  // namespace imbbop::experiment
