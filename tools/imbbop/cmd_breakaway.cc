// imbbop breakaway: the paper's isolated breakaway test ("Isolated Testing", Figure 2): every
// striker strategy against every goalie strategy for a cycle budget per pairing; a table of
// goals / attempts with Wilson 95% intervals, and optionally the result files (JSON, CSV) and
// rcssserver game logs (.rcg) of the trials.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "checks.h"
#include "commands.h"
#include "created_dirs.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/annotate.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/result_set.h"
#include "imbbop/experiment/results.h"
#include "imbbop/experiment/stats.h"
#include "imbbop/experiment/trials.h"
#include "imbbop/io/limits.h"
#include "imbbop/io/rcg.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/params.h"
#include "sim_options.h"

#ifndef IMBBOP_VERSION
#define IMBBOP_VERSION "unknown"
#endif

namespace imbbop::cli {
namespace {

namespace fs = std::filesystem;

int DefaultThreads() {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, limits::kMaxThreads);
}

// the options as typed
struct BreakawayArgs {
  std::vector<std::string> strikers{"all"};
  std::vector<std::string> goalies{"all"};
  SimOptions sim{{"era1999"}, {}, {}, {}};  // --profile, --conf, --set
  std::int64_t cycles = 10000;
  std::string seed = "1";  // parsed by Validate: CLI11 wraps "-1" into 2^64 - 1
  int threads = DefaultThreads();
  double start_distance = 30.0;
  int trial_limit = 300;
  int reset_cycles = -1;  // -1: the default (experiment::TrialSetup)
  std::string trials;     // per-trial evidence file (.csv or .jsonl)
  bool list = false;
  std::string out;
  std::string rcg;
  std::int64_t rcg_cycles = 10000;
  bool annotate = false;  // --annotate: NAME.annotations.json beside each NAME.rcg
};

// the validated study and where its output goes
struct Plan {
  experiment::StudyConfig config;
  experiment::StudyMeta meta;
  std::string out;  // result directory, or empty
  std::string rcg;  // game log directory, or empty
  std::int64_t rcg_cycles = 0;
  bool annotate = false;  // the striker's reasoning beside each game log
  std::string trials;  // per-trial evidence file, or empty
  std::vector<std::string> warnings;  // about the parameters, shown once the input is known good
};

// --- --list ----------------------------------------------------------------------------------

// the role of a strategy string's strategy ("" if it names none)
std::string_view RoleOf(std::string_view spec) {
  const std::string_view name = spec.substr(0, spec.find('('));
  for (const agent::StrategyInfo& i : agent::Strategies()) {
    if (i.name == name) return agent::RoleName(i.role);
  }
  return {};
}

void PrintList() {
  const auto& all = agent::Strategies();
  std::size_t name_w = 0, role_w = 0, param_w = 0, def_w = 0, range_w = 0;
  for (const agent::StrategyInfo& i : all) {
    name_w = std::max(name_w, i.name.size());
    role_w = std::max(role_w, agent::RoleName(i.role).size());
    for (const agent::ParamSpec& p : i.params) {
      param_w = std::max(param_w, p.name.size());
      def_w = std::max(def_w, fmt::format("{}", p.default_value).size());
      range_w = std::max(range_w, fmt::format("[{}, {}]", p.min, p.max).size());
    }
  }
  fmt::print("Strategies (name, role, description; parameters: name, default, range, meaning):\n");
  for (const agent::StrategyInfo& i : all) {
    fmt::print("  {:<{}}  {:<{}}  {}\n", i.name, name_w, agent::RoleName(i.role), role_w, i.doc);
    if (i.params.empty()) fmt::print("      (no parameters)\n");
    for (const agent::ParamSpec& p : i.params) {
      fmt::print("      {:<{}}  default {:<{}}  range {:<{}}  {}\n", p.name, param_w,
                 fmt::format("{}", p.default_value), def_w, fmt::format("[{}, {}]", p.min, p.max),
                 range_w, p.doc);
    }
  }
  fmt::print("\nAliases (the paper's strategies, numbered as in \"Isolated Testing\"):\n");
  for (const auto& [alias, spec] : agent::Aliases()) {
    fmt::print("  {:<4}  {:<{}}  {}\n", alias, RoleOf(spec), role_w, spec);
  }
  fmt::print("  {:<4}  the paper's set: s1..s5 for --striker, g1..g3 for --goalie (the default)\n",
             "all");
  fmt::print(
      "\nA SPEC is a name, NAME(PARAM=VALUE,...) or an alias, e.g. --striker "
      "'imbbop(margin=0.5,steal=4)' s4 --goalie g1 'runout(at=30)'.\n"
      "A VALUE may be a sweep LO:HI:STEP (HI included when on the grid): the SPEC stands for\n"
      "every combination, e.g. 'imbbop(margin=-3:3:1,steal=2:12:2)' is 7 x 6 = 42 strikers\n"
      "(at most 10000 per SPEC; each strategy may be given only once).\n");
  std::fflush(stdout);
}

// --- validation ------------------------------------------------------------------------------

// the command line that reproduces the study, every setting explicit
std::string CanonicalCommand(const Plan& p, const SimOptions& sim) {
  const experiment::StudyConfig& c = p.config;
  std::string cmd = "imbbop breakaway --striker";
  for (const agent::StrategySpec& s : c.strikers) cmd += " " + ShellQuote(s.Label());
  cmd += " --goalie";
  for (const agent::StrategySpec& s : c.goalies) cmd += " " + ShellQuote(s.Label());
  cmd += " --profile " + ShellQuote(sim.profiles.front()) + SimOptionsWords(sim);
  cmd += fmt::format(" --cycles {} --seed {} --threads {} --start-distance {} --trial-limit {}",
                     c.cycles_per_pairing, c.seed, c.threads, c.setup.start_distance,
                     c.setup.trial_cycle_limit);
  if (!p.out.empty()) cmd += " --out " + ShellQuote(p.out);
  if (!p.rcg.empty())
    cmd += fmt::format(" --rcg {} --rcg-cycles {}{}", ShellQuote(p.rcg), p.rcg_cycles,
                       p.annotate ? " --annotate" : "");
  cmd += fmt::format(" --reset-cycles {}", c.setup.reset_cycles);
  if (!p.trials.empty()) cmd += " --trials " + ShellQuote(p.trials);
  return cmd;
}

std::vector<agent::StrategySpec> ParseList(const char* opt, const std::vector<std::string>& items,
                                           agent::Role role) {
  std::vector<agent::StrategySpec> specs;
  try {
    specs = agent::ParseStrategyList(items, role);
  } catch (const agent::StrategyError& e) {
    throw InputError(fmt::format("{}: {}", opt, e.what()));
  }
  // labels name table rows, JSON cells and game log files: each must be unique, and so must
  // the strategies (s1 and imbbop(margin=1,steal=6) are one strategy given twice)
  std::set<std::string> seen;
  std::set<std::string> seen_specs;
  for (const agent::StrategySpec& s : specs) {
    if (!seen.insert(s.Label()).second || !seen_specs.insert(s.ToString()).second) {
      throw InputError(fmt::format("{}: '{}' is given twice", opt, s.Label()));
    }
  }
  return specs;
}

Plan Validate(const BreakawayArgs& a) {
  Plan p;
  if (a.cycles <= 0) throw InputError("--cycles must be > 0");
  // a pairing's attempts are counted in int: at most one per cycle
  if (a.cycles > limits::kMaxCyclesPerPairing) {
    throw InputError(
        fmt::format("--cycles must be <= {} per pairing", limits::kMaxCyclesPerPairing));
  }
  if (const std::string e = CheckThreads(a.threads); !e.empty()) throw InputError(e);
  if (!(a.start_distance > 5.0 && a.start_distance <= 50.0)) {
    throw InputError(
        fmt::format("--start-distance {} must be in (5, 50] (m from the goal)", a.start_distance));
  }
  if (a.trial_limit <= 0) throw InputError("--trial-limit must be > 0");
  if (a.rcg_cycles <= 0) throw InputError("--rcg-cycles must be > 0");
  if (a.annotate && a.rcg.empty()) {
    throw InputError(
        "--annotate needs --rcg DIR (the annotations are written beside the game logs)");
  }
  if (a.reset_cycles < -1 || a.reset_cycles > 100000) {
    throw InputError("--reset-cycles must be in [0, 100000]");
  }
  if (!a.trials.empty()) {
    const std::string ext = fs::path(a.trials).extension().string();
    if (ext != ".csv" && ext != ".jsonl") {
      throw InputError(
          fmt::format("--trials {}: the file name must end in .csv or .jsonl",
                      io::Escaped(a.trials)));
    }
  }

  const std::optional<std::uint64_t> parsed_seed = ParseDecimal<std::uint64_t>(a.seed);
  if (!parsed_seed) {
    throw InputError(fmt::format("--seed {}", NotAnInteger<std::uint64_t>(
                                                  a.seed, 0, std::numeric_limits<std::uint64_t>::max())));
  }
  const std::uint64_t seed = *parsed_seed;

  experiment::StudyConfig& c = p.config;
  c.strikers = ParseList("--striker", a.strikers, agent::Role::kStriker);
  c.goalies = ParseList("--goalie", a.goalies, agent::Role::kGoalie);
  // the whole study's work: at most kMaxTotalCycles (each factor is bounded, so no overflow)
  const std::int64_t pairings = static_cast<std::int64_t>(c.strikers.size() * c.goalies.size());
  if (a.cycles > limits::kMaxTotalCycles / std::max<std::int64_t>(1, pairings)) {
    throw InputError(fmt::format(
        "--cycles {} x {} pairings is more than the limit of {} cycles in all", a.cycles,
        pairings, limits::kMaxTotalCycles));
  }
  SimParams sim = BuildParams(a.sim, a.sim.profiles.front());
  c.params = std::move(sim.params);
  p.warnings = std::move(sim.warnings);
  c.cycles_per_pairing = a.cycles;
  c.seed = seed;
  c.threads = a.threads;
  c.setup.start_distance = a.start_distance;
  c.setup.trial_cycle_limit = a.trial_limit;
  if (a.reset_cycles >= 0) c.setup.reset_cycles = a.reset_cycles;
  c.keep_trials = !a.trials.empty();
  p.trials = a.trials;

  p.meta.version = IMBBOP_VERSION;
  p.meta.profile = sim.description;  // e.g. "era1999 + conf server.conf + set ball_decay=0.9"
  p.out = a.out;
  p.rcg = a.rcg;
  p.rcg_cycles = a.rcg_cycles;
  p.annotate = a.annotate;
  p.meta.command = CanonicalCommand(p, a.sim);
  return p;
}

// --- running ---------------------------------------------------------------------------------

// One updating line on stderr (a terminal): \r, the text, blanks over what was longer.
class ProgressLine {
 public:
  void Show(const std::string& text) {
    const std::size_t pad = width_ > text.size() ? width_ - text.size() : 0;
    fmt::print(stderr, "\r{}{:{}}", text, "", pad);
    std::fflush(stderr);
    width_ = std::max(width_, text.size());
  }
  void Clear() {
    if (width_ == 0) return;
    fmt::print(stderr, "\r{:{}}\r", "", width_);
    std::fflush(stderr);
    width_ = 0;
  }

