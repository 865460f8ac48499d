// The shot picture: the frame, the elements at the field positions the models give, and the SVG.
#include "imbbop/draw/shot_picture.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "imbbop/draw/svg.h"
#include "imbbop/model/kick.h"

namespace imbbop::draw {
namespace {

// the scene `imbbop shot --ball B --goalie G [--unseen N] [--teammate T...]` draws
ShotScene Scene(Vec2 ball, Vec2 goalie, int unseen, std::vector<Vec2> teammates,
                Side attacking = Side::kLeft) {
  ShotScene s;
  s.params = Params::Rcss19();
  model::ShotOptions options;
  options.attacking = attacking;
  options.teammate_shot = model::IdealShot(s.params);
  s.holder.ball = ball;
  s.holder.speed = options.teammate_shot.speed;
  s.holder.kick_cycles = options.teammate_shot.kicks;
  s.holder.goalie = model::AgentEstimate{goalie, unseen};
  s.holder.goalie_body = (ball - goalie).th_deg();
  s.attacking = attacking;
  s.shooter = ball;
  s.teammates = std::move(teammates);
  s.reach = std::hypot(s.params.catchable_area_l, s.params.catchable_area_w / 2);
  s.profile = "rcss19";
  s.rule = "closest";
  s.bound = "speed";
  s.shot = model::EvaluateShot(s.params, s.holder, options);
  for (const Vec2 t : s.teammates) {
    s.better.push_back(model::BetterShot(s.params, s.holder, t, options));
  }
  s.best_pass = model::BestPassTarget(s.params, s.holder, s.teammates, options);
  s.steal = model::CyclesToSteal(s.params, ball, ball, s.holder.goalie);
  std::vector<Vec2> ours = {ball};
  ours.insert(ours.end(), s.teammates.begin(), s.teammates.end());
  const std::array<Vec2, 1> theirs = {goalie};
  s.breakaway = model::OurBreakaway(s.params, ball, ours, theirs, attacking);
  s.cone = model::MakeCone(s.params, ball, attacking);
  return s;
}

bool Near(Point a, Point b) {
  return std::fabs(a.x - b.x) < 1e-9 && std::fabs(a.y - b.y) < 1e-9;
}

// the shapes of kind k with this stroke (or fill, if stroke is "-")
std::vector<const Shape*> Find(const Drawing& d, Shape::Kind k, const std::string& stroke,
                               const std::string& fill = "") {
  std::vector<const Shape*> out;
  for (const Shape& s : d.shapes()) {
    if (s.kind != k) continue;
    if (stroke != "-" && s.style.stroke != stroke) continue;
    if (!fill.empty() && s.style.fill != fill) continue;
    out.push_back(&s);
  }
  return out;
}

const Shape* CircleAt(const Drawing& d, Point centre, double r) {
  for (const Shape& s : d.shapes()) {
    if (s.kind == Shape::Kind::kCircle && Near(s.points[0], centre) &&
        std::fabs(s.radius - r) < 1e-9) {
      return &s;
    }
  }
  return nullptr;
}

const Shape* LineBetween(const Drawing& d, Point a, Point b) {
  for (const Shape& s : d.shapes()) {
    if (s.kind == Shape::Kind::kLine && Near(s.points[0], a) && Near(s.points[1], b)) return &s;
  }
  return nullptr;
}

TEST(ShotPictureTest, TheFrameShowsTheAttackedHalfAndEveryone) {
  const ShotFrame f = MakeShotFrame(Scene({40, 0}, {52, 3}, 0, {}));
  EXPECT_EQ(f.xmin, -3.0);
  EXPECT_EQ(f.xmax, 57.5);
  EXPECT_EQ(f.ymin, -39.0);
  EXPECT_EQ(f.ymax, 39.0);
  EXPECT_EQ(f.field_width(), 605.0);
  EXPECT_EQ(f.field_height(), 780.0);
  EXPECT_TRUE(Near(f.P({-3, -39}), {0, 0}));
  EXPECT_TRUE(Near(f.P({52.5, 0}), {555, 390}));
  // a teammate behind the centre line widens it, to 3 m beyond
  EXPECT_EQ(MakeShotFrame(Scene({40, 0}, {52, 3}, 0, {{-10, 5}})).xmin, -13.0);
  // attacking right: the other half
  const ShotFrame r = MakeShotFrame(Scene({-40, 0}, {-52, 3}, 0, {}, Side::kRight));
  EXPECT_EQ(r.xmin, -57.5);
  EXPECT_EQ(r.xmax, 3.0);
}

TEST(ShotPictureTest, SizeIsFieldPlusLegendAndCaption) {
  const Drawing d = DrawShot(Scene({40, 0}, {52, 3}, 0, {}));
  EXPECT_EQ(d.width(), 605.0 + kShotLegendWidth);
  EXPECT_EQ(d.height(), 780.0 + kShotCaptionHeight);
}

TEST(ShotPictureTest, PitchAndGoalAtTheirPlaces) {
  const ShotScene s = Scene({40, 0}, {52, 3}, 0, {});
  const ShotFrame f = MakeShotFrame(s);
  const Drawing d = DrawShot(s);
  // the pitch: 105 x 68 m from (-52.5, -34)
  bool pitch = false;
  bool goal = false;
  for (const Shape* r : Find(d, Shape::Kind::kRect, "-")) {
    if (Near(r->points[0], f.P({-52.5, -34})) && Near(r->points[1], {1050, 680})) pitch = true;
    if (Near(r->points[0], f.P({52.5, -s.params.goal_width / 2})) &&
        Near(r->points[1], {ShotFrame::L(Params::kGoalDepth), ShotFrame::L(s.params.goal_width)})) {
      goal = true;
    }
  }
  EXPECT_TRUE(pitch);
  EXPECT_TRUE(goal);
  // the posts
  for (const double y : {-s.params.goal_width / 2, s.params.goal_width / 2}) {
    EXPECT_NE(CircleAt(d, f.P({52.5, y}), 4.0), nullptr) << y;
  }
}

TEST(ShotPictureTest, ShotLinesBlockingPointsAndReach) {
  const ShotScene s = Scene({36, 12}, {51, 3}, 0, {});
  const ShotFrame f = MakeShotFrame(s);
  const Drawing d = DrawShot(s);
  const model::ShotExplain& best = s.shot.best();
  const model::ShotExplain& other = s.shot.candidates[1 - s.shot.chosen];
  // the chosen path, thick and yellow; the other dashed white
  const Shape* chosen = LineBetween(d, f.P(s.holder.ball), f.P(best.target));
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->style.stroke, "#ffd400");
  EXPECT_EQ(chosen->style.stroke_width, 4.0);
  const Shape* dashed = LineBetween(d, f.P(s.holder.ball), f.P(other.target));
  ASSERT_NE(dashed, nullptr);
  EXPECT_FALSE(dashed->style.dash.empty());
  // the goalie's run to each blocking point, and a cross on it
  EXPECT_NE(LineBetween(d, f.P(best.goalie), f.P(best.blocking_point)), nullptr);
  EXPECT_NE(LineBetween(d, f.P(other.goalie), f.P(other.blocking_point)), nullptr);
  const Point bp = f.P(best.blocking_point);
  EXPECT_NE(LineBetween(d, {bp.x - 6, bp.y - 6}, {bp.x + 6, bp.y + 6}), nullptr);
  EXPECT_NE(LineBetween(d, {bp.x - 6, bp.y + 6}, {bp.x + 6, bp.y - 6}), nullptr);
  // the goalie's reach around its (best-case) position, the goalie and the ball
  const Shape* reach = CircleAt(d, f.P(best.goalie), ShotFrame::L(s.reach));
  ASSERT_NE(reach, nullptr);
  EXPECT_EQ(reach->style.fill, "#ff4d4d");
  EXPECT_NE(CircleAt(d, f.P(s.holder.goalie.pos), 7.0), nullptr);
  EXPECT_NE(CircleAt(d, f.P(s.holder.ball), 3.5), nullptr);
  // seen now: no uncertainty disc
  EXPECT_TRUE(Find(d, Shape::Kind::kCircle, "#ff7f0e").empty());
}

TEST(ShotPictureTest, AnUnseenGoalieGetsItsUncertaintyDisc) {
  const ShotScene s = Scene({36, 12}, {51, 3}, 3, {});
  const ShotFrame f = MakeShotFrame(s);
  const Drawing d = DrawShot(s);
  const double r = ShotFrame::L(3 * s.params.player_speed_max);
  const Shape* disc = CircleAt(d, f.P({51, 3}), r);
  ASSERT_NE(disc, nullptr);
  EXPECT_EQ(disc->style.fill, "#ff7f0e");
}

TEST(ShotPictureTest, TeammatesNumberedWithTheirIdealShots) {
  const ShotScene s = Scene({36, 12}, {51, 3}, 0, {{44, -9}, {30, 20}});
  const ShotFrame f = MakeShotFrame(s);
  const Drawing d = DrawShot(s);
  for (std::size_t i = 0; i < s.teammates.size(); ++i) {
    const Point p = f.P(s.teammates[i]);
    EXPECT_NE(CircleAt(d, p, 7.0), nullptr) << i;
    bool label = false;
    for (const Shape& sh : d.shapes()) {
      if (sh.kind == Shape::Kind::kText && sh.text == std::to_string(i + 1) &&
          Near(sh.points[0], {p.x, p.y + 4.0})) {
        label = true;
      }
    }
    EXPECT_TRUE(label) << i;
    const Shape* shot = LineBetween(d, p, f.P(s.better[i].teammate.best().target));
    ASSERT_NE(shot, nullptr) << i;
    EXPECT_EQ(shot->style.stroke, "#00bcd4");
    // the one to pass to solid, the others dashed
    EXPECT_EQ(shot->style.dash.empty(), static_cast<int>(i) == s.best_pass) << i;
  }
}

TEST(ShotPictureTest, TheConeOpensFromTheHolderToTheGoal) {
  const ShotScene s = Scene({40, 0}, {52, 3}, 0, {});
  const ShotFrame f = MakeShotFrame(s);
  const Drawing d = DrawShot(s);
  const auto cones = Find(d, Shape::Kind::kPolygon, "#e0b800", "#fff176");
  ASSERT_FALSE(cones.empty());
  const Shape& c = *cones.front();
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_TRUE(Near(c.points[0], f.P({40, 0})));
  // the far corners on the goal line, symmetric about the axis
  EXPECT_NEAR(c.points[1].x, f.P({52.5, 0}).x, 1e-9);
  EXPECT_NEAR(c.points[2].x, f.P({52.5, 0}).x, 1e-9);
  EXPECT_NEAR(c.points[1].y + c.points[2].y, 2 * f.P({52.5, 0}).y, 1e-9);
}

TEST(ShotPictureTest, TheSvgHasTheElementsAtThoseCoordinates) {
  const ShotScene s = Scene({40, 0}, {52, 3}, 0, {});
  const std::string svg = DrawShot(s).ToSvg(kShotTitle);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<title>imbbop shot: the ideal goalie model</title>"), std::string::npos);
  EXPECT_NE(svg.find("width=\"925\" height=\"842\""), std::string::npos);
  // the ball at (40, 0) m = (430, 390) px, the goalie at (52, 3) m = (550, 420) px
  EXPECT_NE(svg.find("<circle cx=\"430\" cy=\"390\" r=\"3.5\""), std::string::npos);
  EXPECT_NE(svg.find("<circle cx=\"550\" cy=\"420\" r=\"7\""), std::string::npos);
  // the pitch
  EXPECT_NE(svg.find("<rect x=\"-495\" y=\"50\" width=\"1050\" height=\"680\""), std::string::npos);
  EXPECT_NE(svg.find(">shot-target</text>"), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(SvgTest, NumbersAreShortAndTextIsEscaped) {
  Drawing d(100.5, 50);
  Style st;
  st.stroke = "#000000";
  st.stroke_width = 2.25;
  st.dash = {3, 1.5};
  d.Line({-0.001, 12.5}, {3.0, 4.126}, st);
  d.Text({1, 2}, "a < b & \"c\"", TextStyle{});
  const std::string svg = d.ToSvg("t&t");
  EXPECT_NE(svg.find("<title>t&amp;t</title>"), std::string::npos);
  EXPECT_NE(svg.find("<line x1=\"0\" y1=\"12.5\" x2=\"3\" y2=\"4.13\" stroke=\"#000000\" "
                     "fill=\"none\" stroke-width=\"2.25\" stroke-dasharray=\"3,1.5\"/>"),
            std::string::npos);
  EXPECT_NE(svg.find(">a &lt; b &amp; &quot;c&quot;</text>"), std::string::npos);
  const nlohmann::json j = d.ToJson();
  EXPECT_EQ(j["width"], 100.5);
  ASSERT_EQ(j["shapes"].size(), 2u);
  EXPECT_EQ(j["shapes"][0]["kind"], "line");
  EXPECT_EQ(j["shapes"][1]["text"], "a < b & \"c\"");
}

}  // namespace
}  // namespace imbbop::draw
