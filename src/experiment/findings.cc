#include "imbbop/experiment/findings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "imbbop/experiment/stats.h"

namespace imbbop::experiment {
namespace {

// the cells of result by (striker label, goalie label)
class Grid {
 public:
  explicit Grid(const StudyResult& r) {
    for (const PairingResult& c : r.cells) cells_[{c.striker.Label(), c.goalie.Label()}] = &c;
    for (const char* s : {"s1", "s2", "s3", "s4", "s5"}) {
      for (const char* g : {"g1", "g2", "g3"}) {
        if (!cells_.count({s, g})) {
          throw std::invalid_argument(std::string("the study has no cell ") + s + " x " + g +
                                      " (the findings need the paper's 5 x 3 strategies)");
        }
      }
    }
  }
  const PairingResult& at(const std::string& s, const std::string& g) const {
    return *cells_.at({s, g});
  }

 private:
  std::map<std::pair<std::string, std::string>, const PairingResult*> cells_;
};

const std::vector<std::string> kGoalies = {"g1", "g2", "g3"};

std::string Pct(double r) {
  return fmt::format("{:.1f}%", 100.0 * r);
}

std::string Pv(double p) {
  if (p < 1e-300) return "<1e-300";
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

// percentage points, signed
std::string Pts(double d) {
  return fmt::format("{:+.1f}", 100.0 * d);
}

// a against b (their cells), untested
Comparison Make(const PairingResult& a, const PairingResult& b) {
  Comparison c;
  c.a = a.striker.Label();
  c.b = b.striker.Label();
  c.goalie = a.goalie.Label();
  c.goals_a = a.goals;
  c.attempts_a = a.attempts;
  c.goals_b = b.goals;
  c.attempts_b = b.attempts;
  c.rate_a = a.goal_rate();
  c.rate_b = b.goal_rate();
  if (IdenticalTrials(a, b)) {
    c.relation = Relation::kIdenticalTrials;
  } else {
    c.p = FisherExactTwoSided(a.goals, a.attempts, b.goals, b.attempts);
  }
  return c;
}

// Holm over the family's tested comparisons (identical-trial ones are not tested), then each
// relation at alpha
void Test(std::vector<Comparison>& family, double alpha) {
  std::vector<double> ps;
  for (const Comparison& c : family) {
    if (c.relation != Relation::kIdenticalTrials) ps.push_back(c.p);
  }
  const std::vector<double> adj = HolmAdjust(ps);
  std::size_t k = 0;
  for (Comparison& c : family) {
    if (c.relation == Relation::kIdenticalTrials) continue;
    c.p_holm = adj[k++];
    c.relation = c.p_holm >= alpha     ? Relation::kNoDifference
                 : c.rate_a > c.rate_b ? Relation::kBetter
                                       : Relation::kWorse;
  }
}

std::size_t Tested(const std::vector<Comparison>& family) {
  return static_cast<std::size_t>(std::count_if(family.begin(), family.end(), [](const auto& c) {
    return c.relation != Relation::kIdenticalTrials;
  }));
}

// the evidence lines and identical-trial notes of f from its comparisons
void Render(Finding& f, const std::string& excluded_from) {
  f.evidence.clear();
  for (const Comparison& c : f.comparisons) f.evidence.push_back(ComparisonText(c));
  for (const Comparison& c : f.context) f.evidence.push_back("(context) " + ComparisonText(c));
  for (const Comparison& c : f.comparisons) {
    if (c.relation != Relation::kIdenticalTrials) continue;
    f.notes.push_back(fmt::format(
        "{}: {} and {} played identical trials (same decisions, {}/{} each): not a tie by "
        "chance; excluded from {}",
        c.goalie, c.a, c.b, c.goals_a, c.attempts_a, excluded_from));
  }
}

std::vector<Comparison> S1AgainstOthers(const Grid& grid) {
  std::vector<Comparison> out;
  for (const std::string& g : kGoalies) {
    for (const char* s : {"s2", "s3", "s4", "s5"})
      out.push_back(Make(grid.at("s1", g), grid.at(s, g)));
  }
  return out;
}

Finding Strict1(const Grid& grid, const FindingOptions& opt) {
  Finding f;
  f.id = "1";
  f.claim =
      "When using both models (strategy 1), the striker performs consistently better than in "
      "all other cases regardless of the goalie's strategy.";
  f.test = fmt::format(
      "strict reading: s1 against each of s2..s5 at each goalie, two-sided Fisher exact tests, "
      "Holm-adjusted (alpha = {:g}); pairs that played identical trials are not tested and are "
      "excluded from the requirement; supported if s1 is significantly better in every other "
      "comparison, contradicted if any other strategy is significantly better than s1 somewhere.",
      opt.alpha);
  f.comparisons = S1AgainstOthers(grid);
  Test(f.comparisons, opt.alpha);
  bool all_better = Tested(f.comparisons) > 0, any_worse = false;
  for (Comparison& c : f.comparisons) {
    if (c.relation == Relation::kIdenticalTrials) continue;
    all_better = all_better && c.relation == Relation::kBetter;
    any_worse = any_worse || c.relation == Relation::kWorse;
    c.against = c.relation == Relation::kWorse;
  }
  f.verdict = any_worse    ? Verdict::kContradicted
              : all_better ? Verdict::kSupported
                           : Verdict::kNotSignificant;
  Render(f, "the \"significantly better\" requirement");
  return f;
}

Finding TieAware1(const Grid& grid, const FindingOptions& opt) {
  Finding f;
  f.id = "1-tie-aware";
  f.claim =
      "Strategy 1 is never worse than any other strategy, whatever the goalie (the claim read "
      "with ties allowed).";
  f.comparisons = S1AgainstOthers(grid);
  Test(f.comparisons, opt.alpha);
  const std::size_t m = std::max<std::size_t>(1, Tested(f.comparisons));
  const double z_ni = NormalQuantile(1.0 - opt.alpha);
  const double z_inf = NormalQuantile(1.0 - opt.alpha / static_cast<double>(m));
  f.test = fmt::format(
      "tie-aware reading, non-inferiority margin delta = {:g} percentage points: for s1 against "
      "each of s2..s5 at each goalie, Newcombe's hybrid score interval of the difference of goal "
      "rates (s1 minus the other). s1 is non-inferior where the one-sided {:g}% lower bound "
      "exceeds -delta, and inferior where the one-sided upper bound, Bonferroni-adjusted over "
      "the {} tested comparisons, is below -delta. Supported if s1 is non-inferior in every "
      "comparison (an intersection-union test: level alpha = {:g} without adjustment), "
      "contradicted if it is inferior in any, else not significant. Pairs that played identical "
      "trials have a difference of exactly 0 and count as non-inferior.",
      100.0 * opt.delta, 100.0 * (1.0 - opt.alpha), m, opt.alpha);
  bool all_ni = true, any_inf = false;
  for (Comparison& c : f.comparisons) {
    c.delta = opt.delta;
    if (c.relation == Relation::kIdenticalTrials) {
      c.diff_lo = c.diff_hi = 0.0;
      c.non_inferior = true;
      continue;
    }
    c.diff_lo = NewcombeDifference(c.goals_a, c.attempts_a, c.goals_b, c.attempts_b, z_ni).lo;
    c.diff_hi = NewcombeDifference(c.goals_a, c.attempts_a, c.goals_b, c.attempts_b, z_inf).hi;
    c.non_inferior = c.diff_lo > -opt.delta;
    c.inferior = c.diff_hi < -opt.delta;
    c.against = c.inferior;
    all_ni = all_ni && c.non_inferior;
    any_inf = any_inf || c.inferior;
  }
  f.verdict = any_inf  ? Verdict::kContradicted
              : all_ni ? Verdict::kSupported
                       : Verdict::kNotSignificant;
  Render(f, "the test (non-inferior by construction)");
  return f;
}

Finding Single2(const Grid& grid, const FindingOptions& opt) {
  Finding f;
  f.id = "2";
  f.claim =
      "When using only one of the models (strategies 2, 3), the results are sometimes worse "
      "than shooting based just on distance (strategies 4, 5).";
  f.test = fmt::format(
      "each of s2, s3 against each of s4, s5 at each goalie: two-sided Fisher exact tests, "
      "Holm-adjusted (alpha = {:g}; identical-trial pairs not tested); supported if some "
      "single-model strategy is significantly worse than some distance strategy, contradicted "
      "if it is significantly better in every tested comparison.",
      opt.alpha);
  for (const std::string& g : kGoalies) {
    for (const char* m : {"s2", "s3"}) {
      for (const char* d : {"s4", "s5"})
        f.comparisons.push_back(Make(grid.at(m, g), grid.at(d, g)));
    }
  }
  Test(f.comparisons, opt.alpha);
  bool some_worse = false, all_better = Tested(f.comparisons) > 0;
  for (Comparison& c : f.comparisons) {
    if (c.relation == Relation::kIdenticalTrials) continue;
    some_worse = some_worse || c.relation == Relation::kWorse;
    all_better = all_better && c.relation == Relation::kBetter;
    c.against = c.relation == Relation::kBetter;
  }
  f.verdict = some_worse   ? Verdict::kSupported
              : all_better ? Verdict::kContradicted
                           : Verdict::kNotSignificant;
  Render(f, "the \"significantly better\" requirement");
  return f;
}

// s4 vs s5 at each goalie, as context for finding 3
std::vector<Comparison> S4S5(const Grid& grid, const FindingOptions& opt) {
  std::vector<Comparison> out;
  for (const std::string& g : kGoalies) out.push_back(Make(grid.at("s4", g), grid.at("s5", g)));
  Test(out, opt.alpha);
  return out;
}

void CheckShape(const StudyConfig& config, const StudyResult& result) {
  if (result.cells.size() != config.strikers.size() * config.goalies.size() ||
      config.strikers.empty()) {
    throw std::invalid_argument(
        fmt::format("sweep result has {} cells, the config {} strikers x {} goalies",
                    result.cells.size(), config.strikers.size(), config.goalies.size()));
  }
}

}  // namespace

std::string VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kSupported:
      return "supported";
    case Verdict::kContradicted:
      return "contradicted";
    case Verdict::kNotSignificant:
      return "not significant";
    case Verdict::kNotTested:
      return "not tested";
  }
  return "?";
}

