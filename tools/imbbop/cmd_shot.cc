// imbbop shot: the ideal goalie model for one situation near the goal (the paper's "When to
// Shoot", "When to Pass Near the Goal", "Breakaways" and "Cycles to Steal"), as readable text,
// JSON, or a picture (SVG, or PNG through python3 + matplotlib).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "checks.h"
#include "commands.h"
#include "imbbop/geom/vec2.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "python.h"
#include "sim_options.h"
#include "svg.h"

namespace imbbop::cli {
namespace {

using json = nlohmann::ordered_json;

// the options as typed
struct ShotArgs {
  std::string ball;
  std::string goalie;
  std::string shooter;
  std::vector<std::string> teammates;
  SimOptions sim{{"rcss19"}, {}, {}, {}};  // --profile, --conf, --set
  std::string rule = "closest";
  std::string bound = "speed";
  std::string attack = "left";
  double speed = 0.0;
  int kicks = 1;
  int unseen = 0;
  double goalie_body = 0.0;
  double goalie_reach = 0.0;
  bool json = false;
  std::string picture;
  // which optional options were given
  CLI::Option* speed_opt = nullptr;
  CLI::Option* kicks_opt = nullptr;
  CLI::Option* shooter_opt = nullptr;
  CLI::Option* body_opt = nullptr;
  CLI::Option* reach_opt = nullptr;
};

// the validated situation
struct Situation {
  Params params;
  std::string profile;                // what made params, e.g. "rcss19 + set ball_decay=0.9"
  std::vector<std::string> warnings;  // about the parameters, shown once the input is known good
  std::string rule_name;
  std::string bound_name;
  std::string attack_name;
  model::ShotOptions options;
  model::StealOptions steal_options;
  model::ShotInput holder;  // the holder's shot (ball, speed, kicks, goalie)
  bool speed_given = false;
  Vec2 shooter;
  std::vector<Vec2> teammates;
  double reach = 0.0;      // m, the goalie reach used
  double threshold = 5.0;  // cycles, better-shot's threshold (CMUnited-99)
};

// what the models say about it
struct Outcome {
  model::ShotEval shot;
  std::vector<model::BetterShotExplain> better;
  int best_pass = -1;  // index into Situation::teammates, or -1
  model::StealExplain steal;
  model::BreakawayExplain breakaway;
  model::BreakawayCone cone{};
};

// --- parsing -------------------------------------------------------------------------------

constexpr double kMaxX = Params::kPitchLength / 2 + Params::kPitchMargin;  // 57.5 m
constexpr double kMaxY = Params::kPitchWidth / 2 + Params::kPitchMargin;   // 39 m

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// a whole number text as a double; nullopt if it is not one
std::optional<double> ParseNumber(std::string_view s) {
  s = Trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// "X,Y" as a position on the field (with its margin); InputError naming opt otherwise
Vec2 ParsePosition(std::string_view opt, const std::string& text) {
  const std::size_t comma = text.find(',');
  const auto bad = [&] {
    return InputError(
        fmt::format("{} '{}': expected X,Y in metres, e.g. {} 40,-3", opt, io::Escaped(text), opt));
  };
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) throw bad();
  const auto x = ParseNumber(std::string_view(text).substr(0, comma));
  const auto y = ParseNumber(std::string_view(text).substr(comma + 1));
  if (!x || !y) throw bad();
  if (!std::isfinite(*x) || !std::isfinite(*y)) {
    throw InputError(
        fmt::format("{} '{}': coordinates must be finite numbers", opt, io::Escaped(text)));
  }
  if (std::fabs(*x) > kMaxX || std::fabs(*y) > kMaxY) {
    throw InputError(fmt::format(
        "{} '{}' is off the field: need |x| <= {} and |y| <= {} (the pitch plus its {} m margin)",
        opt, io::Escaped(text), kMaxX, kMaxY, Params::kPitchMargin));
  }
  return {*x, *y};
}

// the file's extension in lower case, without the dot
std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Situation Validate(const ShotArgs& a) {
  Situation s;
  {
    SimParams sp = BuildParams(a.sim, a.sim.profiles.front());
    s.params = std::move(sp.params);
    s.profile = std::move(sp.description);
    s.warnings = std::move(sp.warnings);
  }
  if (a.rule == "closest") {
    s.options.rule = model::BlockingRule::kClosestPoint;
  } else if (a.rule == "first") {
    s.options.rule = model::BlockingRule::kFirstReachable;
  } else {
    throw InputError(fmt::format("--rule '{}': expected closest or first", io::Escaped(a.rule)));
  }
  if (a.bound == "speed") {
    s.options.bound = model::Bound::kSpeed;
  } else if (a.bound == "dynamics") {
    s.options.bound = model::Bound::kDynamics;
  } else {
    throw InputError(
        fmt::format("--bound '{}': expected speed or dynamics", io::Escaped(a.bound)));
  }
  if (a.attack == "left") {
    s.options.attacking = Side::kLeft;
  } else if (a.attack == "right") {
    s.options.attacking = Side::kRight;
  } else {
    throw InputError(fmt::format(
        "--attack '{}': expected left (the left team, shooting at x = +52.5) or right",
        io::Escaped(a.attack)));
  }
  s.rule_name = a.rule;
  s.bound_name = a.bound;
  s.attack_name = a.attack;
  s.steal_options.bound = s.options.bound;

  const Vec2 ball = ParsePosition("--ball", a.ball);
  const Vec2 goalie = ParsePosition("--goalie", a.goalie);
  s.shooter = a.shooter_opt->count() > 0 ? ParsePosition("--shooter", a.shooter) : ball;
  for (const std::string& t : a.teammates) s.teammates.push_back(ParsePosition("--teammate", t));

  s.speed_given = a.speed_opt->count() > 0;
  if (s.speed_given && !(std::isfinite(a.speed) && a.speed > 0.0)) {
    throw InputError(fmt::format("--speed {}: must be a finite number > 0 (m/cycle)", a.speed));
  }
  if (a.kicks_opt->count() > 0 && a.kicks < 1) {
    throw InputError(fmt::format("--kicks {}: must be >= 1", a.kicks));
  }
  if (a.unseen < 0) throw InputError(fmt::format("--unseen {}: must be >= 0 cycles", a.unseen));
  if (a.body_opt->count() > 0 && !std::isfinite(a.goalie_body)) {
    throw InputError("--goalie-body: must be a finite angle in degrees");
  }
  if (a.reach_opt->count() > 0 && !(std::isfinite(a.goalie_reach) && a.goalie_reach >= 0.0)) {
    throw InputError(
        fmt::format("--goalie-reach {}: must be a finite number >= 0 (m)", a.goalie_reach));
  }
  if (!a.picture.empty()) {
    const std::string ext = Extension(a.picture);
    if (ext != "svg" && ext != "png") {
      throw InputError(
          fmt::format("--picture '{}': the file name must end in .svg or .png",
                      io::Escaped(a.picture)));
    }
  }

  const model::KickPlan ideal = model::IdealShot(s.params);
  s.holder.ball = ball;
  s.holder.speed = s.speed_given ? a.speed : ideal.speed;
  s.holder.kick_cycles = a.kicks_opt->count() > 0 ? a.kicks : (s.speed_given ? 1 : ideal.kicks);
  s.holder.goalie = model::AgentEstimate{goalie, a.unseen};
  // by default the goalie faces the ball (only the dynamics bound turns)
  s.holder.goalie_body = a.body_opt->count() > 0 ? a.goalie_body : (ball - goalie).th_deg();
  s.options.teammate_shot = ideal;
  if (a.reach_opt->count() > 0) s.options.goalie_reach = a.goalie_reach;
  s.reach = s.options.goalie_reach >= 0.0
                ? s.options.goalie_reach
                : std::hypot(s.params.catchable_area_l, s.params.catchable_area_w / 2);
  return s;
}

Outcome Evaluate(const Situation& s) {
  Outcome o;
  try {
    o.shot = model::EvaluateShot(s.params, s.holder, s.options);
    for (const Vec2 t : s.teammates) {
      o.better.push_back(model::BetterShot(s.params, s.holder, t, s.options, s.threshold));
    }
    o.best_pass = model::BestPassTarget(s.params, s.holder, s.teammates, s.options, s.threshold);
    o.steal =
        model::CyclesToSteal(s.params, s.holder.ball, s.shooter, s.holder.goalie, s.steal_options);
    std::vector<Vec2> ours = {s.shooter};
    ours.insert(ours.end(), s.teammates.begin(), s.teammates.end());
    const std::array<Vec2, 1> theirs = {s.holder.goalie.pos};
    o.breakaway = model::OurBreakaway(s.params, s.holder.ball, ours, theirs, s.options.attacking);
    const Vec2 vertex =
        o.breakaway.controlling_teammate >= 0 ? ours[o.breakaway.controlling_teammate] : s.shooter;
    o.cone = model::MakeCone(s.params, vertex, s.options.attacking);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return o;
}

// --- text ------------------------------------------------------------------------------------

// cycles: whole numbers without decimals, infinity as "never"
std::string Cycles(double c) {
  if (!std::isfinite(c)) return "never";
  if (c == 0.0) return "0";  // and -0
  if (c == std::floor(c)) return fmt::format("{:.0f}", c);
  return fmt::format("{:.2f}", c);
}

double Tidy(double v) {
  return std::fabs(v) < 0.005 ? 0.0 : v;
}

std::string Pos(Vec2 p) {
  return fmt::format("({:.2f}, {:.2f})", Tidy(p.x), Tidy(p.y));
}

std::string YesNo(bool b) {
  return b ? "yes" : "no";
}

double GoalX(const Situation& s) {
  return Params::kPitchLength / 2 * Sign(s.options.attacking);
}

std::string SpeedText(const Situation& s) {
  return fmt::format("{:.3f} m/cycle in {} kick{} ({})", s.holder.speed, s.holder.kick_cycles,
                     s.holder.kick_cycles == 1 ? "" : "s",
                     s.speed_given ? "--speed" : "ideal shot");
}

std::string Verdict(const model::ShotEval& e) {
  if (!e.best().reaches_target) {
    return fmt::format(
        "the ball stops before the goal: the ideal goalie can stop it "
        "(shot-margin {})",
        Cycles(e.shot_margin()));
  }
  if (e.unstoppable()) {
    return fmt::format("unstoppable by the ideal goalie (shot-margin {} < 0)",
                       Cycles(e.shot_margin()));
  }
  return fmt::format("the ideal goalie can stop it (shot-margin {})", Cycles(e.shot_margin()));
}

std::string Who(int controlling) {
  if (controlling < 0) return "none";
  if (controlling == 0) return "the shooter";
  return fmt::format("teammate {}", controlling);
}

void PrintText(const Situation& s, const Outcome& o, const std::string& picture) {
  const model::ShotEval& e = o.shot;
  const int unseen = s.holder.goalie.unseen_cycles;
  fmt::print("parameters\n");
  fmt::print("  profile {}   rule {}   bound {}   attack {} (goal at x = {:+.1f})\n", s.profile,
             s.rule_name, s.bound_name, s.attack_name, GoalX(s));
  fmt::print("  shot {}   goalie reach {:.2f} m   better-shot threshold {} cycles\n", SpeedText(s),
             s.reach, Cycles(s.threshold));
  fmt::print("  ball {}   shooter {}\n", Pos(s.holder.ball), Pos(s.shooter));
  fmt::print("  goalie {}, facing {:.1f} deg, ", Pos(s.holder.goalie.pos), s.holder.goalie_body);
  if (unseen > 0) {
    fmt::print("unseen {} cycle{} (within {:.2f} m of there)\n", unseen, unseen == 1 ? "" : "s",
               s.holder.goalie.Uncertainty(s.params.player_speed_max));
  } else {
    fmt::print("seen now\n");
  }

  constexpr std::string_view kRow = "  {:<28}{:<18}{}\n";
  fmt::print(kRow, "shot-targets", "-y post", "+y post");
  const auto row = [&](std::string_view name, auto&& f) {
    fmt::print(kRow, name, f(e.candidates[0]), f(e.candidates[1]));
  };
  using X = const model::ShotExplain&;
  row("target", [](X c) { return Pos(c.target); });
  if (unseen > 0) row("goalie (best case)", [](X c) { return Pos(c.goalie); });
  row("path distance from goalie", [](X c) { return fmt::format("{:.2f} m", c.path_distance); });
  row("blocking point", [](X c) { return Pos(c.blocking_point); });
  row("T ball-to-goalie-cycles", [](X c) { return Cycles(c.ball_to_goalie_cycles); });
  row("t goalie-to-ball-cycles", [](X c) { return Cycles(c.goalie_to_ball_cycles); });
  row("shot-margin T - t", [](X c) { return Cycles(c.shot_margin()); });
  row("ball reaches the target", [](X c) { return YesNo(c.reaches_target); });
  fmt::print(kRow, "shot-target", e.chosen == 0 ? "<- this one" : "",
             e.chosen == 1 ? "<- this one" : "");
  fmt::print("verdict: {}\n", Verdict(e));

  for (std::size_t i = 0; i < o.better.size(); ++i) {
    const model::BetterShotExplain& b = o.better[i];
    const int k = static_cast<int>(i) + 1;
    fmt::print("better-shot({}): teammate {} at {}, ideal shot at {}, shot-margin {}\n", k, k,
               Pos(s.teammates[i]), Pos(b.teammate.best().target),
               Cycles(b.teammate.shot_margin()));
    fmt::print("  advantage t - T      holder {}   teammate {}   gain {}\n",
               Cycles(b.holder_advantage), Cycles(b.teammate_advantage),
               Cycles(model::Prediction{b.teammate_advantage, b.holder_advantage}.margin()));
    fmt::print("  rule 1 teammate beats the goalie (advantage > 0)   {}\n",
               YesNo(b.teammate_beats_goalie));
    fmt::print("  rule 2 gain > threshold {}                          {}\n", Cycles(s.threshold),
               YesNo(b.exceeds_threshold));
    fmt::print("  verdict: better-shot({}) {}\n", k,
               b.better_shot() ? "true: pass rather than shoot" : "false: shoot rather than pass");
  }
  if (!o.better.empty()) {
    if (o.best_pass >= 0) {
      fmt::print("pass: to teammate {} (the largest advantage among those with better-shot)\n",
                 o.best_pass + 1);
    } else {
      fmt::print("pass: no teammate has better-shot: shoot\n");
    }
  }

  const model::StealExplain& st = o.steal;
  fmt::print("cycles-to-steal (the goalie against the holder)\n");
  fmt::print("  steal point {}   distance {:.2f} m   holder in the way {}\n", Pos(st.steal_point),
             st.distance, YesNo(st.holder_in_way));
  fmt::print("  t cycles-to-steal {}   T kick-away {}   T - t {}   can dribble {} (T - t < {})\n",
             Cycles(st.cycles_to_steal), Cycles(st.kick_away_cycles), Cycles(st.margin()),
             YesNo(st.can_dribble), Cycles(s.steal_options.dribble_threshold));
  fmt::print("breakaway\n");
  fmt::print(
      "  controlling teammate {}   goalie controls {}   opponents in cone {}   "
      "our-breakaway {}\n",
      Who(o.breakaway.controlling_teammate), YesNo(o.breakaway.controlling_opponent >= 0),
      o.breakaway.opponents_in_cone, YesNo(o.breakaway.breakaway()));
  if (!picture.empty()) fmt::print("picture: {}\n", picture);
}

// --- json ------------------------------------------------------------------------------------

json J(Vec2 p) {
  return json::array({p.x, p.y});
}

json JCycles(double c) {
  if (c == 0.0) c = 0.0;  // no -0 in the output
  return std::isfinite(c) ? json(c) : json(nullptr);
}

json JShot(const model::ShotEval& e) {
  json cands = json::array();
  for (int i = 0; i < 2; ++i) {
    const model::ShotExplain& c = e.candidates[i];
    cands.push_back({{"target", J(c.target)},
                     {"goalie_best_case", J(c.goalie)},
                     {"path_distance_m", c.path_distance},
                     {"blocking_point", J(c.blocking_point)},
                     {"T_cycles", JCycles(c.ball_to_goalie_cycles)},
                     {"t_cycles", JCycles(c.goalie_to_ball_cycles)},
                     {"shot_margin_cycles", JCycles(c.shot_margin())},
                     {"reaches_target", c.reaches_target},
                     {"chosen", i == e.chosen}});
  }
  return {{"candidates", std::move(cands)},
          {"chosen", e.chosen},
          {"shot_target", J(e.best().target)},
          {"shot_margin_cycles", JCycles(e.shot_margin())},
          {"unstoppable", e.unstoppable()}};
}

json ToJson(const Situation& s, const Outcome& o, const std::string& picture) {
  json mates = json::array();
  for (const Vec2 t : s.teammates) mates.push_back(J(t));
  json better = json::array();
  for (std::size_t i = 0; i < o.better.size(); ++i) {
    const model::BetterShotExplain& b = o.better[i];
    better.push_back({{"teammate", i + 1},
                      {"position", J(s.teammates[i])},
                      {"teammate_shot", JShot(b.teammate)},
                      {"holder_advantage_cycles", JCycles(b.holder_advantage)},
                      {"teammate_advantage_cycles", JCycles(b.teammate_advantage)},
                      {"teammate_beats_goalie", b.teammate_beats_goalie},
                      {"exceeds_threshold", b.exceeds_threshold},
                      {"better_shot", b.better_shot()}});
  }
  const model::StealExplain& st = o.steal;
  const model::BreakawayExplain& br = o.breakaway;
  json j = {
      {"params",
       {{"profile", s.profile},
        {"rule", s.rule_name},
        {"bound", s.bound_name},
        {"attack", s.attack_name},
        {"goal_x_m", GoalX(s)},
        {"speed_m_per_cycle", s.holder.speed},
        {"kicks", s.holder.kick_cycles},
        {"speed_source", s.speed_given ? "--speed" : "ideal"},
        {"goalie_reach_m", s.reach},
        {"goalie_body_deg", s.holder.goalie_body},
        {"unseen_cycles", s.holder.goalie.unseen_cycles},
        {"goalie_uncertainty_m", s.holder.goalie.Uncertainty(s.params.player_speed_max)},
        {"target_inset_m", s.options.target_inset},
        {"better_shot_threshold_cycles", s.threshold}}},
      {"ball", J(s.holder.ball)},
      {"shooter", J(s.shooter)},
      {"goalie", J(s.holder.goalie.pos)},
      {"teammates", std::move(mates)},
      {"shot", JShot(o.shot)},
      {"verdict", Verdict(o.shot)},
      {"better_shot", std::move(better)},
      {"best_pass_teammate", o.best_pass >= 0 ? json(o.best_pass + 1) : json(nullptr)},
      {"cycles_to_steal",
       {{"goalie_best_case", J(st.opponent)},
        {"steal_point", J(st.steal_point)},
        {"distance_m", st.distance},
        {"holder_in_way", st.holder_in_way},
        {"run_cycles", JCycles(st.run_cycles)},
        {"t_cycles", JCycles(st.cycles_to_steal)},
        {"T_cycles", JCycles(st.kick_away_cycles)},
        {"margin_cycles", JCycles(st.margin())},
        {"can_dribble", st.can_dribble}}},
      {"breakaway",
       {{"controlling_teammate",
         br.controlling_teammate >= 0 ? json(br.controlling_teammate) : json(nullptr)},
        {"goalie_controls", br.controlling_opponent >= 0},
        {"opponents_in_cone", br.opponents_in_cone},
        {"our_breakaway", br.breakaway()},
        {"cone_vertex", J(o.cone.vertex)},
        {"cone_half_angle_deg", Rad2Deg(o.cone.half_angle())}}},
  };
  j["picture"] = picture.empty() ? json(nullptr) : json(picture);
  return j;
}

// --- picture ---------------------------------------------------------------------------------

// pixels per metre, and the panels beside and below the field
constexpr double kScale = 10.0;
constexpr double kLegendWidth = 320.0;
constexpr double kCaptionHeight = 62.0;

// where the field lies in the picture
struct Frame {
  double xmin = 0.0;
  double ymin = -kMaxY;
  svg::Point P(Vec2 v) const { return {(v.x - xmin) * kScale, (v.y - ymin) * kScale}; }
  static double L(double m) { return m * kScale; }
};

svg::Style Stroke(std::string colour, double width, std::vector<double> dash = {}) {
  svg::Style s;
  s.stroke = std::move(colour);
  s.stroke_width = width;
  s.dash = std::move(dash);
  return s;
}

svg::Style Fill(std::string colour, double opacity = 1.0, std::string stroke = "none",
                double width = 1.0) {
  svg::Style s;
  s.fill = std::move(colour);
  s.fill_opacity = opacity;
  s.stroke = std::move(stroke);
  s.stroke_width = width;
  return s;
}

svg::TextStyle Font(double size, std::string colour = "#222222", bool bold = false,
                    std::string anchor = "start") {
  svg::TextStyle t;
  t.size = size;
  t.fill = std::move(colour);
  t.bold = bold;
  t.anchor = std::move(anchor);
  return t;
}

// an arc of radius r (m) around c from angle a0 to a1 (rad), as a polyline
std::vector<svg::Point> Arc(const Frame& f, Vec2 c, double r, double a0, double a1) {
  std::vector<svg::Point> pts;
  constexpr int kSteps = 48;
  for (int i = 0; i <= kSteps; ++i) {
    const double a = a0 + (a1 - a0) * i / kSteps;
    pts.push_back(f.P(c + Vec2::FromPolar(r, a)));
  }
  return pts;
}

void Cross(svg::Drawing& d, svg::Point p, double size, const std::string& colour) {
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

svg::Drawing Draw(const Situation& s, const Outcome& o) {
  const int sign = Sign(s.options.attacking);
  const double gx = GoalX(s);
  // the attacked half, widened to show everyone
  std::vector<Vec2> people = {s.holder.ball, s.shooter, s.holder.goalie.pos};
  people.insert(people.end(), s.teammates.begin(), s.teammates.end());
  double lo = sign > 0 ? -3.0 : -kMaxX;
  double hi = sign > 0 ? kMaxX : 3.0;
  for (const Vec2 p : people) {
    if (sign > 0) lo = std::min(lo, p.x - 3.0);
    if (sign < 0) hi = std::max(hi, p.x + 3.0);
  }
  lo = std::max(lo, -kMaxX);
  hi = std::min(hi, kMaxX);
  Frame f;
  f.xmin = lo;
  const double field_w = Frame::L(hi - lo);
  const double field_h = Frame::L(2 * kMaxY);
  svg::Drawing d(field_w + kLegendWidth, field_h + kCaptionHeight);
  const double hl = Params::kPitchLength / 2;
  const double hw = Params::kPitchWidth / 2;
  const std::string white = "#ffffff";

  // pitch
  d.Rect({0, 0}, field_w, field_h, Fill(std::string(kMargin)));
  const svg::Point tl = f.P({-hl, -hw});
  d.Rect(tl, Frame::L(2 * hl), Frame::L(2 * hw), Fill(std::string(kGrass), 1.0, white, 2.0));
  d.Line(f.P({0, -hw}), f.P({0, hw}), Stroke(white, 2.0));
  d.Polyline(Arc(f, {0, 0}, Params::kCenterCircleRadius, 0, 2 * kPi), Stroke(white, 2.0));
  d.Circle(f.P({0, 0}), 2.5, Fill(white));
  const auto area = [&](double len, double width) {
    const double x0 = sign > 0 ? gx - len : gx;
    d.Rect(f.P({x0, -width / 2}), Frame::L(len), Frame::L(width), Stroke(white, 2.0));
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
  d.Rect(f.P({goal_x0, -half_goal}), Frame::L(Params::kGoalDepth), Frame::L(2 * half_goal),
         Fill("#e6e6e6", 1.0, "#333333", 1.5));
  for (const double py : {-half_goal, half_goal}) {
    d.Circle(f.P({gx, py}), std::max(Frame::L(Params::kGoalPostRadius), 4.0),
             Fill("#ffffff", 1.0, "#222222", 1.5));
  }

  // breakaway cone
  {
    const model::BreakawayCone& c = o.cone;
    const Vec2 axis = c.goal - c.vertex;
    const double len = axis.r();
    if (len > 0.0) {
      const Vec2 u = axis / len;
      const Vec2 n{-u.y, u.x};
      const double w = len * std::tan(c.half_angle());
      svg::Style st = Fill(std::string(kCone), 0.35, "#e0b800", 1.5);
      d.Polygon({f.P(c.vertex), f.P(c.goal + n * w), f.P(c.goal - n * w)}, st);
    }
  }

  // teammates' ideal shots
  for (std::size_t i = 0; i < o.better.size(); ++i) {
    const bool best = static_cast<int>(i) == o.best_pass;
    d.Line(f.P(s.teammates[i]), f.P(o.better[i].teammate.best().target),
           Stroke(std::string(kMate), best ? 3.0 : 2.0,
                  best ? std::vector<double>{} : std::vector<double>{7, 4}));
  }

  // the holder's two candidate paths, the chosen one highlighted
  const model::ShotEval& e = o.shot;
  const model::ShotExplain& other = e.candidates[1 - e.chosen];
  const model::ShotExplain& best = e.best();
  {
    svg::Style st = Stroke(std::string(kOther), 2.0, {8, 5});
    st.stroke_opacity = 0.85;
    d.Line(f.P(s.holder.ball), f.P(other.target), st);
  }
  d.Line(f.P(s.holder.ball), f.P(best.target), Stroke(std::string(kChosen), 4.0));

  // goalie: uncertainty disc, reach, runs to the blocking points
  const Vec2 g = s.holder.goalie.pos;
  const double unc = s.holder.goalie.Uncertainty(s.params.player_speed_max);
  if (unc > 0.0) {
    d.Circle(f.P(g), Frame::L(unc), Fill(std::string(kUnseen), 0.22, std::string(kUnseen), 1.5));
  }
  d.Circle(f.P(best.goalie), Frame::L(s.reach), Fill("#ff4d4d", 0.25, std::string(kGoalie), 1.5));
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
    const svg::Point p = f.P(s.teammates[i]);
    d.Circle(p, pr, Fill(std::string(kMate), 1.0, "#00424d", 1.5));
    d.Text({p.x, p.y + 4.0}, fmt::format("{}", i + 1), Font(11, "#00242a", true, "middle"));
  }
  d.Circle(f.P(s.shooter), pr, Fill(std::string(kHolder), 1.0, white, 1.5));
  d.Circle(f.P(g), pr, Fill(std::string(kGoalie), 1.0, white, 1.5));
  d.Text({f.P(g).x, f.P(g).y + 4.0}, "G", Font(10, white, true, "middle"));
  d.Circle(f.P(s.holder.ball), 3.5, Fill(white, 1.0, "#000000", 1.2));
  for (const model::ShotExplain* c : {&other, &best}) {
    const svg::Point p = f.P(c->target);
    d.Circle(p, 3.0, Fill(c == &best ? std::string(kChosen) : white, 1.0, "#333333", 1.0));
  }
  {
    const svg::Point p = f.P(best.target);
    const double below = best.target.y >= 0 ? 18.0 : -10.0;
    d.Text({p.x - sign * 8.0, p.y + below}, "shot-target",
           Font(12, "#ffffff", true, sign > 0 ? "end" : "start"));
  }

  // legend panel
  const double lx = field_w;
  d.Rect({lx, 0}, kLegendWidth, field_h, Fill("#ffffff", 1.0, "#bbbbbb", 1.0));
  double y = 28.0;
  d.Text({lx + 14, y}, "imbbop shot", Font(17, "#111111", true));
  y += 20;
  d.Text({lx + 14, y},
         fmt::format("profile {}, rule {}, bound {}", s.profile, s.rule_name, s.bound_name),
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
    symbol(svg::Point{sx, y - 4});
    d.Text({tx, y}, std::move(text), Font(12));
  };
  entry("ball holder (shooter)", [&](svg::Point p) {
    d.Circle({p.x + 16, p.y}, pr, Fill(std::string(kHolder), 1.0, "#ffffff", 1.5));
  });
  entry("ball", [&](svg::Point p) {
    d.Circle({p.x + 16, p.y}, 3.5, Fill("#ffffff", 1.0, "#000000", 1.2));
  });
  entry("goalie (G)", [&](svg::Point p) {
    d.Circle({p.x + 16, p.y}, pr, Fill(std::string(kGoalie), 1.0, "#ffffff", 1.5));
  });
  entry(fmt::format("goalie reach ({:.2f} m)", s.reach), [&](svg::Point p) {
    d.Circle({p.x + 16, p.y}, 8.0, Fill("#ff4d4d", 0.25, std::string(kGoalie), 1.5));
  });
  if (unc > 0.0) {
    entry(fmt::format("goalie uncertainty ({} cycle{} unseen)", s.holder.goalie.unseen_cycles,
                      s.holder.goalie.unseen_cycles == 1 ? "" : "s"),
          [&](svg::Point p) {
            d.Circle({p.x + 16, p.y}, 8.0,
                     Fill(std::string(kUnseen), 0.22, std::string(kUnseen), 1.5));
          });
  }
  if (unc > 0.0) {
    entry("goalie at its best case", [&](svg::Point p) {
      d.Circle({p.x + 16, p.y}, 5.0, Stroke(std::string(kGoalie), 2.0));
    });
  }
  if (!s.teammates.empty()) {
    entry("teammate", [&](svg::Point p) {
      d.Circle({p.x + 16, p.y}, pr, Fill(std::string(kMate), 1.0, "#00424d", 1.5));
    });
  }
  entry("shot path to the shot-target", [&](svg::Point p) {
    d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kChosen), 4.0));
  });
  entry("path to the other target", [&](svg::Point p) {
    d.Rect({p.x - 2, p.y - 6}, 36, 12, Fill(std::string(kGrass)));
    d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kOther), 2.0, {8, 5}));
  });
  entry("blocking point (shot-target / other)", [&](svg::Point p) {
    Cross(d, {p.x + 8, p.y}, 5.0, std::string(kBlock));
    Cross(d, {p.x + 25, p.y}, 4.0, std::string(kBlockOther));
  });
  entry("goalie's run to the blocking point", [&](svg::Point p) {
    d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kBlock), 2.0, {3, 3}));
  });
  if (!s.teammates.empty()) {
    entry("teammate's ideal shot", [&](svg::Point p) {
      d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kMate), 2.0, {7, 4}));
    });
    if (o.best_pass >= 0) {
      entry("pass: teammate with better-shot", [&](svg::Point p) {
        d.Line({p.x, p.y}, {p.x + 32, p.y}, Stroke(std::string(kMate), 3.0));
      });
    }
  }
  entry("breakaway cone", [&](svg::Point p) {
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
                       Cycles(c.ball_to_goalie_cycles), Cycles(c.goalie_to_ball_cycles),
                       Cycles(c.shot_margin()), i == e.chosen ? "  (shot-target)" : ""),
           Font(12, "#222222", i == e.chosen));
  }
  y += 19;
  d.Text({lx + 14, y},
         e.unstoppable() ? "unstoppable by the ideal goalie" : "the ideal goalie can stop it",
         Font(12, e.unstoppable() ? "#1a7f1a" : "#b22222", true));
  for (std::size_t i = 0; i < o.better.size(); ++i) {
    const model::BetterShotExplain& b = o.better[i];
    y += 19;
    d.Text({lx + 14, y},
           fmt::format("teammate {}: margin {}, better-shot {}", i + 1,
                       Cycles(b.teammate.shot_margin()), b.better_shot() ? "yes" : "no"),
           Font(12));
  }
  y += 19;
  d.Text({lx + 14, y},
         fmt::format("cycles-to-steal {} (T {}): {}", Cycles(o.steal.cycles_to_steal),
                     Cycles(o.steal.kick_away_cycles),
                     o.steal.can_dribble ? "can dribble" : "cannot dribble"),
         Font(12));
  y += 19;
  d.Text({lx + 14, y},
         fmt::format("our-breakaway: {} ({} opponent{} in the cone)",
                     o.breakaway.breakaway() ? "yes" : "no", o.breakaway.opponents_in_cone,
                     o.breakaway.opponents_in_cone == 1 ? "" : "s"),
         Font(12));

  // caption
  d.Rect({0, field_h}, field_w + kLegendWidth, kCaptionHeight,
         Fill("#f4f4f4", 1.0, "#bbbbbb", 1.0));
  d.Text({12, field_h + 24},
         fmt::format("shot at {} from {}: shot-margin {} (T {}, t {}): {}", Pos(best.target),
                     Pos(s.holder.ball), Cycles(best.shot_margin()),
                     Cycles(best.ball_to_goalie_cycles), Cycles(best.goalie_to_ball_cycles),
                     e.unstoppable() ? "unstoppable" : "stoppable"),
         Font(13, "#111111", true));
  d.Text({12, field_h + 46},
         fmt::format("other target {}: shot-margin {}.  Smaller margin = better shot; "
                     "< 0: the ideal goalie cannot stop it.",
                     Pos(other.target), Cycles(other.shot_margin())),
         Font(12, "#333333"));
  return d;
}

