// Soundness of the ideal goalie model (shot.h) against the simulator, noise off (rcss19 and
// era1999 with ball_rand = player_rand = kick_rand = 0).
//
// For random shots at the right goal the model rates the shot (EvaluateShot, Bound::kSpeed, both
// blocking rules) and the simulator plays it out: the trainer gives the ball the shot's velocity
// toward the chosen shot-target (a speed well under ball_speed_max, so what a one-cycle kick
// could give), and a right goalie that knows the shot the moment it leaves (the paper's "reacts
// instantaneously") tries to stop it. Two goalies, both within player_speed_max:
//  - scripted: the simulator's own turn and dash commands; it runs for the first point of the
//    ball's path its look-ahead (its own noise-free dynamics) says it can get to in time, and
//    catches as soon as the ball is in its catch rectangle;
//  - ideal: the model's goalie made real: the trainer moves it at player_speed_max straight to
//    the first reachable point and turns it for free; it has the whole catch rectangle.
// The claims, checked in Check() with the observed rates beside each bound:
//  (a) a kFirstReachable "unstoppable" shot is never stopped (the model is an upper bound), and
//      the ideal goalie stops the ones it rates stoppable (the bound is tight);
//  (b) a shot rated clearly stoppable is stopped by the scripted goalie in most cases;
//  (c) kClosestPoint is not a strict bound: how often its "unstoppable" shots are stopped anyway
//      is measured and bounded loosely.
// Every run prints its verdict x outcome table per profile, goalie and rule.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/shot.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

using model::BlockingRule;

constexpr int kShots = 2000;       // shots per profile (each rated under both rules)
constexpr int kMaxCycles = 60;     // a trial ends after this many cycles at the latest
constexpr int kMinPerClass = 50;   // fewest shots a claim about a class may rest on
constexpr double kTurnTol = 10.0;  // deg: the goalie turns when its target is further off
constexpr int kGoalie = SlotOf(Side::kRight, 1);
constexpr double kGoalLine = Params::kPitchLength * 0.5;

