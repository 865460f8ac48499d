// The goalie all goalie strategies share (internal): catches whenever it can; until it goes
// for the ball it stands on the line from the ball to the goal centre, cutting the angle; once
// it goes (its strategy's GoForBall, or a shot seen) it intercepts the ball at full speed.
#pragma once

#include <string>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"

namespace imbbop::agent::detail {

class Goalie : public Agent, public BreakawayGoalie {
 public:
  void Reset() override {
    shot_seen_ = false;
    gone_ = false;
  }
  bool left_line() const override { return gone_; }

  // The guarding point: on the ball-goal line, between 1.5 and 5 m out (0.15 of the ball's
  // distance from the goal centre).
  static Vec2 GuardPoint(const Belief& b);
  // Whether the ball has been shot at the goalie's goal (fast, heading at the goal line, no
  // opponent on it).
  static bool ShotAtGoal(const Params& params, const Belief& b);
  // The guard behaviour's command: to the guarding point (full power beyond 2 m, else half),
  // and in place (within 0.5 m) a turn to face the ball.
  static BodyCommand GuardCommand(const Params& params, const Belief& b);

 protected:
  // Whether to leave the line and go for the ball now, before any shot.
  virtual bool GoForBall(const Belief& b) const = 0;
  PlayerCommands Decide(const Belief& belief) override;

 private:
  bool shot_seen_ = false;
  bool gone_ = false;
};

}  // namespace imbbop::agent::detail
