// The breakaway striker all striker strategies share (internal): on a breakaway it dribbles
// toward a point slightly across the front of the goal until its strategy's ShouldShoot says
// shoot, then kicks as hard as it can at the shot-target (the paper's "Breakaways").
#pragma once

#include <optional>
#include <string>

#include "imbbop/agent/strategy.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"

namespace imbbop::agent::detail {

// What a striker decides from, computed once per cycle while it has the ball.
struct ShotContext {
  double goal_distance = 0.0;    // m, ball to the centre of the attacked goal
  double shot_margin = 0.0;      // cycles (model::ShotEval, kNever without a goalie)
  double cycles_to_steal = 0.0;  // cycles, the goalie's (kNever without a goalie)
  Vec2 shot_target;              // m, the model's shot-target
};

class Striker : public Agent {
 public:
  explicit Striker(const Params& params);
  PlayerCommands Act(const Params& params, const Belief& belief) override;
  void Reset() override;
  std::optional<ShotRecord> shot() const override { return shot_; }

 protected:
  // Whether to shoot now.
  virtual bool ShouldShoot(const ShotContext& c) const = 0;

 private:
  model::KickPlan ideal_;          // the fastest shot the model allows (constant per Params)
  model::ShotModel left_, right_;  // the ideal goalie model attacking either goal
  bool shooting_ = false;          // between a set-up kick and the final kick of a shot
  Vec2 target_;
  double across_y_ = 0.0;  // m, the dribble target's side, chosen once per trial (0: not yet)
  std::optional<ShotRecord> shot_;
};

// "name(k=v,...)" with the values of spec's parameters, in registry order.
std::string FormatSpec(const StrategySpec& spec);

}  // namespace imbbop::agent::detail
