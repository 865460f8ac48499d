#include "imbbop/io/explain_json.h"

#include <cmath>
#include <string>
#include <utility>

namespace imbbop::io {

Json PointJson(Vec2 p) {
  return Json::array({p.x, p.y});
}

Json CyclesJson(double cycles) {
  if (cycles == 0.0) cycles = 0.0;  // no -0 in the output
  return std::isfinite(cycles) ? Json(cycles) : Json(nullptr);
}

Json ShotExplainJson(const model::ShotExplain& e) {
  return {{"target", PointJson(e.target)},
          {"goalie_best_case", PointJson(e.goalie)},
          {"path_distance_m", e.path_distance},
          {"blocking_point", PointJson(e.blocking_point)},
          {"T_cycles", CyclesJson(e.ball_to_goalie_cycles)},
          {"t_cycles", CyclesJson(e.goalie_to_ball_cycles)},
          {"shot_margin_cycles", CyclesJson(e.shot_margin())},
          {"reaches_target", e.reaches_target}};
}

Json ShotEvalJson(const model::ShotEval& e) {
  Json cands = Json::array();
  for (int i = 0; i < 2; ++i) {
    Json c = ShotExplainJson(e.candidates[i]);
    c["chosen"] = i == e.chosen;
    cands.push_back(std::move(c));
  }
  return {{"candidates", std::move(cands)},
          {"chosen", e.chosen},
          {"shot_target", PointJson(e.best().target)},
          {"shot_margin_cycles", CyclesJson(e.shot_margin())},
          {"unstoppable", e.unstoppable()}};
}

Json BetterShotJson(const model::BetterShotExplain& b, int k, Vec2 position) {
  return {{"teammate", k},
          {"position", PointJson(position)},
          {"teammate_shot", ShotEvalJson(b.teammate)},
          {"holder_advantage_cycles", CyclesJson(b.holder_advantage)},
          {"teammate_advantage_cycles", CyclesJson(b.teammate_advantage)},
          {"teammate_beats_goalie", b.teammate_beats_goalie},
          {"exceeds_threshold", b.exceeds_threshold},
          {"better_shot", b.better_shot()}};
}

Json StealJson(const model::StealExplain& e, std::string_view opponent) {
  return {{std::string(opponent) + "_best_case", PointJson(e.opponent)},
          {"steal_point", PointJson(e.steal_point)},
          {"distance_m", e.distance},
          {"holder_in_way", e.holder_in_way},
          {"run_cycles", CyclesJson(e.run_cycles)},
          {"t_cycles", CyclesJson(e.cycles_to_steal)},
          {"T_cycles", CyclesJson(e.kick_away_cycles)},
          {"margin_cycles", CyclesJson(e.margin())},
          {"can_dribble", e.can_dribble}};
}

Json BreakawayJson(const model::BreakawayExplain& e, const model::BreakawayCone& cone,
                   std::string_view opponent) {
  return {{"controlling_teammate",
           e.controlling_teammate >= 0 ? Json(e.controlling_teammate) : Json(nullptr)},
          {std::string(opponent) + "_controls", e.controlling_opponent >= 0},
          {"opponents_in_cone", e.opponents_in_cone},
          {"our_breakaway", e.breakaway()},
          {"cone_vertex", PointJson(cone.vertex)},
          {"cone_half_angle_deg", Rad2Deg(cone.half_angle())}};
}

Json InterceptJson(const model::InterceptExplain& e) {
  return {{"t_cycles", CyclesJson(e.cycles)},
          {"reachable", e.reachable()},
          {"interception_point", PointJson(e.point)},
          {"ball_velocity", PointJson(e.ball_vel)},
          {"player_best_case", PointJson(e.player)},
          {"reach_m", e.reach},
          {"distance_m", e.distance},
          {"player_cycles", CyclesJson(e.player_cycles)}};
}

Json PassJson(const model::PassExplain& e) {
  Json opps = Json::array();
  for (std::size_t i = 0; i < e.count; ++i) {
    const model::PassOpponentExplain& o = e.opponents[i];
    opps.push_back({{"opponent_best_case", PointJson(o.opponent)},
                    {"blocking_point", PointJson(o.blocking_point)},
                    {"T_cycles", CyclesJson(o.ball_cycles)},
                    {"t_cycles", CyclesJson(o.opponent_cycles)},
                    {"lead_cycles", CyclesJson(o.lead())},
                    {"in_time", o.in_time}});
  }
  return {{"reception_point", PointJson(e.reception)},
          {"reaches_reception", e.reaches_reception},
          {"T_cycles", CyclesJson(e.ball_cycles)},
          {"receiver_best_case", PointJson(e.receiver)},
          {"receiver_cycles", CyclesJson(e.receiver_cycles)},
          {"receiver_in_time", e.receiver_in_time()},
          {"opponents", std::move(opps)},
          {"worst", e.worst >= 0 ? Json(e.worst) : Json(nullptr)},
          {"pass_margin_cycles", CyclesJson(e.pass_margin)},
          {"threshold_cycles", e.threshold},
          {"safe", e.safe()}};
}

}  // namespace imbbop::io
