// imbbop match: one whole game between two teams of eleven (agent/team.h) on the game runner,
// refereed as rcssserver referees it, with the match statistics (experiment/match.h): the score,
// goals with scorer and cycle, shots and shots on target, passes completed, breakaways and how
// they ended, possession, ball in play, and the quality figures per team; optionally the game
// log (.rcg) with the players' decisions beside it, the whole result as JSON, and every shot and
// pass with its predicted margin and outcome.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include <fmt/core.h>

#include "checks.h"
#include "commands.h"
#include "imbbop/agent/team.h"
#include "imbbop/experiment/game.h"
#include "imbbop/experiment/match.h"
#include "imbbop/experiment/result_set.h"
#include "imbbop/io/escape.h"
#include "imbbop/sim/params.h"
#include "sim_options.h"

namespace imbbop::cli {
namespace {

namespace fs = std::filesystem;

// the options as typed
struct MatchArgs {
  std::string left, right;
  SimOptions sim{{"era1999"}, {}, {}, {}};
  std::string seed = "1";  // parsed here: CLI11 would wrap "-1" into 2^64 - 1
  std::optional<int> half_time;
  std::string rcg;
  bool annotate = false;
  std::string json;
  bool shots = false;
};

// side.annotations.json beside NAME.rcg, as imbbop view reads it (NAME.annotations.json)
std::string AnnotationsPath(const std::string& rcg) {
  fs::path a(rcg);
  a.replace_extension(".annotations.json");
  return a.string();
}

// an error unless a file can be created at path (its directory exists and is writable), so that
// a bad output path fails before the game is played
void CheckWritable(const std::string& option, const std::string& path) {
  const fs::path p(path);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    throw InputError(fmt::format("{} {}: is a directory", option, io::Escaped(path)));
  }
  if (!fs::is_directory(dir, ec)) {
    throw InputError(fmt::format("{} {}: no directory {}", option, io::Escaped(path),
                                 io::Escaped(dir.string())));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(fmt::format("{} {}: the directory {} is not writable", option,
                                 io::Escaped(path), io::Escaped(dir.string())));
  }
}

// text written to path.tmp.PID, then renamed over path
void WriteAtomically(const std::string& option, const std::string& path, const std::string& text) {
  const std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  try {
    experiment::WriteNewFile(tmp, text);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{} {}: {}", option, io::Escaped(path), e.what()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(
        fmt::format("{} {}: cannot write it: {}", option, io::Escaped(path), ec.message()));
  }
}

agent::TeamSpec Team(const std::string& which, const std::string& text) {
  try {
    return agent::ParseTeam(text);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: {}", which, e.what()));
  }
}

std::string Percent(double part, double whole) {
  return whole > 0.0 ? fmt::format("{:.1f}%", 100.0 * part / whole) : std::string("-");
}

std::string MarginText(double v) {
  return std::isfinite(v) ? fmt::format("{:+.2f}", v) : std::string("-");
}