 private:
  std::size_t width_ = 0;
};

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void PrintTable(const experiment::StudyConfig& c, const experiment::StudyResult& r) {
  fmt::print("{}", experiment::StudyTable(c, r));

  // what the aliases stand for
  std::string legend;
  const auto add = [&](const std::vector<agent::StrategySpec>& specs) {
    for (const agent::StrategySpec& s : specs) {
      if (s.alias.empty()) continue;
      legend += fmt::format("{}{} = {}", legend.empty() ? "" : ", ", s.alias, s.ToString());
    }
  };
  add(c.strikers);
  add(c.goalies);
  if (!legend.empty()) fmt::print("({})\n", legend);
  fmt::print("cells: goals/attempts, goal rate, Wilson 95% interval (%)\n");
  fmt::print("\noutcomes by cause (attempts):\n{}", experiment::CauseTable(c, r));
  fmt::print("\ncalibration per goalie (shot-margin at the decision, cycles: goals/shots):\n{}",
             experiment::CalibrationTable(c, r));
}

class RcgObserver : public experiment::CycleObserver {
 public:
  explicit RcgObserver(io::RcgWriter& writer) : writer_(writer) {}
  void OnCycle(const World& world) override { writer_.Write(world); }

 private:
  io::RcgWriter& writer_;
};

// a label as part of a file name: characters other than alnum, '-', '_', '=', '.' become '_'
std::string FileWord(const std::string& label) {
  std::string out = label;
  for (char& ch : out) {
    const bool ok = std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '-' || ch == '_' ||
                    ch == '=' || ch == '.';
    if (!ok) ch = '_';
  }
  return out;
}

// cycles per game log: the first shard's, at most --rcg-cycles
std::int64_t RcgBudget(const Plan& p) {
  const experiment::StudyConfig& c = p.config;
  return std::min(
      {c.cycles_per_pairing, std::max<std::int64_t>(1, c.setup.shard_cycles), p.rcg_cycles});
}

// the game log file names, one per cell: STRIKER-vs-GOALIE + extension (".rcg", or
// ".annotations.json" for the annotations beside it)
std::vector<std::string> RcgNames(const Plan& p, const char* extension = ".rcg") {
  const experiment::StudyConfig& c = p.config;
  const std::size_t ng = c.goalies.size();
  std::vector<std::string> names(c.strikers.size() * ng);
  for (std::size_t i = 0; i < names.size(); ++i) {
    names[i] = FileWord(c.strikers[i / ng].Label()) + "-vs-" + FileWord(c.goalies[i % ng].Label()) +
               extension;
  }
  return names;
}

// Re-runs each pairing's first shard (the seed RunStudy gives it) for RcgBudget cycles with
// every cycle written to paths[cell] and, with --annotate, the striker's decisions to
// annotation_paths[cell] (staged files of the run's ResultSet).
void WriteGameLogs(const Plan& p, const std::vector<std::string>& paths,
                   const std::vector<std::string>& annotation_paths, bool progress) {
  const experiment::StudyConfig& c = p.config;
  const std::size_t ng = c.goalies.size();
  const std::size_t cells = c.strikers.size() * ng;
  const std::int64_t budget = RcgBudget(p);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;  // the first failure
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= cells) return;
      try {
        io::RcgWriter writer(paths[i], c.params, "Striker", "Goalie");
        RcgObserver observer(writer);
        const agent::StrategySpec& striker = c.strikers[i / ng];
        const agent::StrategySpec& goalie = c.goalies[i % ng];
        if (p.annotate) {
          // the same play (recording decisions changes none): every decision at its show time
          experiment::AnnotationBuilder annotations(c.params, striker, goalie);
          experiment::AnnotatingObserver annotating(annotations, &observer);
          experiment::RunPairing(c.params, striker, goalie, budget,
                                 experiment::ShardSeed(c.seed, i, 0), c.setup, &annotating);
          writer.Close();
          experiment::WriteNewFile(annotation_paths[i], annotations.Dump() + "\n");
        } else {
          experiment::RunPairing(c.params, striker, goalie, budget,
                                 experiment::ShardSeed(c.seed, i, 0), c.setup, &observer);
          writer.Close();
        }
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        next = cells;  // stop the others
      }
      ++done;
    }
  };
  const int threads = std::max(1, std::min(c.threads, static_cast<int>(cells)));
  ProgressLine line;
  std::function<bool()> report;
  if (progress) {
    report = [&] {
      if (done.load() >= cells || failed.load()) return false;
      line.Show(fmt::format("breakaway: game logs {}/{}", done.load(), cells));
      return true;
    };
  }
  experiment::RunWorkers(threads, worker, report);
  line.Clear();
  if (error) {
    // nothing is published: the staged logs go with the ResultSet
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("--rcg: {}", e.what()));
    }
  }
}

