// The ideal-opponent pass model: for a pass at a kick speed toward a reception point, the
// ball's cycles T to each opponent's blocking-point against that opponent's ideal cycles t, and
// pass_margin, the least lead of the ball over any opponent (issue 12's "pass to the teammate
// whose reception the opponents cannot reach first"). All times in simulator cycles.
//
// Sign: as in the paper's better-shot, where the passing side is predicted, each opponent's
// lead is its t minus the ball's T (the negated shot-margin), and pass_margin = min over the
// opponents of (t - T): > 0 means every ideal opponent comes late; a pass is safe when
// pass_margin > a threshold and the receiver itself gets to the reception point in time.
// Under kFirstReachable an opponent in time has lead <= 0 (0 unless it is in time at once), so
// its pass_margin grades safe passes only; kClosestPoint grades unsafe ones too (not a bound).
// The path ends at the reception point: in the cycle the ball gets there the receiver has it.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/intercept.h"
#include "imbbop/model/shot.h"
#include "imbbop/sim/params.h"

namespace imbbop::model {

// The most opponents one pass is evaluated against (a side's players).
inline constexpr std::size_t kMaxPassOpponents = 11;

// How the pass model is computed.
struct PassOptions {
  // the point of the ball's path an ideal opponent heads for (shot.h's two rules); the default
  // kFirstReachable is the sound one: pass_margin > 0 only if no point can be reached in time
  BlockingRule rule = BlockingRule::kFirstReachable;
  Bound bound = Bound::kSpeed;  // the players' capability bound
  double kick_reach = -1.0;     // m: < 0: params.kickable_area()
  double catch_reach = -1.0;    // m, a goalie's: < 0: max(CatchReach, kick reach)
  double safe_threshold = 0.0;  // cycles: safe when pass_margin > this
  int horizon = 100;            // cycles: a ball that stops short is followed this long at most
};

// A pass to evaluate.
struct PassInput {
  Vec2 ball;                                   // m, where the ball leaves from
  double speed = 0.0;                          // m/cycle as it leaves
  int kick_cycles = 1;                         // cycles the kick takes (it leaves in the last)
  Vec2 reception;                              // m, where the receiver is to take it
  InterceptPlayer receiver;                    // the receiver
  std::span<const InterceptPlayer> opponents;  // at most kMaxPassOpponents
};

// One opponent's values.
struct PassOpponentExplain {
  Vec2 opponent;               // m, its best-case position used
  Vec2 blocking_point;         // m, the point of the path it heads for
  double ball_cycles = 0.0;    // T: cycles for the ball to get there (from now)
  double opponent_cycles = 0;  // t: cycles for the ideal opponent to get within reach of it
  bool in_time = false;        // t <= T: the ideal opponent gets there no later than the ball
  // The ball's lead over this opponent, t - T (cycles; > 0: the opponent comes late).
  double lead() const { return Prediction{opponent_cycles, ball_cycles}.margin(); }
};

// Every intermediate value of one pass (the model's Explain form).
struct PassExplain {
  Vec2 reception;                  // m, the reception point
  bool reaches_reception = false;  // the ball gets there before stopping (within the horizon)
  double ball_cycles = kNever;     // cycles for the ball to get to the reception point
  Vec2 receiver;                   // m, the receiver's best-case position used
  double receiver_cycles = 0;      // the receiver's ideal cycles to get within reach of it
  std::array<PassOpponentExplain, kMaxPassOpponents> opponents{};  // the first count are used
  std::size_t count = 0;                                           // opponents evaluated
  int worst = -1;               // the opponent with the least lead (-1: none)
  double pass_margin = kNever;  // min over opponents of lead() (kNever with no opponents)
  double threshold = 0.0;       // cycles, PassOptions::safe_threshold
  // Whether the receiver can be at the reception point when the ball is.
  bool receiver_in_time() const { return reaches_reception && receiver_cycles <= ball_cycles; }
  // The pass is safe: the ball gets there, the receiver too, and pass_margin > threshold.
  bool safe() const { return receiver_in_time() && pass_margin > threshold; }
};

// The pass model with what depends only on Params and options computed once. Allocates
// nothing per call.
class PassModel {
 public:
  // Precomputes for params and options.
  explicit PassModel(const Params& params, const PassOptions& options = {});
  // pass_margin and its intermediate values. Preconditions (checked, std::invalid_argument):
  // finite positions, speed > 0, kick_cycles >= 1, at most kMaxPassOpponents opponents.
  PassExplain Explain(const PassInput& input) const;

 private:
  PassOpponentExplain Opponent(const InterceptPlayer& opp, Vec2 ball, Vec2 u, double speed,
                               double delay, double end_len, int last) const;
  double ReachOf(const InterceptPlayer& p) const { return p.goalie ? catch_reach_ : kick_reach_; }

  PassOptions options_;
  IdealPlayer ideal_;
  double kick_reach_;
  double catch_reach_;
  BallTravel travel_;
};

// pass_margin with its Explain form (builds a PassModel per call).
PassExplain PassMargin(const Params& params, const PassInput& input,
                       const PassOptions& options = {});

}  // namespace imbbop::model