void PrintRecords(const experiment::MatchResult& r, const std::string (&names)[2]) {
  const auto name = [&](Side s) { return names[s == Side::kLeft ? 0 : 1]; };
  fmt::print(
      "\nshots ({}): cycle, team, shooter, from (m), speed (m/cycle), predicted "
      "shot_margin (cycles), on target, goal\n",
      r.shots.size());
  for (const experiment::MatchShot& s : r.shots) {
    fmt::print("  {:>5}  {:<12} #{:<2} ({:6.1f}, {:5.1f})  {:4.2f}  {:>7}  {:<3}  {}{}\n", s.time,
               name(s.side), s.shooter, s.ball.x, s.ball.y, s.speed, MarginText(s.shot_margin),
               s.on_target ? "yes" : "no", s.goal ? "goal" : "-",
               s.breakaway ? "  (breakaway)" : "");
  }
  fmt::print(
      "\npasses ({}): cycle, team, passer -> receiver, predicted pass_margin (cycles), "
      "completed\n",
      r.passes.size());
  for (const experiment::MatchPass& p : r.passes) {
    fmt::print("  {:>5}  {:<12} #{:<2} -> #{:<2}  {:>7}  {}\n", p.time, name(p.side), p.passer,
               p.receiver, MarginText(p.pass_margin), p.completed ? "yes" : "no");
  }
  fmt::print("\nbreakaways ({}): cycles, team, first holder, shot, ending\n", r.breakaways.size());
  for (const experiment::MatchBreakaway& b : r.breakaways) {
    const std::string to =
        b.lost_to != 0
            ? fmt::format(" (to #{}{})", b.lost_to, b.to_goalie ? ", the goalie" : "")
            : std::string();
    fmt::print("  {:>5}-{:<5}  {:<12} #{:<2}  {:<3}  {}{}\n", b.start, b.end, name(b.side),
               b.holder, b.shot ? "yes" : "no", experiment::BreakawayEndName(b.ending), to);
  }
  // calibration: the outcome by the sign of the prediction
  int n[2][2] = {}, ok[2][2] = {};
  for (const experiment::MatchPass& p : r.passes) {
    if (!std::isfinite(p.pass_margin)) continue;
    const int t = p.side == Side::kLeft ? 0 : 1, pos = p.pass_margin >= 0.0 ? 1 : 0;
    ++n[t][pos];
    ok[t][pos] += p.completed ? 1 : 0;
  }
  int sn[2][2] = {}, sok[2][2] = {};
  for (const experiment::MatchShot& s : r.shots) {
    if (!std::isfinite(s.shot_margin)) continue;
    const int t = s.side == Side::kLeft ? 0 : 1, pos = s.shot_margin >= 0.0 ? 1 : 0;
    ++sn[t][pos];
    sok[t][pos] += s.goal ? 1 : 0;
  }
  fmt::print("\ncalibration (decisions with a model value):\n");
  for (int t = 0; t < 2; ++t) {
    if (n[t][0] + n[t][1] + sn[t][0] + sn[t][1] == 0) continue;
    fmt::print(
        "  {}: passes with pass_margin >= 0: {}/{} completed, < 0: {}/{}; shots with "
        "shot_margin >= 0: {}/{} goals, < 0: {}/{}\n",
        names[t], ok[t][1], n[t][1], ok[t][0], n[t][0], sok[t][1], sn[t][1], sok[t][0], sn[t][0]);
  }
}

void PrintSummary(const experiment::MatchResult& r, const std::string (&names)[2]) {
  const experiment::TeamStats& a = r.teams[0];
  const experiment::TeamStats& b = r.teams[1];
  fmt::print("\n{} {} - {} {}\n", names[0], r.score[0], r.score[1], names[1]);
  fmt::print("goals:{}\n", r.goals.empty() ? " none" : "");
  for (const experiment::MatchGoal& g : r.goals) {
    const std::string& team = names[g.side == Side::kLeft ? 0 : 1];
    const std::string& other = names[g.side == Side::kLeft ? 1 : 0];
    std::string who = g.scorer > 0 ? fmt::format("#{}", g.scorer) : std::string("unknown");
    if (g.own_goal) who += fmt::format(" (own goal by {})", other);
    fmt::print("  cycle {:>5}  {:<14} {}{}\n", g.time, team, who,
               g.from_breakaway ? "  from a breakaway" : "");
  }
  const int w = static_cast<int>(std::max<std::size_t>({names[0].size(), names[1].size(), 8}));
  const auto row = [&](const std::string& label, const std::string& l, const std::string& rr) {
    fmt::print("  {:<30} {:>{}}  {:>{}}\n", label, l, w, rr, w);
  };
  fmt::print("\n");
  row("", names[0], names[1]);
  row("shots (on target)", fmt::format("{} ({})", a.shots, a.shots_on_target),
      fmt::format("{} ({})", b.shots, b.shots_on_target));
  row("passes (completed)", fmt::format("{} ({})", a.passes, a.passes_completed),
      fmt::format("{} ({})", b.passes, b.passes_completed));
  row("breakaways", fmt::format("{}", a.breakaways), fmt::format("{}", b.breakaways));
  const auto ends = [](const experiment::TeamStats& t) {
    std::string s;
    for (std::size_t e = 0; e < t.breakaway_ends.size(); ++e) {
      if (!s.empty()) s += "/";
      s += std::to_string(t.breakaway_ends[e]);
    }
    return s;
  };
  row("  goal/saved/missed/lost/ongoing/other", ends(a), ends(b));
  const double in_play = static_cast<double>(r.in_play_cycles);
  row("possession (of play_on cycles)",
      fmt::format("{}", Percent(static_cast<double>(a.possession_cycles), in_play)),
      fmt::format("{}", Percent(static_cast<double>(b.possession_cycles), in_play)));
  row("players who touched the ball", fmt::format("{}/11", a.players_touched()),
      fmt::format("{}/11", b.players_touched()));
  row("set plays (dropped)", fmt::format("{} ({})", a.set_plays, a.set_plays_dropped),
      fmt::format("{} ({})", b.set_plays, b.set_plays_dropped));
  row("own goals", fmt::format("{}", a.own_goals), fmt::format("{}", b.own_goals));
  fmt::print("  ball in play {} ({} of {} clock cycles in play_on), {} drop ball{}\n",
             Percent(in_play, static_cast<double>(r.play_cycles)), r.in_play_cycles, r.play_cycles,
             r.drop_balls, r.drop_balls == 1 ? "" : "s");
}

