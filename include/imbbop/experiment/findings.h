// The paper's findings on the breakaway study, as hypotheses tested on our data.
#pragma once

#include <string>
#include <vector>

#include "imbbop/experiment/breakaway.h"

namespace imbbop::experiment {

// What the data say about one of the paper's claims.
enum class Verdict { kSupported, kContradicted, kNotSignificant };

// "supported", "contradicted" or "not significant".
std::string VerdictName(Verdict v);

// One claim with its verdict and the evidence (markdown, one line per comparison).
struct Finding {
  std::string claim;  // the paper's claim, in its words where possible
  std::string test;   // the test used, in one sentence
  Verdict verdict = Verdict::kNotSignificant;
  std::vector<std::string> evidence;  // the comparisons behind the verdict
};

// The paper's three findings on the Figure 2 study, evaluated on result (which must hold the
// strikers s1..s5 and goalies g1..g3 by label; std::invalid_argument otherwise):
//  1. strategy 1 is better than every other strategy against every goalie;
//  2. a single model (s2 or s3) is sometimes worse than a distance threshold (s4 or s5);
//  3. the better distance threshold depends on the goalie (s4 and s5 swap places).
// Each comparison is a two-sided Fisher exact test of the goal rates; the p-values of a
// finding's family are Holm-adjusted and compared with alpha.
std::vector<Finding> EvaluateFindings(const StudyResult& result, double alpha = 0.05);

}  // namespace imbbop::experiment