void RunBreakaway(const BreakawayArgs& a) {
  if (a.list) {
    PrintList();
    return;
  }
  Plan p = Validate(a);
  CreatedDirs created;
  if (!p.out.empty()) created.EnsureWritable("--out", p.out);
  if (!p.rcg.empty()) created.EnsureWritable("--rcg", p.rcg);
  if (!p.trials.empty()) {
    const fs::path parent = fs::path(p.trials).parent_path();
    created.EnsureWritable("--trials", parent.empty() ? "." : parent.string());
  }
  // every file of the run is staged, then all are published together with a manifest written
  // last (experiment::ResultSet): a directory never mixes two runs' files under its manifest
  experiment::ResultSet files(p.meta.command);
  std::string json_stage, csv_stage, trials_stage;
  std::vector<std::string> rcg_stage, annotation_stage;
  try {
    if (!p.out.empty()) {
      json_stage = files.Add(p.out, "breakaway.json");
      csv_stage = files.Add(p.out, "breakaway.csv");
    }
    if (!p.trials.empty()) {
      const fs::path parent = fs::path(p.trials).parent_path();
      trials_stage = files.Add(parent.empty() ? "." : parent.string(),
                               fs::path(p.trials).filename().string());
    }
    if (!p.rcg.empty()) {
      for (const std::string& name : RcgNames(p)) rcg_stage.push_back(files.Add(p.rcg, name));
      if (p.annotate) {
        for (const std::string& name : RcgNames(p, ".annotations.json")) {
          annotation_stage.push_back(files.Add(p.rcg, name));
        }
      }
    }
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  created.Keep();
  for (const std::string& w : p.warnings) fmt::print(stderr, "imbbop: warning: {}\n", w);

  experiment::StudyConfig& c = p.config;
  const std::size_t pairings = c.strikers.size() * c.goalies.size();
  fmt::print(
      "breakaway: seed {}, {}, {} striker{} x {} goalie{}, {} cycles per pairing, {} "
      "thread{}\n",
      c.seed, "profile " + p.meta.profile, c.strikers.size(), c.strikers.size() == 1 ? "" : "s",
      c.goalies.size(), c.goalies.size() == 1 ? "" : "s", c.cycles_per_pairing, c.threads,
      c.threads == 1 ? "" : "s");
  std::fflush(stdout);

  const bool tty = isatty(STDERR_FILENO) != 0;
  ProgressLine line;
  const auto t0 = std::chrono::steady_clock::now();
  if (tty) {
    c.progress = [&line, t0](std::int64_t done, std::int64_t total) {
      const double pct =
          total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
      line.Show(
          fmt::format("breakaway: {:.0f}% ({}/{} cycles), {:.1f} s", pct, done, total, Since(t0)));
    };
  }
  const experiment::StudyResult r = experiment::RunStudy(c);
  c.progress = nullptr;
  line.Clear();

  // the files first: a reader that stops reading stdout early does not lose them
  std::string json, csv;
  if (!p.out.empty()) {
    json = (fs::path(p.out) / "breakaway.json").string();
    csv = (fs::path(p.out) / "breakaway.csv").string();
    try {
      experiment::WriteNewFile(json_stage, experiment::StudyJson(c, r, p.meta));
      experiment::WriteNewFile(csv_stage, experiment::StudyCsv(r));
    } catch (const std::runtime_error& e) {
      throw InputError(fmt::format("--out: {}", e.what()));
    }
  }
  if (!p.trials.empty()) {
    const bool jsonl = fs::path(p.trials).extension() == ".jsonl";
    try {
      experiment::WriteNewFile(trials_stage, jsonl ? experiment::TrialsJsonl(c, r.trials)
                                                   : experiment::TrialsCsv(c, r.trials));
    } catch (const std::runtime_error& e) {
      throw InputError(fmt::format("--trials: {}", e.what()));
    }
  }
  if (!p.rcg.empty()) WriteGameLogs(p, rcg_stage, annotation_stage, tty);
  try {
    files.Commit();
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }

  PrintTable(c, r);
  std::int64_t simulated = 0;
  for (const experiment::PairingResult& cell : r.cells) simulated += cell.cycles;
  fmt::print("{} pairing{}, {} cycles in {:.2f} s: {:.0f} cycles/s\n", pairings,
             pairings == 1 ? "" : "s", simulated, r.seconds,
             r.seconds > 0.0 ? static_cast<double>(simulated) / r.seconds : 0.0);
  if (!p.out.empty()) fmt::print("wrote {} and {}\n", json, csv);
  if (!p.trials.empty()) fmt::print("wrote {} ({} trials)\n", p.trials, r.trials.size());
  std::fflush(stdout);

  if (!p.rcg.empty()) {
    fmt::print("wrote {} game log{}{} (the first {} cycles of each pairing) to {}\n",
               rcg_stage.size(), rcg_stage.size() == 1 ? "" : "s",
               p.annotate ? " with annotations" : "", RcgBudget(p), p.rcg);
    std::fflush(stdout);
  }
}

}  // namespace