void WriteText(const std::string& path, std::string_view text, const std::string& shown) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw InputError(
        fmt::format("--picture '{}': cannot write {}: {}", shown, path, std::strerror(errno)));
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw InputError(fmt::format("--picture '{}': cannot write {}", shown, path));
}

void Publish(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(fmt::format("--picture '{}': cannot rename {} to it", path, tmp));
  }
}

// draws d into the PNG file tmp with python3 + matplotlib (the geometry as JSON on stdin)
void RenderPng(const svg::Drawing& d, const std::string& tmp, const std::string& shown) {
  nlohmann::json data = d.ToJson();
  data["out"] = tmp;
  std::string error;
  if (!RunPython(svg::MatplotlibScript(), {}, data.dump(), &error)) {
    throw InputError(
        fmt::format("--picture '{}': a PNG needs python3 with matplotlib: {} (or "
                    "write .svg)",
                    shown, error));
  }
}

// writes the picture to path.tmp, then renames it to path
void WritePicture(const Situation& s, const Outcome& o, const std::string& path) {
  const svg::Drawing d = Draw(s, o);
  const std::string tmp = path + ".tmp";
  try {
    if (Extension(path) == "svg") {
      WriteText(tmp, d.ToSvg("imbbop shot: the ideal goalie model"), path);
    } else {
      WriteText(tmp, "", path);  // can the file be written at all?
      RenderPng(d, tmp, path);
    }
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  Publish(tmp, path);
}

void RunShot(const ShotArgs& a) {
  const Situation s = Validate(a);
  PrintWarnings(s.warnings);
  const Outcome o = Evaluate(s);
  // the picture first, so a failure leaves stdout empty
  if (!a.picture.empty()) WritePicture(s, o, a.picture);
  if (a.json) {
    fmt::print("{}\n", ToJson(s, o, a.picture).dump(2));
  } else {
    PrintText(s, o, a.picture);
  }
  std::fflush(stdout);
}

}  // namespace

