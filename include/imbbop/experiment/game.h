// A whole game between two sides of agents, refereed by the simulator as rcssserver 19 referees
// it, from the first kick-off to time over, with the game's events recorded as they happen.
//
// The loop is the game loop every simulation shares (agent/game_loop.h: each seat perceives
// the full state, each agent acts, Step applies the commands in the server's shuffled order
// and simulates the cycle, the referee deciding everything). The runner adds only what the
// server's auto mode adds around the step (Stadium::checkAutoMode, docs/rcssserver-rules.md
// §4.12), which is the referee's or trainer's "start" (TrainerStart, Stadium::kickOff): after
// every cycle that leaves the world in before_kick_off (the start of the game, and each half
// time TimeRef calls), it counts a wait down, kick_off_wait cycles (connect_wait at time 0
// when fewer than 22 players are in the game, as the server does while it waits for players
// to connect), and then starts the half's kick-off: left for the first half, right for the
// second, as Stadium::kickOff decides. As in the server, the cycle that called half time is
// the wait's first: the first kick-off comes after kick_off_wait cycles of before_kick_off
// (stoppage time 100 at the defaults), the second half's after kick_off_wait - 1 more (99).
// The game ends when TimeRef calls time over (with nr_extra_halfs 0: after nr_normal_halfs
// halves; extra halves after a draw are played the same way), or at a cycle cap, so that no
// set of parameters can make it run for ever (the cap ends it, GameResult::time_over false). A
// final draw with penalty_shoot_outs on is played out by PenaltyRef: each penalty's outcome is
// an event; World::referee.penalty and PenaltyShootOutWinner give the shoot-out's result.
//
// Events are derived from the world before and after each cycle (the play mode, the score, the
// players' card flags and foul counts, the referee's memory in World::referee), never from
// inside the simulator; GameEvent says what each kind records and where a detail is not exact.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imbbop/agent/game_loop.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/io/rcg.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/world.h"

