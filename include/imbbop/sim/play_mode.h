// rcssserver's play modes and sides.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace imbbop {

// A team's side; its value is the sign rcssserver uses (left +1 attacks toward +x).
enum class Side : std::int8_t { kNeutral = 0, kLeft = 1, kRight = -1 };

// The other side.
constexpr Side Opponent(Side s) {
  return static_cast<Side>(-static_cast<int>(s));
}
// +1 for left, -1 for right, 0 for neutral.
constexpr int Sign(Side s) {
  return static_cast<int>(s);
}

// rcssserver's play modes (the ones a referee of this simulator can set, named as the server
// names them; the server's penalty_kick_l/r, first_half_over, pause, human_judge and the
// foul_multiple_attack / foul_ballout ones are set by no referee of rcssserver 19).
enum class PlayMode : std::uint8_t {
  kNull,
  kBeforeKickOff,
  kTimeOver,
  kPlayOn,
  kKickOffLeft,
  kKickOffRight,
  kKickInLeft,
  kKickInRight,
  kFreeKickLeft,
  kFreeKickRight,
  kCornerKickLeft,
  kCornerKickRight,
  kGoalKickLeft,
  kGoalKickRight,
  kAfterGoalLeft,
  kAfterGoalRight,
  kDropBall,
  kOffsideLeft,
  kOffsideRight,
  kBackPassLeft,
  kBackPassRight,
  kFreeKickFaultLeft,
  kFreeKickFaultRight,
  kCatchFaultLeft,
  kCatchFaultRight,
  kIndirectFreeKickLeft,
  kIndirectFreeKickRight,
  kFoulChargeLeft,  // a foul by the left team (FoulRef), then a free kick for the right
  kFoulChargeRight,
  kFoulPushLeft,  // rcssserver's other foul stoppage (no referee of the server calls it)
  kFoulPushRight,
  kPenaltySetupLeft,  // PenaltyRef: the left team's taker and the goalie get ready
  kPenaltySetupRight,
  kPenaltyReadyLeft,  // PenaltyRef: the left team's taker may kick
  kPenaltyReadyRight,
  kPenaltyTakenLeft,  // PenaltyRef: the left team's penalty is under way
  kPenaltyTakenRight,
  kPenaltyMissLeft,  // PenaltyRef: the left team's penalty missed
  kPenaltyMissRight,
  kPenaltyScoreLeft,  // PenaltyRef: the left team's penalty scored
  kPenaltyScoreRight,
  kIllegalDefenseLeft,  // IllegalDefenseRef: the left team defended illegally (free kick right)
  kIllegalDefenseRight,
  kCount
};

// rcssserver's name of mode ("play_on", "goal_l", "free_kick_r", ...).
std::string_view PlayModeName(PlayMode mode);
// The mode called name; also accepts the fullstate's goalie_catch_ball_l/r (= free_kick_l/r).
std::optional<PlayMode> ParsePlayMode(std::string_view name);
// Whether the ball is dead and time stands still in mode (goal, faults, offside, ...).
bool IsStoppage(PlayMode mode);
// Whether mode is one of the penalty shoot-out's (Referee::isPenaltyShootOut with NEUTRAL).
bool IsPenaltyShootOut(PlayMode mode);
// Whether players cannot kick in mode (before kick-off, stoppages, time over).
bool KicksIgnored(PlayMode mode);
// The side that takes the set play of mode, or kNeutral.
Side SetPlaySide(PlayMode mode);

}  // namespace imbbop
