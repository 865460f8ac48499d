// What RcgWriter (rcg.cc) and ReplayRecorder (rcg_read.cc) both derive from a World for one show
// line, so that a log written and a replay recorded from the same worlds cannot differ.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/slot.h"
#include "imbbop/sim/world.h"

namespace imbbop::io::detail {

// v rounded to 1 / scale, without a negative zero.
inline double Round(double v, double scale) {
  return std::round(v * scale) / scale + 0.0;
}

// The show's state bits of every slot of w (defined in rcg.cc): 0 for a disabled slot, else
// 0x1 stand | 0x8 goalie | 0x2 kicked in the cycle just simulated | 0x10 caught: the catch count
// rose since the previous show (never on the first show, first true). Then stores w's catch
// counts in last_catches for the next show.
std::array<std::uint32_t, kMaxPlayers> ShowStates(const World& w, bool first,
                                                  std::array<int, kMaxPlayers>& last_catches);

// rcssserver's parking spot of a disabled slot beyond the top touchline, in m.
Vec2 ParkingSpot(int slot);

}  // namespace imbbop::io::detail