namespace imbbop::experiment {

// One player of a side.
struct GamePlayer {
  int unum = 0;                   // 1..11
  bool goalie = false;            // at most one goalie per side
  agent::Agent* agent = nullptr;  // not owned; started (Agent::Start, with the game's
                                  // parameters); plays this slot only
  // m, the start position in the side's own frame (the team attacking +x, as a client's move
  // gives it); default agent::KickOffSpot(unum). Within the pitch and its 5 m margin.
  std::optional<Vec2> start;
};

// One side.
struct GameTeam {
  std::string name;                 // the team name (the game log's; "" writes "null")
  std::vector<GamePlayer> players;  // 1..11 players, distinct numbers
};

// How the game is run.
struct GameOptions {
  std::uint64_t seed = 1;  // the World's generator (agents have their own)
  // cycles in before_kick_off before the runner starts the kick-off; -1: params.kick_off_wait
  // (rcssserver's kick_off_wait, 100 by default). 0 starts it after the first such cycle.
  int kick_off_wait = -1;
  // cycles before the first kick-off when fewer than 22 players are in the game; -1: the
  // connect_wait of params.other if a server.conf gave one, else rcssserver's default 300.
  int connect_wait = -1;
  // cycles (PlayCycles) after which the runner stops whatever the mode; -1: 10 times the game's
  // full length (normal and extra halves, in cycles, plus two waits per half), at least 10,000.
  std::int64_t max_cycles = -1;
};

// What a GameEvent records. The side and players each kind names are in GameEvent.
enum class GameEventKind : std::uint8_t {
  kKickOff,           // kick_off_l/r (the runner's start of a half, or after a goal)
  kGoal,              // goal_l/r
  kOffside,           // offside_l/r
  kFoul,              // foul_charge_l/r (foul_push_l/r has no referee that calls it)
  kYellowCard,        // a player's first yellow card
  kRedCard,           // a player sent off (a second yellow card, or red_card_probability)
  kHalfTime,          // before_kick_off called by TimeRef within the normal halves
  kTimeExtended,      // before_kick_off called by TimeRef for an extra half
  kTimeOver,          // time_over
  kKickIn,            // kick_in_l/r
  kCornerKick,        // corner_kick_l/r
  kGoalKick,          // goal_kick_l/r
  kFreeKick,          // free_kick_l/r not after a catch (after a foul, offside or fault)
  kIndirectFreeKick,  // indirect_free_kick_l/r
  kGoalieCatch,       // free_kick_l/r after a goalie's catch (fullstate: goalie_catch_ball)
  kBackPass,          // back_pass_l/r
  kFreeKickFault,     // free_kick_fault_l/r
  kCatchFault,        // catch_fault_l/r
  kDropBall,          // drop_ball (play goes on at once: the world never rests in it)
  kPenaltyScore,      // penalty_score_l/r: a shoot-out penalty scored
  kPenaltyMiss,       // penalty_miss_l/r: a shoot-out penalty missed (or its foul)
  kIllegalDefence,    // illegal_defense_l/r
};

// The kind's name: "kick_off", "goal", "offside", "foul", "yellow_card", "red_card", "half_time",
// "time_extended", "time_over", "kick_in", "corner_kick", "goal_kick", "free_kick",
// "indirect_free_kick", "goalie_catch", "back_pass", "free_kick_fault", "catch_fault",
// "penalty_score", "penalty_miss", "illegal_defence",
// "drop_ball".
std::string_view GameEventName(GameEventKind kind);

// One event of a game.
//   kind                        side                    player                   other
//   kick-off, kick-in, corner,  the side taking it      its taker (the kicker    -
//   goal kick, free kick,                               who ended it), -1 if it
//   indirect free kick                                  ended otherwise
//   goalie catch                the goalie's            the goalie               -
//   goal                        the scoring side        the last toucher (an     -
//                                                       own goal's is of the
//                                                       other side), -1 if none
//   offside                     the offending side      the offside player       -
//   foul                        the fouling side        the tackler              the opponent an
//                                                                                intentional foul
//                                                                                froze, else -1
//   yellow / red card           the player's side       the player               -
//   back pass                   the offending side      its goalie               the passer
//   free-kick fault             the offending side      the taker who touched    -
//                                                       the ball again
//   catch fault                 the offending side      its goalie               -
//   penalty score / miss        the taking side         its taker (PenaltyRef's  -
//                                                       last taker), -1 if none
//   illegal defence             the offending side      -                        -
//   half time, time extended    the next kick-off's     -                        -
//   time over, drop ball        neutral                 -                        -
// Players are slots (imbbop/sim/slot.h). Where a detail is not exact:
//   - the goal's last toucher when the ball was touched in the goal's own cycle: the runner
//     takes that cycle's kicker (several kicks in one cycle: the first in slot order; TouchRef
//     keeps the strongest push), else its tackler, else the player it bounced off; the
//     simulator does not say which push it kept, nor whether a tackle reached the ball;
//   - the back pass's passer is CatchRef's last passer as of the cycle before the catch;
//   - a mode that begins and ends inside one cycle (a catch whose free kick is kicked in the
//     same cycle) gives no event, as it gives no line in rcssserver's log; drop_ball is the
//     exception: the runner tells its placement from the referee's memory;
//   - a set play awarded again in the same mode on its first cycle (a goal kick an opponent
//     touches at once) is one event.
// Two things the referee does that the table's words do not say: an indirect free kick near
// the goal line may be taken by a defender (its clearing leaves the players on their goal
// line), who is then its taker; and an offside can name the side of the last kick with a push
// while its player is an opponent whose collision with the ball marked it (OffsideRef keeps
// the last kicker's side at a touch, src/sim/referee_offside.cc).
struct GameEvent {
  GameEventKind kind = GameEventKind::kKickOff;
  int time = 0;           // cycles, World::time after the cycle it happened in
  int stoppage_time = 0;  // cycles, World::stoppage_time then
  Side side = Side::kNeutral;
  int player = -1;  // slot, -1 if none (see above)
  int other = -1;   // slot, -1 if none
  // the play mode the event set (goal_l, foul_charge_r, drop_ball, before_kick_off, ...), or
  // kNull for a card
  PlayMode mode = PlayMode::kNull;

  bool operator==(const GameEvent&) const = default;
};

// Sees the game cycle by cycle (e.g. to write its log: GameRcgLog).
class GameObserver {
 public:
  virtual ~GameObserver() = default;
  // After every cycle, with the world as the step left it (before the runner's start of a
  // kick-off, as rcssserver writes its log before its auto mode starts play) and the events
  // recorded since the previous cycle (a kick-off the runner started after it comes first). A
  // set play's taker is not known yet when it is recorded: these copies have player -1, the
  // runner's events() get the taker when it kicks.
  virtual void OnCycle(const World& world, std::span<const GameEvent> events) = 0;
};

// A whole game's outcome.
struct GameResult {
  World world;                    // the final world
  std::vector<GameEvent> events;  // in order
  std::int64_t cycles = 0;        // cycles played (every step: waits and stoppages included)
  bool time_over = false;         // TimeRef ended it (false: the cycle cap did)
  // every mode the world was in after a cycle or a kick-off start, and drop_ball if one was
  // called: the modes the game reached
  std::array<bool, static_cast<std::size_t>(PlayMode::kCount)> modes_seen{};
};

// A game, cycle by cycle. Copying is not allowed (the seats hold the agents).
class GameRunner {
 public:
  // Checks the sides and builds the world before kick-off: MakeWorld(params, options.seed),
  // every player added at its start (AddPlayer, facing the opponent goal), every agent Reset
  // and its seat's world model fresh. Throws std::invalid_argument, naming the side and the
  // player, for: a side with no player or more than 11, a uniform number outside 1..11 or given
  // twice, two goalies in a side, a missing or unstarted agent, one agent in two slots, a start
  // outside the pitch and its margin or not finite, an option out of range
  // (kick_off_wait / connect_wait below -1, max_cycles 0 or below -1), or parameters
  // Params::Validate refuses.
  GameRunner(const Params& params, const GameTeam& left, const GameTeam& right,
             const GameOptions& options = {});
  GameRunner(const GameRunner&) = delete;
  GameRunner& operator=(const GameRunner&) = delete;