std::string RelationName(Relation r) {
  switch (r) {
    case Relation::kBetter:
      return "better";
    case Relation::kWorse:
      return "worse";
    case Relation::kNoDifference:
      return "no significant difference";
    case Relation::kIdenticalTrials:
      return "identical trials (same decisions)";
  }
  return "?";
}

bool IdenticalTrials(const PairingResult& a, const PairingResult& b) {
  return a.trial_hash != 0 && a.trial_hash == b.trial_hash && a.attempts == b.attempts &&
         a.goals == b.goals && a.causes == b.causes;
}

std::string ComparisonText(const Comparison& c) {
  if (c.relation == Relation::kIdenticalTrials) {
    return fmt::format("{}: {} {} = {} {}: identical trials (same decisions), not tested", c.goalie,
                       c.a, Pct(c.rate_a), c.b, Pct(c.rate_b));
  }
  const char* rel = c.relation == Relation::kBetter  ? ">"
                    : c.relation == Relation::kWorse ? "<"
                                                     : "~";
  std::string out = fmt::format("{}: {} {} {} {} {} (Fisher p = {}, Holm p = {})", c.goalie, c.a,
                                Pct(c.rate_a), rel, c.b, Pct(c.rate_b), Pv(c.p), Pv(c.p_holm));
  if (c.delta > 0.0) {
    out += fmt::format("; difference {} points, bounds [{}, {}] against -{:g}: {}",
                       Pts(c.rate_a - c.rate_b), Pts(c.diff_lo), Pts(c.diff_hi), 100.0 * c.delta,
                       c.non_inferior ? "non-inferior"
                       : c.inferior   ? "inferior"
                                      : "inconclusive");
  }
  return out;
}

