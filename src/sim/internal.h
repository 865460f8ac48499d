// Internal pieces shared by step.cc and referee.cc (not installed).
#pragma once

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop::detail {

// rcssserver's EPS.
inline constexpr double kEps = 1.0e-10;

// Resolves ball-player and player-player overlaps (Stadium::collisions), calling the referee's
// ball-touched hook for every ball contact.
void Collisions(const Params& params, World& world);

// Sets the play mode and what follows from it (kick-off side, referee timers).
void ChangePlayMode(const Params& params, World& world, PlayMode mode);

// Places the ball at pos at rest, sets the set-play side and, unless kNull, the mode.
void PlaceBall(const Params& params, World& world, PlayMode mode, Side side, Vec2 pos);

// Moves every enabled player outside the pitch plus its margin to the nearest edge.
void PlacePlayersInField(World& world);

// --- referee hooks (referee.cc) ---
void RefereeBallTouched(const Params& params, World& world, int slot);
void RefereeKickTaken(const Params& params, World& world, int slot, Events* events);
// slot's kick found no kickable ball (Stadium::failedKickTaken).
void RefereeFailedKickTaken(const Params& params, World& world, int slot);
void RefereeBallCaught(const Params& params, World& world, int slot, Events* events);
// Goalie slot's catch failed and punched the ball (Stadium::ballPunched).
void RefereeBallPunched(const Params& params, World& world, int slot);
// slot's tackle pushed the ball with accel (m/cycle^2); foul: an intentional foul
// (Stadium::tackleTaken). forced decides FoulRef's draws (may be nullptr).
void RefereeTackleTaken(const Params& params, World& world, int slot, double accel, bool foul,
                        const ForcedDraws* forced);
// A draw with probability p, unless forced (>= 0) and 0 < p < 1 (ForcedDraws).
bool Draw(Rng& rng, double p, int forced);
// After the objects moved in a step.
void RefereeAnalyse(const Params& params, World& world, Events& events);

}  // namespace imbbop::detail
