// The breakaway striker all striker strategies share (internal): on a breakaway it dribbles
// toward a point slightly across the front of the goal until its strategy's ShouldShoot says
// shoot, then kicks as hard as it can at the shot-target (the paper's "Breakaways").
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/kick.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"

namespace imbbop::agent::detail {

// How the breakaway striker plays (the behaviour's constants, shared by every strategy).
struct StrikerOptions {
  int max_shot_kicks = 4;      // kicks a hard shot may take (the paper: "4 or fewer cycles")
  double across_x = 6.0;       // m before the goal line: the dribble's end point ...
  double across_y = 4.0;       // m ... this far across the goal's axis, away from the start
  double end_radius = 2.0;     // m: within this of the end point (or 3 m from the line) shoot
  double dribble_speed = 1.2;  // m/cycle, the fastest dribble kick
  double noise_z = 1.96;       // sd: aim inside the post by this many sd of the ball's sideways
                               // noise at the goal (model::LateralNoiseSd); 0: 0.7 m inside
                               // (1.96: wide in 2.5% of shots were the noise normal)
};

// The options a striker strategy's spec sets (noise_z), the rest at their defaults.
StrikerOptions StrikerOptionsOf(const StrategySpec& spec);
// The optional noise_z parameter every striker strategy registers, last.
ParamSpec NoiseZParam();

class Striker;

// What a striker builds from the parameters once (the kick planner's tables, the ideal goalie
// models): shareable between strikers of the same Params in one thread (the planner fills its
// tables lazily).
struct StrikerModels {
  explicit StrikerModels(const Params& params);
  model::KickPlanner planner;    // the striker's own kicks: the shot it makes
  model::ShotModel left, right;  // the ideal goalie model attacking either goal
};

// What a striker decides from, each cycle it has the ball. The shot it would make now (its own
// kick plan, rated by the ideal goalie) is planned only when first asked for, so a strategy
// that decides without the shot-margin pays for it only when it shoots.
class ShotContext {
 public:
  double goal_distance = 0.0;    // m, ball to the centre of the attacked goal
  double cycles_to_steal = 0.0;  // cycles, the goalie's (kNever without a goalie)
  // m, the shot-target: the model's (0.7 m inside the post the paper's rule picks), or with
  // noise_z that far inside again as the shot's noise needs
  Vec2 shot_target() const {
    Rate();
    return target_;
  }
  // cycles, the shot-margin of the shot the striker would make now (kNever without a goalie or
  // a plan).
  double shot_margin() const {
    Rate();
    return margin_;
  }
  // That shot-margin as the paper's IMBBOP prediction: T ball-to-goalie cycles, t goalie-to-ball
  // cycles ({kNever, 0} without a goalie or a plan).
  model::Prediction shot_prediction() const {
    Rate();
    return prediction_;
  }
  // The plan of that shot.
  const model::ShotPlan& plan() const {
    Rate();
    return plan_;
  }

 private:
  friend class Striker;
  void Rate() const;

  const Striker* striker_ = nullptr;
  const Belief* belief_ = nullptr;
  Vec2 nominal_target_;                   // the model's shot-target
  const PlayerBelief* goalie_ = nullptr;  // the goalie, or nullptr
  mutable bool rated_ = false;
  mutable model::ShotPlan plan_;
  mutable double margin_ = 0.0;
  mutable model::Prediction prediction_;
  mutable Vec2 target_;
  mutable Vec2 blocking_point_;  // m, of the rated shot (with a goalie and a plan)
};

class Striker : public Agent, public BreakawayStriker {
 public:
  explicit Striker(const StrikerOptions& options = {}) : options_(options) {}
  void Reset() override;
  std::optional<ShotRecord> shot() const override { return shot_; }
  void RecordDecisions(bool on) override {
    recording_ = on;
    decided_ = false;
  }
  const DecisionRecord* last_decision() const override { return decided_ ? &record_ : nullptr; }

  // Uses models (built for the same Params) instead of building its own in Start: many
  // strikers in one thread then build them once. Call before Start.
  void ShareModels(std::shared_ptr<const StrikerModels> models) { models_ = std::move(models); }
  // The models it uses (null before Start).
  const std::shared_ptr<const StrikerModels>& models() const { return models_; }