std::vector<Finding> EvaluateFindings(const StudyResult& result, const FindingOptions& opt) {
  const Grid grid(result);
  std::vector<Finding> out;
  out.push_back(Strict1(grid, opt));
  out.push_back(TieAware1(grid, opt));
  out.push_back(Single2(grid, opt));
  Finding f;
  f.id = "3";
  f.claim =
      "For any particular goalie strategy some distance threshold performs well; which one "
      "depends on the goalie's strategy.";
  f.test =
      "judged on a sweep of distance thresholds, which was not run for this study; s4 (17 m) "
      "against s5 (25 m) is shown as context only (two thresholds cannot show which is best).";
  f.verdict = Verdict::kNotTested;
  f.context = S4S5(grid, opt);
  Render(f, "");
  out.push_back(std::move(f));
  return out;
}

std::vector<Finding> EvaluateFindings(const StudyResult& result, const StudyConfig& sweep_config,
                                      const StudyResult& sweep, const FindingOptions& opt) {
  std::vector<Finding> out = EvaluateFindings(result, opt);
  Finding f = EvaluateThresholdFinding(sweep_config, sweep, opt);
  f.context = std::move(out.back().context);
  for (const Comparison& c : f.context) f.evidence.push_back("(context) " + ComparisonText(c));
  out.back() = std::move(f);
  return out;
}

