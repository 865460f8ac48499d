// A match between two teams of eleven (agent/team.h) on the game runner (experiment/game.h),
// with the statistics a match summary prints: goals with scorer and cycle, shots and shots on
// target, passes and passes completed, breakaways and how they ended, possession, ball in play,
// and the quality figures of issue 12 (drop balls after a set play nobody took, own goals,
// players who touched the ball). The statistics come from the players' decision reports
// (agent::TeamMember), the runner's events and the world cycle by cycle (MatchRecorder), never
// from inside the simulator. Every prediction recorded (a shot's shot_margin, a pass's
// pass_margin) is kept with its outcome (on target / goal, completed).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "imbbop/agent/team.h"
#include "imbbop/experiment/game.h"
#include "imbbop/sim/params.h"

namespace imbbop::experiment {

// How a breakaway ended. A breakaway starts in the play_on cycle a ball holder of the side
// reports TeamDecision::breakaway after a cycle in which none of its players did; it stays open
// between the holder's touches (its dribble runs), and ends at the first of these (events of
// one cycle in this order: goal, set plays and stoppages, then touches).
enum class BreakawayEnd : std::uint8_t {
  kGoal,     // the side scored
  kSaved,    // the opponent goalie stopped it: caught the ball (a goalie_catch free kick), or
             // was the first opponent to touch it (a kick, a punch, a collision)
  kMissed,   // the ball went out of play (kick-in, corner, goal kick), or the other side got a
             // set play after the breakaway's shot
  kLost,     // an opponent other than the goalie touched the ball (a kick, a tackle that took
             // it, a collision)
  kOngoing,  // the game ended first (time over, or the runner's cycle cap)
  kOther,    // anything else: a team-mate not on breakaway touched it (after a pass), a foul,
             // an offside, a drop ball, half time, the other side's goal
};

// The end's name: "goal", "saved", "missed", "lost", "ongoing", "other".
std::string_view BreakawayEndName(BreakawayEnd end);

// One goal.
struct MatchGoal {
  int time = 0;                 // cycles, when it was given (World::time)
  Side side = Side::kLeft;      // the scoring side
  int scorer = 0;               // unum of the last toucher (GameEvent kGoal; 0: unknown)
  bool own_goal = false;        // the last toucher was of the other side
  bool from_breakaway = false;  // the scoring side had a breakaway in progress
};

// One shot: a player's kick the server took (its kick count rose) whose decision says release
// with kShoot, or kBreakaway with breakaway_shot, and that the ball left with (in play_on it is
// beyond the kicker's kickable area after the cycle); not a kick of the penalty shoot-out. In
// flight until a goal, another player's touch or a change of mode. (Passes: the same rules.)
struct MatchShot {
  int time = 0;  // cycles, World::time after the releasing kick's cycle (its first show)
  Side side = Side::kLeft;
  int shooter = 0;                     // unum
  bool breakaway = false;              // the breakaway strategy's shot
  Vec2 ball;                           // m, where the ball left from
  double speed = 0.0;                  // m/cycle, as it left (the decision's)
  double shot_margin = model::kNever;  // cycles, the decision's (kNever for cmu98)
  // ShotOnTarget of the ball as the release cycle left it (the kick's noise included; the
  // decision's aim and speed if the ball was placed in that cycle), or a goal
  bool on_target = false;
  bool goal = false;  // the shooting side scored while it was in flight
};

// One pass: a kick the server took whose decision says release with kPass. In flight until
// another player (not the passer) touches the ball or the mode changes.
struct MatchPass {
  int time = 0;  // cycles, World::time after the releasing kick's cycle (its first show)
  Side side = Side::kLeft;
  int passer = 0, receiver = 0;        // unums
  double pass_margin = model::kNever;  // cycles, the decision's (kNever for cmu98)
  // the next player but the passer to touch the ball was a team-mate, in play_on (a change of
  // mode first, or the game's end, is not completed)
  bool completed = false;
};

// One breakaway (our-breakaway reported by a ball holder of the side after a cycle none did).
struct MatchBreakaway {
  int start = 0;  // cycles, World::time of the first cycle reported
  int end = 0;    // cycles, World::time when it ended
  Side side = Side::kLeft;
  int holder = 0;     // unum of the ball holder who reported it first
  bool shot = false;  // a shot was released in it
  BreakawayEnd ending = BreakawayEnd::kOngoing;
  int lost_to = 0;         // kLost, or kSaved by a touch: unum of the opponent who touched the
                           // ball (the referee's toucher first), else 0
  bool to_goalie = false;  // that opponent is its goalie (kSaved by a kick, punch or collision)
};

// Per team.
struct TeamStats {
  int goals = 0;
  int own_goals = 0;  // goals this team gave the other side
  int shots = 0, shots_on_target = 0;
  int passes = 0, passes_completed = 0;
  int breakaways = 0;
  std::array<int, 6> breakaway_ends{};  // by BreakawayEnd
  // play_on cycles (of in_play_cycles) its player touched the ball last (the referee's last
  // toucher: none after a drop ball until someone touches it)
  std::int64_t possession_cycles = 0;
  std::array<int, 11> touches{};  // per unum - 1: cycles its player kicked, caught (or
                                  // punched), or tackled and took the ball
  // set plays awarded to it: kick-offs, kick-ins, corners, goal kicks, free kicks (after a
  // goalie's catch too), indirect free kicks (GameEvent's kinds)
  int set_plays = 0;
  int set_plays_dropped = 0;  // of them, ended by the referee's drop ball (nobody took it)
  // Players (of 11) who touched the ball at least once.
  int players_touched() const;
};

// A match's summary.
struct MatchResult {
  std::string left, right;  // the teams' specs (TeamSpec::ToString; empty from MatchRecorder)
  std::uint64_t seed = 0;
  std::array<int, 2> score{};  // left, right
  std::array<TeamStats, 2> teams;
  std::vector<MatchGoal> goals;
  std::vector<MatchShot> shots;
  std::vector<MatchPass> passes;
  std::vector<MatchBreakaway> breakaways;
  std::int64_t cycles = 0;          // every cycle stepped
  std::int64_t play_cycles = 0;     // cycles the game clock ran (not before_kick_off)
  std::int64_t in_play_cycles = 0;  // of them, in play_on
  int drop_balls = 0;               // every drop ball
  bool time_over = false;           // the game ran to time over
  // with MatchOptions::annotate: the game log's ANNOTATIONS object (docs/viewer-format.md), a
  // CYCLE per decision of a player with the ball (the team decision's values); else null. Not
  // part of MatchResultJson.
  nlohmann::json annotations;
  // in_play_cycles / play_cycles (0 with none).
  double ball_in_play() const;
};

// How a match is played.
struct MatchOptions {
  std::uint64_t seed = 1;  // the game's world seed (the agents are deterministic)
  GameOptions game;        // the runner's options (its seed is replaced by seed)
  // keep the goals, shots, passes and breakaways lists (false: counts only)
  bool keep_records = true;
  bool annotate = false;  // collect MatchResult::annotations (for a game log's viewer)
};

// Whether a ball at pos (m) moving at vel (m/cycle), its speed kept params.ball_decay per
// cycle, goes wholly over the goal line side attacks (x = +52.5 m for the left side, -52.5 m
// for the right) before it stops, with its centre between the posts less its radius (|y| <=
// goal_width / 2 - ball_size m) where it crosses the line. The path is straight: nobody touches
// it. A ball already over the line, or moving away from it, is not on target.
bool ShotOnTarget(const Params& params, Vec2 pos, Vec2 vel, Side attacking);

// The statistics engine: an observer of a GameRunner that reads the world after each cycle, the
// runner's events and each player's decision (agent::TeamMember, by dynamic_cast; agents that
// are not team members give no decisions: no shots, passes or breakaways, but every other
// figure). Works with any GameTeam (tests use random agents).
class MatchRecorder : public GameObserver {
 public:
  // For a game between left and right (their agents are read, not owned: they must outlive
  // it), starting from start (the runner's world before its first cycle). next, if not null,
  // sees every cycle after the recorder. keep_records false: counts only, no lists. annotate:
  // collect the annotations (MatchResult::annotations).
  MatchRecorder(const Params& params, const GameTeam& left, const GameTeam& right,
                const World& start, bool keep_records = true, GameObserver* next = nullptr,
                bool annotate = false);
  // Records one cycle (the world after it, the events since the previous one), then passes it
  // on to next.
  void OnCycle(const World& world, std::span<const GameEvent> events) override;
  // The summary so far (left, right and seed empty: PlayMatch fills them). Ends what is still
  // open: a breakaway in progress counts as kOngoing.
  MatchResult Result() const;

