// What a team's players share (internal): the options a TeamSpec resolves to, the formation,
// and the two kinds of player MakeTeam builds (field players: team_player.cc; the goalie:
// team_goalie.cc).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "imbbop/agent/formation.h"
#include "imbbop/agent/team.h"
#include "imbbop/model/intercept.h"

namespace imbbop::agent::detail {

// The race for the ball one team player asks about: the ball and every player estimate used.
struct RaceQuery {
  int time = 0;                                    // cycles, the belief's time
  model::BallState ball;                           // m, m/cycle
  std::array<model::InterceptPlayer, 11> mates{};  // field teammates, ascending unum
  std::array<int, 11> mate_unums{};                // their unums
  int mate_count = 0;
  std::array<model::InterceptPlayer, 11> opponents{};
  int opponent_count = 0;
  // Whether every input equals other's (exactly: a different belief never matches).
  bool SameAs(const RaceQuery& other) const;
};

// What a team's players compute alike each cycle, cached (one object shared by the team's
// players through MakeTeam): a pure-function cache. Each answer is a function of the query
// alone (and of the memo's own model, built once from the team's Params); the last query is
// kept in full and compared field by field, so a different belief can never get a stale
// answer, only a recomputation. Not thread-safe (a team plays in one thread).
class TeamMemo {
 public:
  // Builds the interception model of params.
  explicit TeamMemo(const Params& params) : intercept_(params) {}
  // The race (InterceptModel::Race) of q's field teammates against its opponents.
  const model::InterceptRace& Race(const RaceQuery& q);
  // The interception model the answers come from.
  const model::InterceptModel& intercept() const { return intercept_; }
  // Queries answered from the cache / computed (for tests and profiling).
  std::int64_t hits() const { return hits_; }
  std::int64_t misses() const { return misses_; }

 private:
  model::InterceptModel intercept_;
  bool valid_ = false;
  RaceQuery key_;
  model::InterceptRace value_;
  std::int64_t hits_ = 0, misses_ = 0;
};

// A TeamSpec's options, resolved (every number from TeamParams, by the same name).
struct TeamConfig {
  TeamKind kind = TeamKind::kCmu99;
  StrategySpec breakaway;  // the striker strategy on our-breakaway
  Formation formation = Formation::CMUnitedLike();
  double better_shot_diff = 5.0;    // cycles: better-shot(k)'s threshold (CMUnited-99: 5)
  double shoot_margin = 1.0;        // cycles: cmu99 shoots when shot-margin < this
  double shot_range = 30.0;         // m: nobody shoots from farther (CP_shot_distance)
  double kick_away = 3.0;           // cycles: cycles-to-steal's T (the paper's 3)
  double dribble_threshold = 1.0;   // cycles: cmu99 dribbles only while T - t < this
  double pass_threshold = 0.0;      // cycles: cmu99 passes only when pass_margin > this
  double shot_distance = 17.0;      // m: cmu98 shoots within this of the goal centre
  double far_shot_distance = 30.0;  // m: cmu98 also shoots within this when at most
  int max_between = 1;              //    max_between opponents are between ball and goal
  double dribble_clear = 5.0;       // m: cmu98 dribbles while no opponent is within this
  double push_up = 15.0;            // m: forwards push up to this far ahead of the ball (ours)
  std::string spec;                 // the team spec's ToString() (the players' Spec() prefix)
  std::shared_ptr<TeamMemo> memo;   // the team's shared cache (nullptr: each player its own)
};

// The resolved options of spec.
TeamConfig ConfigOf(const TeamSpec& spec);

// A field player (unum 2..11) of the team config describes, not yet started; its Spec() is
// config.spec then "#" and its unum (e.g. "cmu99(breakaway=distance(d=17))#7"). Throws
// StrategyError for another unum.
std::unique_ptr<Agent> MakeFieldPlayer(const TeamConfig& config, int unum);
// The team's goalie (unum 1), not yet started.
std::unique_ptr<Agent> MakeTeamGoalie(const TeamConfig& config);

}  // namespace imbbop::agent::detail