// the profile with every noise rate 0
Params NoNoise(Params p) {
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

// the shot's speed (m/cycle): well under ball_speed_max (3.0 / 2.7), so the trainer-given
// velocity is one a kick could give
double ShotSpeed(const Params& p) {
  return p.profile == "era1999" ? 2.2 : 2.5;
}

// --- the scripted goalie ---

// the goalie's own state, moved by Advance exactly as the simulator moves it with noise off
struct Mover {
  Vec2 pos;           // m
  Vec2 vel;           // m/cycle
  double body = 0.0;  // deg
  double effort = 1.0;
};

// the catch direction (deg, relative to the body, within the catch angles) that puts the ball
// in the goalie's catch rectangle, if any: the simulator's own test (Player::goalieCatch)
std::optional<double> CatchDir(const Params& p, Vec2 goalie, double body, Vec2 ball) {
  const Vec2 rel = ball - goalie;
  const double r = rel.r();
  const double l = p.catchable_area_l;
  const double hw = 0.5 * p.catchable_area_w;
  if (r > std::hypot(l, hw)) return std::nullopt;
  const double a = NormalizeDeg(rel.th_deg() - body);
  // turned e off the ball, the ball sits at (r cos e, r sin e): inside for e between acos(l / r)
  // and asin(hw / r); take the middle of that range
  const double e =
      r > l ? Rad2Deg(0.5 * (std::acos(l / r) + std::asin(std::min(1.0, hw / r)))) : 0.0;
  for (const double cand : {a, a - e, a + e, p.max_catch_angle, p.min_catch_angle}) {
    const double dir = std::clamp(cand, p.min_catch_angle, p.max_catch_angle);
    const Vec2 q = rel.rotated(-(Deg2Rad(body) + Deg2Rad(dir)));
    if (q.x >= 0.0 && q.x <= l && std::fabs(q.y) <= hw) return dir;
  }
  return std::nullopt;
}

// whether the ball at ball is stopped by the goalie g: catchable now, or touching its body
bool Stops(const Params& p, const Mover& g, Vec2 ball) {
  return g.pos.dist(ball) < p.ball_size + p.player_size || CatchDir(p, g.pos, g.body, ball);
}

// the goalie's command toward target: turn when it is more than kTurnTol off the body, else
// dash at full power (in rcss19 aimed at it); close to it (well within the catch length) and
// facing it, wait for the ball
BodyCommand Policy(const Params& p, const Mover& g, Vec2 target) {
  const Vec2 to = target - g.pos;
  const double off = NormalizeDeg(to.th_deg() - g.body);
  const double turn = off * (1.0 + p.inertia_moment * g.vel.r());
  if (to.r() <= 0.8 * p.catchable_area_l) {
    return std::fabs(off) <= 90.0 ? BodyCommand{} : BodyCommand::Turn(turn);
  }
  if (std::fabs(off) > kTurnTol) return BodyCommand::Turn(turn);
  return BodyCommand::Dash(p.max_dash_power, p.omni_dash ? off : 0.0);
}

// one noise-free cycle of the goalie alone after cmd (Player::turn, Leg::dash, MPObject::_inc)
void Advance(const Params& p, Mover& g, const BodyCommand& cmd) {
  double body_next = g.body;
  Vec2 accel;
  if (cmd.kind == BodyCommand::Kind::kTurn) {
    const double moment = std::clamp(cmd.a, p.minmoment, p.maxmoment);
    body_next = NormalizeDeg(g.body + moment / (1.0 + p.inertia_moment * g.vel.r()));
  } else if (cmd.kind == BodyCommand::Kind::kDash) {
    const double power = std::clamp(cmd.a, p.min_dash_power, p.max_dash_power);
    double dir = std::clamp(cmd.b, p.min_dash_angle, p.max_dash_angle);
    if (p.dash_angle_step > 0.0) dir = p.dash_angle_step * std::rint(dir / p.dash_angle_step);
    double rate = 1.0;
    if (p.omni_dash) {
      rate = p.side_dash_rate + (1.0 - p.side_dash_rate) * (1.0 - std::fabs(dir) / 90.0);
    } else {
      dir = 0.0;
    }
    const double mag = g.effort * power * rate * p.dash_power_rate;
    accel = dir == 0.0 ? Vec2::FromPolarDeg(mag, g.body)
                       : Vec2::FromPolarDeg(mag, NormalizeDeg(g.body + dir));
  }
  if (accel.r() > p.player_accel_max) accel = accel.with_length(p.player_accel_max);
  g.vel += accel;
  if (g.vel.r() > p.player_speed_max) g.vel = g.vel.with_length(p.player_speed_max);
  g.body = body_next;
  g.pos += g.vel;
  g.vel *= p.player_decay;
}

// the goalie's target: the ball's position at the first cycle k at which the goalie, following
// Policy toward it, stops the ball (by cycle k); with no such k, where the ball crosses the
// goal line
Vec2 InterceptionTarget(const Params& p, const Mover& g, Vec2 ball, Vec2 vel) {
  // the ball's noise-free path while it is in front of the goal line: pos += vel, vel *= decay
  std::array<Vec2, kMaxCycles + 1> path;
  int n = 0;
  path[0] = ball;
  while (n < kMaxCycles && path[n].x <= kGoalLine + p.ball_size) {
    path[n + 1] = path[n] + vel;
    vel *= p.ball_decay;
    ++n;
  }
  const double reach = std::hypot(p.catchable_area_l, 0.5 * p.catchable_area_w);
  for (int k = 1; k <= n; ++k) {
    // out of reach even at player_speed_max every cycle: skip the look-ahead
    if (g.pos.dist(path[k]) - reach > k * p.player_speed_max) continue;
    Mover m = g;
    for (int j = 1; j <= k; ++j) {
      Advance(p, m, Policy(p, m, path[k]));
      if (Stops(p, m, path[j])) return path[k];
    }
  }
  return path[n];
}

// --- the ideal goalie, in the simulator ---

// the model's own goalie realised in the simulator: every cycle the trainer sets its velocity
// to at most player_speed_max straight toward the first point of the ball's path it can get
// within catch reach of in time, and turns it to face that point at no cost (Bound::kSpeed's
// "reacts at once, at full speed at once"). It obeys the speed limit and nothing else, so the
// kFirstReachable model should be exact for it.
struct IdealMove {
  Vec2 vel;           // m/cycle, at most player_speed_max
  double body = 0.0;  // deg
};

IdealMove IdealGoalieMove(const Params& p, Vec2 goalie, double body, Vec2 ball, Vec2 vel) {
  // just inside the catch rectangle's far corner (the model's default reach)
  const double reach = std::hypot(p.catchable_area_l, 0.5 * p.catchable_area_w) - 1e-6;
  const double vmax = p.player_speed_max;
  Vec2 target = ball;
  for (int k = 1; k <= kMaxCycles && ball.x <= kGoalLine + p.ball_size; ++k) {
    ball += vel;
    vel *= p.ball_decay;
    target = ball;
    if (goalie.dist(ball) - reach <= k * vmax) break;
  }
  const Vec2 to = target - goalie;
  const double d = to.r();
  IdealMove m;
  m.body = d > 0.0 ? to.th_deg() : body;
  if (d > reach) m.vel = to.with_length(std::min(vmax, d - reach));
  return m;
}

// --- one trial ---

enum class GoalieKind { kScripted, kIdeal };

enum class Outcome { kCaught, kBounced, kGoal, kMissed, kTimeout, kCount };
constexpr std::array<const char*, 5> kOutcomeNames = {"caught", "bounced", "goal", "missed",
                                                      "timeout"};
bool Stopped(Outcome o) {
  return o == Outcome::kCaught || o == Outcome::kBounced;
}

struct Shot {
  Vec2 ball;          // m, at rest before the shot
  Vec2 goalie;        // m
  double body = 0.0;  // deg, the goalie's body
};

struct Trial {
  Outcome outcome = Outcome::kTimeout;
  int cycles = 0;
  double mover_error = 0.0;  // m, largest |Advance's goalie - the simulator's| (scripted)
};

// plays shot out in the simulator: the ball leaves at speed toward target, the goalie of kind
// tries to stop it
Trial PlayShot(const Params& p, GoalieKind kind, const Shot& shot, Vec2 target, double speed) {
  World w = MakeWorld(p, 1);
  TrainerChangeMode(p, w, PlayMode::kPlayOn);
  AddPlayer(p, w, Side::kRight, 1, true, shot.goalie, shot.body);
  TrainerMoveBall(w, shot.ball, (target - shot.ball).with_length(speed));
  Trial t;
  for (t.cycles = 0; t.cycles < kMaxCycles; ++t.cycles) {
    const Player& g = w.players[kGoalie];
    Mover m{g.pos, g.vel, g.body, g.effort};
    BodyCommand cmd;
    if (kind == GoalieKind::kIdeal && g.pos.dist(w.ball.pos) > 0.0) {
      // the ideal goalie turns at no cost: it faces the ball before it tries to catch
      const double face = (w.ball.pos - g.pos).th_deg();
      TrainerMovePlayer(p, w, kGoalie, g.pos, &face);
    }
    if (g.catch_ban == 0) {
      if (const auto dir = CatchDir(p, g.pos, g.body, w.ball.pos)) cmd = BodyCommand::Catch(*dir);
    }
    if (cmd.kind != BodyCommand::Kind::kNone) {
      ApplyBody(p, w, kGoalie, cmd);
    } else if (kind == GoalieKind::kScripted) {
      cmd = Policy(p, m, InterceptionTarget(p, m, w.ball.pos, w.ball.vel));
      if (cmd.kind != BodyCommand::Kind::kNone) ApplyBody(p, w, kGoalie, cmd);
    } else {
      const IdealMove im = IdealGoalieMove(p, g.pos, g.body, w.ball.pos, w.ball.vel);
      TrainerMovePlayer(p, w, kGoalie, g.pos, &im.body, &im.vel);
    }
    // a catch (free_kick_r), or one outside the penalty area (catch_fault_r): the goalie has it
    if (w.play_mode != PlayMode::kPlayOn) {
      t.outcome = Outcome::kCaught;
      return t;
    }
    Advance(p, m, cmd);
    Step(p, w);
    const Player& after = w.players[kGoalie];
    if (after.collided_ball) {
      t.outcome = Outcome::kBounced;
      return t;
    }
    if (w.play_mode == PlayMode::kAfterGoalLeft) {
      t.outcome = Outcome::kGoal;
      return t;
    }
    if (w.play_mode != PlayMode::kPlayOn) {
      t.outcome = Outcome::kMissed;
      return t;
    }
    if (kind == GoalieKind::kScripted) {
      t.mover_error = std::max(t.mover_error, m.pos.dist(after.pos));
    }
  }
  t.outcome = Outcome::kTimeout;
  return t;
}

// --- the model's verdict and the tally ---

// shot-margin classes (margins are whole cycles here: kick_cycles 1, Bound::kSpeed)
enum class Verdict { kUnstoppable, kMargin0, kMargin1, kMargin2, kClear, kCount };
constexpr std::array<const char*, 5> kVerdictNames = {"unstoppable (<0)", "margin 0", "margin 1",
                                                      "margin 2", "clearly stoppable (>=3)"};

Verdict Classify(const model::ShotEval& e) {
  if (e.unstoppable()) return Verdict::kUnstoppable;
  const double m = e.shot_margin();
  if (m >= 3.0) return Verdict::kClear;
  if (m >= 2.0) return Verdict::kMargin2;
  return m >= 1.0 ? Verdict::kMargin1 : Verdict::kMargin0;
}

struct Tally {
  std::array<std::array<int, static_cast<int>(Outcome::kCount)>, static_cast<int>(Verdict::kCount)>
      n{};
  int Count(Verdict v) const {
    int s = 0;
    for (const int c : n[static_cast<int>(v)]) s += c;
    return s;
  }
  int StoppedCount(Verdict v) const {
    const auto& row = n[static_cast<int>(v)];
    return row[static_cast<int>(Outcome::kCaught)] + row[static_cast<int>(Outcome::kBounced)];
  }
  double StoppedRate(Verdict v) const {
    const int c = Count(v);
    return c == 0 ? 0.0 : static_cast<double>(StoppedCount(v)) / c;
  }
};

void Print(const std::string& profile, const char* goalie, const char* rule, const Tally& t) {
  std::printf("%-7s %-8s %-15s %-23s %5s", profile.c_str(), goalie, rule, "model verdict", "shots");
  for (const char* o : kOutcomeNames) std::printf(" %7s", o);
  std::printf(" %8s\n", "stopped");
  for (int v = 0; v < static_cast<int>(Verdict::kCount); ++v) {
    const auto verdict = static_cast<Verdict>(v);
    std::printf("%-7s %-8s %-15s %-23s %5d", profile.c_str(), goalie, rule, kVerdictNames[v],
                t.Count(verdict));
    for (const int c : t.n[v]) std::printf(" %7d", c);
    std::printf(" %7.1f%%\n", 100.0 * t.StoppedRate(verdict));
  }
}

// a case worth a look, printed in full so that it can be replayed
void PrintCase(const char* what, const Params& p, const Shot& s, const model::ShotEval& e,
               const Trial& t) {
  const model::ShotExplain& b = e.best();
  std::printf(
      "  %s (%s): ball (%.4f, %.4f) goalie (%.4f, %.4f) body %.2f target (%.2f, %.2f): T %.0f "
      "t %.0f blocking-point (%.3f, %.3f); simulated: %s after %d cycles\n",
      what, p.profile.c_str(), s.ball.x, s.ball.y, s.goalie.x, s.goalie.y, s.body, b.target.x,
      b.target.y, b.ball_to_goalie_cycles, b.goalie_to_ball_cycles, b.blocking_point.x,
      b.blocking_point.y, kOutcomeNames[static_cast<int>(t.outcome)], t.cycles);
}

struct Result {
  // [goalie kind][rule]: rule 0 kClosestPoint, 1 kFirstReachable
  std::array<std::array<Tally, 2>, 2> tally;
  const Tally& closest(GoalieKind k) const { return tally[static_cast<int>(k)][0]; }
  const Tally& first(GoalieKind k) const { return tally[static_cast<int>(k)][1]; }
  // the ideal goalie on shots kFirstReachable rates stoppable, split by where the blocking-point
  // is: in front of the goal line, or the shot-target itself (on the line)
  std::array<int, 2> ideal_in_front{};  // shots, stopped
  std::array<int, 2> ideal_on_line{};   // shots, stopped
  double mover_error = 0.0;
  int unreached = 0;  // shots whose ball would stop short of the target (none expected)
};

Result RunShots(const Params& p, std::uint64_t seed) {
  Rng rng(seed);
  const double speed = ShotSpeed(p);
  model::ShotOptions closest;
  closest.rule = BlockingRule::kClosestPoint;
  closest.bound = model::Bound::kSpeed;
  model::ShotOptions first = closest;
  first.rule = BlockingRule::kFirstReachable;
  Result r;
  int printed = 0;
  for (int i = 0; i < kShots;) {
    Shot s;
    s.ball = {rng.Uniform(30.0, 48.0), rng.Uniform(-15.0, 15.0)};
    s.goalie = {rng.Uniform(44.0, 52.0), rng.Uniform(-8.0, 8.0)};
    s.body = rng.Uniform(-180.0, 180.0);
    // a shot from within the goalie's reach says nothing about the model
    if (s.ball.dist(s.goalie) < 2.5) continue;
    ++i;
    model::ShotInput in;
    in.ball = s.ball;
    in.speed = speed;
    in.kick_cycles = 1;
    in.goalie = model::AgentEstimate::Exact(s.goalie);
    in.goalie_body = s.body;
    const std::array<model::ShotEval, 2> ev = {model::EvaluateShot(p, in, closest),
                                               model::EvaluateShot(p, in, first)};
    if (!ev[1].best().reaches_target) ++r.unreached;
    // the shot-target does not depend on the rule: one simulation serves both
    EXPECT_EQ(ev[0].best().target, ev[1].best().target);
    for (const GoalieKind kind : {GoalieKind::kScripted, GoalieKind::kIdeal}) {
      const Trial t = PlayShot(p, kind, s, ev[1].best().target, speed);
      r.mover_error = std::max(r.mover_error, t.mover_error);
      for (int rule = 0; rule < 2; ++rule) {
        Tally& tally = r.tally[static_cast<int>(kind)][rule];
        ++tally.n[static_cast<int>(Classify(ev[rule]))][static_cast<int>(t.outcome)];
      }
      if (kind == GoalieKind::kIdeal && !ev[1].unstoppable()) {
        const model::ShotExplain& b = ev[1].best();
        auto& c = b.blocking_point.dist(b.target) < 1e-9 ? r.ideal_on_line : r.ideal_in_front;
        ++c[0];
        if (Stopped(t.outcome)) ++c[1];
      }
      if (ev[1].unstoppable() && Stopped(t.outcome) && printed++ < 5) {
        PrintCase("first-reachable unstoppable, stopped", p, s, ev[1], t);
      }
    }
  }
  return r;
}

std::string Percent(double rate) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * rate);
  return buf;
}

