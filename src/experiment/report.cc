#include "imbbop/experiment/report.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "imbbop/experiment/results.h"
#include "imbbop/experiment/stats.h"
#include "imbbop/sim/formulas.h"

namespace imbbop::experiment {
namespace {

using json = nlohmann::ordered_json;

json Num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string Pct(double r) {
  return fmt::format("{:.1f}%", 100.0 * r);
}

std::string Pv(double p) {
  if (p < 1e-300) return "<1e-300";
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

// a striker's row header: "s1 `imbbop(...)`" or "`distance(d=5)`"
std::string StrikerCell(const agent::StrategySpec& s) {
  return s.Label() == s.ToString() ? fmt::format("`{}`", s.ToString())
                                   : fmt::format("{} `{}`", s.Label(), s.ToString());
}

// the study as a markdown table (strikers x goalies)
std::string Table(const ReportStudy& s) {
  const auto& cfg = s.config;
  const std::size_t ng = cfg.goalies.size();
  std::string out = "| striker \\ goalie |";
  for (const auto& g : cfg.goalies) out += fmt::format(" {} `{}` |", g.Label(), g.ToString());
  out += "\n|---|";
  for (std::size_t j = 0; j < ng; ++j) out += "---|";
  out += "\n";
  for (std::size_t i = 0; i < cfg.strikers.size(); ++i) {
    out += fmt::format("| {} |", StrikerCell(cfg.strikers[i]));
    for (std::size_t j = 0; j < ng; ++j)
      out += fmt::format(" {} |", CellText(s.result.cells[i * ng + j]));
    out += "\n";
  }
  return out;
}

std::pair<int, int> AttemptRange(const ReportStudy& s) {
  int lo = 1 << 30, hi = 0;
  for (const PairingResult& c : s.result.cells) {
    // per 10,000 cycles, to compare with the paper's 95 to 215
    const double cycles = std::max<double>(1.0, static_cast<double>(c.cycles));
    const int a = static_cast<int>(c.attempts * 10000.0 / cycles + 0.5);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

std::string Title(const ReportStudy& s) {
  return fmt::format("{}, {} cycles per pairing", s.profile, s.config.cycles_per_pairing);
}

// the outcome breakdown: a row per cell, attempts by cause (count and share)
std::string CauseMarkdown(const ReportStudy& s) {
  const std::size_t ng = s.config.goalies.size();
  std::string out = "| striker | goalie | attempts |";
  for (int k = 0; k < kCauseCount; ++k)
    out += fmt::format(" {} |", CauseName(static_cast<Cause>(k)));
  out += "\n|---|---|---|";
  for (int k = 0; k < kCauseCount; ++k) out += "---|";
  out += "\n";
  for (std::size_t i = 0; i < s.result.cells.size(); ++i) {
    const PairingResult& c = s.result.cells[i];
    out += fmt::format("| {} | {} | {} |", s.config.strikers[i / ng].Label(),
                       s.config.goalies[i % ng].Label(), c.attempts);
    for (int k = 0; k < kCauseCount; ++k) {
      const double share = c.attempts > 0 ? static_cast<double>(c.causes[k]) / c.attempts : 0.0;
      out += c.causes[k] > 0 ? fmt::format(" {} ({}) |", c.causes[k], Pct(share))
                             : std::string(" 0 |");
    }
    out += "\n";
  }
  return out;
}

// the calibration per goalie: margin bins with shots down, goalies across
std::string CalibrationMarkdown(const ReportStudy& s) {
  const std::vector<GoalieCalibration> cal = CalibrationByGoalie(s.config, s.result);
  std::string out = "| shot-margin at the decision (cycles) |";
  for (const GoalieCalibration& g : cal) out += fmt::format(" {} |", g.goalie.Label());
  out += "\n|---|";
  for (std::size_t k = 0; k < cal.size(); ++k) out += "---|";
  out += "\n";
  int rows = 0;
  for (int k = 0; k < kMarginBins; ++k) {
    bool any = false;
    for (const GoalieCalibration& g : cal) any = any || g.rows[k].shots > 0;
    if (!any) continue;
    ++rows;
    out += fmt::format("| {} |", MarginBinLabel(k));
    for (const GoalieCalibration& g : cal) {
      const CalibrationRow& r = g.rows[k];
      out += r.shots > 0 ? fmt::format(" {}/{} {} [{:.1f}-{:.1f}] |", r.goals, r.shots, Pct(r.rate),
                                       100.0 * r.wilson.lo, 100.0 * r.wilson.hi)
                         : std::string(" - |");
    }
    out += "\n";
  }
  if (rows == 0) return "(No shots were recorded with a shot-margin.)\n";
  return out;
}

std::string FindingsMarkdown(const std::vector<Finding>& fs) {
  std::string out;
  for (const Finding& f : fs) {
    out += fmt::format("- **Finding {}: {}** — *{}*\n", f.id, VerdictName(f.verdict), f.claim);
    out += fmt::format("  Test: {}\n\n", f.test);
    for (const std::string& e : f.evidence) out += fmt::format("  - {}\n", e);
    for (const std::string& n : f.notes) out += fmt::format("  - Note: {}\n", n);
    out += "\n";
  }
  return out;
}

// one goalie's margin x steal grid as markdown: margins down, steals across, goal rates
std::string GridMarkdown(const ReportStudy& s, const ThresholdGrid& t, std::size_t g) {
  const std::size_t ng = s.config.goalies.size();
  std::string out = "| margin \\ steal |";
  for (const double st : t.steals) out += fmt::format(" {:g} |", st);
  out += "\n|---|";
  for (std::size_t k = 0; k < t.steals.size(); ++k) out += "---|";
  out += "\n";
  for (std::size_t mi = 0; mi < t.margins.size(); ++mi) {
    out += fmt::format("| {:g} |", t.margins[mi]);
    for (std::size_t si = 0; si < t.steals.size(); ++si) {
      const int i = t.cell[mi * t.steals.size() + si];
      if (i < 0) {
        out += " - |";
        continue;
      }
      const std::size_t idx = static_cast<std::size_t>(i);
      const std::string rate = Pct(s.result.cells[idx * ng + g].goal_rate());
      const bool best = idx == t.best, paper = i == t.paper;
      out += fmt::format(" {}{} |", best ? fmt::format("**{}** (best)", rate) : rate,
                         paper ? " †" : "");
    }
    out += "\n";
  }
  const PairingResult& bc = s.result.cells[t.best * ng + g];
  out += fmt::format("\nAgainst {} the best cell is `{}`: {}. ", t.goalie,
                     s.config.strikers[t.best].ToString(), CellText(bc));
  if (t.paper < 0) {
    out += "The paper's margin=1, steal=6 is not in the grid.\n";
  } else if (static_cast<std::size_t>(t.paper) == t.best) {
    out += "It is the paper's margin=1, steal=6 (†).\n";
  } else {
    const Comparison& c = t.paper_vs_best;
    out += fmt::format(
        "The paper's margin=1, steal=6 (†) scores {}: {} the best cell's Wilson 95% interval, "
        "and {} (Fisher p = {}, Holm p = {} over the goalies).\n",
        Pct(c.rate_a), t.paper_within_best_ci ? "within" : "outside",
        c.relation == Relation::kWorse             ? "significantly worse than the best"
        : c.relation == Relation::kIdenticalTrials ? "identical in its trials to the best"
                                                   : "not significantly worse than the best",
        Pv(c.p), Pv(c.p_holm));
  }
  return out;
}

json ComparisonJson(const Comparison& c) {
  json e;
  e["a"] = c.a;
  e["b"] = c.b;
  e["goalie"] = c.goalie;
  e["goals_a"] = c.goals_a;
  e["attempts_a"] = c.attempts_a;
  e["goals_b"] = c.goals_b;
  e["attempts_b"] = c.attempts_b;
  e["rate_a"] = Num(c.rate_a);
  e["rate_b"] = Num(c.rate_b);
  e["p_fisher"] = Num(c.p);
  e["p_holm"] = Num(c.p_holm);
  e["relation"] = RelationName(c.relation);
  if (c.delta > 0.0) {
    e["delta"] = Num(c.delta);
    e["diff_lo"] = Num(c.diff_lo);
    e["diff_hi"] = Num(c.diff_hi);
    e["non_inferior"] = c.non_inferior;
    e["inferior"] = c.inferior;
  }
  e["against_claim"] = c.against;
  return e;
}

}  // namespace

std::string FindingsJson(const std::vector<Finding>& findings) {
  json out = json::array();
  for (const Finding& f : findings) {
    json e;
    e["id"] = f.id;
    e["claim"] = f.claim;
    e["test"] = f.test;
    e["verdict"] = VerdictName(f.verdict);
    e["comparisons"] = json::array();
    for (const Comparison& c : f.comparisons) e["comparisons"].push_back(ComparisonJson(c));
    e["context"] = json::array();
    for (const Comparison& c : f.context) e["context"].push_back(ComparisonJson(c));
    e["evidence"] = f.evidence;
    e["notes"] = f.notes;
    out.push_back(std::move(e));
  }
  return out.dump(1);
}

std::string GridsJson(const StudyConfig& config, const StudyResult& result,
                      const std::vector<ThresholdGrid>& grids) {
  json out = json::array();
  const std::size_t ng = config.goalies.size();
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const ThresholdGrid& t = grids[g];
    json e;
    e["goalie"] = t.goalie;
    e["margins"] = t.margins;
    e["steals"] = t.steals;
    json rates = json::array();
    for (std::size_t mi = 0; mi < t.margins.size(); ++mi) {
      json row = json::array();
      for (std::size_t si = 0; si < t.steals.size(); ++si) {
        const int i = t.cell[mi * t.steals.size() + si];
        row.push_back(i < 0 ? json(nullptr)
                            : Num(result.cells[static_cast<std::size_t>(i) * ng + g].goal_rate()));
      }
      rates.push_back(std::move(row));
    }
    e["goal_rate"] = std::move(rates);  // [margin][steal]
    e["best"] = config.strikers[t.best].ToString();
    e["best_goal_rate"] = Num(result.cells[t.best * ng + g].goal_rate());
    if (t.paper >= 0) {
      e["paper"] = config.strikers[static_cast<std::size_t>(t.paper)].ToString();
      e["paper_within_best_ci"] = t.paper_within_best_ci;
      e["paper_vs_best"] = ComparisonJson(t.paper_vs_best);
    } else {
      e["paper"] = nullptr;
    }
    out.push_back(std::move(e));
  }
  return out.dump(1);
}

Report BuildReport(const ReportInput& in) {
  if (in.studies.empty()) throw std::invalid_argument("the report needs at least one study");
  if (in.primary >= in.studies.size()) throw std::invalid_argument("primary study out of range");
  Report rep;
  for (std::size_t k = 0; k < in.studies.size(); ++k) {
    const ReportStudy& s = in.studies[k];
    rep.findings.push_back(k == in.primary && in.distance_sweep
                               ? EvaluateFindings(s.result, in.distance_sweep->config,
                                                  in.distance_sweep->result, in.findings)
                               : EvaluateFindings(s.result, in.findings));
  }
  if (in.margin_steal_sweep) {
    rep.grids =
        MarginStealGrids(in.margin_steal_sweep->config, in.margin_steal_sweep->result, in.findings);
  }
  const ReportStudy& p = in.studies[in.primary];
  const std::vector<Finding>& pf = rep.findings[in.primary];

  std::string md;
  md += "# The breakaway study (the paper's Figure 2), reproduced by imbbop\n\n";
  md += fmt::format(
      "Produced by `{}` (imbbop {}). Same command, same numbers: every run is determined by its "
      "seed, whatever the thread count.\n\n",
      in.command, in.version);

  md += "## Setup\n\n";
  const TrialSetup& st = in.studies[0].config.setup;
  md += fmt::format(
      "Two players, as in the paper's isolated test: a striker (left 9) and a goalie (right 1). "
      "Each trial the trainer puts the ball {:g} m (± {:g} m) from the right goal's centre, on a "
      "bearing up to {:g}° off the goal's axis, the striker 0.5 m behind it facing the goal, and "
      "the goalie {:g} m in front of its goal, in a fresh world seeded for the trial (stamina "
      "full; the trial replays from its seed). A trial ends on a goal, a "
      "goalie catch, the ball out of play, or {} cycles; {} cycles of pause follow before the "
      "next trial. Trials follow each other within the budget of cycles per pairing, so the "
      "number of attempts is an outcome (the paper: 95 to 215 per 10,000 cycles); a trial cut "
      "off by the end of a budget shard ({} cycles) is not counted. Cells give goals/attempts, "
      "the goal rate and its Wilson 95% interval.\n\n",
      st.start_distance, st.distance_jitter, st.angle_jitter, st.goalie_depth, st.trial_cycle_limit,
      st.reset_cycles, st.shard_cycles);
  md +=
      "Strikers (shoot at the model's shot-target, as hard as they can, after dribbling toward "
      "a point slightly across the front of the goal): s1 both models, s2 the stealing model "
      "only, s3 the shot-margin model only, s4 shoot within 17 m, s5 within 25 m. Goalies: g1 "
      "waits for the shot, g2 runs out once the ball is within 24 m, g3 within 35 m (effectively "
      "at once).\n\n";

  md += "## Results\n\n";
  md += in.figure ? std::string("![Figure 2](figure2.png)\n\n")
                  : fmt::format("(The figure could not be drawn: {}.)\n\n", in.figure_error);
  for (const ReportStudy& s : in.studies) {
    const auto [lo, hi] = AttemptRange(s);
    md += fmt::format(
        "### {}\n\n{}\nAttempts per 10,000 cycles: {} to {} (the paper: 95 to 215). Wall time "
        "{:.1f} s.\n\n",
        Title(s), Table(s), lo, hi, s.result.seconds);
  }

  md += "## Outcomes by cause\n\n";
  md +=
      "How each attempt ended (count and share of the cell's attempts): goal; caught before the "
      "shot; caught from the shot directly; caught after a rebound (post or player); wide of the "
      "goal; off a post and out; any other end of play; timeout.\n\n";
  for (const ReportStudy& s : in.studies) {
    md += fmt::format("### {}\n\n{}\n", Title(s), CauseMarkdown(s));
  }

  md += "## Calibration: shot-margin at the decision against the goal rate\n\n";
  md +=
      "Shots grouped by the model's shot-margin (cycles) when the striker decided to shoot, over "
      "all strikers, per goalie: goals/shots, goal rate, Wilson 95% interval (%). A margin below "
      "0 means the ideal goalie cannot reach the shot; \"none\" means no finite margin.\n\n";
  for (const ReportStudy& s : in.studies) {
    md += fmt::format("### {}\n\n{}\n", Title(s), CalibrationMarkdown(s));
  }

  md += "## The paper's findings, tested\n\n";
  md += fmt::format(
      "The evidence is the {} study (the first profile's largest budget); the verdicts on "
      "the other studies follow it. Finding 1 is read twice: strictly (s1 significantly better "
      "than every other strategy everywhere) and tie-aware (s1 never worse by more than {:g} "
      "percentage points), because strategies that make the same decisions play identical "
      "trials and cannot differ. Finding 3 is judged on the distance-threshold sweep{}; the s4 "
      "vs s5 comparison is context only. alpha = {:g}.\n\n",
      Title(p), 100.0 * in.findings.delta,
      in.distance_sweep ? "" : " (not run here, so finding 3 is not tested)", in.findings.alpha);
  md += FindingsMarkdown(pf);
  md += "Verdicts on every study:\n\n| study |";
  for (const Finding& f : pf) md += fmt::format(" finding {} |", f.id);
  md += "\n|---|";
  for (std::size_t k = 0; k < pf.size(); ++k) md += "---|";
  md += "\n";
  for (std::size_t k = 0; k < in.studies.size(); ++k) {
    md += fmt::format("| {} |", Title(in.studies[k]));
    for (const Finding& f : rep.findings[k]) md += fmt::format(" {} |", VerdictName(f.verdict));
    md += "\n";
  }
  md += "\n";

  if (in.distance_sweep) {
    const ReportStudy& sw = *in.distance_sweep;
    const Finding& f3 = pf.back();
    md += fmt::format(
        "### Which distance threshold is best depends on the goalie?\n\nA sweep of "
        "`distance(d)` strikers ({}):\n\n{}\n",
        Title(sw), Table(sw));
    for (const std::string& n : f3.notes) md += fmt::format("- {}\n", n);
    for (const Comparison& c : f3.comparisons) md += fmt::format("  - {}\n", ComparisonText(c));
    md += fmt::format("\nFinding 3 tested on the sweep: **{}**.\n\n", VerdictName(f3.verdict));
  }

  if (in.margin_steal_sweep) {
    const ReportStudy& ms = *in.margin_steal_sweep;
    md += fmt::format(
        "## The margin x steal sweep\n\n`imbbop(margin=M,steal=S)` strikers ({} of them; {}) "
        "against each goalie: goal rates, the best cell in bold, the paper's margin=1, steal=6 "
        "marked †.\n\n",
        ms.config.strikers.size(), Title(ms));
    for (std::size_t g = 0; g < rep.grids.size(); ++g) {
      md += fmt::format("### Against {} `{}`\n\n{}\n", rep.grids[g].goalie,
                        ms.config.goalies[g].ToString(), GridMarkdown(ms, rep.grids[g], g));
    }
  }

  md += in.games_markdown;
  md += "## What differs from the paper\n\n";
  {
    const std::size_t ng = p.config.goalies.size();
    for (std::size_t gi = 0; gi < ng; ++gi) {
      double top = 0.0;
      for (std::size_t si = 0; si < p.config.strikers.size(); ++si) {
        top = std::max(top, p.result.cells[si * ng + gi].goal_rate());
      }
      if (top < 0.25) {
        md += fmt::format(
            "- On {} no striker scores more than {} against {} ({}): this goalie wins most "
            "breakaways here whatever the striker does, so the strategies differ little "
            "there.\n",
            p.profile, Pct(top), p.config.goalies[gi].Label(), p.config.goalies[gi].ToString());
      }
    }
    for (const Finding& f : pf) {
      if (f.verdict != Verdict::kContradicted) continue;
      std::vector<std::string> why;
      for (const Comparison& c : f.comparisons) {
        if (c.against) why.push_back(ComparisonText(c));
      }
      if (why.empty()) why = f.notes;
      md += fmt::format("- Finding {} (\"{}\") does not hold here: {}.\n", f.id, f.claim,
                        fmt::join(why, "; "));
    }
    for (const Finding& f : pf) {
      for (const Comparison& c : f.comparisons) {
        if (c.relation != Relation::kIdenticalTrials || f.id != "1") continue;
        md += fmt::format(
            "- Against {}, {} and {} play identical trials (same decisions): the paper's "
            "strategies are distinct there, ours coincide.\n",
            c.goalie, c.a, c.b);
      }
    }
    if (p.config.params.catchable_area_l > 1.5) {
      md += fmt::format(
          "- On {} the goalie catches within {:g} m (catchable_area_l) and one kick gives the "
          "ball at most {:g} m/cycle: a goalie that runs out meets the striker with a large "
          "catch area against slow shots.\n",
          p.profile, p.config.params.catchable_area_l,
          rcss::MaxKickAccel(p.config.params, 0.0, 0.0));
    }
    const auto [lo, hi] = AttemptRange(p);
    md += fmt::format(
        "- Attempts per 10,000 cycles are {} to {} here against the paper's 95 to 215.\n", lo, hi);
  }
  md +=
      "- The agents are this project's implementations of the behaviours the paper describes "
      "(its text, not CMUnited-99's code, which is not public for the goalie model and the "
      "breakaway): their dribbling, shooting and goalkeeping skills, and so the absolute goal "
      "rates, differ from CMUnited-99's. The paper's Figure 2 is not reproduced in its text, so "
      "only its qualitative findings and its attempt counts can be compared.\n";
  md +=
      "- The simulator is rcssserver 19 with the 1999 values (era1999) or its defaults "
      "(rcss19); rcssserver 5/6 had other details (e.g. no two-leg dash, per-component noise "
      "only), see README.md.\n";
  std::int64_t largest = 0;
  for (const ReportStudy& s : in.studies) largest = std::max(largest, s.config.cycles_per_pairing);
  md += fmt::format(
      "- Budgets here go to {} cycles per pairing, so intervals are far narrower than the "
      "paper's 95 to 215 attempts allowed: differences the paper could not resolve are tested "
      "here.\n",
      largest);
  if (!in.figure) md += fmt::format("- The figure is missing: {}.\n", in.figure_error);
  rep.markdown = std::move(md);

  for (const Finding& f : pf) {
    rep.summary.push_back(
        fmt::format("{} {}: {}{}", f.id, VerdictName(f.verdict), f.claim,
                    f.id == "3" && in.distance_sweep ? " (on the distance-threshold sweep)" : ""));
  }
  if (in.margin_steal_sweep) {
    const ReportStudy& ms = *in.margin_steal_sweep;
    const std::size_t ng = ms.config.goalies.size();
    for (std::size_t g = 0; g < rep.grids.size(); ++g) {
      const ThresholdGrid& t = rep.grids[g];
      rep.summary.push_back(fmt::format(
          "margin x steal sweep, {}: best {} {}{}", t.goalie, ms.config.strikers[t.best].ToString(),
          Pct(ms.result.cells[t.best * ng + g].goal_rate()),
          t.paper < 0 ? std::string()
          : static_cast<std::size_t>(t.paper) == t.best
              ? std::string(" (the paper's)")
              : fmt::format(
                    "; the paper's margin=1, steal=6 {} ({} its interval{})",
                    Pct(t.paper_vs_best.rate_a), t.paper_within_best_ci ? "within" : "outside",
                    t.paper_vs_best.relation == Relation::kWorse ? ", significantly worse" : "")));
    }
  }
  return rep;
}

}  // namespace imbbop::experiment
