// imbbop reproduce: the paper's breakaway study at its budget and at a far larger one, on the
// paper's server (era1999) and on today's (rcss19), with a figure and a report that tests the
// paper's findings.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "figure2_py.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/findings.h"
#include "imbbop/experiment/results.h"
#include "imbbop/experiment/stats.h"
#include "python.h"

#ifndef IMBBOP_VERSION
#define IMBBOP_VERSION "unknown"
#endif

namespace imbbop::cli {
namespace {

namespace fs = std::filesystem;
using experiment::PairingResult;
using experiment::StudyConfig;
using experiment::StudyResult;

struct Study {
  std::string profile;
  StudyConfig config;
  StudyResult result;
  std::string name;  // file-name stem, e.g. era1999_10000
};

// the study as a table (strikers x goalies): markdown, or aligned text
std::string Table(const Study& s, bool markdown) {
  const auto& cfg = s.config;
  std::string out;
  const std::size_t ng = cfg.goalies.size();
  if (markdown) {
    out += "| striker \\ goalie |";
    for (const auto& g : cfg.goalies) out += fmt::format(" {} `{}` |", g.Label(), g.ToString());
    out += "\n|---|";
    for (std::size_t j = 0; j < ng; ++j) out += "---|";
    out += "\n";
    for (std::size_t i = 0; i < cfg.strikers.size(); ++i) {
      const auto& st = cfg.strikers[i];
      out += st.Label() == st.ToString() ? fmt::format("| `{}` |", st.ToString())
                                         : fmt::format("| {} `{}` |", st.Label(), st.ToString());
      for (std::size_t j = 0; j < ng; ++j)
        out += fmt::format(" {} |", experiment::CellText(s.result.cells[i * ng + j]));
      out += "\n";
    }
    return out;
  }
  return experiment::StudyTable(cfg, s.result);
}

std::pair<int, int> AttemptRange(const Study& s) {
  int lo = 1 << 30, hi = 0;
  for (const PairingResult& c : s.result.cells) {
    // per 10,000 cycles, to compare with the paper's 95 to 215
    const int a = static_cast<int>(c.attempts * 10000.0 / static_cast<double>(c.cycles) + 0.5);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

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

std::string FindingsMarkdown(const std::vector<experiment::Finding>& fs_, bool evidence) {
  std::string out;
  for (std::size_t k = 0; k < fs_.size(); ++k) {
    const auto& f = fs_[k];
    out += fmt::format("{}. **{}** — *{}*\n", k + 1, experiment::VerdictName(f.verdict), f.claim);
    if (evidence) {
      out += fmt::format("   Test: {}\n\n", f.test);
      for (const auto& e : f.evidence) out += fmt::format("   - {}\n", e);
      out += "\n";
    }
  }
  return out;
}

}  // namespace

void AddReproduce(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's breakaway study (Figure 2): every striker strategy s1..s5 against\n"
      "every goalie strategy g1..g3, at the paper's budget (--cycles per pairing) and at --scale\n"
      "times that, on the paper's server (era1999) and on rcssserver 19 (rcss19); plus a sweep\n"
      "of distance thresholds. Writes DIR/reproduce.json (the source of truth), one CSV per\n"
      "study, DIR/figure2.png (goal rates with Wilson 95% intervals) and DIR/report.md, which\n"
      "tests each of the paper's findings (supported / contradicted / not significant).\n"
      "This is what `make run` runs.");
  auto out_dir = std::make_shared<std::string>("out");
  auto seed = std::make_shared<std::uint64_t>(1);
  auto cycles = std::make_shared<std::int64_t>(10000);
  auto scale = std::make_shared<std::int64_t>(100);
  auto threads = std::make_shared<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto profiles =
      std::make_shared<std::vector<std::string>>(std::vector<std::string>{"era1999", "rcss19"});
  auto sweep = std::make_shared<bool>(true);
  cmd->add_option("--out", *out_dir, "directory for the results")->capture_default_str();
  cmd->add_option("--seed", *seed, "random seed of the whole reproduction")->capture_default_str();
  cmd->add_option("--cycles", *cycles, "the paper's budget: cycles per pairing")
      ->capture_default_str();
  cmd->add_option("--scale", *scale, "the large study runs this many times --cycles (>= 1)")
      ->capture_default_str();
  cmd->add_option("--threads", *threads, "worker threads (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--profile", *profiles, "parameter profiles to run")->capture_default_str();
  cmd->add_flag("!--no-sweep", *sweep, "skip the distance-threshold sweep");
  cmd->callback([=] {
    if (*cycles <= 0) throw InputError("--cycles must be > 0");
    if (*scale < 1) throw InputError("--scale must be >= 1");
    if (*threads < 1) throw InputError("--threads must be >= 1");
    std::vector<Params> params;
    for (const std::string& p : *profiles) {
      try {
        params.push_back(Params::Profile(p));
      } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
      }
    }
    if (params.empty()) throw InputError("--profile: give at least one profile");
    // the output directory must be writable before hours of simulation
    std::error_code ec;
    fs::create_directories(*out_dir, ec);
    const std::string probe = (fs::path(*out_dir) / ".imbbop-probe").string();
    try {
      experiment::WriteFileAtomic(probe, "probe");
      fs::remove(probe, ec);
    } catch (const std::exception&) {
      throw InputError(fmt::format("--out '{}' is not a writable directory", *out_dir));
    }
    const bool tty = ::isatty(2) != 0;
    const std::string command = fmt::format(
        "imbbop reproduce --out {} --seed {} --cycles {} "
        "--scale {} --profile {}{}",
        *out_dir, *seed, *cycles, *scale, fmt::format("{}", fmt::join(*profiles, " ")),
        *sweep ? "" : " --no-sweep");
    fmt::print("imbbop reproduce: seed {}, {} cycles per pairing, profiles {}, {} threads\n", *seed,
               *scale > 1 ? fmt::format("{} and {}", *cycles, *cycles * *scale)
                          : fmt::format("{}", *cycles),
               fmt::join(*profiles, ", "), *threads);
    std::fflush(stdout);

    const auto strikers = agent::ParseStrategyList({"all"}, "striker");
    const auto goalies = agent::ParseStrategyList({"all"}, "goalie");
    std::vector<Study> studies;
    std::vector<std::int64_t> budgets = {*cycles};
    if (*scale > 1) budgets.push_back(*cycles * *scale);
    for (std::size_t pi = 0; pi < params.size(); ++pi) {
      for (const std::int64_t b : budgets) {
        Study s;
        s.profile = (*profiles)[pi];
        s.name = fmt::format("{}_{}", s.profile, b);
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
                   Table(s, false));
        std::fflush(stdout);
        studies.push_back(std::move(s));
      }
    }
    // a sweep of distance thresholds at the largest budget of the first profile
    std::optional<Study> sw;
    if (*sweep) {
      Study s;
      s.profile = (*profiles)[0];
      s.name = fmt::format("{}_{}_distance_sweep", s.profile, budgets.back());
      s.config.params = params[0];
      for (const int d : {5, 9, 13, 17, 21, 25, 29}) {
        s.config.strikers.push_back(
            agent::ParseStrategy(fmt::format("distance(d={})", d), "striker"));
      }
      s.config.goalies = goalies;
      s.config.cycles_per_pairing = budgets.back();
      s.config.seed = *seed + 1;
      s.config.threads = *threads;
      s.result = Run(s.config, s.name, tty);
      sw = std::move(s);
    }

    // findings: on every 5 x 3 study; the first profile's largest study is the primary one
    std::vector<std::vector<experiment::Finding>> findings;
    for (const Study& s : studies) findings.push_back(experiment::EvaluateFindings(s.result));
    const std::size_t primary = budgets.size() - 1;

    // reproduce.json
    nlohmann::ordered_json j;
    j["imbbop_version"] = IMBBOP_VERSION;
    j["command"] = command;
    j["seed"] = *seed;
    j["studies"] = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < studies.size(); ++k) {
      experiment::StudyMeta meta{IMBBOP_VERSION, studies[k].profile, command};
      nlohmann::ordered_json sj = nlohmann::ordered_json::parse(
          experiment::StudyJson(studies[k].config, studies[k].result, meta));
      sj["findings"] = nlohmann::ordered_json::array();
      for (const auto& f : findings[k]) {
        sj["findings"].push_back({{"claim", f.claim},
                                  {"test", f.test},
                                  {"verdict", experiment::VerdictName(f.verdict)},
                                  {"evidence", f.evidence}});
      }
      j["studies"].push_back(sj);
    }
    if (sw) {
      experiment::StudyMeta meta{IMBBOP_VERSION, sw->profile, command};
      j["distance_sweep"] =
          nlohmann::ordered_json::parse(experiment::StudyJson(sw->config, sw->result, meta));
    }
    const fs::path dir(*out_dir);
    try {
      experiment::WriteFileAtomic((dir / "reproduce.json").string(), j.dump(1) + "\n");
      for (const Study& s : studies) {
        experiment::WriteFileAtomic((dir / (s.name + ".csv")).string(),
                                    experiment::StudyCsv(s.result));
      }
      if (sw) {
        experiment::WriteFileAtomic((dir / (sw->name + ".csv")).string(),
                                    experiment::StudyCsv(sw->result));
      }
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    // the figure
    std::string py_error;
    const bool figure = RunPython(
        kFigure2Script, {(dir / "reproduce.json").string(), (dir / "figure2.png").string()}, "",
        &py_error);

    // report.md
    std::string md;
    md += "# The breakaway study (the paper's Figure 2), reproduced by imbbop\n\n";
    md += fmt::format(
        "Produced by `{}` (imbbop {}). Same command, same numbers: every run is "
        "determined by its seed, whatever the thread count.\n\n",
        command, IMBBOP_VERSION);
    md += "## Setup\n\n";
    const auto& st = studies[0].config.setup;
    md += fmt::format(
        "Two players, as in the paper's isolated test: a striker (left 9) and a goalie (right 1). "
        "Each trial the trainer puts the ball {:g} m (± {:g} m) from the right goal's centre, on a "
        "bearing up to {:g}° off the goal's axis, the striker 0.5 m behind it facing the goal, and "
        "the goalie {:g} m in front of its goal; stamina is restored. A trial ends on a goal, a "
        "goalie catch, the ball out of play, or {} cycles. Trials follow each other within the "
        "budget of cycles per pairing, so the number of attempts is an outcome (the paper: 95 to "
        "215 per 10,000 cycles); a trial cut off by the end of a budget shard ({} cycles) is not "
        "counted. Cells give goals/attempts, the goal rate and its Wilson 95% interval.\n\n",
        st.start_distance, st.distance_jitter, st.angle_jitter, st.goalie_depth,
        st.trial_cycle_limit, st.shard_cycles);
    md +=
        "Strikers (shoot at the model's shot-target, as hard as they can, after dribbling toward "
        "a point slightly across the front of the goal): s1 both models, s2 the stealing model "
        "only, s3 the shot-margin model only, s4 shoot within 17 m, s5 within 25 m. Goalies: "
        "g1 waits for the shot, g2 runs out once the ball is within 24 m, g3 within 35 m "
        "(effectively at once).\n\n";
    md += "## Results\n\n";
    if (figure) {
      md += "![Figure 2](figure2.png)\n\n";
    } else {
      md += fmt::format("(The figure could not be drawn: {}.)\n\n", py_error);
    }
    for (std::size_t k = 0; k < studies.size(); ++k) {
      const auto [lo, hi] = AttemptRange(studies[k]);
      md += fmt::format(
          "### {}, {} cycles per pairing\n\n{}\nAttempts per 10,000 cycles: {} to "
          "{} (the paper: 95 to 215). Wall time {:.1f} s.\n\n",
          studies[k].profile, studies[k].config.cycles_per_pairing, Table(studies[k], true), lo, hi,
          studies[k].result.seconds);
    }
    md += "## The paper's findings, tested\n\n";
    md += fmt::format(
        "The evidence is the {} study at {} cycles per pairing (the largest "
        "budget on the paper's server); the verdicts on the other studies follow "
        "it. Each comparison is a two-sided Fisher exact test of two goal rates; "
        "the tests behind one finding are Holm-adjusted, alpha = 0.05.\n\n",
        studies[primary].profile, studies[primary].config.cycles_per_pairing);
    md += FindingsMarkdown(findings[primary], true);
    md +=
        "Verdicts on every study:\n\n| study | finding 1 | finding 2 | finding 3 "
        "|\n|---|---|---|---|\n";
    for (std::size_t k = 0; k < studies.size(); ++k) {
      md +=
          fmt::format("| {} {} cycles |", studies[k].profile, studies[k].config.cycles_per_pairing);
      for (const auto& f : findings[k])
        md += fmt::format(" {} |", experiment::VerdictName(f.verdict));
      md += "\n";
    }
    md += "\n";
    std::string sweep_verdict;
    std::vector<std::size_t> best_of;
    if (sw) {
      md += fmt::format(
          "### Which distance threshold is best depends on the goalie?\n\n"
          "A sweep of `distance(d)` strikers ({}, {} cycles per pairing):\n\n{}\n",
          sw->profile, sw->config.cycles_per_pairing, Table(*sw, true));
      const std::size_t ng = sw->config.goalies.size();
      for (std::size_t gi = 0; gi < ng; ++gi) {
        std::size_t best = 0;
        for (std::size_t si = 0; si < sw->config.strikers.size(); ++si) {
          if (sw->result.cells[si * ng + gi].goal_rate() >
              sw->result.cells[best * ng + gi].goal_rate()) {
            best = si;
          }
        }
        md += fmt::format("- against {} the best threshold is {} ({:.1f}%)\n",
                          sw->config.goalies[gi].Label(), sw->config.strikers[best].ToString(),
                          100.0 * sw->result.cells[best * ng + gi].goal_rate());
        best_of.push_back(best);
      }
      // is the best threshold at one goalie significantly worse than another's best there, and
      // the other way round? (Fisher exact tests, Holm-adjusted over all such pairs)
      std::vector<double> ps;
      std::vector<std::string> lines;
      for (std::size_t a = 0; a < ng; ++a) {
        for (std::size_t b = 0; b < ng; ++b) {
          if (a == b || best_of[a] == best_of[b]) continue;
          const auto& x = sw->result.cells[best_of[a] * ng + a];
          const auto& y = sw->result.cells[best_of[b] * ng + a];
          ps.push_back(experiment::FisherExactTwoSided(x.goals, x.attempts, y.goals, y.attempts));
          lines.push_back(
              fmt::format("at {}: {} {:.1f}% vs {} {:.1f}%", sw->config.goalies[a].Label(),
                          sw->config.strikers[best_of[a]].ToString(), 100.0 * x.goal_rate(),
                          sw->config.strikers[best_of[b]].ToString(), 100.0 * y.goal_rate()));
        }
      }
      const auto adj = experiment::HolmAdjust(ps);
      bool all_sig = !ps.empty();
      for (std::size_t k = 0; k < adj.size(); ++k) {
        all_sig = all_sig && adj[k] < 0.05;
        md += adj[k] < 1e-300 ? fmt::format("  - {} (Holm p <1e-300)\n", lines[k])
                              : fmt::format("  - {} (Holm p = {:.3g})\n", lines[k], adj[k]);
      }
      sweep_verdict = ps.empty() ? "contradicted (one threshold is best against every goalie)"
                      : all_sig  ? "supported (the best threshold differs between goalies, and "
                                   "each goalie's best beats the others' best there)"
                                 : "not significant";
      md += fmt::format("\nFinding 3 tested on the sweep: **{}**.\n\n", sweep_verdict);
    }
    md += "## What differs from the paper\n\n";
    {
      // where the data disagree with the paper, say where
      const Study& p = studies[primary];
      const std::size_t ng = p.config.goalies.size();
      for (std::size_t gi = 0; gi < ng; ++gi) {
        double top = 0.0;
        for (std::size_t si = 0; si < p.config.strikers.size(); ++si) {
          top = std::max(top, p.result.cells[si * ng + gi].goal_rate());
        }
        if (top < 0.25) {
          md += fmt::format(
              "- On {} no striker scores more than {:.1f}% against {} ({}): this "
              "goalie wins most breakaways here whatever the striker does, so the "
              "strategies differ little there.\n",
              p.profile, 100.0 * top, p.config.goalies[gi].Label(),
              p.config.goalies[gi].ToString());
        }
      }
      for (const auto& f : findings[primary]) {
        if (f.verdict != experiment::Verdict::kContradicted) continue;
        md += fmt::format("- The paper's claim \"{}\" does not hold here:", f.claim);
        for (const auto& e : f.evidence) {
          if (e.find(" ~ ") == std::string::npos &&
              ((f.claim.find("strategy 1") != std::string::npos &&
                e.find("s1") != std::string::npos && e.find(" < ") != std::string::npos) ||
               f.claim.find("strategy 1") == std::string::npos)) {
            md += fmt::format(" {};", e);
          }
        }
        md += "\n";
      }
      if (p.config.params.catchable_area_l > 1.5) {
        md += fmt::format(
            "- On {} the goalie catches within {:g} m (catchable_area_l) and one "
            "kick gives the ball at most {:g} m/cycle: a goalie that runs out "
            "meets the striker with a large catch area against slow shots.\n",
            p.profile, p.config.params.catchable_area_l,
            std::min(p.config.params.kick_power_rate * p.config.params.maxpower,
                     p.config.params.ball_accel_max));
      }
      const auto [lo, hi] = AttemptRange(p);
      md += fmt::format(
          "- Attempts per 10,000 cycles are {} to {} here against the paper's 95 to "
          "215: our trials end sooner (quicker catches and shots).\n",
          lo, hi);
    }
    md +=
        "- The agents are this project's implementations of the behaviours the paper describes "
        "(its text, not CMUnited-99's code, which is not public for the goalie model and the "
        "breakaway): their dribbling, shooting and goalkeeping skills, and so the absolute goal "
        "rates, differ from CMUnited-99's. The paper's Figure 2 is not reproduced in its text, "
        "so only its qualitative findings and its attempt counts can be compared.\n";
    md +=
        "- The simulator is rcssserver 19 with the 1999 values (era1999) or its defaults "
        "(rcss19); rcssserver 5/6 had other details (e.g. no two-leg dash, per-component noise "
        "only), see README.md.\n";
    md += fmt::format(
        "- Budgets here go to {} cycles per pairing, so intervals are far narrower "
        "than the paper's 95 to 215 attempts allowed: differences the paper could "
        "not resolve are tested here.\n",
        budgets.back());
    if (!figure) md += fmt::format("- The figure is missing: {}.\n", py_error);
    try {
      experiment::WriteFileAtomic((dir / "report.md").string(), md);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    fmt::print("\nfindings ({} {} cycles per pairing):\n", studies[primary].profile,
               studies[primary].config.cycles_per_pairing);
    for (std::size_t k = 0; k < findings[primary].size(); ++k) {
      fmt::print("  {}. {}: {}\n", k + 1, experiment::VerdictName(findings[primary][k].verdict),
                 findings[primary][k].claim);
    }
    if (!sweep_verdict.empty()) {
      fmt::print("  3 on the distance-threshold sweep: {}\n", sweep_verdict);
    }
    fmt::print("\nwrote {}/reproduce.json, {}/report.md{}\n", *out_dir, *out_dir,
               figure ? fmt::format(", {}/figure2.png", *out_dir) : "");
    if (!figure) throw CheckFailed(fmt::format("the figure could not be drawn: {}", py_error));
  });
}

}  // namespace imbbop::cli
