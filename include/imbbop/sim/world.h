// The simulated world: a plain copyable value holding everything rcssserver's Stadium holds
// that changes from cycle to cycle, including the random generator.
#pragma once

#include <array>
#include <cstdint>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/commands.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/rng.h"
#include "imbbop/sim/slot.h"

namespace imbbop {

struct Params;

// The ball.
struct Ball {
  Vec2 pos;    // m
  Vec2 vel;    // m/cycle
  Vec2 accel;  // m/cycle^2, pushed by kicks this cycle, cleared by the step
};

// Per-player command counters, as fullstate's (count ...) reports them.
struct CommandCounts {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0;
  int change_view = 0;  // view changes accepted
  int tackle = 0;  // tackles taken (rcssserver's M_tackle_count; not in fullstate's counts)
};

// One player slot.
struct Player {
  bool enabled = false;  // in the game
  Side side = Side::kNeutral;
  int unum = 0;  // 1..11
  bool goalie = false;
  Vec2 pos;                // m
  Vec2 vel;                // m/cycle
  Vec2 accel;              // m/cycle^2, from this cycle's dash
  double body = 0.0;  // deg, global body direction (committed): Rad2Deg(body_rad), kept by the step
  double body_rad = 0.0;       // rad, the body direction as rcssserver stores it (the state)
  double body_rad_next = 0.0;  // rad, body direction a turn this cycle has set (= body_rad)
  double neck = 0.0;       // deg, neck relative to the body (committed)
  double neck_next = 0.0;  // deg, neck after this cycle's turn_neck
  double stamina = 0.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 0.0;  // stamina still recoverable this half
  int catch_ban = 0;      // cycles until the goalie may try to catch again
  int goalie_moves = 0;   // moves made since the last catch
  // tackles and fouls (rcssserver's Player: M_tackle_cycles, M_foul_cycles, M_dash_cycles, cards)
  int tackle_cycles = 0;     // cycles left of a tackle's ban on body commands (fullstate 't')
  int foul_cycles = 0;       // cycles left of a fouled player's freeze (fullstate 'f')
  int dash_cycles = -1;      // 1 when dashing this cycle, 0 the next; >= 0: "dashed" (fouls)
  bool yellow_card = false;  // one yellow card (a second one is a red card)
  bool red_card = false;     // sent off: the player is disabled for good
  int foul_count = 0;        // fouls called against the player
  // the view (Player::change_view, synch_see; it only matters to vision, which is to come)
  ViewWidth view_width = ViewWidth::kNormal;
  bool view_high = true;   // high view quality (false: low)
  bool synch_see = false;  // sent (synch_see): its views come every cycle
  // this cycle's bookkeeping (reset at every step)
  bool command_done = false;  // a body command was accepted (or a tackle / foul bans them)
  bool turn_neck_done = false;
  bool kick_issued = false;    // sent a kick command this cycle
  bool kicked = false;         // sent a kick in the cycle just simulated (fullstate 'k')
  bool dash_pending = false;   // a dash waits for the step
  double dash_power = 0.0;     // the pending dash's power (clipped)
  double dash_dir = 0.0;       // deg, the pending dash's direction (clipped, stepped)
  bool collided_ball = false;  // collisions of the cycle just simulated
  bool collided_player = false;
  bool collided_post = false;
  CommandCounts counts;
};

// TimeRef's memory: the halves called so far (rcssserver's s_half_time_count).
struct TimeRefState {
  int half_time_count = 0;  // half times and extra-time starts called since the game began
};

// BallStuckRef's memory: the circle the ball has not left.
struct BallStuckRefState {
  Vec2 anchor;     // m, centre of the circle the ball has not left
  int cycles = 0;  // cycles it has stayed within ball_stuck_area of it
};

// OffsideRef's memory: the last kick or touch, the players offside at it, the offside stoppage.
struct OffsideRefState {
  struct Candidate {
    int slot = -1;  // the player beyond the offside line at the kick
    Vec2 pos;       // m, (offside line's x, the player's y) at the kick: the offside spot
  };
  int last_kick_time = -1;                        // cycles, time of the last kick or touch
  int last_kick_stoppage_time = -1;               // cycles, its stoppage time
  double last_kick_accel = 0.0;                   // m/cycle^2, the strongest kick of that cycle
  Side last_kicker_side = Side::kNeutral;         // that kick's team; kNeutral after two in a cycle
  std::array<Candidate, kTeamSize> candidates{};  // the first n_candidates are offside
  int n_candidates = 0;
  Vec2 offside_pos;            // m, the spot of the offside called
  int after_offside_time = 0;  // cycles since the offside was called
};

// FreeKickRef's memory: the set play's taker, the drop-ball timer, the fault wait.
struct FreeKickRefState {
  bool kick_taken = false;  // the set play's kick was taken
  int taker = -1;           // slot of the set play's kicker, -1 if none
  int taker_dashes = 0;     // its dash count when it kicked
  int drop_timer = -1;      // cycles until an untaken set play becomes a drop ball, -1 if off
  int fault_counter = 0;    // cycles spent in a free-kick fault
  int goal_kick_count = 0;  // goal kicks in a row without play_on (proper_goal_kicks)
};

// TouchRef's memory: the last toucher, the goal-line crossing, the after-goal wait.
struct TouchRefState {
  int last_toucher = -1;          // slot of the last player to touch the ball, -1 if none
  int last_touch_time = -1;       // cycles, the time of that touch
  double last_touch_accel = 0.0;  // m/cycle^2, the touch's push (0 for a collision)
  Vec2 prev_ball_pos;             // m, the ball at the previous analysis (goal-line crossing)
  int after_goal_time = 0;        // cycles since the goal
  bool indirect_mode = false;     // an indirect free kick's ball no one else has touched yet
  int last_indirect_kicker = -1;  // slot of the indirect free kick's kicker, -1 if none
};

// CatchRef's memory: the catch-fault / back-pass wait and the back-pass rule's kickers.
struct CatchRefState {
  int catch_counter = 0;          // cycles spent in a catch fault or back pass
  int last_passer = -1;           // slot of the last kicker (back-pass rule), -1 if none
  int before_passer = -1;         // slot of the kicker before it, -1 if none
  int last_pass_time = -1;        // cycles, the time of last_passer's kick
  std::array<bool, 2> touched{};  // left / right touched the ball in this cycle
};

// FoulRef's memory: the foul's stoppage.
struct FoulRefState {
  int after_foul_time = 0;  // cycles spent in a foul_charge / foul_push stoppage
};

// IllegalDefenseRef's memory (rcssserver's M_left/right_illegal_counter, M_last_kicker_side,
// M_last_kick_time, M_after_illegal_defense_time).
struct IllegalDefenseRefState {
  std::array<int, 2> counter{};            // cycles, left / right in illegal defence in a row
  Side last_kicker_side = Side::kNeutral;  // the last kick's team; kNeutral after two in a cycle
  int last_kick_time = -1;                 // cycles, the time of that kick
  int after_time = 0;                      // cycles spent in the illegal_defense_l/r stoppage
};

// PenaltyRef's memory: the shoot-out's draw, timer, takers and score (the shoot-out score is
// the teams' penalty points, separate from World::score, as in the server's Team).
struct PenaltyRefState {
  bool started = false;              // the shoot-out began (the server's static first_time)
  bool time_over = false;            // decided: time_over at the next analysis (M_timeover)
  Side pen_side = Side::kNeutral;    // the goal the shoot-out is played on (drawn)
  Side taker_side = Side::kNeutral;  // the team taking the current penalty (M_cur_pen_taker)
  int timer = -1;                    // cycles left in the current penalty mode
  int nr_taken = 0;                  // penalties taken by both teams (M_pen_nr_taken)
  int last_taker = -1;               // slot of the player who kicked this penalty, -1 if none
  Vec2 prev_ball_pos;                // m, the ball at the previous analysis (goal-line crossing)
  std::array<std::uint16_t, 2> taken_by{};  // left / right: bit unum set once unum took one
  std::array<int, 2> points{};              // left / right penalties scored (Team::penaltyPoint)
  std::array<int, 2> taken{};               // left / right penalties taken (Team::penaltyTaken)
  Side coin_toss_winner = Side::kNeutral;   // pen_random_winner's draw (Team::penaltyWon)
};

// The referee's memory between cycles: one part per rcssserver sub-referee, in the server's
// order (src/sim/referee.cc runs them).
struct RefereeState {
  TimeRefState time;             // TimeRef (src/sim/referee_time.cc)
  BallStuckRefState ball_stuck;  // BallStuckRef (src/sim/referee_ball_stuck.cc)
  OffsideRefState offside;       // OffsideRef (src/sim/referee_offside.cc)
  FreeKickRefState free_kick;    // FreeKickRef (src/sim/referee_free_kick.cc)
  TouchRefState touch;           // TouchRef (src/sim/referee_touch.cc)
  CatchRefState catch_;          // CatchRef (src/sim/referee_catch.cc)
  FoulRefState foul;             // FoulRef (src/sim/referee_foul.cc)
  IllegalDefenseRefState illegal_defense;  // IllegalDefenseRef (referee_illegal_defense.cc)
  PenaltyRefState penalty;                 // PenaltyRef (src/sim/referee_penalty.cc)
};

// The whole state.
struct World {
  int time = 0;           // cycles, the server's clock (stands still in stoppages)
  int stoppage_time = 0;  // cycles since the clock last moved
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  Side kick_off_side = Side::kLeft;  // who takes the next set play
  std::array<int, 2> score{};        // left, right
  Ball ball;
  std::array<Player, kMaxPlayers> players;
  int ball_catcher = -1;  // slot of the goalie holding the ball, -1 if none
  RefereeState referee;
  Rng rng;  // every random draw of the simulation comes from here

