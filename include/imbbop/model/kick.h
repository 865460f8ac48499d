// The kicker's own action-outcome model: how fast, in how many kicks and from where a player
// can send the ball toward a point from the ball's current state (the paper: "an agent can
// generally position the ball and kick it with high power in a chosen direction in 4 or fewer
// simulator cycles"). rcssserver's kick physics with the noise left out; all times in cycles.
#pragma once

#include <array>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/ball.h"
#include "imbbop/sim/params.h"

namespace imbbop::model {

// The kicker and the ball at the moment a plan starts.
struct KickState {
  Vec2 player_pos;    // m
  Vec2 player_vel;    // m/cycle (the player drifts while it kicks: no dash in a plan)
  double body = 0.0;  // deg
  Vec2 ball_pos;      // m
  Vec2 ball_vel;      // m/cycle
};

// A hard shot: set-up kicks that keep the ball kickable, then the final kick toward the target.
struct ShotPlan {
  bool valid = false;        // some plan of at most max_kicks kicks sends the ball at target
  int kicks = 0;             // kick commands, one per cycle; the ball leaves with the last
  double first_power = 0.0;  // the first kick's power (rcssserver's kick power)
  double first_dir = 0.0;    // deg relative to the body, the first kick's direction
  Vec2 first_accel;          // m/cycle^2, the acceleration the first kick gives the ball
  Vec2 release;              // m, where the ball is when the final kick is applied
  Vec2 velocity;             // m/cycle, its velocity as the final kick leaves it
  double speed = 0.0;        // m/cycle, |velocity| (after ball_speed_max)
  int arrival = -1;          // cycles from now until the ball reaches the target; -1: never
  double target_dist = 0.0;  // m, release to target
  // the set-up kicks' spots: where each leaves the ball, relative to the player one cycle
  // later, in its body frame (m); kicks - 1 of them
  std::array<Vec2, 3> spots{};
};

// The largest acceleration (m/cycle^2) a kick can give a ball at rel (m, relative to the
// player) when the player faces body_unit (a unit vector): rcssserver's kick rate times
// maxpower, after ball_accel_max; 0 when the ball is not kickable.
double KickAccelMax(const Params& params, Vec2 rel, Vec2 body_unit);

// The kick command (power, dir deg relative to body) that gives a ball at rel (m, relative to
// the player facing body deg) the acceleration accel (m/cycle^2); power after maxpower.
void KickCommandFor(const Params& params, Vec2 rel, double body, Vec2 accel, double* power,
                    double* dir);

// The planner of hard shots with what depends only on Params computed once: the grid of spots
// around the player a set-up kick may leave the ball at, and per shot direction the spots from
// which two more kicks make the fastest shot. What an agent planning every cycle should use.
class KickPlanner {
 public:
  static constexpr int kMaxKicks = 4;      // the most kicks a plan may take
  static constexpr int kSpots = 36;        // set-up spots: 3 radii x 12 directions
  static constexpr int kLaunchDirs = 72;   // shot directions of the launch table (5 deg apart)
  static constexpr int kLaunchSpots = 4;   // reachable launch spots a plan tries
  static constexpr int kLaunchFinals = 3;  // spots tried for the kick after a launch spot
  static constexpr int kRefineLevels = 3;  // halvings of the pattern search around a spot
  // One set-up spot, in the player's body frame.
  struct Spot {
    Vec2 unit;           // direction from the player (unit vector)
    double angle = 0.0;  // rad, the same direction from the body
    double radius = 0;   // m from the player
    double accel = 0;    // m/cycle^2, the largest acceleration a kick can give a ball there
  };
  // Precomputes the spots for params (a copy of params is kept); the launch table is filled in
  // per shot direction as plans need it, so one planner must not be used by two threads at once.
  explicit KickPlanner(const Params& params);
  // As PlanShot.
  ShotPlan Plan(const KickState& state, Vec2 target, int max_kicks = 3) const;
  // The rest of a plan being executed: set-up kicks to its remaining spots (spots[first..
  // kicks - 2] of plan), then the final kick, from state; invalid if a spot cannot be reached
  // any more (noise), when the caller re-plans.
  ShotPlan Follow(const KickState& state, const ShotPlan& plan, int first, Vec2 target) const;

 private:
  friend class PlanSearch;
  Params params_;
  BallTravel travel_;
  std::array<Spot, kSpots> spots_;
  // fills in the launch table of shot direction q
  void BuildLaunch(int q) const;
  // the ball's velocity (after decay) from spot e to spot f, and whether one kick from rest can
  std::array<std::array<Vec2, kSpots>, kSpots> pair_vel_;
  std::array<std::array<bool, kSpots>, kSpots> pair_ok_;
  // per shot direction relative to the body (index (dir + 180) / 5), once built: every spot,
  // ranked by the two-kick shot a still player makes from a ball at rest there, fastest first
  mutable std::array<bool, kLaunchDirs> launch_built_{};
  mutable std::array<std::array<int, kSpots>, kLaunchDirs> launch_;
  // the pattern search's direction steps: 15, 7.5, 3.75 deg as unit vectors and in rad
  std::array<Vec2, kRefineLevels> rotation_;
  std::array<double, kRefineLevels> rotation_angle_;
  // per shot direction and launch spot: the spots to kick the ball to next, best first
  mutable std::array<std::array<std::array<int, kLaunchFinals>, kSpots>, kLaunchDirs> launch_final_;
};

// The hard shot at target from state in at most max_kicks kicks (1 to 4). For each number of
// kicks it searches set-up kicks that leave the ball on spots around the player (kickable, off
// its body): for two kicks every spot of the grid, refined; for three, the launch spots of the
// shot direction, then the best second spot; for four, a spot before the best three-kick plan.
// Of the fastest plan for each number of kicks it takes the one whose ball reaches target
// soonest, then the one with fewer kicks; when none reaches target, the fastest. Invalid when
// the ball is not kickable. Allocates nothing. Noise is left out: re-plan every cycle.
ShotPlan PlanShot(const Params& params, const KickState& state, Vec2 target, int max_kicks = 3);

// The standard deviation (m) of how far sideways of its line a ball kicked at speed (m/cycle)
// by a full-power kick ends up after travelling distance (m), from rcssserver's noise as
// Params set it: the kick's (kick_rand, at its largest: the ball at the kickable edge behind the
// kicker and moving at full speed) and the movement noise of every cycle (ball_rand, per
// component in era1999, polar in rcss19), all independent. 0 with both off; a ball that stops
// short is followed to where it stops.
double LateralNoiseSd(const Params& params, double speed, double distance);

}  // namespace imbbop::model