void RunMatch(const MatchArgs& a) {
  const agent::TeamSpec left = Team("LEFT", a.left);
  const agent::TeamSpec right = Team("RIGHT", a.right);
  const std::optional<std::uint64_t> seed = ParseDecimal<std::uint64_t>(a.seed);
  if (!seed) {
    throw InputError(fmt::format(
        "--seed {}",
        NotAnInteger<std::uint64_t>(a.seed, 0, std::numeric_limits<std::uint64_t>::max())));
  }
  SimParams sp = BuildParams(a.sim, a.sim.profiles.front());
  if (a.half_time) {
    sp.params.half_time = *a.half_time;
    sp.description += fmt::format(" + --half-time {}", *a.half_time);
    try {
      sp.params.Validate();
    } catch (const std::exception& e) {
      throw InputError(fmt::format("--half-time {}: {}", *a.half_time, e.what()));
    }
  }
  if (a.annotate && a.rcg.empty()) {
    throw InputError("--annotate needs --rcg FILE (the annotations are written beside the log)");
  }
  if (!a.json.empty() && !a.rcg.empty()) {
    const auto same = [](const std::string& x, const std::string& y) {
      std::error_code ex, ey;
      const fs::path cx = fs::weakly_canonical(x, ex), cy = fs::weakly_canonical(y, ey);
      return ex || ey ? x == y : cx == cy;
    };
    if (same(a.json, a.rcg) || (a.annotate && same(a.json, AnnotationsPath(a.rcg)))) {
      throw InputError(
          fmt::format("--json {}: the game log's own file (--rcg)", io::Escaped(a.json)));
    }
  }
  if (!a.json.empty()) CheckWritable("--json", a.json);
  if (!a.rcg.empty()) {
    CheckWritable("--rcg", a.rcg);
    if (a.annotate) CheckWritable("--rcg", AnnotationsPath(a.rcg));
  }
  PrintWarnings(sp.warnings);
  const Params& params = sp.params;

  std::unique_ptr<experiment::GameRcgLog> log;
  if (!a.rcg.empty()) {
    try {
      log = std::make_unique<experiment::GameRcgLog>(a.rcg, params, experiment::MatchTeamName(left),
                                                     experiment::MatchTeamName(right));
    } catch (const std::exception& e) {
      throw InputError(fmt::format("--rcg {}: {}", io::Escaped(a.rcg), e.what()));
    }
  }
  const std::string names[2] = {left.Label(), right.Label()};
  const std::string command = fmt::format(
      "imbbop match {} {} --seed {} --profile {}{} --half-time {}", ShellQuote(names[0]),
      ShellQuote(names[1]), *seed, ShellQuote(a.sim.profiles.front()), SimOptionsWords(a.sim),
      static_cast<int>(params.half_time));
  fmt::print("match: {} (left) vs {} (right), seed {}, parameters {}\n", left.ToString(),
             right.ToString(), *seed, sp.description);
  fmt::print(
      "  half_time {} s ({} cycles a half), {} halves, {} extra halves if drawn, "
      "penalty shoot-out {}\n",
      static_cast<int>(params.half_time), params.half_time_cycles(),
      static_cast<int>(params.nr_normal_halfs), static_cast<int>(params.nr_extra_halfs),
      params.penalty_shoot_outs != 0.0 ? "on" : "off");
  fmt::print("  reproduce: {}\n", command);
  std::fflush(stdout);

  experiment::MatchOptions options;
  options.seed = *seed;
  options.annotate = a.annotate;
  const auto t0 = std::chrono::steady_clock::now();
  experiment::MatchResult r;
  try {
    r = experiment::PlayMatch(params, left, right, options, log.get());
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    try {
      log->Close();
    } catch (const std::exception& e) {
      throw InputError(fmt::format("--rcg {}: {}", io::Escaped(a.rcg), e.what()));
    }
  }
  if (a.annotate) WriteAtomically("--rcg", AnnotationsPath(a.rcg), r.annotations.dump() + "\n");
  if (!a.json.empty()) {
    nlohmann::json j = experiment::MatchResultJson(r);
    j["format"] = "imbbop-match";
    j["version"] = 1;
    j["parameters"] = sp.description;
    j["half_time"] = static_cast<int>(params.half_time);
    j["command"] = command;
    WriteAtomically("--json", a.json, j.dump(2) + "\n");
  }

  PrintSummary(r, names);
  if (a.shots) PrintRecords(r, names);
  fmt::print("\n{} cycles ({}) in {:.2f} s\n", r.cycles,
             r.time_over ? "time over" : "stopped at the cycle cap", seconds);
  if (log) fmt::print("wrote {}{}\n", a.rcg, a.annotate ? " and " + AnnotationsPath(a.rcg) : "");
  if (!a.json.empty()) fmt::print("wrote {}\n", a.json);
  std::fflush(stdout);
}

}  // namespace