std::vector<BestThreshold> BestPerGoalie(const StudyConfig& config, const StudyResult& result) {
  CheckShape(config, result);
  const std::size_t ng = config.goalies.size();
  std::vector<BestThreshold> out;
  for (std::size_t g = 0; g < ng; ++g) {
    BestThreshold b{g, 0, result.cells[g].goal_rate()};
    for (std::size_t s = 1; s < config.strikers.size(); ++s) {
      const double r = result.cells[s * ng + g].goal_rate();
      if (r > b.rate) b = {g, s, r};
    }
    out.push_back(b);
  }
  return out;
}

Finding EvaluateThresholdFinding(const StudyConfig& config, const StudyResult& result,
                                 const FindingOptions& opt) {
  CheckShape(config, result);
  const std::size_t ng = config.goalies.size();
  if (ng < 2) throw std::invalid_argument("finding 3 needs a sweep against 2 or more goalies");
  const std::vector<BestThreshold> best = BestPerGoalie(config, result);
  Finding f;
  f.id = "3";
  f.claim =
      "For any particular goalie strategy some distance threshold performs well; which one "
      "depends on the goalie's strategy.";
  f.test = fmt::format(
      "on the sweep of {} distance thresholds: each goalie's best threshold (highest goal "
      "rate) against each different best threshold of the other goalies, at that goalie, two-sided "
      "Fisher exact tests Holm-adjusted over all such pairs (alpha = {:g}); supported if the "
      "best threshold differs between goalies and at every goalie its best is significantly "
      "better there than some other goalie's best, contradicted if one threshold is best for "
      "every goalie, else not significant.",
      config.strikers.size(), opt.alpha);
  for (std::size_t a = 0; a < ng; ++a) {
    // each other best threshold once (two goalies may share one)
    std::vector<std::size_t> seen;
    for (std::size_t b = 0; b < ng; ++b) {
      const std::size_t other = best[b].striker;
      if (other == best[a].striker || std::count(seen.begin(), seen.end(), other) > 0) continue;
      seen.push_back(other);
      f.comparisons.push_back(
          Make(result.cells[best[a].striker * ng + a], result.cells[other * ng + a]));
    }
  }
  for (const BestThreshold& b : best) {
    f.notes.push_back(fmt::format("against {} the best threshold is {} ({})",
                                  config.goalies[b.goalie].Label(),
                                  config.strikers[b.striker].Label(), Pct(b.rate)));
  }
  if (f.comparisons.empty()) {
    f.verdict = Verdict::kContradicted;
    f.notes.push_back(fmt::format("{} is the best threshold against every goalie",
                                  config.strikers[best[0].striker].Label()));
  } else {
    Test(f.comparisons, opt.alpha);
    bool every = true;
    for (std::size_t a = 0; a < ng; ++a) {
      const std::string g = config.goalies[a].Label();
      bool some = false;
      for (const Comparison& c : f.comparisons) {
        some = some || (c.goalie == g && c.relation == Relation::kBetter);
      }
      every = every && some;
    }
    f.verdict = every ? Verdict::kSupported : Verdict::kNotSignificant;
  }
  for (Comparison& c : f.comparisons) c.against = c.relation == Relation::kWorse;
  Render(f, "the requirement");
  return f;
}

