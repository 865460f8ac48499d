// The ideal goalie model: shot-target, blocking-point, ball-to-goalie-cycles (T),
// goalie-to-ball-cycles (t), shot-margin = T - t, and better-shot(k) (the paper's "When to
// Shoot" and "When to Pass Near the Goal"). All times in simulator cycles.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"

namespace imbbop::model {

// Which point of the ball's path the ideal goalie heads for.
//
// The paper: "blocking-point: the point on the ball's path for which an optimal goalie heads",
// with the worked example T = 20, t = 5 (margin 15). A margin that large cannot come from the
// first point the goalie can reach in time (there T - t is at most a cycle or two), so the
// paper's wording and numbers support kClosestPoint, the default. kFirstReachable is the
// stricter reading ("moves to exactly the right position to stop the ball"): it is a sound
// upper bound on any goalie (margin < 0 only if no point of the path can be reached in time).
enum class BlockingRule {
  kClosestPoint,    // the point of the path nearest to the goalie
  kFirstReachable,  // the first point of the path the goalie can reach before the ball
};

// How the ideal goalie model is computed.
struct ShotOptions {
  BlockingRule rule = BlockingRule::kClosestPoint;
  Bound bound = Bound::kSpeed;   // the goalie's capability bound
  double target_inset = 0.7;     // m: shot targets this far inside each post
  double goalie_reach = -1.0;    // m: the goalie stops the ball within this; < 0: the catch
                                 // rectangle's far corner, hypot(catchable_area_l, w / 2)
  Side attacking = Side::kLeft;  // the shooter's side: kLeft shoots at the goal at x = +52.5
  KickPlan teammate_shot;        // better-shot's ideal teammate shot; speed 0: IdealShot(params)
                                 // (a search: compute it once and set it here in a hot loop)
};

// A shot to evaluate: where the ball starts, how fast it leaves, and the goalie.
struct ShotInput {
  Vec2 ball;                 // m
  double speed = 0.0;        // m/cycle as the ball leaves (e.g. IdealShot(params).speed)
  int kick_cycles = 1;       // cycles the kick takes (the ball leaves in the last one)
  AgentEstimate goalie;      // the goalie, possibly unseen for some cycles
  double goalie_body = 0.0;  // deg, for Bound::kDynamics
};

// Every intermediate value of one shot at one target (the model's Explain form).
struct ShotExplain {
  Vec2 target;                       // m, the shot-target
  Vec2 goalie;                       // m, the best-case goalie position used
  Vec2 blocking_point;               // m, the blocking-point
  double path_distance = 0;          // m, distance from the goalie to the ball's path to target
  double ball_to_goalie_cycles = 0;  // T: cycles for the ball to reach the blocking-point
  double goalie_to_ball_cycles = 0;  // t: cycles for the goalie to get within reach of it
  bool reaches_target = false;       // the ball gets into the goal (past the line) before stopping
  // shot-margin = T - t: the smaller, the better; < 0: the ideal goalie cannot stop it.
  double shot_margin() const {
    return Prediction{ball_to_goalie_cycles, goalie_to_ball_cycles}.margin();
  }
};

// Both candidate targets and the chosen one.
struct ShotEval {
  std::array<ShotExplain, 2> candidates;  // just inside the -y post, just inside the +y post
  int chosen = 0;                         // the one whose path lies further from the goalie
  const ShotExplain& best() const { return candidates[chosen]; }
  // shot-margin of the chosen target (cycles).
  double shot_margin() const { return best().shot_margin(); }
  // Whether the ideal goalie cannot stop the chosen shot (shot-margin < 0).
  bool unstoppable() const { return best().reaches_target && shot_margin() < 0.0; }
};

// The two shot-targets for options.attacking: (+/-52.5, +/-(goal_width/2 - target_inset)).
std::array<Vec2, 2> ShotTargets(const Params& params, const ShotOptions& options);

// The blocking-point and T, t for a ball shot from input.ball at target.
ShotExplain ExplainShotAt(const Params& params, const ShotInput& input, Vec2 target,
                          const ShotOptions& options = {});

// shot-target and its blocking-point, T, t and margin (both candidates kept for Explain).
// Preconditions (checked, std::invalid_argument): finite positions, speed > 0, kick_cycles >= 1.
ShotEval EvaluateShot(const Params& params, const ShotInput& input,
                      const ShotOptions& options = {});

// better-shot(k) for one teammate, with the paper's two anti-loop rules.
struct BetterShotExplain {
  ShotEval holder;                     // the ball holder's own shot
  ShotEval teammate;                   // teammate k's ideal shot (ball at k, fastest shot)
  double holder_advantage = 0;         // holder's T - t = goalie-to-ball - ball-to-goalie cycles
  double teammate_advantage = 0;       // the same from teammate k's position
  bool teammate_beats_goalie = false;  // rule 1: teammate_advantage > 0
  bool exceeds_threshold = false;      // rule 2: teammate - holder advantage > threshold
  bool better_shot() const { return teammate_beats_goalie && exceeds_threshold; }
};

// better-shot(k): holder shoots with holder (its speed from its kick state); teammate at
// teammate_pos shoots ideally (IdealShot). threshold in cycles (CMUnited-99: 5).
BetterShotExplain BetterShot(const Params& params, const ShotInput& holder, Vec2 teammate_pos,
                             const ShotOptions& options = {}, double threshold = 5.0);

// The index of the best teammate to pass to by better-shot, or -1 if none is better.
int BestPassTarget(const Params& params, const ShotInput& holder, std::span<const Vec2> teammates,
                   const ShotOptions& options = {}, double threshold = 5.0);

// The same models with everything that depends only on Params and options computed once
// (decay powers, reach, the goalie's limits, the ideal teammate shot): what an agent evaluating
// shots every cycle should use. The free functions above build one per call.
class ShotModel {
 public:
  // Precomputes for params and options (IdealShot's search runs here unless
  // options.teammate_shot is set).
  explicit ShotModel(const Params& params, const ShotOptions& options = {});
  // As EvaluateShot.
  ShotEval Evaluate(const ShotInput& input) const;
  // As ExplainShotAt.
  ShotExplain ExplainAt(const ShotInput& input, Vec2 target) const;
  // As BetterShot.
  BetterShotExplain Better(const ShotInput& holder, Vec2 teammate_pos,
                           double threshold = 5.0) const;
  // As BestPassTarget (the holder's shot evaluated once).
  int BestPass(const ShotInput& holder, std::span<const Vec2> teammates,
               double threshold = 5.0) const;
  // The ideal teammate shot used by Better.
  const KickPlan& teammate_shot() const { return options_.teammate_shot; }
  // The goalie's reach (m).
  double reach() const { return reach_; }
  // The shot-targets.
  const std::array<Vec2, 2>& targets() const { return targets_; }
  // Which shot-target (index into targets()) a ball at ball shoots at: the one whose line from
  // the ball lies further from the goalie at goalie (the first on a tie).
  int ChooseTarget(Vec2 ball, Vec2 goalie) const;

 private:
  double GoalieCycles(const ShotInput& in, Vec2 g, Vec2 p) const;
  BetterShotExplain BetterFrom(const ShotEval& holder, Vec2 teammate_pos,
                               const ShotInput& holder_in, double threshold) const;

  double goal_line_;  // |x| the ball must pass to score: 52.5 + ball_size
  ShotOptions options_;
  double reach_;
  double player_speed_max_;
  MoverLimits goalie_;
  std::array<Vec2, 2> targets_;
  BallTravel travel_;
};

}  // namespace imbbop::model
