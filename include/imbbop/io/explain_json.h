// The models' Explain structs as JSON (nlohmann::ordered_json: keys in the order written here),
// with the units in the key names: "_m" metres, "_cycles" simulator cycles, "_deg" degrees;
// positions are [x, y] in metres. A time no bound reaches (infinity, "never") is null. The
// `imbbop shot --json` document is built from these.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/intercept.h"
#include "imbbop/model/pass.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"

namespace imbbop::io {

// The JSON value type of these serialisers (insertion-ordered keys).
using Json = nlohmann::ordered_json;

// A position (m) as [x, y].
Json PointJson(Vec2 p);

// A time in cycles: the number (-0 written as 0), or null if infinite.
Json CyclesJson(double cycles);

// One shot-target's values: target, goalie_best_case, path_distance_m, blocking_point,
// T_cycles, t_cycles, shot_margin_cycles, reaches_target.
Json ShotExplainJson(const model::ShotExplain& e);

// Both candidates (each ShotExplainJson plus "chosen"), chosen (0: -y post, 1: +y post),
// shot_target, shot_margin_cycles (of the chosen one), unstoppable.
Json ShotEvalJson(const model::ShotEval& e);

// better-shot(k) for teammate number k at position (m): teammate, position, teammate_shot
// (ShotEvalJson), holder_advantage_cycles, teammate_advantage_cycles, teammate_beats_goalie,
// exceeds_threshold, better_shot. The holder's own shot (b.holder) is not repeated: it is the
// same for every teammate (write it once with ShotEvalJson).
Json BetterShotJson(const model::BetterShotExplain& b, int k, Vec2 position);

// cycles-to-steal: <opponent>_best_case, steal_point, distance_m, holder_in_way, run_cycles,
// t_cycles (cycles-to-steal), T_cycles (kick-away), margin_cycles (T - t), can_dribble.
// opponent names the opponent in the key (the shot command's is "goalie").
Json StealJson(const model::StealExplain& e, std::string_view opponent = "opponent");

// our-breakaway and its cone: controlling_teammate (index, or null), <opponent>_controls,
// opponents_in_cone, our_breakaway, cone_vertex, cone_half_angle_deg. opponent names the
// controlling opponent in the key (the shot command's is "goalie").
Json BreakawayJson(const model::BreakawayExplain& e, const model::BreakawayCone& cone,
                   std::string_view opponent = "opponent");

// ideal interception: t_cycles (ideal_intercept_cycles, null if never), reachable,
// interception_point, ball_velocity (m/cycle), player_best_case, reach_m, distance_m,
// player_cycles.
Json InterceptJson(const model::InterceptExplain& e);

// pass_margin: reception_point, reaches_reception, T_cycles (the ball's to the reception point),
// receiver_best_case, receiver_cycles, receiver_in_time, opponents (each: opponent_best_case,
// blocking_point, T_cycles, t_cycles, lead_cycles = t - T, in_time), worst (index or null),
// pass_margin_cycles, threshold_cycles, safe.
Json PassJson(const model::PassExplain& e);

}  // namespace imbbop::io
