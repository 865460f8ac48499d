// Player slots: how the simulator numbers the 22 players (left 1..11, then right 1..11).
#pragma once

#include "imbbop/sim/play_mode.h"

namespace imbbop {

// Players per team.
inline constexpr int kTeamSize = 11;
// Player slots: left 1..11 are slots 0..10, right 1..11 are slots 11..21.
inline constexpr int kMaxPlayers = 2 * kTeamSize;
// The slot of side's player unum (1..11).
constexpr int SlotOf(Side side, int unum) {
  return (side == Side::kLeft ? 0 : kTeamSize) + unum - 1;
}
// The side of slot (0..21).
constexpr Side SideOfSlot(int slot) {
  return slot < kTeamSize ? Side::kLeft : Side::kRight;
}
// The uniform number (1..11) of slot (0..21).
constexpr int UnumOfSlot(int slot) {
  return slot % kTeamSize + 1;
}

}  // namespace imbbop