  // The player of side's unum.
  Player& player(Side side, int unum) { return players[SlotOf(side, unum)]; }
  const Player& player(Side side, int unum) const { return players[SlotOf(side, unum)]; }
};

// The shoot-out's winner: the team with more penalty points once it is over (time_over), the
// coin toss's under pen_random_winner, else kNeutral (no shoot-out, not over, or drawn).
inline Side PenaltyShootOutWinner(const World& world) {
  const PenaltyRefState& p = world.referee.penalty;
  if (!p.started || world.play_mode != PlayMode::kTimeOver) return Side::kNeutral;
  if (p.points[0] != p.points[1]) return p.points[0] > p.points[1] ? Side::kLeft : Side::kRight;
  return p.coin_toss_winner;
}

// An empty world at time 0, before kick-off, with stamina etc. as params start them and the
// random generator seeded with seed. No players are enabled.
World MakeWorld(const Params& params, std::uint64_t seed);

// Enables side's player unum (1..11) at pos facing body (deg) with fresh stamina.
Player& AddPlayer(const Params& params, World& world, Side side, int unum, bool goalie, Vec2 pos,
                  double body);

// A 64-bit hash of every bit of the world's state (positions, velocities, stamina, modes,
// generator), for determinism tests.
std::uint64_t Hash(const World& world);

}  // namespace imbbop
