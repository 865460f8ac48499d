// The referee's insides, shared by its files (not installed). As in rcssserver, the referee is
// a list of sub-referees, each with its own memory (a part of RefereeState, world.h) and its own
// answer to each event; referee.cc calls them in the server's order (docs/rcssserver-rules.md
// §4): TimeRef, BallStuckRef, OffsideRef, FreeKickRef, TouchRef, CatchRef, FoulRef,
// IllegalDefenseRef, (KeepawayRef: not simulated, keepaway is refused), PenaltyRef.
//
//   sub-referee   file                    what it decides
//   TimeRef       referee_time.cc         half time, time over
//   BallStuckRef  referee_ball_stuck.cc   a ball stuck in play becomes a drop ball
//   OffsideRef    referee_offside.cc      offside; players in their half before kick-off
//   FreeKickRef   referee_free_kick.cc    set-play takers, their faults, the drop-ball timer
//   TouchRef      referee_touch.cc        the last toucher, goals, ball out of play
//   CatchRef      referee_catch.cc        catches, catch faults, back passes
//   FoulRef       referee_foul.cc         fouls in tackles, cards, the foul's stoppage
//   IllegalDefenseRef referee_illegal_defense.cc  too many defenders near their goal (off by
//                                         default: illegal_defense_number 0)
//   PenaltyRef    referee_penalty.cc      the penalty shoot-out after a final draw
//
// A new sub-referee, say TimeRef, plugs in with
//   1. its memory: `struct TimeRefState {...};` in world.h, and a `TimeRefState time;` member of
//      RefereeState at its place in the order (then Hash in world.cc, if it must be hashed);
//   2. its file src/sim/referee_time.cc defining the events it answers, among
//        void time_ref::Analyse(const Params&, World&, Events&);
//        void time_ref::PlayModeChange(const Params&, World&, PlayMode mode);
//        void time_ref::KickTaken(const Params&, World&, int slot, double accel);
//        void time_ref::BallTouched(const Params&, World&, int slot);
//      declared below under its name, using the helpers of this header;
//   3. one call per event in referee.cc's dispatchers, at its place in the order;
//   4. the file in CMakeLists.txt's sim SOURCES and a test in tests/sim/referee_test.cc.
// The goalie's moves after a catch (goalie_max_moves) are Player::move's in the server, hence
// the move command's in step.cc, not a sub-referee's.
#pragma once

#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"
#include "internal.h"

