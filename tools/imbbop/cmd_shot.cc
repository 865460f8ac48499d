// imbbop shot: the ideal goalie model for one situation near the goal (the paper's "When to
// Shoot", "When to Pass Near the Goal", "Breakaways" and "Cycles to Steal"), as readable text,
// JSON, or a picture (SVG, or PNG through python3 + matplotlib).
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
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
#include "imbbop/draw/shot_picture.h"
#include "imbbop/draw/svg.h"
#include "imbbop/geom/vec2.h"
#include "imbbop/io/explain_json.h"
#include "imbbop/io/report_text.h"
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
  return io::CyclesText(c);
}

// a position (m) as "(x, y)"
std::string Pos(Vec2 p) {
  return io::PositionText(p);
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

json ToJson(const Situation& s, const Outcome& o, const std::string& picture) {
  json mates = json::array();
  for (const Vec2 t : s.teammates) mates.push_back(io::PointJson(t));
  json better = json::array();
  for (std::size_t i = 0; i < o.better.size(); ++i) {
    better.push_back(io::BetterShotJson(o.better[i], static_cast<int>(i) + 1, s.teammates[i]));
  }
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
      {"ball", io::PointJson(s.holder.ball)},
      {"shooter", io::PointJson(s.shooter)},
      {"goalie", io::PointJson(s.holder.goalie.pos)},
      {"teammates", std::move(mates)},
      {"shot", io::ShotEvalJson(o.shot)},
      {"verdict", Verdict(o.shot)},
      {"better_shot", std::move(better)},
      {"best_pass_teammate", o.best_pass >= 0 ? json(o.best_pass + 1) : json(nullptr)},
      {"cycles_to_steal", io::StealJson(o.steal, "goalie")},
      {"breakaway", io::BreakawayJson(o.breakaway, o.cone, "goalie")},
  };
  j["picture"] = picture.empty() ? json(nullptr) : json(picture);
  return j;
}

// --- picture ---------------------------------------------------------------------------------

// what the picture shows
draw::ShotScene Scene(const Situation& s, const Outcome& o) {
  draw::ShotScene sc;
  sc.params = s.params;
  sc.holder = s.holder;
  sc.attacking = s.options.attacking;
  sc.shooter = s.shooter;
  sc.teammates = s.teammates;
  sc.reach = s.reach;
  sc.profile = s.profile;
  sc.rule = s.rule_name;
  sc.bound = s.bound_name;
  sc.shot = o.shot;
  sc.better = o.better;
  sc.best_pass = o.best_pass;
  sc.steal = o.steal;
  sc.breakaway = o.breakaway;
  sc.cone = o.cone;
  return sc;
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
void RenderPng(const draw::Drawing& d, const std::string& tmp, const std::string& shown) {
  nlohmann::json data = d.ToJson();
  data["out"] = tmp;
  std::string error;
  if (!RunPython(draw::MatplotlibScript(), {}, data.dump(), &error)) {
    throw InputError(
        fmt::format("--picture '{}': a PNG needs python3 with matplotlib: {} (or "
                    "write .svg)",
                    shown, error));
  }
}

// writes the picture to path.tmp, then renames it to path
void WritePicture(const Situation& s, const Outcome& o, const std::string& path) {
  const draw::Drawing d = draw::DrawShot(Scene(s, o));
  const std::string tmp = path + ".tmp";
  try {
    if (Extension(path) == "svg") {
      WriteText(tmp, d.ToSvg(draw::kShotTitle), path);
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