  // What Decide would do on a belief, computed without changing any state.
  struct Preview {
    bool kickable = false;    // the ball is within the kickable area
    bool continuing = false;  // the kicks of a shot under way continue
    bool decides = false;     // record is filled
    DecisionRecord record;    // the shot Decide would rate (rated: always, when decides)
    bool has_input = false;   // input holds the rated shot (a goalie and a plan)
    model::ShotInput input;   // the rated shot: ball at release, plan speed and kicks
  };
  // Fills out with what Decide would do on b, changing no state: whether the ball is kickable,
  // whether the kicks of a shot under way continue, and, if it would decide afresh (kickable,
  // play on, no shot continuing), the record its decision would fill (shoot left false) and,
  // with a goalie and a plan, the rated shot as the ideal goalie model's input.
  void PreviewDecision(const Belief& b, Preview& out) const;

 protected:
  // Whether to shoot now.
  virtual bool ShouldShoot(const ShotContext& c) const = 0;
  // Builds the kick planner and the ideal goalie models from the parameters.
  void OnStart() override;
  PlayerCommands Decide(const Belief& belief) override;
  // Whether at_end holds on b with the ball (the dribble's end: it shoots whatever ShouldShoot).
  bool AtEnd(const Belief& b) const;
  // Whether a shot's kicks are under way (between its first and final kick).
  bool shooting() const { return shooting_; }
  // Drops a shot under way (a subclass that sent another kick instead).
  void ForgetShot() { shooting_ = false; }
  // Marks the last Act as not a decision (a subclass that sent its own command).
  void ClearDecision() { decided_ = false; }
  // The ideal goalie model for the side b's believer plays on.
  const model::ShotModel& ShotsFor(const Belief& b) const { return Shots(b); }

 private:
  friend class ShotContext;
  // The ideal goalie model for the side the believer plays on.
  const model::ShotModel& Shots(const Belief& b) const {
    return b.side() == Side::kLeft ? *left_ : *right_;
  }
  // Sends this cycle's kick of the shot being made (committed_); false if the ball is lost.
  bool ContinueShot(const Belief& b, PlayerCommands& out);
  // Whether ContinueShot would send a kick on b (a shot under way, the ball kickable, still
  // planned), changing nothing.
  bool WouldContinueShot(const Belief& b, bool kickable) const;
  // Fills c (not rated), chosen and at_end, across for a decision on b with the ball, the
  // dribble's side across_y (m).
  void Prepare(const Belief& b, double across_y, ShotContext& c, int& chosen, bool& at_end,
               Vec2& across) const;
  // Whether the ball of b is at the dribble's end (across receives the dribble's end point for
  // the side across_y, m).
  bool DribbleEnd(const Belief& b, double across_y, Vec2& across) const;
  // The dribble's side Decide uses on b (chosen on the first decision of a trial).
  double AcrossY(const Belief& b) const;
  // Fills r from this cycle's context c (rating it) before the decision.
  void FillRecord(const Belief& b, const ShotContext& c, const model::ShotModel& shots, int chosen,
                  bool at_end, DecisionRecord& r) const;
  // Fills record_ from this cycle's context c (rating it) before the decision.
  void Record(const Belief& b, const ShotContext& c, const model::ShotModel& shots, int chosen,
              bool at_end);

  StrikerOptions options_;
  // built by OnStart (or shared, ShareModels):
  std::shared_ptr<const StrikerModels> models_;
  const model::KickPlanner* planner_ = nullptr;                // models_->planner
  const model::ShotModel *left_ = nullptr, *right_ = nullptr;  // models_->left, right
  bool shooting_ = false;      // between the first and the final kick of a shot
  model::ShotPlan committed_;  // the shot being made (its plan when it began, or re-planned)
  int kicks_done_ = 0;         // kicks of committed_ sent
  Vec2 target_;
  double across_y_ = 0.0;  // m, the dribble target's side, chosen once per trial (0: not yet)
  std::optional<ShotRecord> shot_;
  bool recording_ = false;  // RecordDecisions(true): record_ is filled each cycle it decides
  bool decided_ = false;    // record_ holds the last Act's decision
  DecisionRecord record_;
};

// The paper's condition 1 as the generic IMBBOP rule: the shot-margin T - t is below margin
// (cycles).
inline bool ShotMarginBelow(const ShotContext& c, double margin) {
  return model::Threshold{margin, model::Threshold::Rule::kBelow}.Holds(c.shot_prediction());
}
// Condition 2 in the same form: the goalie could steal the ball within steal cycles, i.e. with
// T = steal and t its cycles-to-steal, T - t > 0.
inline bool GoalieCanSteal(const ShotContext& c, double steal) {
  return model::Threshold{0.0, model::Threshold::Rule::kAbove}.Holds(
      model::Prediction{steal, c.cycles_to_steal});
}

}  // namespace imbbop::agent::detail
