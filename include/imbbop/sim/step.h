// Commands and the simulation cycle, exactly as rcssserver 19 runs them (rcssserver.md).
//
// A cycle is: trainer commands, then every player's commands (each acts when received: kick,
// catch, move and turn act on the live state at once; a dash waits in the legs), then Step.
#pragma once

#include <array>
#include <cstdint>

#include "imbbop/sim/commands.h"
#include "imbbop/sim/world.h"

namespace imbbop {

struct Params;

// What happened in a Step.
struct Events {
  PlayMode mode_before = PlayMode::kNull;  // mode the step started in
  PlayMode mode_after = PlayMode::kNull;   // mode it ended in
  Side goal = Side::kNeutral;              // side that scored in this step
  bool caught = false;                     // a goalie caught the ball (this cycle's commands)
  bool out_of_play = false;                // the ball left the pitch (kick-in, corner, goal kick)
  bool ball_hit_post = false;              // the ball bounced off a goal post
};

// The outcomes of rcssserver's random draws in a tackle that a trace replay takes from the trace
// (the server draws them even with noise off). Each is -1 to draw, or 0 / 1 to force the
// outcome; a forced outcome applies only where the server's probability is strictly between 0
// and 1 (at 0 or 1 the draw cannot go the other way).
struct ForcedDraws {
  int tackle = -1;  // the tackle succeeds (probability 1 - the failure probability)
  int foul = -1;    // the referee sees a foul (foul_detect_probability)
  int red = -1;     // a seen foul earns the red_card_probability draw
};

// --- commands: each acts at once on world, as rcssserver does when it receives it ---

// Applies one body command from slot; returns false if it was refused outright (a second body
// command, a disabled player, a move outside the modes that allow it). A command that is taken
// but has no effect (a kick out of reach, a catch by a field player or during a ban) returns
// true: it uses up the cycle's body command, as in rcssserver.
// A tackle or a foul bans a player's body commands for tackle_cycles / foul_cycles: they are
// refused (false). forced, if given, decides a tackle's random draws (see ForcedDraws).
bool ApplyBody(const Params& params, World& world, int slot, const BodyCommand& cmd,
               Events* events = nullptr, const ForcedDraws* forced = nullptr);
// (change_view WIDTH [QUALITY]) from slot, as rcssserver 19's Player::change_view: quality 1
// (high) or -1 (low) is the two-word form, 0 the one-word form (high quality). A player that
// sent synch_see has a low quality refused (false, not counted); otherwise sets the width and
// quality and counts it. No limit per cycle.
bool ApplyChangeView(World& world, int slot, ViewWidth width, int quality);
// (synch_see) from slot: its views are synchronous from now on, at high quality.
void ApplySynchSee(World& world, int slot);
// The visible angle (deg) of p's view: visible_angle (deg) scaled by its width, as the server
// computes it for asynchronous (x 1/2, 1, 2) or synchronous (x 2/3, 4/3, 2) views.
double VisibleAngle(double visible_angle, const Player& p);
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
// (start), rcssserver's Stadium::kickOff: on a half's first cycle (time a multiple of the
// half's length, or any time if half_time <= 0) the kick-off of that half, left for even
// halves and right for odd ones, after TrainerRecover if the normal time is not over;
// otherwise nothing.
void TrainerStart(const Params& params, World& world);

// --- the cycle ---

// One simulation step: pending dashes, movement with noise and goal posts, collisions, the
// referee, then stamina. Allocates nothing.
Events Step(const Params& params, World& world);

// Applies commands in a random order (as the server reads its clients) and then Steps.
Events Step(const Params& params, World& world, const Commands& commands);

// Whether slot can kick the ball now (|ball - player| <= kickable area).
bool Kickable(const Params& params, const World& world, int slot);

}  // namespace imbbop