namespace imbbop::detail {

// --- constants of rcssserver's referees ---
inline constexpr double kHalfLength = Params::kPitchLength * 0.5;  // m, 52.5
inline constexpr double kHalfWidth = Params::kPitchWidth * 0.5;    // m, 34
inline constexpr int kAfterGoalWait = 50;    // cycles of goal_l/r before the kick-off
inline constexpr int kAfterFaultWait = 30;   // cycles of a fault's stoppage before the free kick
inline constexpr int kClearPlayerTime = 25;  // cycles: from then on a stoppage clears players

// --- mode and side helpers ---
// 0 for left, 1 for right.
inline int TeamIndex(Side s) {
  return s == Side::kLeft ? 0 : 1;
}
// left's or right's mode, by s.
inline PlayMode ForSide(Side s, PlayMode left, PlayMode right) {
  return s == Side::kLeft ? left : right;
}
// FreeKickRef::freeKick: kick-off, kick-in, free kick, corner, indirect free kick.
bool IsFreeKickLike(PlayMode m);
// goal_kick_l/r.
inline bool IsGoalKick(PlayMode m) {
  return m == PlayMode::kGoalKickLeft || m == PlayMode::kGoalKickRight;
}
// goal_l/r.
inline bool IsAfterGoal(PlayMode m) {
  return m == PlayMode::kAfterGoalLeft || m == PlayMode::kAfterGoalRight;
}
// kick_off_l/r.
inline bool IsKickOff(PlayMode m) {
  return m == PlayMode::kKickOffLeft || m == PlayMode::kKickOffRight;
}

// --- the Referee base class's placement helpers and awards (referee.cc) ---
// p clamped into the pitch (m).
Vec2 TruncateToPitch(Vec2 p);
// p (m) moved out of side's penalty area (both for kNeutral) to the area's corner line.
Vec2 MoveOutOfPenalty(Side side, Vec2 p);
// p (m) in side's penalty area (either for kNeutral), the area grown by the ball's radius.
bool InPenaltyArea(const Params& params, Side side, Vec2 p);
// side's players (all for kNeutral) moved out of a 9.15 m circle around the ball, at rest.
void ClearPlayersFromBall(const Params& params, World& world, Side side);
// Before a kick-off: everyone in their own half, the non-kick-off team out of the centre circle.
void PlacePlayersInTheirField(const Params& params, World& world);
// A drop ball at pos (m), out of the penalty areas; play goes on at once.
void DropBall(const Params& params, World& world, Vec2 pos);
// A free kick for side at pos (m), out of the opponent's penalty area.
void AwardFreeKick(const Params& params, World& world, Side side, Vec2 pos);
// A goal kick for side from its goal area's corner on the ball's half.
void AwardGoalKick(const Params& params, World& world, Side side);
// A corner kick for side on the ball's half.
void AwardCornerKick(const Params& params, World& world, Side side);
// A kick-in for side where the ball left the pitch.
void AwardKickIn(const Params& params, World& world, Side side);

// --- the sub-referees, in the server's order ---
namespace time_ref {  // referee_time.cc
// Half time, the extra halves and time over, by the play time (half_time, nr_normal_halfs,
// nr_extra_halfs, golden_goal, penalty_shoot_outs).
void Analyse(const Params& params, World& world, Events& events);
}  // namespace time_ref

namespace ball_stuck_ref {  // referee_ball_stuck.cc
// Counts the cycles the ball stays within ball_stuck_area in play; drops it after drop_ball_time.
void Analyse(const Params& params, World& world, Events& events);
}  // namespace ball_stuck_ref

namespace offside_ref {  // referee_offside.cc
// The kick-off placement; the offside stoppage (clearing, then the free kick); forgets the
// offside players outside play_on.
void Analyse(const Params& params, World& world, Events& events);
// Any mode but play_on forgets the offside players.
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// slot kicked the ball with accel (m/cycle^2): offside if slot was offside, else the new marks.
void KickTaken(const Params& params, World& world, int slot, double accel);
// slot's kick missed the ball: offside if slot was offside and within offside_active_area_size.
void FailedKickTaken(const Params& params, World& world, int slot);
// slot touched the ball (collision or catch): as a kick without push.
void BallTouched(const Params& params, World& world, int slot);
}  // namespace offside_ref

namespace free_kick_ref {  // referee_free_kick.cc
// The fault wait, goal-kick placement, a moved ball starting play, the drop-ball timer.
void Analyse(const Params& params, World& world, Events& events);
// The set play's clearing and timers for the new mode.
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// The set play's kick; false if it was a fault or re-award that ends the event (the
// sub-referees after it are then not told; imbbop's order, see referee.cc).
bool KickTaken(const Params& params, World& world, int slot, double accel);
// A collision or catch by slot; false as for KickTaken.
bool BallTouched(const Params& params, World& world, int slot);
}  // namespace free_kick_ref

namespace touch_ref {  // referee_touch.cc
// The after-goal wait and kick-off, goals, the ball over the goal or touch line.
void Analyse(const Params& params, World& world, Events& events);
// A set play forgets the last toucher.
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// slot kicked the ball with accel (m/cycle^2): the last toucher.
void KickTaken(const Params& params, World& world, int slot, double accel);
// slot touched the ball (collision or catch): the last toucher unless a kick beat it.
void BallTouched(const Params& params, World& world, int slot);
}  // namespace touch_ref

namespace catch_ref {  // referee_catch.cc
// The catch-fault / back-pass wait and the held ball's area check.
void Analyse(const Params& params, World& world, Events& events);
// Any stop ends the back-pass memory.
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// slot kicked the ball: the back-pass memory.
void KickTaken(const Params& params, World& world, int slot, double accel);
// slot touched the ball: its team touched it this cycle.
void BallTouched(const Params& params, World& world, int slot);
// Goalie slot caught the ball: a catch fault, a back pass or its free kick.
void BallCaught(const Params& params, World& world, int slot);
}  // namespace catch_ref

namespace foul_ref {  // referee_foul.cc
// The foul's stoppage: the fouling side cleared from the ball in its last 5 cycles, then the
// (indirect, in the fouling side's penalty area) free kick.
void Analyse(const Params& params, World& world, Events& events);
// A foul stoppage starts its wait.
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// slot's tackle took the ball (foul: intentional): the opponents it fouled, the foul called,
// cards (Referee::checkFoul, FoulRef::tackleTaken). forced decides the draws (may be nullptr).
void TackleTaken(const Params& params, World& world, int slot, bool foul,
                 const ForcedDraws* forced);
}  // namespace foul_ref

namespace illegal_defense_ref {  // referee_illegal_defense.cc
// The count of defenders in their area in play_on, the call, the stoppage and its free kick.
void Analyse(const Params& params, World& world, Events& events);
// The illegal_defense_l/r stoppage starts its wait.
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// slot kicked or tackled the ball: the last kicker's team (kNeutral after both in a cycle).
void KickTaken(const Params& params, World& world, int slot, double accel);
}  // namespace illegal_defense_ref

namespace penalty_ref {  // referee_penalty.cc
// Starts the shoot-out after a final draw; the penalty modes' timers, placements and fouls.
void Analyse(const Params& params, World& world, Events& events);
// A penalty mode starts its timer (pen_*_wait).
void PlayModeChange(const Params& params, World& world, PlayMode mode);
// slot kicked the ball: the penalty's start, or a foul (a kick in setup, a second taker, ...).
void KickTaken(const Params& params, World& world, int slot, double accel);
// slot's tackle took the ball: a foul the referee sees is a penalty foul, else a kick.
void TackleTaken(const Params& params, World& world, int slot, double accel, bool foul,
                 const ForcedDraws* forced);
// Goalie slot caught (or punched) the ball: a save, or a foul; the ball stops.
void BallCaught(const Params& params, World& world, int slot);
}  // namespace penalty_ref

// Referee::crossGoalLine: the ball went from prev to cur (m) over side's goal line between the
// posts (TouchRef's goals, PenaltyRef's).
bool CrossGoalLine(const Params& params, Side side, Vec2 prev, Vec2 cur);

// What Referee::checkFoul saw in a tackle.
struct FoulCheck {
  bool charge = false;  // a foul
  bool yellow = false;  // a yellow card
  bool red = false;     // a red card
};
// Referee::checkFoul for slot's tackle (foul: intentional), with its side effects (the fouled
// opponents frozen for foul_cycles) and draws (forced may be nullptr); referee_foul.cc.
FoulCheck CheckFoul(const Params& params, World& world, int slot, bool foul,
                    const ForcedDraws* forced);

}  // namespace imbbop::detail