void AddShot(CLI::App& app) {
  auto a = std::make_shared<ShotArgs>();
  CLI::App* sub = app.add_subcommand(
      "shot",
      "The ideal goalie model (Stone, Riley & Veloso 2000, \"IMBBOP in CMUnited-99\") for one\n"
      "situation: the holder has the ball at --ball and shoots as fast as the world model allows\n"
      "(or at --speed) at one of two shot-targets just inside the posts: the one whose path lies\n"
      "further from the goalie. The ideal goalie reacts at once, heads for the blocking-point on\n"
      "the ball's path and stops the ball once within its reach.\n"
      "  T = ball-to-goalie-cycles: cycles for the ball to reach the blocking-point\n"
      "  t = goalie-to-ball-cycles: cycles for the goalie to get within reach of it\n"
      "  shot-margin = T - t: the smaller, the better the shot; < 0: the ideal goalie cannot\n"
      "      stop it (unstoppable); \"never\" (JSON null): a time no bound reaches\n"
      "Blocking rules (--rule): closest = the point of the path nearest the goalie (the paper's\n"
      "numbers); first = the first point the goalie can reach in time (a sound bound on any\n"
      "goalie). An unseen goalie (--unseen N) may be anywhere within N * player_speed_max of\n"
      "where it was seen, and is assumed at its best case.\n"
      "Also: better-shot(k) for each --teammate (k = 1, 2, ... in order), which shoots ideally:\n"
      "true if its advantage t - T (goalie-to-ball minus ball-to-goalie cycles) is > 0 and\n"
      "exceeds the holder's by more than 5 cycles (then pass rather than shoot),\n"
      "cycles-to-steal of the goalie against the holder, and our-breakaway (teammates: the\n"
      "shooter, numbered 0, and the --teammate players; opponents: the goalie).");
  sub->add_option("--ball", a->ball, "Ball position X,Y (m), held by the shooter")
      ->type_name("X,Y")
      ->required();
  sub->add_option("--goalie", a->goalie, "Goalie position X,Y (m), as last seen")
      ->type_name("X,Y")
      ->required();
  a->shooter_opt =
      sub->add_option("--shooter", a->shooter, "Ball holder position X,Y (m); default: the ball's")
          ->type_name("X,Y");
  sub->add_option("--teammate", a->teammates,
                  "A teammate's position X,Y (m), for better-shot; repeatable")
      ->type_name("X,Y")
      ->allow_extra_args(false);
  AddSimOptions(*sub, a->sim);
  sub->add_option("--rule", a->rule, "Blocking-point rule: closest or first")
      ->type_name("NAME")
      ->capture_default_str();
  sub->add_option("--bound", a->bound,
                  "Goalie capability bound: speed (distance / max speed, the paper's) or "
                  "dynamics (turn, then accelerate as the simulator does)")
      ->type_name("NAME")
      ->capture_default_str();
  a->speed_opt = sub->add_option("--speed", a->speed,
                                 "The holder's shot speed (m/cycle); default: the ideal shot's")
                     ->type_name("V");
  a->kicks_opt = sub->add_option("--kicks", a->kicks,
                                 "Cycles the holder's kick takes; default: the ideal shot's, or "
                                 "1 with --speed")
                     ->type_name("N")
                     ->transform(Integer<int>());
  sub->add_option("--unseen", a->unseen, "Cycles since the goalie was seen")
      ->type_name("N")
      ->transform(Integer<int>())
      ->capture_default_str();
  a->body_opt = sub->add_option("--goalie-body", a->goalie_body,
                                "Goalie body direction (deg), for --bound dynamics; default: "
                                "facing the ball")
                    ->type_name("DEG");
  a->reach_opt = sub->add_option("--goalie-reach", a->goalie_reach,
                                 "Distance (m) within which the goalie stops the ball; default: "
                                 "hypot(catchable_area_l, catchable_area_w / 2)")
                     ->type_name("M");
  sub->add_option("--attack", a->attack,
                  "The attacking team's side: left (shoots at the goal at x = +52.5) or right "
                  "(at x = -52.5)")
      ->type_name("SIDE")
      ->capture_default_str();
  sub->add_flag("--json", a->json, "Print one JSON object instead of text (null = never)");
  sub->add_option("--picture", a->picture,
                  "Also draw the situation into FILE.svg, or FILE.png (needs python3 with "
                  "matplotlib)")
      ->type_name("FILE");
  sub->callback([a] { RunShot(*a); });
}

}  // namespace imbbop::cli
