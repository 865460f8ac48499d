// Agents whose choice comes from outside every cycle (a learning agent's action), playing with
// the breakaway agents' own skills: the environments (imbbop/env/breakaway_env.h) drive them.
// A learner striker's "shoot" executes exactly the hard shot its Preview rated, so a policy
// never sees a shot-margin for a shot it will not make.
#pragma once

#include <memory>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"

namespace imbbop::agent {

// A striker's high-level actions (HFO's, restricted to the breakaway).
enum class StrikerChoice : std::uint8_t {
  kDribble,  // with the ball: the breakaway striker's dribble toward the point across the goal
  kShoot,    // with the ball: the hard shot at the shot-target (kicks of a shot then continue)
  kPass,     // with the ball: one kick to the teammate (needs one: set_teammate)
  kMove,     // without the ball: run to the support spot (with it: as kDribble)
};

// A goalie's high-level actions (it catches whenever it can, as every goalie strategy does).
enum class GoalieChoice : std::uint8_t {
  kGuard,      // stand on the ball-goal line, cutting the angle (the goalies' guard point)
  kIntercept,  // go for the ball at full speed
};

// What a learner striker sees of the shot it would make now (Preview): the breakaway
// striker's own decision record, filled whether or not it has the ball.
struct StrikerPreview {
  bool kickable = false;       // the ball is within its kickable area
  bool shooting = false;       // a multi-kick shot is under way: its kicks continue whatever chosen
  DecisionRecord decision;     // with the ball and not shooting: the rated shot, as Act would rate
                               // it (decision.rated); else rated is false
  double teammate_gain = 0.0;  // cycles, better-shot's teammate_advantage - holder_advantage
                               // for the teammate (0 without one, or without the ball)
  bool teammate_open = false;  // better-shot's rule 1 for the teammate (its ideal shot beats
                               // the ideal goalie)
};

// A striker playing the breakaway striker's skills on its choice, set before each Act.
// Without the ball every choice but kMove intercepts it (as the breakaway striker does); at
// the dribble's end it shoots whatever was chosen (the breakaway striker's rule), and during a
// multi-kick shot the shot's kicks continue.
class LearnerStriker : public Agent, public BreakawayStriker {
 public:
  // The choice the next Act plays.
  virtual void Choose(StrikerChoice choice) = 0;
  // The teammate a pass goes to and the support spot is taken against (slot, -1: none).
  virtual void set_teammate(int slot) = 0;
  // Uses the kick planner and ideal goalie models of other (a started learner striker of the
  // same Params) instead of building its own; call before Start. Many strikers in one thread
  // then build them once (the results are the same).
  virtual void ShareModelsWith(const LearnerStriker& other) = 0;
  // What the next Act on belief would rate (the same plan a kShoot then executes). Changes no
  // state: Act after it decides as it would without it.
  virtual StrikerPreview Preview(const Belief& belief) const = 0;
};

// A goalie playing the goalies' skills on its choice, set before each Act.
class LearnerGoalie : public Agent, public BreakawayGoalie {
 public:
  // The choice the next Act plays.
  virtual void Choose(GoalieChoice choice) = 0;
};

// The support spot of the player believing b: level with the ball plus 4 m toward the attacked
// goal (at most 6 m from its line), offset sideways from the ball by offset m on the side the
// player stands (+y if level), inside the pitch by 2 m.
Vec2 SupportSpot(const Belief& b, double offset = 10.0);

// A new learner striker (not started: Agent::Start), aiming as striker strategies do with
// noise_z (sd; 1.96 as theirs by default). Its Spec is "learner".
std::unique_ptr<LearnerStriker> MakeLearnerStriker(double noise_z = 1.96);
// A new learner goalie (not started).
std::unique_ptr<LearnerGoalie> MakeLearnerGoalie();

// A scripted second striker for a team of two: when it is the one of the two who reaches the
// ball first (ideal interception, ties to the ball holder) or has it, it plays striker (a
// started striker strategy's agent, owned); otherwise it runs to the support spot beside the
// ball. Its Spec is "support(<striker spec>)"; it reports the striker's shots
// (BreakawayStriker), Reset forwards. It is not started itself (Agent::Start it).
std::unique_ptr<Agent> MakeSupportStriker(std::unique_ptr<Agent> striker, int teammate_slot);

}  // namespace imbbop::agent
