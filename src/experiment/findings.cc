#include "imbbop/experiment/findings.h"

#include <cstdio>
#include <map>
#include <stdexcept>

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

// one comparison a vs b at goalie g
struct Cmp {
  std::string a, b, g;
  double ra = 0, rb = 0, p = 1, p_holm = 1;
};

std::string Pct(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * r);
  return buf;
}

std::string Pv(double p) {
  char buf[32];
  if (p < 1e-300) return "<1e-300";
  if (p < 1e-4) {
    std::snprintf(buf, sizeof buf, "%.1e", p);
  } else {
    std::snprintf(buf, sizeof buf, "%.4f", p);
  }
  return buf;
}

std::vector<Cmp> Compare(
    const Grid& grid, const std::vector<std::tuple<std::string, std::string, std::string>>& pairs) {
  std::vector<Cmp> out;
  std::vector<double> ps;
  for (const auto& [a, b, g] : pairs) {
    const PairingResult& ca = grid.at(a, g);
    const PairingResult& cb = grid.at(b, g);
    Cmp c{a,
          b,
          g,
          ca.goal_rate(),
          cb.goal_rate(),
          FisherExactTwoSided(ca.goals, ca.attempts, cb.goals, cb.attempts),
          1.0};
    ps.push_back(c.p);
    out.push_back(c);
  }
  const std::vector<double> adj = HolmAdjust(ps);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].p_holm = adj[i];
  return out;
}

std::string Line(const Cmp& c, double alpha) {
  const char* rel = c.p_holm < alpha ? (c.ra > c.rb ? ">" : "<") : "~";
  return c.g + ": " + c.a + " " + Pct(c.ra) + " " + rel + " " + c.b + " " + Pct(c.rb) +
         " (Fisher p = " + Pv(c.p) + ", Holm p = " + Pv(c.p_holm) + ")";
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
  }
  return "?";
}

std::vector<Finding> EvaluateFindings(const StudyResult& result, double alpha) {
  const Grid grid(result);
  const std::vector<std::string> goalies = {"g1", "g2", "g3"};
  std::vector<Finding> out;

  {  // 1. strategy 1 best against every goalie
    Finding f;
    f.claim =
        "When using both models (strategy 1), the striker performs consistently better "
        "than in all other cases regardless of the goalie's strategy.";
    f.test =
        "s1 against each of s2..s5 at each goalie: 12 Fisher exact tests, Holm-adjusted; "
        "supported if s1 is significantly better in all 12, contradicted if any other "
        "strategy is significantly better than s1 somewhere.";
    std::vector<std::tuple<std::string, std::string, std::string>> pairs;
    for (const auto& g : goalies) {
      for (const char* s : {"s2", "s3", "s4", "s5"}) pairs.emplace_back("s1", s, g);
    }
    const auto cmps = Compare(grid, pairs);
    bool all_better = true, any_worse = false;
    for (const Cmp& c : cmps) {
      const bool sig = c.p_holm < alpha;
      all_better = all_better && sig && c.ra > c.rb;
      any_worse = any_worse || (sig && c.ra < c.rb);
      f.evidence.push_back(Line(c, alpha));
    }
    f.verdict = any_worse    ? Verdict::kContradicted
                : all_better ? Verdict::kSupported
                             : Verdict::kNotSignificant;
    out.push_back(f);
  }
  {  // 2. a single model sometimes worse than a distance threshold
    Finding f;
    f.claim =
        "When using only one of the models (strategies 2, 3), the results are sometimes "
        "worse than shooting based just on distance (strategies 4, 5).";
    f.test =
        "each of s2, s3 against each of s4, s5 at each goalie: 12 Fisher exact tests, "
        "Holm-adjusted; supported if some single-model strategy is significantly worse "
        "than some distance strategy, contradicted if it is significantly better in all 12.";
    std::vector<std::tuple<std::string, std::string, std::string>> pairs;
    for (const auto& g : goalies) {
      for (const char* m : {"s2", "s3"}) {
        for (const char* d : {"s4", "s5"}) pairs.emplace_back(m, d, g);
      }
    }
    const auto cmps = Compare(grid, pairs);
    bool some_worse = false, all_better = true;
    for (const Cmp& c : cmps) {
      const bool sig = c.p_holm < alpha;
      some_worse = some_worse || (sig && c.ra < c.rb);
      all_better = all_better && sig && c.ra > c.rb;
      f.evidence.push_back(Line(c, alpha));
    }
    f.verdict = some_worse   ? Verdict::kSupported
                : all_better ? Verdict::kContradicted
                             : Verdict::kNotSignificant;
    out.push_back(f);
  }
  {  // 3. the best distance threshold depends on the goalie
    Finding f;
    f.claim =
        "For any particular goalie strategy some distance threshold performs well; which "
        "one depends on the goalie's strategy.";
    f.test =
        "s4 (17 m) against s5 (25 m) at each goalie: 3 Fisher exact tests, Holm-adjusted; "
        "supported if each is significantly better at some goalie, contradicted if the "
        "same one is significantly better at all three.";
    std::vector<std::tuple<std::string, std::string, std::string>> pairs;
    for (const auto& g : goalies) pairs.emplace_back("s4", "s5", g);
    const auto cmps = Compare(grid, pairs);
    int s4_better = 0, s5_better = 0;
    for (const Cmp& c : cmps) {
      if (c.p_holm < alpha) (c.ra > c.rb ? s4_better : s5_better) += 1;
      f.evidence.push_back(Line(c, alpha));
    }
    f.verdict = (s4_better > 0 && s5_better > 0)     ? Verdict::kSupported
                : (s4_better == 3 || s5_better == 3) ? Verdict::kContradicted
                                                     : Verdict::kNotSignificant;
    out.push_back(f);
  }
  return out;
}

}  // namespace imbbop::experiment
