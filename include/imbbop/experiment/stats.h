// Statistics for trial results: confidence intervals for a success rate and tests that compare
// two rates (goals / attempts per cell, pairwise), with a multiple-comparison correction.
// Pure functions; bad input throws std::invalid_argument.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace imbbop::experiment {

// A closed interval [lo, hi]: of proportions, or of whatever the function returning it says.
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

// Regularized incomplete beta function I_x(a, b) for a, b > 0 and x in [0, 1] (Lentz's
// continued fraction, ~1e-14 absolute); throws for arguments outside those ranges.
double RegularizedBeta(double x, double a, double b);

// Regularized lower incomplete gamma function P(a, x) for a > 0, x >= 0 (series or continued
// fraction, ~1e-14 absolute); throws for arguments outside those ranges.
double RegularizedGammaP(double a, double x);

// Student's t cumulative distribution function P(T <= t) with df > 0 degrees of freedom (df may
// be fractional, as Welch's is); throws unless df > 0 and t is not NaN.
double StudentTCdf(double t, double df);

// Student's t quantile (inverse of StudentTCdf) for p in (0, 1), to ~1e-12 relative; throws for
// p outside (0, 1) or df <= 0.
double StudentTQuantile(double p, double df);

// A sample's size, mean and standard deviation (n - 1 in the denominator; 0 when n < 2).
struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0;  // 0 when n == 0
  double sd = 0.0;
};

// The summary of xs (two-pass, so large samples keep precision).
SampleSummary Summarize(const std::vector<double>& xs);

// The t-based confidence interval of a mean at level (two-sided): mean ± t_{(1+level)/2, n-1}
// sd / sqrt(n); {-inf, +inf} when n < 2; throws unless 0 < level < 1.
Interval MeanInterval(const SampleSummary& s, double level = 0.95);

// Welch's unequal-variances t-test of mean(a) - mean(b).
struct WelchTest {
  double diff = 0.0;       // mean(a) - mean(b)
  double se = 0.0;         // sqrt(sd_a^2 / n_a + sd_b^2 / n_b)
  double t = 0.0;          // diff / se (±inf if se == 0 and diff != 0, 0 if both are 0)
  double df = 0.0;         // Welch-Satterthwaite degrees of freedom (n_a + n_b - 2 if se == 0)
  double p_two = 1.0;      // two-sided p-value
  double p_greater = 0.5;  // one-sided p-value for the alternative mean(a) > mean(b)
  double p_less = 0.5;     // one-sided p-value for the alternative mean(a) < mean(b)
};

// Welch's t-test from two samples' summaries; throws unless both have n >= 2.
WelchTest Welch(const SampleSummary& a, const SampleSummary& b);

// The Mann-Whitney U test of a against b.
struct MannWhitneyTest {
  double u = 0.0;          // U of a: pairs (x in a, y in b) with x > y, plus half the ties
  double z = 0.0;          // normal score of the greater alternative (continuity-corrected)
  double p_greater = 0.5;  // one-sided p-value: a tends to be larger than b
  double p_two = 1.0;      // two-sided p-value
};

// Mann-Whitney U with the normal approximation, the tie correction of the variance and a
// continuity correction of 0.5 (scipy's mannwhitneyu(method="asymptotic") and R's
// wilcox.test(exact = FALSE, correct = TRUE) compute the same); p-values 1 (and 0.5 one-sided)
// when every value is tied; throws if a or b is empty or holds a NaN.
MannWhitneyTest MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

// P(X <= k) for X ~ Poisson(mu), mu >= 0 (1 for k >= 0 when mu == 0, 0 for k < 0); throws for
// mu < 0 or NaN.
double PoissonCdf(std::int64_t k, double mu);

// The exact (Garwood) one-sided upper confidence bound at level on a Poisson mean, given k >= 0
// observed events: the mu with P(X <= k; mu) = 1 - level (k = 0: -ln(1 - level)); throws unless
// k >= 0 and 0 < level < 1.
double PoissonUpper(std::int64_t k, double level = 0.95);

// The exact one-sided lower bound: the mu with P(X >= k; mu) = 1 - level (0 for k = 0).
double PoissonLower(std::int64_t k, double level = 0.95);

}  // namespace imbbop::experiment