  // Plays one cycle (PlayCycle, the events it caused, the wait and start of a kick-off);
  // false, playing nothing, once the game is over. observer, if given, sees the cycle.
  bool Cycle(GameObserver* observer = nullptr);
  // Plays the game to its end (Cycle until it is over).
  void Run(GameObserver* observer = nullptr);
  // Whether the game is over: time over, or the cycle cap reached.
  bool over() const { return over_; }

  const World& world() const { return world_; }
  const std::vector<GameEvent>& events() const { return events_; }
  std::int64_t cycles() const { return cycles_; }
  // The cap on cycles in effect (GameOptions::max_cycles resolved).
  std::int64_t max_cycles() const { return max_cycles_; }
  // The result so far (the final one once over()).
  GameResult Result() const;

 private:
  // what the event derivation compares from the world before a cycle
  struct PlayerMark {
    bool enabled = false, yellow = false, red = false;
    int foul_count = 0, foul_cycles = 0, kicks = 0, tackles = 0, catches = 0;
    double y = 0.0;  // m, the player's y (an offside spot's)
  };
  struct Before {
    PlayMode mode = PlayMode::kNull;
    std::array<int, 2> score{};
    int ball_catcher = -1;
    int last_toucher = -1, last_touch_time = -1;
    int last_passer = -1;
    int half_time_count = 0;
    int stuck_cycles = 0;
    int drop_timer = -1;
    std::array<int, 2> penalty_points{}, penalty_taken{};  // the shoot-out's counts
    int penalty_taker = -1;
    OffsideRefState::Candidate candidates[kTeamSize];
    int n_candidates = 0;
    std::array<PlayerMark, kMaxPlayers> players;
  };
  void Mark(Before& b) const;
  void Derive(const Before& b, const Events& ev);
  void Add(GameEventKind kind, Side side, int player = -1, int other = -1,
           PlayMode mode = PlayMode::kNull);
  void StartKickOffIfDue();
  void See(PlayMode mode) { modes_seen_[static_cast<std::size_t>(mode)] = true; }

  Params params_;
  World world_;
  std::vector<agent::Seat> seats_;
  Commands commands_{};
  std::vector<GameEvent> events_;
  std::size_t observed_ = 0;  // events_ already given to an observer
  int open_set_play_ = -1;    // index in events_ of the set play in progress, -1 if none
  std::int64_t cycles_ = 0;
  std::int64_t max_cycles_ = 0;
  int kick_off_wait_ = 0, connect_wait_ = 0;    // the options, resolved
  int kick_off_count_ = 0, connect_count_ = 0;  // auto mode's counters (M_kick_off_wait, ...)
  bool full_teams_ = false;                     // 22 players in the game at the start
  bool over_ = false;
  bool time_over_ = false;
  std::array<bool, static_cast<std::size_t>(PlayMode::kCount)> modes_seen_{};
};

// Builds a GameRunner and runs it to the end.
GameResult PlayGame(const Params& params, const GameTeam& left, const GameTeam& right,
                    const GameOptions& options = {}, GameObserver* observer = nullptr);

// Writes a game's .rcg log (io::RcgWriter) as rcssserver's logger writes one: a show for every
// cycle but those in before_kick_off (the server logs none of them), the final time_over cycle
// once, with the team names given (rcssmonitor and `imbbop view` open it). Close it after the
// game: the log appears at path only then.
class GameRcgLog : public GameObserver {
 public:
  // Throws as RcgWriter's constructor does (a team name with whitespace or parentheses, a file
  // that cannot be created).
  GameRcgLog(const std::string& path, const Params& params, std::string team_left,
             std::string team_right)
      : writer_(path, params, std::move(team_left), std::move(team_right)) {}
  void OnCycle(const World& world, std::span<const GameEvent> events) override;
  // Closes the log (RcgWriter::Close).
  void Close() { writer_.Close(); }
  // The shows written.
  std::int64_t shows() const { return shows_; }

 private:
  io::RcgWriter writer_;
  std::int64_t shows_ = 0;
  bool wrote_time_over_ = false;
};

}  // namespace imbbop::experiment
