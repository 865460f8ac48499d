// Statistics for trial results: confidence intervals for a success rate and tests that compare
// two rates (goals / attempts per cell, pairwise), with a multiple-comparison correction.
// Pure functions; bad input throws std::invalid_argument.
#pragma once

#include <vector>

namespace imbbop::experiment {

// A closed interval [lo, hi] of proportions.
struct Interval {
  double lo = 0.0;
  double hi = 1.0;
};

// Wilson score interval for successes / trials at two-sided normal quantile z (default: 95%);
// {0, 1} for trials == 0; throws unless 0 <= successes <= trials and z > 0 is finite.
Interval Wilson(int successes, int trials, double z = 1.959963984540054);

// Newcombe's hybrid score interval (his method 10, from two Wilson intervals at z) of the
// difference of proportions s1/n1 - s2/n2, within [-1, 1]; {-1, 1} if n1 or n2 is 0; throws as
// Wilson does.
Interval NewcombeDifference(int s1, int n1, int s2, int n2, double z = 1.959963984540054);

// Standard normal cumulative distribution function P(Z <= x).
double NormalCdf(double x);

// Standard normal quantile (inverse of NormalCdf) for p in (0, 1), to ~2e-15 relative (Acklam's
// rational approximation plus one Halley step); throws for p outside (0, 1).
double NormalQuantile(double p);

// Result of comparing two proportions s1/n1 and s2/n2.
struct ProportionTest {
  double p1 = 0.0;       // s1 / n1 (0 if n1 == 0)
  double p2 = 0.0;       // s2 / n2 (0 if n2 == 0)
  double diff = 0.0;     // p1 - p2
  double z = 0.0;        // pooled z statistic (0 when undefined)
  double p_value = 1.0;  // two-sided (1 when undefined)
};

// Two-sided pooled two-proportion z-test; z = 0, p_value = 1 when n1 or n2 is 0 or the pooled
// proportion is 0 or 1; throws unless 0 <= s <= n for both.
ProportionTest TwoProportionZ(int s1, int n1, int s2, int n2);

// Two-sided Fisher exact test p-value for the 2x2 table [[s1, n1-s1], [s2, n2-s2]]: the sum of
// the hypergeometric probabilities <= the observed one (relative tolerance 1e-7, as R does).
// Exact at any size (no z-test fallback): log-probabilities from log-gamma in long double
// (std::lgamma; its reentrant lgammal_r on glibc), summed only over the part of the support that
// adds to the result (O(sqrt(n)) terms), so n1 + n2 up to ~10^9 neither overflows nor takes long
// (10^7: ~10 ms); results below ~1e-308 underflow to 0.
// Throws unless 0 <= s <= n for both.
double FisherExactTwoSided(int s1, int n1, int s2, int n2);

// Holm-Bonferroni adjusted p-values (step-down, monotone, capped at 1), in the input order;
// throws if a p-value is not in [0, 1].
std::vector<double> HolmAdjust(std::vector<double> p_values);

}  // namespace imbbop::experiment