void Report(const Params& p, const Result& r) {
  for (const GoalieKind kind : {GoalieKind::kScripted, GoalieKind::kIdeal}) {
    const char* name = kind == GoalieKind::kScripted ? "scripted" : "ideal";
    Print(p.profile, name, "first-reachable", r.first(kind));
    Print(p.profile, name, "closest-point", r.closest(kind));
    const std::string pre = p.profile + "_" + name + "_";
    testing::Test::RecordProperty(pre + "first_reachable_unstoppable_stopped",
                                  r.first(kind).StoppedCount(Verdict::kUnstoppable));
    testing::Test::RecordProperty(pre + "closest_point_unstoppable_stopped",
                                  Percent(r.closest(kind).StoppedRate(Verdict::kUnstoppable)));
    testing::Test::RecordProperty(pre + "closest_point_clear_stopped",
                                  Percent(r.closest(kind).StoppedRate(Verdict::kClear)));
  }
  std::printf(
      "%-7s ideal    first-reachable stoppable, blocking-point in front of the goal line: %d of "
      "%d stopped; at the shot-target on the line: %d of %d stopped\n",
      p.profile.c_str(), r.ideal_in_front[1], r.ideal_in_front[0], r.ideal_on_line[1],
      r.ideal_on_line[0]);
}

