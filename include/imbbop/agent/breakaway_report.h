// What the breakaway protocol observes of its agents beyond their commands: optional
// interfaces a strategy implements and the trial protocol finds by dynamic_cast (an Agent that
// does not implement one reports nothing). Agent itself knows nothing of breakaways.
#pragma once

#include <array>
#include <optional>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/play_mode.h"

namespace imbbop::agent {

// What a striker's shot looked like, for tests and analysis.
struct ShotRecord {
  int time = 0;                  // cycle of the decision
  double goal_distance = 0.0;    // m, ball to the goal centre when it decided
  double shot_margin = 0.0;      // cycles, the model's shot-margin then (kNever if not computed)
  double cycles_to_steal = 0.0;  // cycles, the goalie's then
  double model_speed = 0.0;      // m/cycle, the speed the shot plan rated by the model predicts
  int model_kicks = 0;           // kicks that plan takes
  int kicks = 0;                 // kick commands sent for the shot so far
  int release_time = -1;         // cycle of the final kick (-1: not yet, or the shot was lost)
};

// One cycle's reasoning of a striker that had the ball and decided (dribble or shoot), exactly
// as it computed it: recorded only when asked (BreakawayStriker::RecordDecisions), and then
// with the shot always rated. Positions are global (m), times in cycles.
struct DecisionRecord {
  int time = 0;                     // cycles, the belief's time it decided on
  Side side = Side::kLeft;          // the striker's side (the ball holder)
  int unum = 0;                     // its uniform number, 1..11
  Vec2 ball;                        // m, the ball where it believed it
  std::array<Vec2, 2> targets{};    // m, the model's shot-targets (-y post, +y post)
  int chosen = 0;                   // index into targets of the one it aims at
  Vec2 aim;                         // m, the point it aims at (inside the post by the noise margin)
  bool rated = false;               // the shot was planned and rated this cycle
  bool planned = false;             // a kick plan to aim exists (else no shot could be made)
  double shot_speed = 0.0;          // m/cycle, the plan's speed as the ball leaves (planned only)
  int shot_kicks = 0;               // kicks the plan takes (planned only)
  bool has_blocking_point = false;  // the ideal goalie rated it (a goalie and a plan)
  Vec2 blocking_point;              // m, the ideal goalie's blocking-point (has_blocking_point)
  double T = 0.0;                   // cycles, ball to the blocking-point (kNever: none)
  double t = 0.0;                   // cycles, goalie to the ball's path there (0: none)
  double shot_margin = 0.0;         // cycles, T - t (kNever without a goalie or a plan)
  double cycles_to_steal = 0.0;     // cycles, the goalie's cycles-to-steal (kNever: no goalie)
  double goal_distance = 0.0;       // m, ball to the centre of the attacked goal
  bool at_end = false;              // at its dribble's end (it shoots whatever its rule says)
  bool shoot = false;               // it shot this cycle (the first kick); else it dribbled
};

// A striker that reports its shot (every striker strategy: the breakaway striker).
class BreakawayStriker {
 public:
  virtual ~BreakawayStriker() = default;
  // Its shot decision in the current trial, if it has shot.
  virtual std::optional<ShotRecord> shot() const = 0;
  // Turns the per-cycle decision record on or off (off by default; kept across Reset). On, the
  // shot is rated every cycle it decides; its decisions are the same either way.
  virtual void RecordDecisions(bool /*on*/) {}
  // The record of its last Act, or nullptr if recording is off or it did not decide then (no
  // ball, play not on, or in the middle of a shot).
  virtual const DecisionRecord* last_decision() const { return nullptr; }
};

// A goalie that reports leaving its line (every goalie strategy).
class BreakawayGoalie {
 public:
  virtual ~BreakawayGoalie() = default;
  // Whether it has left its line (run out or gone for the ball) in this trial.
  virtual bool left_line() const = 0;
};

}  // namespace imbbop::agent
