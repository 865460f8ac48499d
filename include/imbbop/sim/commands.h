// What a player sends the server in a cycle: at most one body command and a turn_neck, as
// rcssserver's protocol has them (the World-free half of step.h, for agents).
#pragma once

#include <array>
#include <cstdint>

#include "imbbop/sim/slot.h"

namespace imbbop {

// One body command (a player's first body command in a cycle counts; later ones are ignored).
struct BodyCommand {
  enum class Kind : std::uint8_t { kNone, kDash, kTurn, kKick, kCatch, kMove, kTackle };
  Kind kind = Kind::kNone;
  double a = 0.0;  // dash/kick power, turn moment (deg), catch direction (deg), move x (m),
                   // tackle direction (deg)
  double b = 0.0;  // dash/kick direction (deg), move y (m), tackle: 1 for an intentional foul

  // (dash power dir): power in [min_dash_power, max_dash_power], dir deg relative to the body.
  static BodyCommand Dash(double power, double dir = 0.0) { return {Kind::kDash, power, dir}; }
  // (turn moment): moment deg.
  static BodyCommand Turn(double moment) { return {Kind::kTurn, moment, 0.0}; }
  // (kick power dir): dir deg relative to the body.
  static BodyCommand Kick(double power, double dir) { return {Kind::kKick, power, dir}; }
  // (catch dir): dir deg relative to the body.
  static BodyCommand Catch(double dir) { return {Kind::kCatch, dir, 0.0}; }
  // (move x y): in the player's own side's frame, as a client sends it (m).
  static BodyCommand Move(double x, double y) { return {Kind::kMove, x, y}; }
  // (tackle POWER [FOUL]): POWER is the push's direction in deg relative to the body (protocol
  // >= 12, clipped to [minmoment, maxmoment]); foul: (tackle POWER true|on), an intentional foul.
  static BodyCommand Tackle(double power, bool foul = false) {
    return {Kind::kTackle, power, foul ? 1.0 : 0.0};
  }
};

// A view width (change_view).
enum class ViewWidth : std::uint8_t { kNarrow, kNormal, kWide };

// What one player sends in a cycle.
struct PlayerCommands {
  BodyCommand body;                           // at most one body command
  bool turn_neck = false;                     // whether a turn_neck is sent too
  double neck_moment = 0.0;                   // deg
  bool change_view = false;                   // whether a change_view is sent too
  ViewWidth view_width = ViewWidth::kNormal;  // its width
  int view_quality = 0;  // its quality: 1 high, -1 low, 0 not given (the one-word form)
};

// Every player's commands for one cycle, by slot.
using Commands = std::array<PlayerCommands, kMaxPlayers>;

}  // namespace imbbop
