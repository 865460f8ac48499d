// imbbop reproduce: the paper's breakaway study at its budget and at a far larger one, on the
// paper's server (era1999) and on today's (rcss19), with a figure and a report that tests the
// paper's findings.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "checks.h"
#include "commands.h"
#include "created_dirs.h"
#include "figure2_py.h"
#include "games_output.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/findings.h"
#include "imbbop/experiment/games.h"
#include "imbbop/experiment/report.h"
#include "imbbop/experiment/result_set.h"
#include "imbbop/experiment/results.h"
#include "imbbop/experiment/stats.h"
#include "imbbop/io/limits.h"
#include "python.h"
#include "sim_options.h"

#ifndef IMBBOP_VERSION
#define IMBBOP_VERSION "unknown"
#endif

namespace imbbop::cli {
namespace {

namespace fs = std::filesystem;
using experiment::StudyConfig;
using experiment::StudyResult;

struct Study {
  std::string profile;
  StudyConfig config;
  StudyResult result;
  std::string name;  // file-name stem, e.g. era1999_10000
};

void Progress(const std::string& what, std::int64_t done, std::int64_t total, double secs) {
  std::fprintf(
      stderr, "\rreproduce: %s %3.0f%% (%lld/%lld cycles), %.1f s   ", what.c_str(),
      100.0 * static_cast<double>(done) / static_cast<double>(std::max<std::int64_t>(1, total)),
      static_cast<long long>(done), static_cast<long long>(total), secs);
  std::fflush(stderr);
}

StudyResult Run(StudyConfig cfg, const std::string& what, bool tty) {
  const auto t0 = std::chrono::steady_clock::now();
  if (tty) {
    cfg.progress = [&](std::int64_t done, std::int64_t total) {
      Progress(what, done, total,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
  }
  StudyResult r = experiment::RunStudy(cfg);
  if (tty) std::fprintf(stderr, "\r%80s\r", "");
  return r;
}

}  // namespace

void AddReproduce(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's breakaway study (Figure 2): every striker strategy s1..s5 against\n"
      "every goalie strategy g1..g3, at the paper's budget (--cycles per pairing) and at --scale\n"
      "times that, on the paper's server (era1999) and on rcssserver 19 (rcss19); plus a sweep\n"
      "of distance thresholds (finding 3) and one of imbbop's margin x steal thresholds (first\n"
      "profile). Writes DIR/reproduce.json (the source of truth), one CSV per study and sweep,\n"
      "study, DIR/figure2.png (goal rates with Wilson 95% intervals) and DIR/report.md, which\n"
      "tests each of the paper's findings (supported / contradicted / not significant).\n"
      "With --table1, then the paper's Table 1 on the first profile (as `imbbop games`): five\n"
      "versions of cmu99 (breakaway s1..s5) against cmu98 plus the self-play rows, --games\n"
      "games per row (the paper's 9) and --games-scale times that (default 20: 180 games per\n"
      "row, chosen to keep `make run` under 3 minutes on 2 cores), into DIR/games.json,\n"
      "DIR/games.csv, DIR/table1.png and a Table 1 section of DIR/report.md.\n"
      "This is what `make run` runs (with --table1).");
  auto out_dir = std::make_shared<std::string>("out");
  auto seed = std::make_shared<std::uint64_t>(1);
  auto cycles = std::make_shared<std::int64_t>(10000);
  auto scale = std::make_shared<std::int64_t>(100);
  auto threads = std::make_shared<int>(
      std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, limits::kMaxThreads));
  auto sim = std::make_shared<SimOptions>();
  sim->profiles = {"era1999", "rcss19"};
  const std::vector<std::string>* const profiles = &sim->profiles;
  auto sweep = std::make_shared<bool>(true);
  cmd->add_option("--out", *out_dir, "directory for the results")
      ->check(NonEmpty())
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "random seed of the whole reproduction")
      ->transform(Integer<std::uint64_t>())
      ->capture_default_str();
  cmd->add_option("--cycles", *cycles, "the paper's budget: cycles per pairing")
      ->transform(Integer<std::int64_t>())
      ->capture_default_str();
  cmd->add_option("--scale", *scale, "the large study runs this many times --cycles (>= 1)")
      ->transform(Integer<std::int64_t>())
      ->capture_default_str();
  cmd->add_option("--threads", *threads, "worker threads (results do not depend on it)")
      ->transform(Integer<int>())
      ->capture_default_str();
  AddSimOptions(*cmd, *sim, /*several=*/true);
  cmd->add_flag("!--no-sweep", *sweep, "skip both sweeps (distance thresholds, margin x steal)");
  auto sweep_cycles = std::make_shared<std::int64_t>(100000);
  cmd->add_option("--sweep-cycles", *sweep_cycles,
                  "cycles per pairing of the margin x steal sweep (42 strikers x 3 goalies)")
      ->transform(Integer<std::int64_t>())
      ->capture_default_str();
  auto games = std::make_shared<int>(9);
  auto games_scale = std::make_shared<int>(20);
  auto with_games = std::make_shared<bool>(false);
  cmd->add_option("--games", *games, "Table 1: games per row at the paper's budget (the paper: 9)")
      ->transform(Integer<int>())
      ->capture_default_str();
  cmd->add_option("--games-scale", *games_scale,
                  "Table 1: the scaled run plays this many times --games per row (>= 1)")
      ->transform(Integer<int>())
      ->capture_default_str();
  cmd->add_flag("--table1", *with_games,
                "also play the paper's Table 1 (the games against cmu98; --games, --games-scale)");
  cmd->callback([=] {
    if (*cycles <= 0) throw InputError("--cycles must be > 0");
    if (*games < 1) throw InputError("--games must be >= 1");
    if (*games_scale < 1) throw InputError("--games-scale must be >= 1");
    // 7 rows (5 versions, 2 self-play) of games x games-scale games, within imbbop games' limit
    if (static_cast<std::int64_t>(*games) * *games_scale > 1000000 / 7) {
      throw InputError(
          fmt::format("--games {} x --games-scale {} is more than the limit of {} games per row",
                      *games, *games_scale, 1000000 / 7));
    }
    if (*scale < 1) throw InputError("--scale must be >= 1");
    if (const std::string e = CheckThreads(*threads); !e.empty()) throw InputError(e);
    if (*sweep_cycles <= 0) throw InputError("--sweep-cycles must be > 0");
    // budgets: each study's per pairing within kMaxCyclesPerPairing (checked before the
    // product is formed, so it cannot overflow), the whole run's within kMaxTotalCycles
    constexpr std::int64_t kMaxPairing = limits::kMaxCyclesPerPairing;
    if (*cycles > kMaxPairing) {
      throw InputError(fmt::format("--cycles must be <= {} per pairing", kMaxPairing));
    }
    if (*scale > kMaxPairing / *cycles) {
      throw InputError(fmt::format("--cycles {} x --scale {} must be <= {} cycles per pairing",
                                   *cycles, *scale, kMaxPairing));
    }
    if (*sweep_cycles > kMaxPairing) {
      throw InputError(fmt::format("--sweep-cycles must be <= {} per pairing", kMaxPairing));
    }
    {
      // 15 pairings per study (s1..s5 x g1..g3) at each budget of each profile, then the sweeps:
      // 7 distance strikers x 3 goalies at the large budget, 42 x 3 at --sweep-cycles
      const std::int64_t n = static_cast<std::int64_t>(profiles->size());
      const std::int64_t large = *scale > 1 ? *cycles * *scale : 0;
      const std::int64_t total = n * 15 * (*cycles + large) +
                                 (*sweep ? 21 * std::max(*cycles, large) + 126 * *sweep_cycles : 0);
      if (n > 1000 || total > limits::kMaxTotalCycles) {
        throw InputError(fmt::format(
            "the run would simulate more than the limit of {} cycles in all (lower --cycles, "
            "--scale or --sweep-cycles)",
            limits::kMaxTotalCycles));
      }
    }
    for (std::size_t i = 0; i < profiles->size(); ++i) {
      for (std::size_t k = 0; k < i; ++k) {
        if ((*profiles)[k] == (*profiles)[i]) {
          throw InputError(
              fmt::format("--profile: '{}' is given twice", io::Escaped((*profiles)[i])));
        }
      }
    }
    // --conf and --set apply over each profile
    std::vector<Params> params;
    std::vector<std::string> applied;  // what made each, e.g. "era1999 + set ball_decay=0.9"
    std::vector<std::string> warnings;
    for (const std::string& p : *profiles) {
      SimParams sp = BuildParams(*sim, p);
      params.push_back(std::move(sp.params));
      applied.push_back(std::move(sp.description));
      for (std::string& w : sp.warnings) {
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) {
          warnings.push_back(std::move(w));
        }
      }
    }
    if (params.empty()) throw InputError("--profile: give at least one profile");
    // the output directory must be writable before hours of simulation; the directories made
    // for it are removed again (when empty) if the run fails before writing its results
    CreatedDirs created;
    created.EnsureWritable("--out", *out_dir);
    const bool tty = ::isatty(2) != 0;
    const std::string command = fmt::format(
        "imbbop reproduce --out {} --seed {} --cycles {} "
        "--scale {} --profile {}{}{}{}",
        *out_dir, *seed, *cycles, *scale, fmt::format("{}", fmt::join(*profiles, " ")),
        SimOptionsWords(*sim),
        *sweep ? fmt::format(" --sweep-cycles {}", *sweep_cycles) : std::string(" --no-sweep"),
        *with_games ? fmt::format(" --table1 --games {} --games-scale {}", *games, *games_scale)
                    : std::string());
    PrintWarnings(warnings);
    fmt::print("imbbop reproduce: seed {}, {} cycles per pairing, profiles {}, {} threads\n", *seed,
               *scale > 1 ? fmt::format("{} and {}", *cycles, *cycles * *scale)
                          : fmt::format("{}", *cycles),
               fmt::join(applied, ", "), *threads);
    std::fflush(stdout);

    const auto strikers = agent::ParseStrategyList({"all"}, agent::Role::kStriker);
    const auto goalies = agent::ParseStrategyList({"all"}, agent::Role::kGoalie);
    std::vector<Study> studies;
    std::vector<std::int64_t> budgets = {*cycles};
    if (*scale > 1) budgets.push_back(*cycles * *scale);
    for (std::size_t pi = 0; pi < params.size(); ++pi) {
      for (const std::int64_t b : budgets) {
        Study s;
        s.profile = applied[pi];
        s.name = fmt::format("{}_{}", (*profiles)[pi], b);
        s.config.params = params[pi];
        s.config.strikers = strikers;
        s.config.goalies = goalies;
        s.config.cycles_per_pairing = b;
        s.config.seed = *seed;
        s.config.threads = *threads;
        s.result = Run(s.config, s.name, tty);
        fmt::print("\n{}: {} cycles per pairing ({:.1f} s, {:.2f} M cycles/s)\n{}", s.profile, b,
                   s.result.seconds,
                   static_cast<double>(b) * 15.0 / std::max(1e-9, s.result.seconds) / 1e6,
                   experiment::StudyTable(s.config, s.result));
        std::fflush(stdout);
        studies.push_back(std::move(s));
      }
    }
    // a sweep of distance thresholds at the largest budget of the first profile
    std::optional<Study> sw;
    if (*sweep) {
      Study s;
      s.profile = applied[0];
      s.name = fmt::format("{}_{}_distance_sweep", (*profiles)[0], budgets.back());
      s.config.params = params[0];
      for (const int d : {5, 9, 13, 17, 21, 25, 29}) {
        s.config.strikers.push_back(
            agent::ParseStrategy(fmt::format("distance(d={})", d), agent::Role::kStriker));
      }
      s.config.goalies = goalies;
      s.config.cycles_per_pairing = budgets.back();
      s.config.seed = *seed + 1;
      s.config.threads = *threads;
      s.result = Run(s.config, s.name, tty);
      sw = std::move(s);
    }

    // a margin x steal sweep of imbbop strikers on the first profile
    std::optional<Study> ms;
    if (*sweep) {
      Study s;
      s.profile = applied[0];
      s.name = fmt::format("{}_{}_margin_steal_sweep", (*profiles)[0], *sweep_cycles);
      s.config.params = params[0];
      s.config.strikers =
          agent::ParseStrategyList({"imbbop(margin=-3:3:1,steal=2:12:2)"}, agent::Role::kStriker);
      s.config.goalies = goalies;
      s.config.cycles_per_pairing = *sweep_cycles;
      s.config.seed = *seed + 2;
      s.config.threads = *threads;
      s.result = Run(s.config, s.name, tty);
      ms = std::move(s);
    }

    // Table 1 on the first profile: the paper's games against cmu98 (imbbop games)
    std::optional<experiment::GamesConfig> games_cfg;
    std::optional<experiment::GamesResult> games_result;
    if (*with_games) {
      experiment::GamesConfig g;
      g.params = params[0];
      g.profile = applied[0];
      g.games = *games;
      g.scale = *games_scale;
      g.seed = *seed;
      g.threads = *threads;
      fmt::print("\nTable 1 on {}: {} and {} games per row\n", applied[0], *games,
                 static_cast<std::int64_t>(*games) * *games_scale);
      std::fflush(stdout);
      games_result = RunGamesPrinted(g, "reproduce: Table 1", tty);
      games_cfg = std::move(g);
    }

    // the findings and the report: the first profile's largest study is the primary one
    const fs::path dir(*out_dir);
    experiment::ReportInput in;
    in.command = command;
    in.version = IMBBOP_VERSION;
    for (const Study& s : studies) in.studies.push_back({s.profile, s.config, s.result});
    in.primary = budgets.size() - 1;
    if (sw) in.distance_sweep = experiment::ReportStudy{sw->profile, sw->config, sw->result};
    if (ms) in.margin_steal_sweep = experiment::ReportStudy{ms->profile, ms->config, ms->result};
    experiment::Report rep = experiment::BuildReport(in);

    // reproduce.json and the CSVs, staged: every file of the run is published together by
    // Commit, DIR/MANIFEST.json last (experiment::ResultSet)
    experiment::ResultSet files(command);
    const auto write_json = [&] {
      nlohmann::ordered_json j;
      j["imbbop_version"] = IMBBOP_VERSION;
      j["command"] = command;
      j["seed"] = *seed;
      j["studies"] = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k < studies.size(); ++k) {
        experiment::StudyMeta meta{IMBBOP_VERSION, studies[k].profile, command};
        nlohmann::ordered_json sj = nlohmann::ordered_json::parse(
            experiment::StudyJson(studies[k].config, studies[k].result, meta));
        sj["findings"] = nlohmann::ordered_json::parse(experiment::FindingsJson(rep.findings[k]));
        j["studies"].push_back(sj);
      }
      if (sw) {
        experiment::StudyMeta meta{IMBBOP_VERSION, sw->profile, command};
        j["distance_sweep"] =
            nlohmann::ordered_json::parse(experiment::StudyJson(sw->config, sw->result, meta));
      }
      if (ms) {
        experiment::StudyMeta meta{IMBBOP_VERSION, ms->profile, command};
        j["margin_steal_sweep"] =
            nlohmann::ordered_json::parse(experiment::StudyJson(ms->config, ms->result, meta));
        j["margin_steal_sweep"]["grids"] =
            nlohmann::ordered_json::parse(experiment::GridsJson(ms->config, ms->result, rep.grids));
      }
      return files.Write(dir.string(), "reproduce.json", j.dump(1) + "\n");
    };
    std::string json_stage, figure_stage, report_stage;
    std::optional<GamesStage> games_stage;
    try {
      json_stage = write_json();
      for (const Study& s : studies) {
        files.Write(dir.string(), s.name + ".csv", experiment::StudyCsv(s.result));
      }
      for (const std::optional<Study>* s : {&sw, &ms}) {
        if (!*s) continue;
        files.Write(dir.string(), (*s)->name + ".csv", experiment::StudyCsv((*s)->result));
      }
      if (games_result) {
        games_stage =
            StageGames(files, dir.string(), *games_cfg, *games_result, {IMBBOP_VERSION, command});
      }
      // registered even if not drawn: a previous run's figure is then removed, not kept
      figure_stage = files.Add(dir.string(), "figure2.png");
      report_stage = files.Add(dir.string(), "report.md");
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    created.Keep();
    // the figure (drawn from reproduce.json), then report.md, which says whether it was drawn
    std::string py_error;
    in.figure = RunPython(kFigure2Script, {json_stage, figure_stage}, "", &py_error) &&
                fs::is_regular_file(figure_stage);
    if (!in.figure) {
      std::error_code rm;
      fs::remove(figure_stage, rm);  // a half-drawn figure is not published
    }
    in.figure_error = py_error;
    std::string table1_error;
    bool table1 = true;
    if (games_stage) {
      table1 = DrawTable1(*games_stage, &table1_error);
      in.games_markdown = experiment::GamesMarkdown(*games_cfg, *games_result,
                                                    table1 ? "table1.png" : "", table1_error);
    }
    rep = experiment::BuildReport(in);
    try {
      experiment::WriteNewFile(report_stage, rep.markdown);
      files.Commit();  // every file above, then DIR/MANIFEST.json
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    fmt::print("\nfindings ({} {} cycles per pairing):\n", studies[in.primary].profile,
               studies[in.primary].config.cycles_per_pairing);
    for (const std::string& line : rep.summary) fmt::print("  {}\n", line);
    if (games_result) {
      fmt::print("\nTable 1 claims ({} games per row):\n", games_result->per_row);
      for (const experiment::GamesClaim& c :
           experiment::EvaluateGamesClaims(*games_result, games_result->per_row)) {
        fmt::print("  {} {}\n", c.id, experiment::VerdictName(c.verdict));
      }
    }
    fmt::print("\nwrote {}/reproduce.json, {}/report.md{}{}\n", *out_dir, *out_dir,
               in.figure ? fmt::format(", {}/figure2.png", *out_dir) : "",
               games_result ? fmt::format(", {0}/games.json, {0}/games.csv{1}", *out_dir,
                                          table1 ? fmt::format(", {}/table1.png", *out_dir) : "")
                            : std::string());
    if (!in.figure) throw CheckFailed(fmt::format("the figure could not be drawn: {}", py_error));
    if (!table1) {
      throw CheckFailed(fmt::format("the Table 1 figure could not be drawn: {}", table1_error));
    }
  });
}

}  // namespace imbbop::cli
