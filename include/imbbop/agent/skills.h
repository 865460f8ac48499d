// Low-level skills, each returning the body command to send this cycle. They use the
// simulator's own kinematics (rcssserver's), from Params, on the agent's Belief.
#pragma once

#include "imbbop/agent/belief.h"
#include "imbbop/model/kick.h"
#include "imbbop/sim/commands.h"
#include "imbbop/sim/params.h"

namespace imbbop::agent {

// The ball's position after k more cycles if nobody touches it (m).
Vec2 PredictBall(const Params& params, const BallBelief& ball, int k);

// Turn toward target if it is more than tolerance (deg) off the body (the moment chosen so the
// turn lands on it despite inertia), else dash with power; a no-op turn within stop_dist (m).
BodyCommand GoTo(const Params& params, const PlayerBelief& me, Vec2 target, double power = 100.0,
                 double tolerance = 10.0, double stop_dist = 0.3);

// The earliest point of the ball's path the player can reach (within reach m) under the
// simulator's dynamics (turn, then dash), and when.
struct Interception {
  bool reachable = false;  // within max_cycles
  int cycles = 0;          // cycles until the player and the ball meet
  Vec2 point;              // m, the ball's position then
};
Interception PredictInterception(const Params& params, const PlayerBelief& me,
                                 const BallBelief& ball, double reach, int max_cycles = 60);

// GoTo the earliest interception point (or toward the ball if none is reachable).
BodyCommand Intercept(const Params& params, const Belief& b, double reach);

// One kick sending the ball toward target at speed (m/cycle), or as near to it as one kick
// can (achieved, if given, receives the speed it will have). Precondition: ball kickable.
BodyCommand KickToward(const Params& params, const PlayerBelief& me, const BallBelief& ball,
                       Vec2 target, double speed, double* achieved = nullptr);

// The kicker state of the agent and the ball it believes in, for the kick planner.
model::KickState KickStateOf(const Belief& b);

// The hard shot at target (the paper: "position the ball and kick it with high power in a chosen
// direction in 4 or fewer simulator cycles"): this cycle's kick of planner's plan of at most
// max_kicks kicks from the believed state (plan, if given, receives it). Re-plan every cycle
// with the kicks left; kNone when the ball is not kickable.
BodyCommand HardShot(const model::KickPlanner& planner, const Belief& b, Vec2 target, int max_kicks,
                     model::ShotPlan* plan = nullptr);

// The next kick of the hard shot committed (a plan from HardShot) after kicks_done kicks: to its
// next set-up spot, or the final kick; if noise put its next spot out of reach, a new plan with
// the kicks left (plan receives what is executed from now on, replanned whether it is new).
BodyCommand FollowShot(const model::KickPlanner& planner, const Belief& b,
                       const model::ShotPlan& committed, int kicks_done, Vec2 target,
                       model::ShotPlan* plan, bool* replanned);

// Dribble toward target: when the ball is kickable, a short kick ahead (speed m/cycle), turned
// up to 20 deg away from the nearest opponent when it is near the line; else run onto the ball.
BodyCommand Dribble(const Params& params, const Belief& b, Vec2 target, double speed = 0.8);

// The goalie's catch when the ball is inside the catch rectangle for some catch direction
// within the allowed range, the ban is over, the mode is play_on and the ball is inside the
// goalie's penalty area; kNone otherwise.
BodyCommand CatchIfPossible(const Params& params, const Belief& b);

}  // namespace imbbop::agent
