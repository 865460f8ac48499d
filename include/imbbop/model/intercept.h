// The ideal interception model: the smallest cycle at which an ideal player (the generic
// capability bound of imbbop.h, PlayerMover's limits) could be within reach of a moving ball,
// ideal_intercept_cycles, and the race for the ball between teammates and opponents (issue 12's
// "who goes for the ball"). All times in simulator cycles.
#pragma once

#include <span>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/params.h"

namespace imbbop::model {

// The ideal player: a capability bound, its limits and how near (m) it must get to a point.
// Shared by the interception and the pass model.
struct IdealPlayer {
  Bound bound = Bound::kSpeed;   // the capability bound
  MoverLimits limits;            // PlayerMover's
  double uncertainty_speed = 0;  // m/cycle: how fast an unseen player's disc grows
  // Cycles (whole, or kNever) for the player at the best case of a (toward p) facing body (deg,
  // kDynamics only) to get within reach (m) of p; *from gets that best-case position (m).
  double CyclesTo(const AgentEstimate& a, double body, Vec2 p, double reach, Vec2* from) const;
};

// The ideal player of params: PlayerMover(params, effort_init) under bound; unseen players'
// discs grow at player_speed_max.
IdealPlayer IdealPlayerOf(const Params& params, Bound bound = Bound::kSpeed);

// The reach (m) of a goalie's catch: the catch rectangle's far corner,
// hypot(catchable_area_l, catchable_area_w / 2) (the shot model's goalie reach).
double CatchReach(const Params& params);

// How ideal interception is computed.
struct InterceptOptions {
  // the player's capability bound; kDynamics (turn, then dash) takes the player to start at rest
  // (its velocity is no input), so it bounds players at rest only; kSpeed bounds any player
  Bound bound = Bound::kSpeed;
  int horizon = 100;          // cycles: no interception later than this (kNever)
  double kick_reach = -1.0;   // m: within reach of the ball; < 0: params.kickable_area()
  double catch_reach = -1.0;  // m: a goalie's reach; < 0: max(CatchReach, kick reach)
};

// The ball as it moves from now on, with no one touching it.
struct BallState {
  Vec2 pos;  // m
  Vec2 vel;  // m/cycle, the velocity it moves by in the next cycle
};

// One player who might go for the ball.
struct InterceptPlayer {
  AgentEstimate estimate;  // where it was seen, and how many cycles ago
  double body = 0.0;       // deg, its body direction (Bound::kDynamics only)
  bool goalie = false;     // catches: reach is the catch reach
};

// Every intermediate value of one ideal interception (the model's Explain form).
struct InterceptExplain {
  double cycles = kNever;    // t: ideal_intercept_cycles, the first cycle within reach (kNever)
  Vec2 point;                // m, the interception point: the ball's position at cycle t
  Vec2 ball_vel;             // m/cycle, the ball's velocity then
  Vec2 player;               // m, the best-case player position used for that point
  double reach = 0.0;        // m, the reach used (kick or catch)
  double distance = 0.0;     // m, from the best-case player to the point, less the reach (>= 0)
  double player_cycles = 0;  // cycles the ideal player needs to cover distance (<= cycles)
  // Whether the ideal player can intercept within the horizon.
  bool reachable() const { return cycles != kNever; }
};

// A player's place in the ranking by ideal interception time.
struct InterceptRank {
  int index = -1;          // into the players given
  double cycles = kNever;  // its ideal_intercept_cycles
};

// The race for the ball: the fastest teammate and the fastest opponent by ideal time.
struct InterceptRace {
  InterceptRank teammate;  // the fastest teammate (index -1 if none reaches within the horizon)
  InterceptRank opponent;  // the fastest opponent (index -1 if none does)
  // Whether some opponent could get there strictly sooner than every teammate.
  bool opponent_first() const { return opponent.cycles < teammate.cycles; }
};

// The interception model with everything that depends only on Params and options computed
// once (reaches, the player's limits). Allocates nothing per call.
class InterceptModel {
 public:
  // Precomputes for params and options.
  explicit InterceptModel(const Params& params, const InterceptOptions& options = {});
  // ideal_intercept_cycles and its intermediate values for player and ball; a bound found
  // after limit cycles (<= horizon) counts as kNever. Precondition (checked,
  // std::invalid_argument): finite positions, unseen_cycles >= 0.
  InterceptExplain Explain(const InterceptPlayer& player, const BallState& ball,
                           int limit = -1) const;
  // Just ideal_intercept_cycles (cycles, or kNever).
  double Cycles(const InterceptPlayer& player, const BallState& ball) const;
  // Ranks players by ideal_intercept_cycles into out (out.size() >= players.size(): the first
  // players.size() entries are written, soonest first, ties by index); returns the count.
  std::size_t Rank(std::span<const InterceptPlayer> players, const BallState& ball,
                   std::span<InterceptRank> out) const;
  // The fastest teammate and the fastest opponent ("can any opponent get there first").
  InterceptRace Race(std::span<const InterceptPlayer> teammates,
                     std::span<const InterceptPlayer> opponents, const BallState& ball) const;
  // The reach (m) used for player.
  double ReachOf(const InterceptPlayer& player) const {
    return player.goalie ? catch_reach_ : kick_reach_;
  }
  // The ideal player used.
  const IdealPlayer& ideal() const { return ideal_; }

 private:
  IdealPlayer ideal_;
  double ball_decay_;
  double kick_reach_;
  double catch_reach_;
  int horizon_;
};

// ideal_intercept_cycles with its Explain form (builds an InterceptModel per call).
InterceptExplain IdealIntercept(const Params& params, const InterceptPlayer& player,
                                const BallState& ball, const InterceptOptions& options = {});

}  // namespace imbbop::model
