// The paper's findings on the breakaway study, as hypotheses tested on our data. Every finding
// is built from structured comparisons (Comparison); its evidence text is rendered from them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "imbbop/experiment/breakaway.h"

namespace imbbop::experiment {

// What the data say about one of the paper's claims.
enum class Verdict { kSupported, kContradicted, kNotSignificant, kNotTested };

// "supported", "contradicted", "not significant" or "not tested".
std::string VerdictName(Verdict v);

// How strategy a compares with strategy b at one goalie.
enum class Relation {
  kBetter,          // a's goal rate is significantly higher (Holm-adjusted p < alpha)
  kWorse,           // a's goal rate is significantly lower
  kNoDifference,    // not significantly different
  kIdenticalTrials  // a and b played identical trials (same decisions): no test
};

// "better", "worse", "no significant difference", "identical trials (same decisions)".
std::string RelationName(Relation r);

// Whether two cells played identical trials: equal non-zero trial_hash, attempts, goals and
// causes (then their difference is not a tie by chance, and no test applies).
bool IdenticalTrials(const PairingResult& a, const PairingResult& b);

// One comparison of two strategies' goal rates at one goalie.
struct Comparison {
  std::string a, b;                   // striker labels (a is the one the claim is about)
  std::string goalie;                 // goalie label
  int goals_a = 0, attempts_a = 0;    // a's counts
  int goals_b = 0, attempts_b = 0;    // b's counts
  double rate_a = 0.0, rate_b = 0.0;  // goal rates (goals / attempts)
  double p = 1.0;                     // two-sided Fisher exact p-value (1 for identical trials)
  double p_holm = 1.0;                // p Holm-adjusted within the finding's family
  Relation relation = Relation::kNoDifference;  // a relative to b at alpha
  // non-inferiority (tie-aware reading only), from Newcombe intervals of rate_a - rate_b
  double delta = 0.0;         // proportion, the non-inferiority margin (0: not tested)
  double diff_lo = -1.0;      // proportion, one-sided lower (1 - alpha) bound of rate_a - rate_b
  double diff_hi = 1.0;       // proportion, one-sided upper (1 - alpha / m) bound (m: the family)
  bool non_inferior = false;  // diff_lo > -delta: a is not worse than b by more than delta
  bool inferior = false;      // diff_hi < -delta: a is worse than b by more than delta
  bool against = false;       // this comparison goes against the paper's claim
};

// One claim with its verdict and the evidence.
struct Finding {
  std::string id;     // "1", "1-tie-aware", "2", "3"
  std::string claim;  // the paper's claim, in its words where possible
  std::string test;   // the test used and the verdict rule
  Verdict verdict = Verdict::kNotSignificant;
  std::vector<Comparison> comparisons;  // the comparisons behind the verdict
  std::vector<Comparison> context;      // comparisons shown as evidence only (no verdict)
  std::vector<std::string> evidence;    // markdown, one line per comparison, from the above
  std::vector<std::string> notes;       // e.g. identical trials and why they were excluded
};

// How the findings are tested.
struct FindingOptions {
  double alpha = 0.05;  // significance level of every finding (familywise, Holm)
  double delta = 0.02;  // non-inferiority margin of the tie-aware reading (proportion: 2 points)
};

// A comparison as one markdown line, e.g. "g1: s1 40.0% > s2 30.0% (Fisher p = ..., Holm p =
// ...)"; with a non-inferiority margin (delta > 0) it adds the bounds of the difference.
std::string ComparisonText(const Comparison& c);

// The paper's findings on the Figure 2 study, evaluated on result (which must hold the
// strikers s1..s5 and goalies g1..g3 by label; std::invalid_argument otherwise), in order:
//  "1"  strategy 1 is significantly better than every other strategy against every goalie
//       (12 Fisher exact tests, Holm-adjusted; identical-trial pairs excluded);
//  "1-tie-aware" strategy 1 is never worse than another by more than delta (Newcombe);
//  "2"  a single model (s2 or s3) is sometimes worse than a distance threshold (s4 or s5);
//  "3"  the better distance threshold depends on the goalie: kNotTested here, with s4 vs s5
//       as context only (EvaluateThresholdFinding judges it on a sweep).
std::vector<Finding> EvaluateFindings(const StudyResult& result, const FindingOptions& opt = {});

// The same, with finding 3 judged on a distance sweep (EvaluateThresholdFinding) and the
// s4-vs-s5 comparisons of result kept as its context.
std::vector<Finding> EvaluateFindings(const StudyResult& result, const StudyConfig& sweep_config,
                                      const StudyResult& sweep, const FindingOptions& opt = {});

// The best threshold of a sweep against one goalie.
struct BestThreshold {
  std::size_t goalie = 0;   // index into the sweep's goalies
  std::size_t striker = 0;  // index into the sweep's strikers: the highest goal rate (first)
  double rate = 0.0;        // its goal rate
};

// Each goalie's best striker of a sweep (config.goalies order).
std::vector<BestThreshold> BestPerGoalie(const StudyConfig& config, const StudyResult& result);

// Finding 3 on a sweep of distance(d) strikers against two or more goalies: for each goalie a,
// its best threshold against each different best threshold of the other goalies, at a (Fisher
// exact, Holm-adjusted over all such pairs). Supported if the best threshold differs between
// goalies and at every goalie its best is significantly better there than some other goalie's best;
// contradicted if one threshold is best for every goalie; else not significant. Throws
// std::invalid_argument on a shape mismatch or fewer than 2 goalies.
Finding EvaluateThresholdFinding(const StudyConfig& config, const StudyResult& result,
                                 const FindingOptions& opt = {});

// One goalie's margin x steal grid of imbbop(margin=M,steal=S) strikers.
struct ThresholdGrid {
  std::string goalie;                 // goalie label
  std::vector<double> margins;        // cycles, the grid's margin values, ascending
  std::vector<double> steals;         // cycles, the grid's steal values, ascending
  std::vector<int> cell;              // striker index per (margin, steal), row-major; -1: none
  std::size_t best = 0;               // striker index of the highest goal rate
  int paper = -1;                     // striker index of margin=1, steal=6 (-1: not in it)
  bool paper_within_best_ci = false;  // the paper's rate lies in the best's Wilson 95% interval
  Comparison paper_vs_best;           // a = the paper's cell, b = the best (Holm over goalies)
};

// The margin x steal grid per goalie of a study whose strikers are all imbbop(margin,steal)
// (std::invalid_argument otherwise); paper_vs_best is Holm-adjusted over the goalies.
std::vector<ThresholdGrid> MarginStealGrids(const StudyConfig& config, const StudyResult& result,
                                            const FindingOptions& opt = {});

}  // namespace imbbop::experiment
