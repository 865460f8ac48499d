#include "imbbop/draw/shot_picture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "imbbop/io/report_text.h"

namespace imbbop::draw {
namespace {

// the pitch and its margin (m)
constexpr double kMaxX = Params::kPitchLength / 2 + Params::kPitchMargin;  // 57.5 m
constexpr double kMaxY = Params::kPitchWidth / 2 + Params::kPitchMargin;   // 39 m

Style Stroke(std::string colour, double width, std::vector<double> dash = {}) {
  Style s;
  s.stroke = std::move(colour);
  s.stroke_width = width;
  s.dash = std::move(dash);
  return s;
}

Style Fill(std::string colour, double opacity = 1.0, std::string stroke = "none",
           double width = 1.0) {
  Style s;
  s.fill = std::move(colour);
  s.fill_opacity = opacity;
  s.stroke = std::move(stroke);
  s.stroke_width = width;
  return s;
}

TextStyle Font(double size, std::string colour = "#222222", bool bold = false,
               std::string anchor = "start") {
  TextStyle t;
  t.size = size;
  t.fill = std::move(colour);
  t.bold = bold;
  t.anchor = std::move(anchor);
  return t;
}

// an arc of radius r (m) around c from angle a0 to a1 (rad), as a polyline
std::vector<Point> Arc(const ShotFrame& f, Vec2 c, double r, double a0, double a1) {
  std::vector<Point> pts;
  constexpr int kSteps = 48;
  for (int i = 0; i <= kSteps; ++i) {
    const double a = a0 + (a1 - a0) * i / kSteps;
    pts.push_back(f.P(c + Vec2::FromPolar(r, a)));
  }
  return pts;
}

void Cross(Drawing& d, Point p, double size, const std::string& colour) {
  d.Line({p.x - size, p.y - size}, {p.x + size, p.y + size}, Stroke(colour, 2.5));
  d.Line({p.x - size, p.y + size}, {p.x + size, p.y - size}, Stroke(colour, 2.5));
}

// colours
constexpr std::string_view kGrass = "#4c9a4c";
constexpr std::string_view kMargin = "#3f8440";
constexpr std::string_view kChosen = "#ffd400";
constexpr std::string_view kOther = "#ffffff";
constexpr std::string_view kBlock = "#d62728";
constexpr std::string_view kBlockOther = "#ff9896";
constexpr std::string_view kGoalie = "#d62728";
constexpr std::string_view kUnseen = "#ff7f0e";
constexpr std::string_view kHolder = "#1f4fd6";
constexpr std::string_view kMate = "#00bcd4";
constexpr std::string_view kCone = "#fff176";

}  // namespace

ShotFrame MakeShotFrame(const ShotScene& s) {
  const int sign = Sign(s.attacking);
  // the attacked half, widened to show everyone
  std::vector<Vec2> people = {s.holder.ball, s.shooter, s.holder.goalie.pos};
  people.insert(people.end(), s.teammates.begin(), s.teammates.end());
  double lo = sign > 0 ? -3.0 : -kMaxX;
  double hi = sign > 0 ? kMaxX : 3.0;
  for (const Vec2 p : people) {
    if (sign > 0) lo = std::min(lo, p.x - 3.0);
    if (sign < 0) hi = std::max(hi, p.x + 3.0);
  }
  ShotFrame f;
  f.xmin = std::max(lo, -kMaxX);
  f.xmax = std::min(hi, kMaxX);
  f.ymin = -kMaxY;
  f.ymax = kMaxY;
  return f;
}

Drawing DrawShot(const ShotScene& s) {
  const int sign = Sign(s.attacking);
  const double gx = Params::kPitchLength / 2 * sign;
  const ShotFrame f = MakeShotFrame(s);
  const double field_w = f.field_width();
  const double field_h = f.field_height();
  Drawing d(field_w + kShotLegendWidth, field_h + kShotCaptionHeight);
  const double hl = Params::kPitchLength / 2;
  const double hw = Params::kPitchWidth / 2;
  const std::string white = "#ffffff";

  // pitch
  d.Rect({0, 0}, field_w, field_h, Fill(std::string(kMargin)));
  const Point tl = f.P({-hl, -hw});
  d.Rect(tl, ShotFrame::L(2 * hl), ShotFrame::L(2 * hw),
         Fill(std::string(kGrass), 1.0, white, 2.0));
  d.Line(f.P({0, -hw}), f.P({0, hw}), Stroke(white, 2.0));
  d.Polyline(Arc(f, {0, 0}, Params::kCenterCircleRadius, 0, 2 * kPi), Stroke(white, 2.0));
  d.Circle(f.P({0, 0}), 2.5, Fill(white));
  const auto area = [&](double len, double width) {
    const double x0 = sign > 0 ? gx - len : gx;
    d.Rect(f.P({x0, -width / 2}), ShotFrame::L(len), ShotFrame::L(width), Stroke(white, 2.0));
  };
  area(Params::kPenaltyAreaLength, Params::kPenaltyAreaWidth);
  area(Params::kGoalAreaLength, Params::kGoalAreaWidth);
  const Vec2 spot{gx - sign * 11.0, 0.0};
  d.Circle(f.P(spot), 2.5, Fill(white));
  const double arc_half = std::acos((Params::kPenaltyAreaLength - 11.0) / 9.15);
  const double arc_mid = sign > 0 ? kPi : 0.0;
  d.Polyline(Arc(f, spot, 9.15, arc_mid - arc_half, arc_mid + arc_half), Stroke(white, 2.0));
  // goal and posts
  const double half_goal = s.params.goal_width / 2;
  const double goal_x0 = sign > 0 ? gx : gx - Params::kGoalDepth;
  d.Rect(f.P({goal_x0, -half_goal}), ShotFrame::L(Params::kGoalDepth), ShotFrame::L(2 * half_goal),
         Fill("#e6e6e6", 1.0, "#333333", 1.5));
  for (const double py : {-half_goal, half_goal}) {
    d.Circle(f.P({gx, py}), std::max(ShotFrame::L(Params::kGoalPostRadius), 4.0),
             Fill("#ffffff", 1.0, "#222222", 1.5));
  }

  // breakaway cone
  {
    const model::BreakawayCone& c = s.cone;
    const Vec2 axis = c.goal - c.vertex;
    const double len = axis.r();
    if (len > 0.0) {
      const Vec2 u = axis / len;
      const Vec2 n{-u.y, u.x};
      const double w = len * std::tan(c.half_angle());
      Style st = Fill(std::string(kCone), 0.35, "#e0b800", 1.5);
      d.Polygon({f.P(c.vertex), f.P(c.goal + n * w), f.P(c.goal - n * w)}, st);
    }
  }

  // teammates' ideal shots
  for (std::size_t i = 0; i < s.better.size(); ++i) {
    const bool best = static_cast<int>(i) == s.best_pass;
    d.Line(f.P(s.teammates[i]), f.P(s.better[i].teammate.best().target),
           Stroke(std::string(kMate), best ? 3.0 : 2.0,
                  best ? std::vector<double>{} : std::vector<double>{7, 4}));
  }

  // the holder's two candidate paths, the chosen one highlighted
  const model::ShotEval& e = s.shot;
  const model::ShotExplain& other = e.candidates[1 - e.chosen];
  const model::ShotExplain& best = e.best();
  {
    Style st = Stroke(std::string(kOther), 2.0, {8, 5});
    st.stroke_opacity = 0.85;
    d.Line(f.P(s.holder.ball), f.P(other.target), st);
  }
  d.Line(f.P(s.holder.ball), f.P(best.target), Stroke(std::string(kChosen), 4.0));

  // goalie: uncertainty disc, reach, runs to the blocking points
  const Vec2 g = s.holder.goalie.pos;
  const double unc = s.holder.goalie.Uncertainty(s.params.player_speed_max);
  if (unc > 0.0) {
    d.Circle(f.P(g), ShotFrame::L(unc),
             Fill(std::string(kUnseen), 0.22, std::string(kUnseen), 1.5));
  }
  d.Circle(f.P(best.goalie), ShotFrame::L(s.reach),
           Fill("#ff4d4d", 0.25, std::string(kGoalie), 1.5));
  d.Line(f.P(other.goalie), f.P(other.blocking_point),
         Stroke(std::string(kBlockOther), 1.5, {3, 3}));
  d.Line(f.P(best.goalie), f.P(best.blocking_point), Stroke(std::string(kBlock), 2.0, {3, 3}));
  Cross(d, f.P(other.blocking_point), 5.0, std::string(kBlockOther));
  Cross(d, f.P(best.blocking_point), 6.0, std::string(kBlock));
  if (unc > 0.0 && !(best.goalie == g)) {
    d.Circle(f.P(best.goalie), 5.0, Stroke(std::string(kGoalie), 2.0));
  }

  // players and ball
  const double pr = 7.0;
  for (std::size_t i = 0; i < s.teammates.size(); ++i) {
    const Point p = f.P(s.teammates[i]);
    d.Circle(p, pr, Fill(std::string(kMate), 1.0, "#00424d", 1.5));
    d.Text({p.x, p.y + 4.0}, fmt::format("{}", i + 1), Font(11, "#00242a", true, "middle"));
  }
  d.Circle(f.P(s.shooter), pr, Fill(std::string(kHolder), 1.0, white, 1.5));
  d.Circle(f.P(g), pr, Fill(std::string(kGoalie), 1.0, white, 1.5));
  d.Text({f.P(g).x, f.P(g).y + 4.0}, "G", Font(10, white, true, "middle"));
  d.Circle(f.P(s.holder.ball), 3.5, Fill(white, 1.0, "#000000", 1.2));
  for (const model::ShotExplain* c : {&other, &best}) {
    const Point p = f.P(c->target);
    d.Circle(p, 3.0, Fill(c == &best ? std::string(kChosen) : white, 1.0, "#333333", 1.0));
  }
  {
    const Point p = f.P(best.target);
    const double below = best.target.y >= 0 ? 18.0 : -10.0;
    d.Text({p.x - sign * 8.0, p.y + below}, "shot-target",
           Font(12, "#ffffff", true, sign > 0 ? "end" : "start"));
  }

  // legend panel
  const double lx = field_w;
  d.Rect({lx, 0}, kShotLegendWidth, field_h, Fill("#ffffff", 1.0, "#bbbbbb", 1.0));
  double y = 28.0;
  d.Text({lx + 14, y}, "imbbop shot", Font(17, "#111111", true));
  y += 20;
  d.Text({lx + 14, y}, fmt::format("profile {}, rule {}, bound {}", s.profile, s.rule, s.bound),
         Font(11, "#444444"));
  y += 16;
  d.Text({lx + 14, y},
         fmt::format("speed {:.2f} m/cycle, {} kick{}, reach {:.2f} m", s.holder.speed,
                     s.holder.kick_cycles, s.holder.kick_cycles == 1 ? "" : "s", s.reach),
         Font(11, "#444444"));
  y += 26;
  d.Text({lx + 14, y}, "legend", Font(13, "#111111", true));
  y += 8;
  const double sx = lx + 16;  // symbol column
  const double tx = lx + 58;  // text column
  const auto entry = [&](std::string text, auto&& symbol) {
    y += 22;
    symbol(Point{sx, y - 4});
    d.Text({tx, y}, std::move(text), Font(12));
  };
  entry("ball holder (shooter)", [&](Point p) {
    d.Circle({p.x + 16, p.y}, pr, Fill(std::string(kHolder), 1.0, "#ffffff", 1.5));
  });
  entry("ball", [&](Point p) {
    d.Circle({p.x + 16, p.y}, 3.5, Fill("#ffffff", 1.0, "#000000", 1.2));
  });
  entry("goalie (G)", [&](Point p) {
    d.Circle({p.x + 16, p.y}, pr, Fill(std::string(kGoalie), 1.0, "#ffffff", 1.5));
  });
  entry(fmt::format("goalie reach ({:.2f} m)", s.reach), [&](Point p) {
    d.Circle({p.x + 16, p.y}, 8.0, Fill("#ff4d4d", 0.25, std::string(kGoalie), 1.5));
  });
  if (unc > 0.0) {
    entry(fmt::format("goalie uncertainty ({} cycle{} unseen)", s.holder.goalie.unseen_cycles,
                      s.holder.goalie.unseen_cycles == 1 ? "" : "s"),
          [&](Point p) {
            d.Circle({p.x + 16, p.y}, 8.0,
                     Fill(std::string(kUnseen), 0.22, std::string(kUnseen), 1.5));
          });
  }
  if (unc > 0.0) {
    entry("goalie at its best case", [&](Point p) {
      d.Circle({p.x + 16, p.y}, 5.0, Stroke(std::string(kGoalie), 2.0));
    });
  }
  if (!s.teammates.empty()) {
    entry("teammate", [&](Point p) {
      d.Circle({p.x + 16, p.y}, pr, Fill(std::string(kMate), 1.0, "#00424d", 1.5));
    });
  }
  entry("shot path to the shot-target", [&](Point p) {
    d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kChosen), 4.0));
  });
  entry("path to the other target", [&](Point p) {
    d.Rect({p.x - 2, p.y - 6}, 36, 12, Fill(std::string(kGrass)));
    d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kOther), 2.0, {8, 5}));
  });
  entry("blocking point (shot-target / other)", [&](Point p) {
    Cross(d, {p.x + 8, p.y}, 5.0, std::string(kBlock));
    Cross(d, {p.x + 25, p.y}, 4.0, std::string(kBlockOther));
  });
  entry("goalie's run to the blocking point", [&](Point p) {
    d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kBlock), 2.0, {3, 3}));
  });
  if (!s.teammates.empty()) {
    entry("teammate's ideal shot", [&](Point p) {
      d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kMate), 2.0, {7, 4}));
    });
    if (s.best_pass >= 0) {
      entry("pass: teammate with better-shot", [&](Point p) {
        d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kMate), 3.0));
      });
    }
  }
  entry("breakaway cone", [&](Point p) {
    d.Polygon({{p.x, p.y}, {p.x + 32, p.y - 7}, {p.x + 32, p.y + 7}},
              Fill(std::string(kCone), 0.6, "#e0b800", 1.5));
  });

  // results
  y += 34;
  d.Text({lx + 14, y}, "shot-margin = T - t (cycles)", Font(13, "#111111", true));
  for (int i = 0; i < 2; ++i) {
    const model::ShotExplain& c = e.candidates[i];
    y += 19;
    d.Text({lx + 14, y},
           fmt::format("{} post: T {}, t {}, margin {}{}", i == 0 ? "-y" : "+y",
                       io::CyclesText(c.ball_to_goalie_cycles),
                       io::CyclesText(c.goalie_to_ball_cycles), io::CyclesText(c.shot_margin()),
                       i == e.chosen ? "  (shot-target)" : ""),
           Font(12, "#222222", i == e.chosen));
  }
  y += 19;
  d.Text({lx + 14, y},
         e.unstoppable() ? "unstoppable by the ideal goalie" : "the ideal goalie can stop it",
         Font(12, e.unstoppable() ? "#1a7f1a" : "#b22222", true));
  for (std::size_t i = 0; i < s.better.size(); ++i) {
    const model::BetterShotExplain& b = s.better[i];
    y += 19;
    d.Text({lx + 14, y},
           fmt::format("teammate {}: margin {}, better-shot {}", i + 1,
                       io::CyclesText(b.teammate.shot_margin()), b.better_shot() ? "yes" : "no"),
           Font(12));
  }
  y += 19;
  d.Text({lx + 14, y},
         fmt::format("cycles-to-steal {} (T {}): {}", io::CyclesText(s.steal.cycles_to_steal),
                     io::CyclesText(s.steal.kick_away_cycles),
                     s.steal.can_dribble ? "can dribble" : "cannot dribble"),
         Font(12));
  y += 19;
  d.Text({lx + 14, y},
         fmt::format("our-breakaway: {} ({} opponent{} in the cone)",
                     s.breakaway.breakaway() ? "yes" : "no", s.breakaway.opponents_in_cone,
                     s.breakaway.opponents_in_cone == 1 ? "" : "s"),
         Font(12));

  // caption
  d.Rect({0, field_h}, field_w + kShotLegendWidth, kShotCaptionHeight,
         Fill("#f4f4f4", 1.0, "#bbbbbb", 1.0));
  d.Text({12, field_h + 24},
         fmt::format("shot at {} from {}: shot-margin {} (T {}, t {}): {}",
                     io::PositionText(best.target), io::PositionText(s.holder.ball),
                     io::CyclesText(best.shot_margin()), io::CyclesText(best.ball_to_goalie_cycles),
                     io::CyclesText(best.goalie_to_ball_cycles),
                     e.unstoppable() ? "unstoppable" : "stoppable"),
         Font(13, "#111111", true));
  d.Text({12, field_h + 46},
         fmt::format("other target {}: shot-margin {}.  Smaller margin = better shot; "
                     "< 0: the ideal goalie cannot stop it.",
                     io::PositionText(other.target), io::CyclesText(other.shot_margin())),
         Font(12, "#333333"));
  return d;
}

}  // namespace imbbop::draw
