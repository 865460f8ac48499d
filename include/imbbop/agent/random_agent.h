// A player that issues random legal commands, for whole games that must reach every play mode
// the referee can call (tests/experiment/game_test.cc) and for benchmarks. Modelled on the
// client of the recorded fuzz traces (w2_fuzz_*, ../shared/rcss/traces/INDEX.md), with what a
// whole game needs besides. It reads only its Belief and draws from its own generator, seeded
// by its constructor (Reset starts the sequence again), so a game of random agents replays
// from its seeds. Not a registered strategy: a plain Agent for any slot.
//
// Every cycle, in this order ("own frame": the team attacks +x; [fuzz]: as the fuzz client):
//  - turn_neck with probability 0.15, moment uniform in [-180, 180] [fuzz] (drawn every cycle);
//    at each change of play mode it also draws whether to leave the new mode's set play to the
//    others (p 0.2: if it is its side's, it neither kicks it nor goes for the ball, so that a set
//    play nobody takes becomes a drop ball after drop_ball_time).
//  - not in the game (not yet seen, sent off), time_over: no body command.
//  - before_kick_off: with p 0.1 a move, 4 in 5 to its kick-off spot (KickOffSpot) plus up to
//    5 m of noise (the goalie 1 m), 1 in 5 anywhere on the pitch (the referee puts a player in
//    the other half back into its own); else with p 0.3 a random turn; else nothing.
//  - goal_l / goal_r: with p 0.05 a move to the kick-off spot; else as in play (the scorers keep
//    running at the ball: the referee holds them off).
//  - the goalie holding the ball (its free kick after a catch): with p 0.2 a move, half to a
//    random spot of its penalty area, half to one up to 5 m outside it (the held ball leaves the
//    area: a catch fault; goalie_max_moves refuses the third and later, which still count);
//    else, unless it leaves the free kick, with p 0.03 a kick (power 40..100 toward the centre
//    +- 60 deg); else nothing.
//  - the goalie in play_on, no catch ban, the ball within catchable_area_l + 0.1 m: with p 0.6
//    a catch toward the ball +- 5 deg (+- 40 deg in 3 cases of 10 [fuzz]), inside or outside its
//    area (outside: a catch fault).
//  - the taker of its side's set play who drew (p 0.5, at the kick) to touch the ball again:
//    in the next 15 cycles of play_on it dashes once, then goes for the ball and kicks it
//    whenever kickable (the free-kick fault).
//  - the ball kickable: with p 0.85 a kick of one of seven kinds, with shares by where it is
//    (own set play / own half / within 25 m of the opponent goal / elsewhere in the opponent
//    half):
//      random power 0..100 and direction -180..180 [fuzz]              .20 .20 .10 .20
//      a shot at the opponent goal, power 70..100, +- 35 deg           .10 .10 .45 .25
//      a dribble, power 5..30 toward the opponent goal +- 45 deg       .50 .10 .05 .05
//      a pass to the own goalie, power 20..60 (a back pass if it catches
//        it; a clearance instead when the goalie is not within 35 m)   .05 .25 0   .05
//      a clearance, power 80..100, to a random point of the own goal line
//        (3 in 5) or of a touch line in the own half; in the opponent half
//        a cross, power 50..100, to a point of its goal line           .05 .25 .15 0
//      a through ball, power 40..90, to the team-mate furthest forward .05 .05 .15 .35
//      a pass, power 30..80, to a random team-mate                     .05 .05 .10 .10
//    (with no team-mate known, the passes are random kicks). Else as when not kickable.
//  - the ball within offside_active_area_size but not kickable: with p 0.15 (forwards 0.3) a
//    kick that misses (the server takes it; an offside player's miss there is offside).
//  - the ball within tackle_dist ahead and tackle_width to the side: a tackle toward the
//    opponent goal with p 0.9 when an opponent that can kick the ball stands between it and
//    the agent facing it (intentional with p 0.9: a foul, a yellow card when the referee sees
//    it), with p 0.4 when an opponent can kick it otherwise (intentional with p 0.8), and with
//    p 0.02 for a free ball.
//  - who goes for the ball: the team's two nearest field players (the nearest alone in its
//    side's set play), the goalie when the ball is within 30 m of its goal centre, a forward
//    (10, 11) when the ball is ahead of it and it is among the two nearest or within 15 m, or
//    when it stands beyond the second-last opponent in the opponent half with the ball within
//    20 m. With p 0.9 it runs (a turn when more than 30 deg off, else a dash of power 50..100
//    +- 20 deg) to where the ball will be in dist / 0.9 cycles, or, when a nearer opponent can
//    kick the ball, to 0.8 m behind that opponent (a tackle from behind); else with p 0.1 a
//    random dash (power 0..100, direction -180..180), turn (-180..180) or nothing [fuzz].
//  - anyone else: with p 0.6 toward its home spot (power 30..80, +- 10 deg; within 2 m a turn
//    to the ball): the goalie 3.5 m before its goal, the defenders (2..5) on a high line at
//    0.5 * ball x - 12, the midfielders at their kick-off spot + 0.6 * ball x + 14, the forwards
//    1 m beyond the second-last opponent or the ball (offside, when a team-mate kicks), 2 m to
//    the side of the ball; else the random dash, turn or nothing above.
// With 22 of them, rcss19's parameters and two halves (tests/experiment/game_test.cc), a game
// reaches every play mode the referee can call in about four seeds of five: per 6,000 cycles,
// per side, about 5 back passes, catch faults, fouls, goal kicks, indirect free kicks and
// kick-offs, 6 corners and kick-ins, 4 goals, 3.5 offsides, 9 free-kick faults, 21 free kicks
// and 1.3 yellow cards, and 6 drop balls in all; a red card (a second yellow) in one seed of
// seven. (Measured over seeds 1..100; the rarest, offside and catch fault, are what a seed
// misses most often.)
#pragma once

#include <cstdint>
#include <string>

#include "imbbop/agent/strategy.h"
#include "imbbop/sim/rng.h"

namespace imbbop::agent {

// The kick-off spot of uniform number unum (1..11) in the own frame (m; the team attacks +x):
// the goalie at its goal, four defenders, four midfielders, two forwards, all in the own half
// and outside the centre circle. Throws std::out_of_range for a number outside 1..11.
Vec2 KickOffSpot(int unum);

// The random agent described above.
class RandomAgent : public Agent {
 public:
  // An agent whose draws are all determined by seed.
  explicit RandomAgent(std::uint64_t seed);
  // Starts the generator again from the seed: the same beliefs then give the same commands.
  void Reset() override;
  // "random(seed=N)".
  std::string Spec() const override;

 protected:
  PlayerCommands Decide(const Belief& belief) override;

 private:
  std::uint64_t seed_;
  Rng rng_;
  PlayMode last_mode_ = PlayMode::kNull;  // the mode of the previous cycle
  bool leave_set_play_ = false;           // drawn at each change of mode
  int set_play_kick_time_ = -1;           // cycles, when it last kicked an own set play
  bool touch_again_ = false;              // it means to touch that ball again
  bool dashed_again_ = false;             // and has dashed since
};

}  // namespace imbbop::agent