void AddBreakaway(CLI::App& app) {
  auto a = std::make_shared<BreakawayArgs>();
  CLI::App* sub = app.add_subcommand(
      "breakaway",
      "The paper's isolated breakaway test (Stone, Riley & Veloso 2000, \"Isolated Testing\",\n"
      "Figure 2): a striker and the ball start --start-distance m from the goal, the goalie\n"
      "beside the goal; trials follow each other for --cycles simulator cycles per pairing of\n"
      "every --striker with every --goalie. Prints goals/attempts per pairing with the goal\n"
      "rate and its Wilson 95% interval. The results depend only on the options and --seed,\n"
      "never on --threads. See --list for the strategies and their parameters.");
  sub->add_option("--striker", a->strikers,
                  "Striker strategies: names, aliases s1..s5, NAME(PARAM=VALUE,...) or all")
      ->type_name("SPEC")
      ->delimiter('\0')  // "imbbop(margin=1,steal=6)" is one strategy
      ->expected(1, CLI::detail::expected_max_vector_size)
      ->default_str("all");
  sub->add_option("--goalie", a->goalies,
                  "Goalie strategies: names, aliases g1..g3, NAME(PARAM=VALUE,...) or all")
      ->type_name("SPEC")
      ->delimiter('\0')
      ->expected(1, CLI::detail::expected_max_vector_size)
      ->default_str("all");
  AddSimOptions(*sub, a->sim);
  sub->add_option("--cycles", a->cycles, "Simulator cycles per pairing (the paper: 10000)")
      ->type_name("N")
      ->transform(Integer<std::int64_t>())
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "Random seed of the study")
      ->type_name("S")
      ->capture_default_str();
  sub->add_option("--threads", a->threads, "Worker threads (default: the hardware's)")
      ->type_name("T")
      ->transform(Integer<int>());
  sub->add_option("--start-distance", a->start_distance,
                  "m from the goal where each trial starts, in (5, 50]")
      ->type_name("M")
      ->capture_default_str();
  sub->add_option("--trial-limit", a->trial_limit, "Cycles after which a trial is a timeout")
      ->type_name("N")
      ->transform(Integer<int>())
      ->capture_default_str();
  sub->add_option("--reset-cycles", a->reset_cycles,
                  "Cycles of pause between two trials, as a trainer resetting the field takes "
                  "(default: " + std::to_string(experiment::TrialSetup{}.reset_cycles) + ")")
      ->type_name("N")
      ->transform(Integer<int>());
  sub->add_option("--trials", a->trials,
                  "Write one row per trial (pairing, seed, start, outcome, cause, the model's "
                  "shot-margin, cycles-to-steal and shot speed at the decision, the speed "
                  "kicked, ...) to FILE.csv or FILE.jsonl")
      ->type_name("FILE")
      ->check(NonEmpty());
  sub->add_flag("--list", a->list,
                "List the strategies, their parameters and the aliases, and exit");
  sub->add_option("--out", a->out, "Write DIR/breakaway.json and DIR/breakaway.csv (and DIR/MANIFEST.json, last)")
      ->type_name("DIR")
      ->check(NonEmpty());
  CLI::Option* rcg =
      sub->add_option("--rcg", a->rcg,
                      "Write game logs (rcssserver .rcg) DIR/STRIKER-vs-GOALIE.rcg of "
                      "each pairing's first cycles")
          ->type_name("DIR")
          ->check(NonEmpty());
  sub->add_option("--rcg-cycles", a->rcg_cycles, "At most this many cycles per game log")
      ->type_name("N")
      ->transform(Integer<std::int64_t>())
      ->capture_default_str()
      ->needs(rcg);
  sub->add_flag("--annotate", a->annotate,
                "With --rcg: also write DIR/STRIKER-vs-GOALIE.annotations.json beside each log, "
                "the striker's reasoning in every cycle it decided (shot-targets, aim, "
                "blocking-point, T, t, shot-margin, cycles-to-steal, the breakaway cone, the "
                "decision; for imbbop view)");
  sub->callback([a] { RunBreakaway(*a); });
}

}  // namespace imbbop::cli
