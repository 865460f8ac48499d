// imbbop games: the paper's Table 1, five versions of CMUnited-99 differing only in their
// breakaway strategy, each playing whole games against CMUnited-98, at the paper's budget (9
// games per version) and at --scale times that, with self-play sanity rows, the paper's claims
// tested, and the result files (games.json, games.csv, table1.png, report.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "checks.h"
#include "commands.h"
#include "created_dirs.h"
#include "games_output.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/agent/team.h"
#include "imbbop/experiment/games.h"
#include "imbbop/experiment/result_set.h"
#include "imbbop/io/escape.h"
#include "imbbop/io/limits.h"
#include "python.h"
#include "sim_options.h"
#include "table1_py.h"

#ifndef IMBBOP_VERSION
#define IMBBOP_VERSION "unknown"
#endif

namespace imbbop::cli {
namespace {

namespace fs = std::filesystem;

// The most games one run may play (rows x games x scale).
constexpr std::int64_t kMaxGames = 1000000;

void Progress(const std::string& what, std::int64_t done, std::int64_t total, double secs) {
  std::fprintf(
      stderr, "\r%s %3.0f%% (%lld/%lld games), %.1f s   ", what.c_str(),
      100.0 * static_cast<double>(done) / static_cast<double>(std::max<std::int64_t>(1, total)),
      static_cast<long long>(done), static_cast<long long>(total), secs);
  std::fflush(stderr);
}

std::vector<std::string> VerdictLines(const std::vector<experiment::GamesClaim>& claims) {
  std::vector<std::string> out;
  for (const experiment::GamesClaim& c : claims) {
    out.push_back(fmt::format("{}: {}", c.id, experiment::VerdictName(c.verdict)));
    for (const std::string& e : c.evidence) out.push_back("    " + e);
  }
  return out;
}

}  // namespace

experiment::GamesResult RunGamesPrinted(experiment::GamesConfig cfg, const std::string& what,
                                        bool tty) {
  const auto t0 = std::chrono::steady_clock::now();
  if (tty) {
    cfg.progress = [&](std::int64_t done, std::int64_t total) {
      Progress(what, done, total,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
  }
  experiment::GamesResult r = experiment::RunGames(cfg);
  if (tty) std::fprintf(stderr, "\r%80s\r", "");
  std::vector<std::int64_t> budgets = {std::min<std::int64_t>(cfg.games, r.per_row)};
  if (r.per_row > budgets[0]) budgets.push_back(r.per_row);
  for (const std::int64_t n : budgets) {
    fmt::print("\nTable 1, {} games per row ({}; {} cycles per game, {}):\n{}", n,
               n == cfg.games ? "the paper's budget" : fmt::format("scale {}", cfg.scale),
               cfg.params.half_time_cycles() * static_cast<int>(cfg.params.nr_normal_halfs),
               cfg.profile, experiment::GamesTable(r, experiment::SummarizeRows(r, n)));
    fmt::print("claims ({} games per row):\n", n);
    for (const std::string& line : VerdictLines(experiment::EvaluateGamesClaims(r, n))) {
      fmt::print("  {}\n", line);
    }
  }
  fmt::print("({} games in {:.1f} s on {} threads)\n", r.games.size(), r.seconds, cfg.threads);
  std::fflush(stdout);
  return r;
}

GamesStage StageGames(experiment::ResultSet& files, const std::string& dir,
                      const experiment::GamesConfig& config, const experiment::GamesResult& result,
                      const experiment::GamesMeta& meta) {
  GamesStage s;
  s.json = files.Write(dir, "games.json", experiment::GamesJson(config, result, meta));
  s.csv = files.Write(dir, "games.csv", experiment::GamesCsv(result));
  s.figure = files.Add(dir, "table1.png");
  return s;
}

bool DrawTable1(const GamesStage& stage, std::string* error) {
  const bool ok = RunPython(kTable1Script, {stage.json, stage.figure}, "", error) &&
                  fs::is_regular_file(stage.figure);
  if (!ok) {
    std::error_code rm;
    fs::remove(stage.figure, rm);  // a half-drawn figure is not published
    if (error->empty()) *error = "table1.py wrote no figure";
  }
  return ok;
}

void AddGames(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "games",
      "Reproduce the paper's Table 1: five versions of our CMUnited-99-like team (cmu99),\n"
      "differing only in their breakaway strategy (s1..s5), each play --games whole games\n"
      "(the paper: 9 ten-minute games) against our CMUnited-98-like team (cmu98), and a scaled\n"
      "run of --scale times as many; plus the self-play rows cmu98 vs cmu98 (the paper: roughly\n"
      "one goal per team every 3 games) and cmu99 vs cmu99. Prints goals per game (mean ± sd,\n"
      "t-based 95% interval) beside the paper's mean ± sd, the opponent's goals and quality\n"
      "figures (ball in play, drop-balled set plays, own goals, players who touched the ball,\n"
      "shots, completed passes, breakaways), and tests the paper's claims: s1-s3 beat s4-s5\n"
      "(one-sided Welch, pooled), s2 vs s1 only borderline (two-sided Welch), CMUnited-98\n"
      "never scores (Poisson bound). The paper-budget table is the scaled run's first --games\n"
      "games per row. Game g of row r is seeded from (--seed, r, g): results do not depend on\n"
      "--threads. The version plays left in even games, right in odd ones. Every game is the\n"
      "normal halves only (no extra halves, no shoot-out: a draw stays a draw, as in the\n"
      "paper's 10-minute games). Shorter games: --set half_time=SECONDS. With --out DIR: "
      "DIR/games.json (the source of truth: every\n"
      "game's seed and score, the rows, the claims), DIR/games.csv (one line per game),\n"
      "DIR/table1.png, and with --report DIR/report.md.");
  auto games = std::make_shared<int>(9);
  auto scale = std::make_shared<int>(100);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto threads = std::make_shared<int>(
      std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, limits::kMaxThreads));
  auto sim = std::make_shared<SimOptions>();
  sim->profiles = {"era1999"};
  auto out = std::make_shared<std::string>();
  auto versions = std::make_shared<std::vector<std::string>>(
      std::vector<std::string>{"cmu99(breakaway=s1)", "cmu99(breakaway=s2)", "cmu99(breakaway=s3)",
                               "cmu99(breakaway=s4)", "cmu99(breakaway=s5)"});
  auto opponent = std::make_shared<std::string>("cmu98");
  auto self_play = std::make_shared<bool>(true);
  auto report = std::make_shared<bool>(false);
  cmd->add_option("--games", *games, "games per version at the paper's budget (the paper: 9)")
      ->transform(Integer<int>())
      ->capture_default_str();
  cmd->add_option("--scale", *scale, "the scaled run plays this many times --games per row (>= 1)")
      ->transform(Integer<int>())
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "random seed of the whole run")
      ->transform(Integer<std::uint64_t>())
      ->capture_default_str();
  cmd->add_option("--threads", *threads, "worker threads (results do not depend on it)")
      ->transform(Integer<int>())
      ->capture_default_str();
  AddSimOptions(*cmd, *sim);
  cmd->add_option("--out", *out, "directory for games.json, games.csv and table1.png")
      ->check(NonEmpty());
  cmd->add_option("--versions", *versions,
                  "the team specs of the rows (imbbop match's syntax; the paper's five by "
                  "default)")
      ->capture_default_str();
  cmd->add_option("--opponent", *opponent, "the team every version plays")->capture_default_str();
  cmd->add_flag("!--no-self-play", *self_play, "skip the rows cmu98 vs cmu98 and cmu99 vs cmu99");
  cmd->add_flag("--report", *report, "also write DIR/report.md (needs --out)");
  cmd->callback([=] {
    if (*games < 1) throw InputError("--games must be >= 1");
    if (*scale < 1) throw InputError("--scale must be >= 1");
    if (const std::string e = CheckThreads(*threads); !e.empty()) throw InputError(e);
    if (*report && out->empty()) throw InputError("--report needs --out DIR");
    if (versions->empty()) throw InputError("--versions: give at least one team");
    experiment::GamesConfig cfg;
    cfg.versions.clear();
    for (const std::string& v : *versions) {
      try {
        cfg.versions.push_back(agent::ParseTeam(v));
      } catch (const std::exception& e) {
        throw InputError(fmt::format("--versions: {}", e.what()));
      }
    }
    try {
      cfg.opponent = agent::ParseTeam(*opponent);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("--opponent: {}", e.what()));
    }
    const std::int64_t rows = static_cast<std::int64_t>(cfg.versions.size()) + (*self_play ? 2 : 0);
    if (static_cast<std::int64_t>(*games) * *scale > kMaxGames / rows) {
      throw InputError(
          fmt::format("{} rows x --games {} x --scale {} is more than the limit of {} games in all",
                      rows, *games, *scale, kMaxGames));
    }
    SimParams sp = BuildParams(*sim, sim->profiles.front());
    cfg.params = sp.params;
    cfg.profile = sp.description;
    cfg.games = *games;
    cfg.scale = *scale;
    cfg.seed = *seed;
    cfg.threads = *threads;
    cfg.self_play = *self_play;
    std::vector<std::string> specs;
    for (const agent::TeamSpec& v : cfg.versions) specs.push_back(ShellQuote(v.ToString()));
    const std::string command = fmt::format(
        "imbbop games --games {} --scale {} --seed {} --profile {}{} --versions {} --opponent "
        "{}{}{}",
        *games, *scale, *seed, sim->profiles.front(), SimOptionsWords(*sim), fmt::join(specs, " "),
        ShellQuote(cfg.opponent.ToString()), *self_play ? "" : " --no-self-play",
        out->empty() ? std::string()
                     : fmt::format(" --out {}{}", ShellQuote(*out), *report ? " --report" : ""));
    CreatedDirs created;
    if (!out->empty()) created.EnsureWritable("--out", *out);
    PrintWarnings(sp.warnings);
    fmt::print("imbbop games: seed {}, {} and {} games per row, {}, {} threads\n", *seed, *games,
               static_cast<std::int64_t>(*games) * *scale, cfg.profile, *threads);
    std::fflush(stdout);
    const bool tty = ::isatty(2) != 0;
    experiment::GamesResult r;
    try {
      r = RunGamesPrinted(cfg, "games:", tty);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    if (out->empty()) return;
    experiment::ResultSet files(command);
    GamesStage stage;
    std::string report_stage;
    try {
      stage = StageGames(files, *out, cfg, r, {IMBBOP_VERSION, command});
      if (*report) report_stage = files.Add(*out, "report.md");
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    created.Keep();
    std::string py_error;
    const bool figure = DrawTable1(stage, &py_error);
    try {
      if (*report) {
        const std::string md = fmt::format(
            "# The paper's Table 1, reproduced by imbbop\n\nProduced by `{}` (imbbop {}). Same "
            "command, same numbers: every game is determined by its seed, whatever the thread "
            "count.\n\n{}",
            command, IMBBOP_VERSION,
            experiment::GamesMarkdown(cfg, r, figure ? "table1.png" : "", py_error));
        experiment::WriteNewFile(report_stage, md);
      }
      files.Commit();
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    fmt::print("\nwrote {0}/games.json, {0}/games.csv{1}{2}\n", *out,
               figure ? fmt::format(", {}/table1.png", *out) : "",
               *report ? fmt::format(", {}/report.md", *out) : "");
    if (!figure) throw CheckFailed(fmt::format("the figure could not be drawn: {}", py_error));
  });
}

}  // namespace imbbop::cli
