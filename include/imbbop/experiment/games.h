// The paper's Table 1: versions of CMUnited-99 differing only in their breakaway strategy (s1..s5)
// each play games against CMUnited-98; goals per game for and against, beside the paper's mean
// ± sd, with the match quality figures, the paper's claims tested on them, and self-play rows
// (cmu98 vs cmu98: the paper's "roughly one goal by each team every 3 games"; cmu99 vs cmu99).
//
// Seeds: game g of row r is played from GameSeed(seed, r, g), so the results depend only on the
// config, never on the thread count or the order games finish in. Rows are the versions in order,
// then the self-play rows (so turning self-play off changes no version's games). Sides: in even
// games the row's version plays on the left, in odd games on the right (the left side kicks off
// the first half). A run of N games per row holds, as its first n games, exactly the games of a
// run of n games per row with the same seed: the paper-budget table is the first `games` games of
// each row, the scaled table all of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "imbbop/agent/team.h"
#include "imbbop/experiment/findings.h"
#include "imbbop/experiment/match.h"
#include "imbbop/experiment/stats.h"
#include "imbbop/sim/params.h"

namespace imbbop::experiment {

// The paper's Table 1 entry of a version (goals per game over its 9 games).
struct PaperGoals {
  double mean = 0.0;  // goals per game
  double sd = 0.0;    // goals per game
};

// The paper's mean ± sd for breakaway strategy label "s1".."s5" of cmu99 against cmu98, or
// nothing for any other row.
std::optional<PaperGoals> PaperTable1(const std::string& breakaway_label);

// Plays one match (PlayMatch's signature without the observer); injectable for tests.
using MatchFunction = std::function<MatchResult(const Params&, const agent::TeamSpec& left,
                                                const agent::TeamSpec& right, const MatchOptions&)>;

// What a Table 1 run plays.
struct GamesConfig {
  Params params = Params::Era1999();      // the server's parameters (half_time 300 s: 6,000 cycles)
  std::string profile = "era1999";        // what made params, for the outputs
  std::vector<agent::TeamSpec> versions;  // the rows against opponent (default: DefaultVersions)
  agent::TeamSpec opponent;               // default cmu98
  int games = 9;                          // games per row at the paper's budget (>= 1)
  int scale = 100;                        // the scaled run plays scale * games per row (>= 1)
  bool self_play = true;                  // add the rows cmu98 vs cmu98 and cmu99 vs cmu99
  std::uint64_t seed = 1;                 // the run's seed
  int threads = 1;                        // worker threads (results do not depend on it)
  GameOptions game;                       // the game runner's options (seed replaced per game)
  // every game is the normal halves only (the paper's "10-minute games"; a draw stays a draw):
  // nr_extra_halfs and penalty_shoot_outs of params are set to 0 (false: params as given)
  bool normal_time_only = true;
  MatchFunction match;  // empty: PlayMatch
  // Called now and then from the calling thread with (games done, games in all).
  std::function<void(std::int64_t, std::int64_t)> progress;
  GamesConfig();
};

// cmu99 with breakaway s1, s2, s3, s4, s5 (the paper's five versions).
std::vector<agent::TeamSpec> DefaultVersions();

// One row of the table: a version against an opponent.
struct GamesRow {
  std::string label;     // e.g. "cmu99(s2) vs cmu98"
  agent::TeamSpec team;  // the row's version
  agent::TeamSpec opponent;
  bool self_play = false;           // a sanity row (not a Table 1 version)
  std::optional<PaperGoals> paper;  // the paper's mean ± sd, for the five versions only
};

// The rows a config plays: the versions against the opponent, then (self_play) cmu98 vs cmu98
// and cmu99 vs cmu99.
std::vector<GamesRow> GamesRows(const GamesConfig& config);

// The seed of game `game` of row `row` in a run seeded `seed`.
std::uint64_t GameSeed(std::uint64_t seed, std::size_t row, std::int64_t game);

// One team's figures in one game.
struct GameTeamFigures {
  int goals = 0;      // goals scored for it (its own goals included, as in the score)
  int own_goals = 0;  // goals it gave the other side
  int shots = 0, shots_on_target = 0;
  int passes = 0, passes_completed = 0;
  int breakaways = 0;                  // our-breakaway episodes
  int breakaway_goals = 0;             // of them, ended in a goal
  int set_plays = 0;                   // set plays awarded to it
  int set_plays_dropped = 0;           // of them, ended by the referee's drop ball (nobody took it)
  int players_touched = 0;             // players (of 11) who touched the ball
  std::int64_t possession_cycles = 0;  // cycles
};

// One game of a row, from the row's version's point of view.
struct GameRecord {
  std::size_t row = 0;
  std::int64_t index = 0;    // the game's index within the row
  std::uint64_t seed = 0;    // GameSeed(config.seed, row, index): replays the game
  bool version_left = true;  // the version played on the left (even index)
  GameTeamFigures version, opponent;
  double ball_in_play = 0.0;  // fraction of the clock's cycles in play_on
  int drop_balls = 0;         // every drop ball
  std::int64_t cycles = 0;    // cycles stepped
  bool time_over = false;     // the game ran to time over
  double seconds = 0.0;       // wall time of the game (varies; not part of the results)
};

// Everything a run played.
struct GamesResult {
  std::vector<GamesRow> rows;
  std::vector<GameRecord> games;  // row-major: rows[r]'s games are [r * per_row, (r+1) * per_row)
  std::int64_t per_row = 0;       // games per row (config.games * config.scale)
  double seconds = 0.0;           // wall time of the run
};

// Plays config.games * config.scale games per row on config.threads threads. Throws
// std::invalid_argument for games or scale < 1, threads < 1, or an empty versions list; what
// the match function throws otherwise.
GamesResult RunGames(const GamesConfig& config);

// A row's numbers over its first n games.
struct RowSummary {
  std::size_t row = 0;
  std::int64_t games = 0;
  SampleSummary goals_for, goals_against;  // goals per game (the version's, the opponent's)
  Interval ci_for, ci_against;             // t-based 95% intervals of the means (n - 1 df)
  std::int64_t total_for = 0, total_against = 0;
  // the paper's mean against ours: two-sided Welch test from the paper's summary (n = 9)
  std::optional<WelchTest> vs_paper;
  // quality figures, per game (means over the games)
  double ball_in_play = 0.0;                     // fraction
  double drop_balls = 0.0;                       // drop balls per game
  double set_plays_dropped = 0.0;                // drop-balled set plays per game, both teams
  int own_goals_for = 0, own_goals_against = 0;  // totals: the version's, the opponent's
  double players_touched_for = 0.0, players_touched_against = 0.0;  // players of 11
  double shots_for = 0.0, shots_against = 0.0;
  double on_target_for = 0.0, on_target_against = 0.0;
  double passes_for = 0.0, passes_against = 0.0;
  double completed_for = 0.0, completed_against = 0.0;  // passes completed per game
  double breakaways_for = 0.0, breakaways_against = 0.0;
  double breakaway_goals_for = 0.0, breakaway_goals_against = 0.0;
  double possession_for = 0.0;  // fraction of the possession cycles that were the version's
  int not_time_over = 0;        // games the cycle cap ended
  double seconds = 0.0;         // the games' summed wall time
};

// The summary of each row over its first n games (1 <= n <= result.per_row).
std::vector<RowSummary> SummarizeRows(const GamesResult& result, std::int64_t n);

// One of the paper's claims about Table 1, tested.
struct GamesClaim {
  std::string id;     // "1-3 > 4-5", "2 vs 1", "cmu98 never scores", "cmu98 self-play"
  std::string claim;  // the paper's words
  std::string test;   // the test and the verdict rule
  Verdict verdict = Verdict::kNotTested;
  std::vector<std::string> evidence;  // markdown lines
  // the primary test's numbers (NaN where it has none)
  double statistic = 0.0;     // t (Welch) or the count (Poisson)
  double p = 1.0;             // the primary p-value (NaN for the Poisson claims)
  double estimate = 0.0;      // goals per game: the difference of means, or the rate
  double lo = 0.0, hi = 0.0;  // goals per game: the 95% interval of the estimate
};

// Significance levels of the claims.
struct GamesClaimOptions {
  double alpha = 0.05;       // significance level
  double borderline = 0.10;  // claim "2 vs 1": alpha <= p < borderline is "borderline"
};

// The claims on each row's first n games, in order:
//  "1-3 > 4-5": cmu99(s1..s3) score more per game than cmu99(s4, s5): one-sided Welch test of
//    the pooled s1-s3 games against the pooled s4-s5 games (primary), Mann-Whitney U and the six
//    pairwise one-sided Welch tests (Holm) as evidence; supported if p < alpha, contradicted if
//    the opposite one-sided p < alpha, else not significant;
//  "2 vs 1": s2 outscores s1, only borderline significant: two-sided Welch; supported if s2's
//    mean is higher with p < borderline (the evidence says significant or borderline),
//    contradicted if s1's is higher with p < alpha, else not significant;
//  "cmu98 never scores": the opponent's goals over the five versions' games; supported if 0,
//    contradicted if the one-sided 95% lower bound of its rate exceeds what the paper's 0 in 45
//    games allows (-ln 0.05 / 45 per game), else not significant; the one-sided 95% upper bound
//    of its rate is given;
//  "cmu98 self-play": about one goal per team every 3 games: the 95% Poisson interval of goals
//    per team per game; supported if inside [1/6, 2/3] (a factor of 2), contradicted if
//    disjoint from it, else not significant.
// A claim whose rows are missing (custom --versions, no self-play) or have n < 2 is not tested.
std::vector<GamesClaim> EvaluateGamesClaims(const GamesResult& result, std::int64_t n,
                                            const GamesClaimOptions& opt = {});

// The table as text for the terminal: one line per row (goals per game mean ± sd [95%], the
// paper's, the opponent's, the quality figures).
std::string GamesTable(const GamesResult& result, const std::vector<RowSummary>& rows);

// Descriptive metadata for the JSON.
struct GamesMeta {
  std::string version;  // imbbop's version
  std::string command;  // the command line
};

// games.json: config (profile, params that matter, versions, games, scale, seed), every game
// (row, index, seed, side, score, figures), the rows and claims at the paper's budget and scaled.
std::string GamesJson(const GamesConfig& config, const GamesResult& result, const GamesMeta& meta);

// games.csv: one line per game (row label, index, seed, side, goals for/against, figures).
std::string GamesCsv(const GamesResult& result);

// The report.md section on Table 1 (a level-2 heading, the tables beside the paper's, the
// claims, the quality figures, what is ours); figure names the figure file ("" if not drawn,
// then figure_error says why).
std::string GamesMarkdown(const GamesConfig& config, const GamesResult& result,
                          const std::string& figure, const std::string& figure_error);

}  // namespace imbbop::experiment