// the claims, the same for both profiles; the numbers in the comments are the observed ones
// (rcss19 / era1999, seeds 19 / 1999, 2000 shots each)
void Check(const Result& r) {
  const Tally& sf = r.first(GoalieKind::kScripted);
  const Tally& sc = r.closest(GoalieKind::kScripted);
  const Tally& idf = r.first(GoalieKind::kIdeal);
  const Tally& idc = r.closest(GoalieKind::kIdeal);
  // noise off, the shots go where the model sends them: every one reaches its target, is a goal
  // unless the goalie stops it, and ends well within kMaxCycles; the scripted goalie's
  // look-ahead moves it exactly as the simulator does
  EXPECT_EQ(r.unreached, 0);
  EXPECT_LT(r.mover_error, 1e-9);
  for (const Tally* t : {&sf, &sc, &idf, &idc}) {
    for (int v = 0; v < static_cast<int>(Verdict::kCount); ++v) {
      EXPECT_EQ(t->n[v][static_cast<int>(Outcome::kMissed)], 0);
      EXPECT_EQ(t->n[v][static_cast<int>(Outcome::kTimeout)], 0);
    }
  }
  // enough shots in every class a claim is made about (observed: 1030 / 738 unstoppable by
  // kFirstReachable, 1197 / 944 by kClosestPoint, 268 / 516 clearly stoppable by
  // kClosestPoint, 222 / 319 kFirstReachable margin >= 1, 864 / 1163 in front of the line)
  const int fr_margin1 =
      sf.Count(Verdict::kMargin1) + sf.Count(Verdict::kMargin2) + sf.Count(Verdict::kClear);
  EXPECT_GE(sf.Count(Verdict::kUnstoppable), kMinPerClass);
  EXPECT_GE(sc.Count(Verdict::kUnstoppable), kMinPerClass);
  EXPECT_GE(sc.Count(Verdict::kClear), kMinPerClass);
  EXPECT_GE(fr_margin1, kMinPerClass);
  EXPECT_GE(r.ideal_in_front[0], kMinPerClass);

  // (a) kFirstReachable is an upper bound: no goalie within player_speed_max stops a shot it
  // rates unstoppable, neither the scripted one (turn + dash) nor the ideal one (observed: 0 of
  // 1030 / 738 for both). The ideal goalie is the sharp half: a model reach cut to
  // catchable_area_l (no rectangle corner) lets it stop 3 such shots in each profile, the
  // scripted goalie none.
  EXPECT_EQ(sf.StoppedCount(Verdict::kUnstoppable), 0);
  EXPECT_EQ(idf.StoppedCount(Verdict::kUnstoppable), 0);
  // ... and a tight one: the ideal goalie stops every shot it rates stoppable whose
  // blocking-point is in front of the goal line (observed 864 of 864 / 1163 of 1163); the
  // bound leaves room for a changed tolerance, not for a wrong reach. (Where the blocking-point
  // is the shot-target itself the model is generous, see the on-line count printed above:
  // 5 of 106 / 6 of 99 stopped.)
  EXPECT_GE(r.ideal_in_front[1], 0.97 * r.ideal_in_front[0]);

  // (b) clearly stoppable shots are stopped by the scripted goalie in most cases:
  // kClosestPoint margin >= 3, observed 100% (268 of 268 / 516 of 516); asserted >= 90%.
  EXPECT_GE(sc.StoppedRate(Verdict::kClear), 0.9);
  // kFirstReachable margins stay below 3 (the first reachable point leaves the goalie at most
  // a cycle or two: observed 0 shots >= 3), so its "clearly stoppable" is margin >= 1:
  // observed 89.6% (199 of 222) / 97.8% (312 of 319); asserted >= 75%.
  const int fr_margin1_stopped = sf.StoppedCount(Verdict::kMargin1) +
                                 sf.StoppedCount(Verdict::kMargin2) +
                                 sf.StoppedCount(Verdict::kClear);
  EXPECT_GE(fr_margin1_stopped, 0.75 * fr_margin1);

  // (c) kClosestPoint is not a bound: some shots it rates unstoppable are stopped anyway.
  // The scripted goalie: observed 0.5% (6 of 1197) / 3.2% (30 of 944), asserted < 10%.
  EXPECT_LT(sc.StoppedRate(Verdict::kUnstoppable), 0.10);
  // The ideal goalie, the most any goalie within the speed limit can do: observed 9.4%
  // (113 of 1197) / 16.4% (155 of 944), asserted < 30%, and above 2% (it is not a bound).
  EXPECT_LT(idc.StoppedRate(Verdict::kUnstoppable), 0.30);
  EXPECT_GT(idc.StoppedRate(Verdict::kUnstoppable), 0.02);
}

TEST(SoundnessTest, Rcss19NoNoise) {
  const Params p = NoNoise(Params::Rcss19());
  const Result r = RunShots(p, 19);
  Report(p, r);
  Check(r);
}

TEST(SoundnessTest, Era1999NoNoise) {
  const Params p = NoNoise(Params::Era1999());
  const Result r = RunShots(p, 1999);
  Report(p, r);
  Check(r);
}

}  // namespace
}  // namespace imbbop
