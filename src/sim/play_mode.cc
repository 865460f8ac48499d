#include "imbbop/sim/play_mode.h"

#include <array>

namespace imbbop {
namespace {

constexpr std::array<std::string_view, static_cast<int>(PlayMode::kCount)> kNames = {
    "",
    "before_kick_off",
    "time_over",
    "play_on",
    "kick_off_l",
    "kick_off_r",
    "kick_in_l",
    "kick_in_r",
    "free_kick_l",
    "free_kick_r",
    "corner_kick_l",
    "corner_kick_r",
    "goal_kick_l",
    "goal_kick_r",
    "goal_l",
    "goal_r",
    "drop_ball",
    "offside_l",
    "offside_r",
    "back_pass_l",
    "back_pass_r",
    "free_kick_fault_l",
    "free_kick_fault_r",
    "catch_fault_l",
    "catch_fault_r",
    "indirect_free_kick_l",
    "indirect_free_kick_r",
    "foul_charge_l",
    "foul_charge_r",
    "foul_push_l",
    "foul_push_r",
    "penalty_setup_l",
    "penalty_setup_r",
    "penalty_ready_l",
    "penalty_ready_r",
    "penalty_taken_l",
    "penalty_taken_r",
    "penalty_miss_l",
    "penalty_miss_r",
    "penalty_score_l",
    "penalty_score_r",
    "illegal_defense_l",
    "illegal_defense_r",
};
static_assert(!kNames.back().empty(), "a play mode without its name");

}  // namespace

std::string_view PlayModeName(PlayMode mode) {
  const auto i = static_cast<std::size_t>(mode);
  return i < kNames.size() ? kNames[i] : std::string_view{};
}

std::optional<PlayMode> ParsePlayMode(std::string_view name) {
  if (name == "goalie_catch_ball_l") return PlayMode::kFreeKickLeft;
  if (name == "goalie_catch_ball_r") return PlayMode::kFreeKickRight;
  for (std::size_t i = 1; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<PlayMode>(i);
  }
  return std::nullopt;
}

bool IsStoppage(PlayMode mode) {
  switch (mode) {
    case PlayMode::kAfterGoalLeft:
    case PlayMode::kAfterGoalRight:
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight:
    case PlayMode::kBackPassLeft:
    case PlayMode::kBackPassRight:
    case PlayMode::kFreeKickFaultLeft:
    case PlayMode::kFreeKickFaultRight:
    case PlayMode::kCatchFaultLeft:
    case PlayMode::kCatchFaultRight:
    case PlayMode::kFoulChargeLeft:
    case PlayMode::kFoulChargeRight:
    case PlayMode::kFoulPushLeft:
    case PlayMode::kFoulPushRight:
    case PlayMode::kIllegalDefenseLeft:  // Stadium::step's stoppage list (stadium.cpp:826)
    case PlayMode::kIllegalDefenseRight:
      return true;
    default:
      return false;
  }
}

// Referee::isPenaltyShootOut (referee.cpp:359): the five penalty modes of either side
bool IsPenaltyShootOut(PlayMode mode) {
  return mode >= PlayMode::kPenaltySetupLeft && mode <= PlayMode::kPenaltyScoreRight;
}

bool KicksIgnored(PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kTimeOver || IsStoppage(mode);
}

Side SetPlaySide(PlayMode mode) {
  switch (mode) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickInLeft:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kIndirectFreeKickLeft:
      return Side::kLeft;
    case PlayMode::kKickOffRight:
    case PlayMode::kKickInRight:
    case PlayMode::kFreeKickRight:
    case PlayMode::kCornerKickRight:
    case PlayMode::kGoalKickRight:
    case PlayMode::kIndirectFreeKickRight:
      return Side::kRight;
    default:
      return Side::kNeutral;
  }
}

}  // namespace imbbop
