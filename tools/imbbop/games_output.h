// Table 1 (experiment/games.h) as the command-line program runs and publishes it: shared by
// `imbbop games` and `imbbop reproduce` (tools/imbbop/cmd_games.cc).
#pragma once

#include <string>

#include "imbbop/experiment/games.h"
#include "imbbop/experiment/result_set.h"

namespace imbbop::cli {

// Runs config with a progress line on stderr when tty ("<what>: N% (done/all games), s"), then
// prints the paper-budget table, the scaled table (if any) and the claims to stdout.
experiment::GamesResult RunGamesPrinted(experiment::GamesConfig config, const std::string& what,
                                        bool tty);

// The staged paths of a run's Table 1 files in files (published by its Commit).
struct GamesStage {
  std::string json;    // DIR/games.json, written
  std::string csv;     // DIR/games.csv, written
  std::string figure;  // DIR/table1.png, registered (drawn by DrawTable1)
};

// Writes games.json and games.csv into dir's staging and registers table1.png; throws what
// ResultSet throws.
GamesStage StageGames(experiment::ResultSet& files, const std::string& dir,
                      const experiment::GamesConfig& config, const experiment::GamesResult& result,
                      const experiment::GamesMeta& meta);

// Draws the staged table1.png from the staged games.json (scripts/table1.py, embedded); false
// with a one-line reason in *error if it could not (a half-drawn file is removed).
bool DrawTable1(const GamesStage& stage, std::string* error);

}  // namespace imbbop::cli
