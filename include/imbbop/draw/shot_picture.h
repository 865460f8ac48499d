// The shot picture: one situation near the goal and what the ideal goalie model, better-shot,
// cycles-to-steal and our-breakaway say about it (`imbbop shot --picture`). The attacked half of
// the pitch (widened to show everyone) with the goal, both candidate shot paths, the blocking
// points and the goalie's runs to them, its reach and uncertainty, the teammates' ideal shots
// and the breakaway cone; a legend panel on the right and a caption below.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "imbbop/draw/svg.h"
#include "imbbop/geom/vec2.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"

namespace imbbop::draw {

// Pixels per metre of the field.
inline constexpr double kShotScale = 10.0;
// Width of the legend panel right of the field (px).
inline constexpr double kShotLegendWidth = 320.0;
// Height of the caption panel below the field and legend (px).
inline constexpr double kShotCaptionHeight = 62.0;
// The SVG <title> of the shot picture.
inline constexpr std::string_view kShotTitle = "imbbop shot: the ideal goalie model";

// One situation and the models' results: what the shot picture shows.
struct ShotScene {
  Params params;                 // goal_width (the goal) and player_speed_max (uncertainty)
  model::ShotInput holder;       // the holder's shot: ball (m), speed (m/cycle), kicks, goalie
  Side attacking = Side::kLeft;  // the holder's side: kLeft attacks the goal at x = +52.5
  Vec2 shooter;                  // m, the ball holder
  std::vector<Vec2> teammates;   // m, numbered 1, 2, ... in order
  double reach = 0.0;            // m, the goalie reach used
  std::string profile;           // the parameters' description, for the legend ("rcss19")
  std::string rule;              // the blocking rule's name, for the legend ("closest")
  std::string bound;             // the capability bound's name, for the legend ("speed")
  model::ShotEval shot;          // the holder's shot
  std::vector<model::BetterShotExplain> better;  // better-shot(k) for teammates[k - 1]
  int best_pass = -1;                            // index into teammates to pass to, or -1
  model::StealExplain steal;                     // cycles-to-steal of the goalie
  model::BreakawayExplain breakaway;             // our-breakaway
  model::BreakawayCone cone{};                   // its cone (vertex at the controlling player)
};

// Where the field lies in the picture: metres to pixels (x right, y down as on the field).
struct ShotFrame {
  double xmin = 0.0;  // m, the field's x at the picture's left edge
  double xmax = 0.0;  // m, the field's x at the field's right edge (the legend starts there)
  double ymin = 0.0;  // m, the field's y at the top edge (-(pitch width / 2 + margin))
  double ymax = 0.0;  // m, the field's y at the field's bottom edge
  // The pixel of field position v (m).
  Point P(Vec2 v) const { return {(v.x - xmin) * kShotScale, (v.y - ymin) * kShotScale}; }
  // A length of m metres in pixels.
  static double L(double m) { return m * kShotScale; }
  // The field part's width (px).
  double field_width() const { return L(xmax - xmin); }
  // The field part's height (px).
  double field_height() const { return L(ymax - ymin); }
};

// The frame of scene's picture: the attacked half from 3 m behind the centre line, widened to
// 3 m beyond every player and the ball, within the pitch and its margin; all of the width.
ShotFrame MakeShotFrame(const ShotScene& scene);

// The shot picture of scene, (field width + kShotLegendWidth) x (field height +
// kShotCaptionHeight) px; write it with ToSvg(kShotTitle) or render its ToJson().
Drawing DrawShot(const ShotScene& scene);

}  // namespace imbbop::draw