std::vector<ThresholdGrid> MarginStealGrids(const StudyConfig& config, const StudyResult& result,
                                            const FindingOptions& opt) {
  CheckShape(config, result);
  std::vector<double> margins, steals;
  for (const agent::StrategySpec& s : config.strikers) {
    if (s.name != "imbbop" || !s.params.count("margin") || !s.params.count("steal")) {
      throw std::invalid_argument("a margin x steal grid needs imbbop strikers, got " +
                                  s.ToString());
    }
    margins.push_back(s.params.at("margin"));
    steals.push_back(s.params.at("steal"));
  }
  const auto unique = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  unique(margins);
  unique(steals);
  const std::size_t ng = config.goalies.size();
  std::vector<ThresholdGrid> out;
  std::vector<Comparison> family;  // the paper's cell against the best, one per goalie
  for (std::size_t g = 0; g < ng; ++g) {
    ThresholdGrid t;
    t.goalie = config.goalies[g].Label();
    t.margins = margins;
    t.steals = steals;
    t.cell.assign(margins.size() * steals.size(), -1);
    for (std::size_t i = 0; i < config.strikers.size(); ++i) {
      const auto& p = config.strikers[i].params;
      const auto mi =
          std::lower_bound(margins.begin(), margins.end(), p.at("margin")) - margins.begin();
      const auto si =
          std::lower_bound(steals.begin(), steals.end(), p.at("steal")) - steals.begin();
      t.cell[static_cast<std::size_t>(mi) * steals.size() + static_cast<std::size_t>(si)] =
          static_cast<int>(i);
      if (result.cells[i * ng + g].goal_rate() > result.cells[t.best * ng + g].goal_rate()) {
        t.best = i;
      }
      if (p.at("margin") == 1.0 && p.at("steal") == 6.0) t.paper = static_cast<int>(i);
    }
    if (t.paper >= 0) {
      const PairingResult& pc = result.cells[static_cast<std::size_t>(t.paper) * ng + g];
      const PairingResult& bc = result.cells[t.best * ng + g];
      const Interval w = Wilson(bc.goals, bc.attempts);
      t.paper_within_best_ci = pc.goal_rate() >= w.lo && pc.goal_rate() <= w.hi;
      t.paper_vs_best = Make(pc, bc);
      family.push_back(t.paper_vs_best);
    }
    out.push_back(std::move(t));
  }
  Test(family, opt.alpha);
  std::size_t k = 0;
  for (ThresholdGrid& t : out) {
    if (t.paper >= 0) t.paper_vs_best = family[k++];
  }
  return out;
}

}  // namespace imbbop::experiment