 private:
  struct Breakaway {
    bool open = false;
    int holder = -1;    // slot of the ball holder that reported it last
    bool shot = false;  // a shot was released in it
    MatchBreakaway record;
  };
  // Ends side_index's open breakaway (if any) as end at time (cycles).
  void EndBreakaway(int side_index, BreakawayEnd end, int time);
  // Adds slot's decision d, if with the ball, as an annotation CYCLE: time, decided_on, holder,
  // decision ("shoot" for a shot, else TeamActionName), shot_margin, pass_margin, steal_margin
  // (null for kNever), goal_distance (m), breakaway, set_play, release, and for a kick aim
  // and speed, for a pass receiver, and better_shot when set.
  void Annotate(const World& w, int slot, const agent::TeamDecision& d);
  Params params_;
  double kickable2_ = 0.0;  // m^2, the kickable area squared
  std::array<const agent::TeamMember*, kMaxPlayers> members_{};
  bool keep_records_ = true;
  GameObserver* next_ = nullptr;
  bool annotate_ = false;
  nlohmann::json annotation_cycles_ = nlohmann::json::array();
  MatchResult r_;
  // the previous cycle's world, what is compared
  PlayMode prev_mode_ = PlayMode::kBeforeKickOff;
  int prev_time_ = 0;
  int last_time_ = 0;
  Vec2 prev_ball_;
  int prev_toucher_ = -1, prev_touch_time_ = -1;
  std::array<int, kMaxPlayers> prev_kicks_{}, prev_tackles_{}, prev_catches_{};
  std::array<bool, 2> prev_breakaway_{};  // some player of the side reported breakaway
  std::array<Breakaway, 2> breakaway_{};
  // the shot in flight (until a goal, a touch by another player or a change of mode)
  bool shot_open_ = false;
  int shot_slot_ = -1;
  int shot_index_ = -1;  // in r_.shots, -1 if not kept
  MatchShot shot_;
  // the pass in flight (until the next touch by another player or a change of mode)
  bool pass_open_ = false;
  int pass_slot_ = -1;
  int pass_index_ = -1;  // in r_.passes, -1 if not kept
  MatchPass pass_;
};

// The whole result as JSON: every field of MatchResult but annotations, the lists with names
// ("left"/"right", breakaway ends by name), kNever margins as null.
nlohmann::json MatchResultJson(const MatchResult& result);

// A team's GameTeam name (the game log's): its Label() with '(' ',' '=' as '_' and ')' dropped
// (a log's team name has no parentheses), e.g. "cmu99_s2".
std::string MatchTeamName(const agent::TeamSpec& spec);

// Plays left against right (MakeTeam for each; unum 1 the goalie; each player starts at its
// CMUnitedLike() kick-off position, the left side kicking off) to the game's end and summarises
// it; observer, if given, also sees every cycle (e.g. a GameRcgLog). The same parameters, specs
// and options.seed give the same result. Throws what MakeTeam and GameRunner throw.
MatchResult PlayMatch(const Params& params, const agent::TeamSpec& left,
                      const agent::TeamSpec& right, const MatchOptions& options = {},
                      GameObserver* observer = nullptr);

}  // namespace imbbop::experiment