void AddMatch(CLI::App& app) {
  auto a = std::make_shared<MatchArgs>();
  CLI::App* sub = app.add_subcommand(
      "match",
      "One whole game between two teams of eleven, LEFT against RIGHT, from the first kick-off\n"
      "to time over, refereed as rcssserver referees it (extra halves after a draw when the\n"
      "parameters have them: --set nr_extra_halfs=0 turns them off). Team specs: cmu99 (the\n"
      "paper's decisions with the ideal models), cmu98 (no ideal model), with parameters as in\n"
      "'cmu99(breakaway=s2)' or 'cmu99(breakaway=imbbop(margin=1,steal=6))'. Prints the seed\n"
      "and parameters, the score, the goals with scorer and cycle, shots (on target), passes\n"
      "(completed), breakaways and how they ended (goal, saved: the goalie caught or touched\n"
      "it, missed: out of play, lost: another opponent touched it, ongoing at the end, other),\n"
      "possession (the play_on cycles each team touched the ball last), ball in play (play_on\n"
      "cycles of the cycles the clock ran), and per team the players who touched the ball,\n"
      "the set plays and those the referee ended with a drop ball, and own goals. The same\n"
      "options and seed give the same match, bit for bit. Example:\n"
      "  imbbop match 'cmu99(breakaway=s2)' cmu98 --seed 3 --shots --rcg game.rcg --annotate\n"
      "  imbbop view game.rcg");
  sub->add_option("LEFT", a->left, "The left team's spec (kicks off the first half)")
      ->required()
      ->type_name("TEAM");
  sub->add_option("RIGHT", a->right, "The right team's spec")->required()->type_name("TEAM");
  AddSimOptions(*sub, a->sim);
  sub->add_option("--seed", a->seed, "The world's random seed (the players are deterministic)")
      ->type_name("S")
      ->capture_default_str();
  sub->add_option("--half-time", a->half_time,
                  "rcssserver's half_time: seconds per half, 10 cycles a second (default: the "
                  "profile's, 300 = 3,000 cycles a half)")
      ->type_name("SECONDS")
      ->transform(Integer<int>(1, 100000));
  CLI::Option* rcg =
      sub->add_option("--rcg", a->rcg, "Write the game log (rcssserver .rcg; imbbop view opens it)")
          ->type_name("FILE")
          ->check(NonEmpty());
  sub->add_flag("--annotate", a->annotate,
                "With --rcg: also write NAME.annotations.json beside NAME.rcg: the decision of "
                "every player with the ball each cycle (shoot, pass, dribble, ..., aim, "
                "shot_margin, pass_margin, steal_margin, breakaway; for imbbop view)")
      ->needs(rcg);
  sub->add_option("--json", a->json,
                  "Write the whole result (every count, goal, shot and pass) as JSON to FILE")
      ->type_name("FILE")
      ->check(NonEmpty());
  sub->add_flag("--shots", a->shots,
                "Also print every shot and pass with its predicted margin and its outcome, every "
                "breakaway with its ending, and the outcome by the sign of the prediction");
  sub->callback([a] { RunMatch(*a); });
}

}  // namespace imbbop::cli
