// Commands and the simulation cycle, exactly as rcssserver 19 runs them (rcssserver.md).
//
// A cycle is: trainer commands, then every player's commands (each acts when received: kick,
// catch, move and turn act on the live state at once; a dash waits in the legs), then Step.
#pragma once

#include <array>
#include <cstdint>

#include "imbbop/sim/world.h"

namespace imbbop {

struct Params;

// One body command (a player's first body command in a cycle counts; later ones are ignored).
struct BodyCommand {
  enum class Kind : std::uint8_t { kNone, kDash, kTurn, kKick, kCatch, kMove };
  Kind kind = Kind::kNone;
  double a = 0.0;  // dash/kick power, turn moment (deg), catch direction (deg), move x (m)
  double b = 0.0;  // dash/kick direction (deg), move y (m)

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
};

// What one player sends in a cycle.
struct PlayerCommands {
  BodyCommand body;          // at most one body command
  bool turn_neck = false;    // whether a turn_neck is sent too
  double neck_moment = 0.0;  // deg
};

// Every player's commands for one cycle, by slot.
using Commands = std::array<PlayerCommands, kMaxPlayers>;

// What happened in a Step.
struct Events {
  PlayMode mode_before = PlayMode::kNull;  // mode the step started in
  PlayMode mode_after = PlayMode::kNull;   // mode it ended in
  Side goal = Side::kNeutral;              // side that scored in this step
  bool caught = false;                     // a goalie caught the ball (this cycle's commands)
  bool out_of_play = false;                // the ball left the pitch (kick-in, corner, goal kick)
  bool ball_hit_post = false;              // the ball bounced off a goal post
};

// --- commands: each acts at once on world, as rcssserver does when it receives it ---

// Applies one body command from slot; returns false if it was refused outright (a second body
// command, a disabled player, a move outside the modes that allow it). A command that is taken
// but has no effect (a kick out of reach, a catch by a field player or during a ban) returns
// true: it uses up the cycle's body command, as in rcssserver.
bool ApplyBody(const Params& params, World& world, int slot, const BodyCommand& cmd,
               Events* events = nullptr);
// (turn_neck moment): returns false if a turn_neck was already sent this cycle.
bool ApplyTurnNeck(const Params& params, World& world, int slot, double moment);

// --- the trainer (offline coach) ---

// (move (ball) x y [dir [vx vy]]): ball at pos with velocity vel, no acceleration.
void TrainerMoveBall(World& world, Vec2 pos, Vec2 vel = {});
// (move (player T U) x y [body [vx vy]]): global coordinates; runs the collision resolver at
// once, as the server does. body in deg; nullptr keeps the current value.
void TrainerMovePlayer(const Params& params, World& world, int slot, Vec2 pos,
                       const double* body = nullptr, const Vec2* vel = nullptr);
// (recover): every player's stamina, recovery, effort and stamina capacity as at the start of
// a half (rcssserver's Player::recoverAll: stamina_max, recovery 1, the type's effort max).
void TrainerRecover(const Params& params, World& world);
// (change_mode MODE).
void TrainerChangeMode(const Params& params, World& world, PlayMode mode);

// --- the cycle ---

// One simulation step: pending dashes, movement with noise and goal posts, collisions, the
// referee, then stamina. Allocates nothing.
Events Step(const Params& params, World& world);

// Applies commands in a random order (as the server reads its clients) and then Steps.
Events Step(const Params& params, World& world, const Commands& commands);

// Whether slot can kick the ball now (|ball - player| <= kickable area).
bool Kickable(const Params& params, const World& world, int slot);

}  // namespace imbbop
