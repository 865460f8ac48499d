// What the breakaway protocol observes of its agents beyond their commands: optional
// interfaces a strategy implements and the trial protocol finds by dynamic_cast (an Agent that
// does not implement one reports nothing). Agent itself knows nothing of breakaways.
#pragma once

#include <optional>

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

// A striker that reports its shot (every striker strategy: the breakaway striker).
class BreakawayStriker {
 public:
  virtual ~BreakawayStriker() = default;
  // Its shot decision in the current trial, if it has shot.
  virtual std::optional<ShotRecord> shot() const = 0;
};

// A goalie that reports leaving its line (every goalie strategy).
class BreakawayGoalie {
 public:
  virtual ~BreakawayGoalie() = default;
  // Whether it has left its line (run out or gone for the ball) in this trial.
  virtual bool left_line() const = 0;
};

}  // namespace imbbop::agent
