// The ideal models (shot, better-shot, cycles-to-steal, breakaway, interception, pass) as
// functions returning their Explain forms as dicts (io/explain_json.h's keys and units).
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "imbbop/io/explain_json.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/model/intercept.h"
#include "imbbop/model/pass.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/params.h"

namespace py = pybind11;

namespace imbbop::python {
namespace {

constexpr double kMaxX = Params::kPitchLength / 2 + Params::kPitchMargin;  // 57.5 m
constexpr double kMaxY = Params::kPitchWidth / 2 + Params::kPitchMargin;   // 39 m

std::string Num(double v) {
  std::string s = py::str(py::float_(v));
  if (s.size() > 2 && s.substr(s.size() - 2) == ".0") s.resize(s.size() - 2);
  return s;
}

// a position on the pitch with its margin, as `imbbop shot` requires
Vec2 FieldPos(py::handle h, std::string_view what) {
  const Vec2 p = ToVec2(h, what);
  if (std::fabs(p.x) > kMaxX || std::fabs(p.y) > kMaxY) {
    throw py::value_error(std::string(what) + " (" + Num(p.x) + ", " + Num(p.y) +
                          ") is off the field: need |x| <= " + Num(kMaxX) +
                          " and |y| <= " + Num(kMaxY) + " (the pitch plus its " +
                          Num(Params::kPitchMargin) + " m margin)");
  }
  return p;
}

std::vector<Vec2> FieldPositions(py::handle list, std::string_view what) {
  std::vector<Vec2> out;
  std::size_t i = 0;
  for (py::handle h : list) {
    out.push_back(FieldPos(h, std::string(what) + "[" + std::to_string(i) + "]"));
    ++i;
  }
  return out;
}

model::BlockingRule RuleFrom(const std::string& s) {
  if (s == "closest_point" || s == "closest") return model::BlockingRule::kClosestPoint;
  if (s == "first_reachable" || s == "first") return model::BlockingRule::kFirstReachable;
  throw py::value_error("rule '" + s + "': expected closest_point or first_reachable");
}

model::Bound BoundFrom(const std::string& s) {
  if (s == "speed") return model::Bound::kSpeed;
  if (s == "dynamics") return model::Bound::kDynamics;
  throw py::value_error("bound '" + s + "': expected speed or dynamics");
}

Side AttackFrom(const std::string& s) {
  if (s == "left") return Side::kLeft;
  if (s == "right") return Side::kRight;
  throw py::value_error("attacking '" + s +
                        "': expected left (the left team, shooting at x = +52.5) or right");
}

int NonNegative(int v, const char* what) {
  if (v < 0)
    throw py::value_error(std::string(what) + " " + std::to_string(v) + ": must be >= 0 cycles");
  return v;
}

double FiniteNum(double v, const std::string& what) {
  if (!std::isfinite(v)) throw py::value_error(what + " must be finite");
  return v;
}

// the shot model's options and the holder's shot input, as `imbbop shot` fills them
struct ShotSetup {
  model::ShotOptions options;
  model::ShotInput input;
};

ShotSetup MakeShot(const Params& params, Vec2 ball, Vec2 goalie, std::optional<double> speed,
                   std::optional<int> kick_cycles, int goalie_age, const std::string& rule,
                   const std::string& bound, const std::string& attacking,
                   std::optional<double> goalie_body, std::optional<double> goalie_reach,
                   double target_inset) {
  ShotSetup s;
  s.options.rule = RuleFrom(rule);
  s.options.bound = BoundFrom(bound);
  s.options.attacking = AttackFrom(attacking);
  if (speed && !(std::isfinite(*speed) && *speed > 0.0)) {
    throw py::value_error("speed " + Num(*speed) + ": must be a finite number > 0 (m/cycle)");
  }
  if (kick_cycles && *kick_cycles < 1) {
    throw py::value_error("kick_cycles " + std::to_string(*kick_cycles) + ": must be >= 1");
  }
  NonNegative(goalie_age, "goalie_age");
  if (goalie_body) FiniteNum(*goalie_body, "goalie_body");
  if (goalie_reach && !(std::isfinite(*goalie_reach) && *goalie_reach >= 0.0)) {
    throw py::value_error("goalie_reach " + Num(*goalie_reach) +
                          ": must be a finite number >= 0 (m)");
  }
  if (!(std::isfinite(target_inset) && target_inset >= 0.0)) {
    throw py::value_error("target_inset must be a finite number >= 0 (m)");
  }
  params.Validate();
  const model::KickPlan ideal = model::IdealShot(params);
  s.input.ball = ball;
  s.input.speed = speed ? *speed : ideal.speed;
  s.input.kick_cycles = kick_cycles ? *kick_cycles : (speed ? 1 : ideal.kicks);
  s.input.goalie = model::AgentEstimate{goalie, goalie_age};
  s.input.goalie_body = goalie_body ? *goalie_body : (ball - goalie).th_deg();
  s.options.teammate_shot = ideal;
  s.options.target_inset = target_inset;
  if (goalie_reach) s.options.goalie_reach = *goalie_reach;
  return s;
}

// a player for the interception and pass models: (x, y) or a dict with pos and optional
// unseen_cycles, body (deg), goalie
model::InterceptPlayer PlayerFrom(py::handle h, const std::string& what) {
  model::InterceptPlayer p;
  if (py::isinstance<py::dict>(h)) {
    py::dict d = py::reinterpret_borrow<py::dict>(h);
    if (!d.contains("pos")) throw py::value_error(what + " needs a pos");
    for (auto [k, v] : d) {
      const std::string key = py::str(k);
      if (key != "pos" && key != "unseen_cycles" && key != "body" && key != "goalie") {
        throw py::value_error(what + ": unknown key '" + key +
                              "' (pos, unseen_cycles, body, goalie)");
      }
    }
    p.estimate.pos = FieldPos(d["pos"], what);
    if (d.contains("unseen_cycles")) {
      p.estimate.unseen_cycles = NonNegative(py::cast<int>(d["unseen_cycles"]), "unseen_cycles");
    }
    if (d.contains("body")) p.body = FiniteNum(py::cast<double>(d["body"]), what + " body");
    if (d.contains("goalie")) p.goalie = py::cast<bool>(d["goalie"]);
    return p;
  }
  p.estimate.pos = FieldPos(h, what);
  return p;
}

double Reach(std::optional<double> r, const char* what) {
  if (!r) return -1.0;
  if (!(std::isfinite(*r) && *r >= 0.0)) {
    throw py::value_error(std::string(what) + " " + Num(*r) + ": must be a finite number >= 0 (m)");
  }
  return *r;
}

template <class F>
auto Guard(F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace

void BindModel(py::module_& m) {
  m.def(
      "ideal_shot",
      [](const Params& params) {
        const model::KickPlan k = model::IdealShot(params);
        py::dict d;
        d["speed_m_per_cycle"] = k.speed;
        d["kicks"] = k.kicks;
        return d;
      },
      py::arg("params"), "The ideal kicker's fastest shot: speed (m/cycle) and kicks (cycles)");

  m.def(
      "shot",
      [](const Params& params, py::object ball, py::object goalie, std::optional<double> speed,
         std::optional<int> kick_cycles, int goalie_age, const std::string& rule,
         const std::string& bound, const std::string& attacking, std::optional<double> goalie_body,
         std::optional<double> goalie_reach, double target_inset) {
        const Vec2 b = FieldPos(ball, "ball");
        const Vec2 g = FieldPos(goalie, "goalie");
        const ShotSetup s = MakeShot(params, b, g, speed, kick_cycles, goalie_age, rule, bound,
                                     attacking, goalie_body, goalie_reach, target_inset);
        return ToPython(Guard(
            [&] { return io::ShotEvalJson(model::EvaluateShot(params, s.input, s.options)); }));
      },
      py::arg("params"), py::arg("ball"), py::arg("goalie"), py::arg("speed") = py::none(),
      py::arg("kick_cycles") = py::none(), py::arg("goalie_age") = 0,
      py::arg("rule") = "closest_point", py::arg("bound") = "speed", py::arg("attacking") = "left",
      py::arg("goalie_body") = py::none(), py::arg("goalie_reach") = py::none(),
      py::arg("target_inset") = 0.7,
      "The ideal goalie model of a shot from ball (m) against goalie (m): targets, T, t (cycles)");

  m.def(
      "better_shot",
      [](const Params& params, py::object holder_ball, py::object goalie, py::object teammate,
         std::optional<double> holder_speed, double threshold, int k,
         std::optional<int> kick_cycles, int goalie_age, const std::string& rule,
         const std::string& bound, const std::string& attacking, std::optional<double> goalie_body,
         std::optional<double> goalie_reach) {
        const Vec2 b = FieldPos(holder_ball, "holder_ball");
        const Vec2 g = FieldPos(goalie, "goalie");
        const Vec2 t = FieldPos(teammate, "teammate");
        FiniteNum(threshold, "threshold");
        const ShotSetup s = MakeShot(params, b, g, holder_speed, kick_cycles, goalie_age, rule,
                                     bound, attacking, goalie_body, goalie_reach, 0.7);
        return Guard([&] {
          const model::BetterShotExplain e =
              model::BetterShot(params, s.input, t, s.options, threshold);
          io::Json j = io::BetterShotJson(e, k, t);
          j["holder_shot"] = io::ShotEvalJson(e.holder);
          j["threshold_cycles"] = threshold;
          return ToPython(j);
        });
      },
      py::arg("params"), py::arg("holder_ball"), py::arg("goalie"), py::arg("teammate"),
      py::arg("holder_speed") = py::none(), py::arg("threshold") = 5.0, py::arg("k") = 0,
      py::arg("kick_cycles") = py::none(), py::arg("goalie_age") = 0,
      py::arg("rule") = "closest_point", py::arg("bound") = "speed", py::arg("attacking") = "left",
      py::arg("goalie_body") = py::none(), py::arg("goalie_reach") = py::none(),
      "better-shot(k): teammate's ideal shot against the holder's; threshold in cycles");

  m.def(
      "best_pass_target",
      [](const Params& params, py::object holder_ball, py::object goalie, py::object teammates,
         std::optional<double> holder_speed, double threshold, std::optional<int> kick_cycles,
         int goalie_age, const std::string& rule, const std::string& bound,
         const std::string& attacking, std::optional<double> goalie_body,
         std::optional<double> goalie_reach) -> py::object {
        const Vec2 b = FieldPos(holder_ball, "holder_ball");
        const Vec2 g = FieldPos(goalie, "goalie");
        const std::vector<Vec2> mates = FieldPositions(teammates, "teammates");
        FiniteNum(threshold, "threshold");
        const ShotSetup s = MakeShot(params, b, g, holder_speed, kick_cycles, goalie_age, rule,
                                     bound, attacking, goalie_body, goalie_reach, 0.7);
        const int best = Guard(
            [&] { return model::BestPassTarget(params, s.input, mates, s.options, threshold); });
        if (best < 0) return py::none();
        return py::int_(best);
      },
      py::arg("params"), py::arg("holder_ball"), py::arg("goalie"), py::arg("teammates"),
      py::arg("holder_speed") = py::none(), py::arg("threshold") = 5.0,
      py::arg("kick_cycles") = py::none(), py::arg("goalie_age") = 0,
      py::arg("rule") = "closest_point", py::arg("bound") = "speed", py::arg("attacking") = "left",
      py::arg("goalie_body") = py::none(), py::arg("goalie_reach") = py::none(),
      "Index of the teammate to pass to by better-shot, or None (shoot)");

  m.def(
      "cycles_to_steal",
      [](const Params& params, py::object ball, py::object holder, py::object opponent,
         int opponent_age, double kick_away_cycles, int detour_cycles, double dribble_threshold,
         const std::string& bound, const std::string& opponent_name) {
        const Vec2 b = FieldPos(ball, "ball");
        const Vec2 h = FieldPos(holder, "holder");
        const Vec2 o = FieldPos(opponent, "opponent");
        NonNegative(opponent_age, "opponent_age");
        FiniteNum(kick_away_cycles, "kick_away_cycles");
        NonNegative(detour_cycles, "detour_cycles");
        FiniteNum(dribble_threshold, "dribble_threshold");
        model::StealOptions opt;
        opt.bound = BoundFrom(bound);
        opt.kick_away_cycles = kick_away_cycles;
        opt.detour_cycles = detour_cycles;
        opt.dribble_threshold = dribble_threshold;
        return ToPython(Guard([&] {
          return io::StealJson(
              model::CyclesToSteal(params, b, h, model::AgentEstimate{o, opponent_age}, opt),
              opponent_name);
        }));
      },
      py::arg("params"), py::arg("ball"), py::arg("holder"), py::arg("opponent"),
      py::arg("opponent_age") = 0, py::arg("kick_away_cycles") = 3.0, py::arg("detour_cycles") = 3,
      py::arg("dribble_threshold") = 1.0, py::arg("bound") = "speed",
      py::arg("opponent_name") = "opponent",
      "cycles-to-steal of opponent (m) against holder (m) with the ball at ball (m), in cycles");

  m.def(
      "our_breakaway",
      [](const Params& params, py::object ball, py::object teammates, py::object opponents,
         const std::string& attacking, double min_distance, const std::string& opponent_name) {
        const Vec2 b = FieldPos(ball, "ball");
        const std::vector<Vec2> ours = FieldPositions(teammates, "teammates");
        const std::vector<Vec2> theirs = FieldPositions(opponents, "opponents");
        const Side side = AttackFrom(attacking);
        if (!(std::isfinite(min_distance) && min_distance >= 0.0)) {
          throw py::value_error("min_distance must be a finite number >= 0 (m)");
        }
        const model::BreakawayExplain e =
            model::OurBreakaway(params, b, ours, theirs, side, min_distance);
        const Vec2 vertex = e.controlling_teammate >= 0
                                ? ours[static_cast<std::size_t>(e.controlling_teammate)]
                                : (ours.empty() ? b : ours.front());
        const model::BreakawayCone cone = model::MakeCone(params, vertex, side, min_distance);
        return ToPython(io::BreakawayJson(e, cone, opponent_name));
      },
      py::arg("params"), py::arg("ball"), py::arg("teammates"), py::arg("opponents"),
      py::arg("attacking") = "left", py::arg("min_distance") = 18.0,
      py::arg("opponent_name") = "opponent",
      "our-breakaway and its cone (positions m; min_distance m)");

  m.def(
      "ideal_intercept",
      [](const Params& params, py::object ball, py::object ball_vel, py::object player,
         const std::string& bound, int horizon, std::optional<double> kick_reach,
         std::optional<double> catch_reach) {
        model::BallState bs;
        bs.pos = FieldPos(ball, "ball");
        bs.vel = ToVec2(ball_vel, "ball_vel");
        const model::InterceptPlayer p = PlayerFrom(player, "player");
        if (horizon < 0) throw py::value_error("horizon must be >= 0 cycles");
        model::InterceptOptions opt;
        opt.bound = BoundFrom(bound);
        opt.horizon = horizon;
        opt.kick_reach = Reach(kick_reach, "kick_reach");
        opt.catch_reach = Reach(catch_reach, "catch_reach");
        return ToPython(
            Guard([&] { return io::InterceptJson(model::IdealIntercept(params, p, bs, opt)); }));
      },
      py::arg("params"), py::arg("ball"), py::arg("ball_vel"), py::arg("player"),
      py::arg("bound") = "speed", py::arg("horizon") = 100, py::arg("kick_reach") = py::none(),
      py::arg("catch_reach") = py::none(),
      "ideal_intercept_cycles of player ((x, y) m or dict pos, unseen_cycles, body deg, goalie)");

  m.def(
      "pass_margin",
      [](const Params& params, py::object ball, double speed, py::object reception,
         py::object receiver, py::object opponents, int kick_cycles, const std::string& rule,
         const std::string& bound, std::optional<double> kick_reach,
         std::optional<double> catch_reach, double safe_threshold, int horizon) {
        model::PassInput in;
        in.ball = FieldPos(ball, "ball");
        if (!(std::isfinite(speed) && speed > 0.0)) {
          throw py::value_error("speed " + Num(speed) + ": must be a finite number > 0 (m/cycle)");
        }
        in.speed = speed;
        if (kick_cycles < 1) throw py::value_error("kick_cycles must be >= 1");
        in.kick_cycles = kick_cycles;
        in.reception = FieldPos(reception, "reception");
        in.receiver = PlayerFrom(receiver, "receiver");
        std::vector<model::InterceptPlayer> opps;
        std::size_t i = 0;
        for (py::handle h : opponents) {
          opps.push_back(PlayerFrom(h, "opponents[" + std::to_string(i) + "]"));
          ++i;
        }
        if (opps.size() > model::kMaxPassOpponents) {
          throw py::value_error("at most 11 opponents, not " + std::to_string(opps.size()));
        }
        in.opponents = opps;
        model::PassOptions opt;
        opt.rule = RuleFrom(rule);
        opt.bound = BoundFrom(bound);
        opt.kick_reach = Reach(kick_reach, "kick_reach");
        opt.catch_reach = Reach(catch_reach, "catch_reach");
        opt.safe_threshold = FiniteNum(safe_threshold, "safe_threshold");
        if (horizon < 0) throw py::value_error("horizon must be >= 0 cycles");
        opt.horizon = horizon;
        return ToPython(Guard([&] { return io::PassJson(model::PassMargin(params, in, opt)); }));
      },
      py::arg("params"), py::arg("ball"), py::arg("speed"), py::arg("reception"),
      py::arg("receiver"), py::arg("opponents"), py::arg("kick_cycles") = 1,
      py::arg("rule") = "first_reachable", py::arg("bound") = "speed",
      py::arg("kick_reach") = py::none(), py::arg("catch_reach") = py::none(),
      py::arg("safe_threshold") = 0.0, py::arg("horizon") = 100,
      "pass_margin of a pass at speed (m/cycle) to reception (m) against ideal opponents");
}

}  // namespace imbbop::python
