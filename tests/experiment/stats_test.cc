// Statistics against published values and independently computed references.
//
// References marked "mpmath" were computed in Python with mpmath at 50 significant digits:
// the Wilson interval from its closed form with z = sqrt(2) erfinv(0.95), normal quantiles as
// sqrt(2) erfinv(2p - 1) (or findroot on ncdf for the far tail), NormalCdf as mp.ncdf. Fisher
// references marked "exact" sum C(n1, k) C(n2, K - k) / C(N, K) over the whole support in exact
// rational arithmetic (fractions.Fraction, math.comb) with R's inclusion rule (<= observed
// * (1 + 1e-7)); those marked "mpmath, full support" use the pmf's ratio recurrence at 50 digits
// over every k of the support (no truncation, no log-gamma).
#include "imbbop/experiment/stats.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace imbbop::experiment {
namespace {

TEST(StatsWilson, PublishedValues) {
  // the three values quoted in the literature (4 decimals)
  Interval i = Wilson(0, 10);
  EXPECT_EQ(i.lo, 0.0);
  EXPECT_NEAR(i.hi, 0.2775, 5e-5);
  i = Wilson(5, 10);
  EXPECT_NEAR(i.lo, 0.2366, 5e-5);
  EXPECT_NEAR(i.hi, 0.7634, 5e-5);
  i = Wilson(81, 263);
  EXPECT_NEAR(i.lo, 0.2553, 5e-5);
  EXPECT_NEAR(i.hi, 0.3662, 5e-5);
}

TEST(StatsWilson, MatchesHighPrecisionReferences) {
  struct Case {
    int s, n;
    double lo, hi;  // mpmath
  };
  const Case cases[] = {
      {0, 10, 0.0, 0.27753279986288925},
      {5, 10, 0.23659309051256398, 0.76340690948743602},
      {81, 263, 0.25528851987827423, 0.36620957698280007},
      {1, 1, 0.20654931437723739, 1.0},
      {10, 10, 0.72246720013711075, 1.0},
      {3, 100, 0.010254524024038922, 0.084519364290527621},
      {950, 1000, 0.9346861797557492, 0.96186973760725119},
      {4700, 10000, 0.4602312271720255, 0.4797918127302151},
      {0, 1, 0.0, 0.79345068562276261},
  };
  for (const Case& c : cases) {
    const Interval i = Wilson(c.s, c.n);
    EXPECT_NEAR(i.lo, c.lo, 1e-12) << c.s << "/" << c.n;
    EXPECT_NEAR(i.hi, c.hi, 1e-12) << c.s << "/" << c.n;
  }
}

TEST(StatsWilson, EdgeCasesAndShape) {
  const Interval none = Wilson(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
  // symmetric: s/n and (n-s)/n mirror each other
  const Interval a = Wilson(7, 40), b = Wilson(33, 40);
  EXPECT_NEAR(a.lo, 1.0 - b.hi, 1e-15);
  EXPECT_NEAR(a.hi, 1.0 - b.lo, 1e-15);
  // a larger z gives a wider interval containing the narrower one
  const Interval w99 = Wilson(7, 40, NormalQuantile(0.995));
  EXPECT_LT(w99.lo, a.lo);
  EXPECT_GT(w99.hi, a.hi);
  // huge counts neither overflow nor leave [0, 1]
  const Interval big = Wilson(1, 2'000'000'000);
  EXPECT_GE(big.lo, 0.0);
  EXPECT_LT(big.hi, 1e-8);
}

// Newcombe (1998), "Interval estimation for the difference between independent proportions",
// Table II, method 10 (to 4 decimals)
TEST(StatsNewcombe, PublishedValues) {
  const Interval a = NewcombeDifference(56, 70, 48, 80);
  EXPECT_NEAR(a.lo, 0.0524, 5e-5);
  EXPECT_NEAR(a.hi, 0.3339, 5e-5);
  const Interval b = NewcombeDifference(9, 10, 3, 10);
  EXPECT_NEAR(b.lo, 0.1705, 5e-5);
  EXPECT_NEAR(b.hi, 0.8090, 5e-5);
  // antisymmetric in the two groups; no data: the whole range
  const Interval r = NewcombeDifference(48, 80, 56, 70);
  EXPECT_NEAR(r.lo, -a.hi, 1e-15);
  EXPECT_NEAR(r.hi, -a.lo, 1e-15);
  const Interval none = NewcombeDifference(0, 0, 3, 10);
  EXPECT_EQ(none.lo, -1.0);
  EXPECT_EQ(none.hi, 1.0);
  EXPECT_THROW(NewcombeDifference(11, 10, 3, 10), std::invalid_argument);
}

TEST(StatsWilson, RejectsBadInput) {
  EXPECT_THROW(Wilson(-1, 10), std::invalid_argument);
  EXPECT_THROW(Wilson(11, 10), std::invalid_argument);
  EXPECT_THROW(Wilson(0, -1), std::invalid_argument);
  EXPECT_THROW(Wilson(1, 10, 0.0), std::invalid_argument);
  EXPECT_THROW(Wilson(1, 10, -1.96), std::invalid_argument);
  EXPECT_THROW(Wilson(1, 10, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(StatsNormal, QuantileKnownValues) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-9);
  EXPECT_NEAR(NormalQuantile(0.975), 1.9599639845400542, 1e-14);  // mpmath
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
  EXPECT_NEAR(NormalQuantile(0.001), -3.0902323061678135, 1e-13);   // mpmath
  EXPECT_NEAR(NormalQuantile(0.3), -0.52440051270804078, 1e-14);    // mpmath
  EXPECT_NEAR(NormalQuantile(1e-10), -6.3613409024040562, 1e-12);   // mpmath
  EXPECT_NEAR(NormalQuantile(0.999999), 4.7534243088228989, 1e-9);  // 1 - p has 1e-17 error
  EXPECT_NEAR(NormalQuantile(1e-20), -9.2623400897984076, 1e-12);   // mpmath findroot
  EXPECT_NEAR(NormalQuantile(1e-300), -37.047096299361199, 1e-11);  // mpmath findroot
  EXPECT_EQ(NormalQuantile(0.75), -NormalQuantile(0.25));           // both exact in binary
  EXPECT_NEAR(NormalQuantile(0.025), -NormalQuantile(0.975), 1e-14);
}

TEST(StatsNormal, CdfKnownValuesAndRoundTrip) {
  EXPECT_EQ(NormalCdf(0.0), 0.5);
  EXPECT_NEAR(NormalCdf(1.959963984540054), 0.975, 1e-15);
  EXPECT_NEAR(NormalCdf(0.5), 0.6914624612740131, 1e-15);              // mpmath
  EXPECT_NEAR(NormalCdf(-3.0), 0.0013498980316300945, 1e-17);          // mpmath
  EXPECT_NEAR(NormalCdf(5.0), 0.99999971334842812, 1e-15);             // mpmath
  EXPECT_NEAR(NormalCdf(-10.0) / 7.6198530241605261e-24, 1.0, 1e-13);  // mpmath, relative
  for (double p = 0.0005; p < 1.0; p += 0.0123) {
    EXPECT_NEAR(NormalCdf(NormalQuantile(p)), p, 1e-15 + 1e-13 * p) << p;
  }
}

TEST(StatsNormal, QuantileRejectsOutsideTheOpenInterval) {
  EXPECT_THROW(NormalQuantile(0.0), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(1.0), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(-0.1), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(StatsTwoProportionZ, HandComputedExample) {
  // 45/100 vs 30/100: pooled 0.375, se = sqrt(0.375 * 0.625 * (1/100 + 1/100)) = sqrt(0.0046875),
  // z = 0.15 / se = sqrt(4.8) = 2.19089..., two-sided p = erfc(z / sqrt 2) = 0.0284597...
  const ProportionTest t = TwoProportionZ(45, 100, 30, 100);
  EXPECT_DOUBLE_EQ(t.p1, 0.45);
  EXPECT_DOUBLE_EQ(t.p2, 0.30);
  EXPECT_NEAR(t.diff, 0.15, 1e-15);
  EXPECT_NEAR(t.z, std::sqrt(4.8), 1e-12);
  EXPECT_NEAR(t.p_value, 0.028459736916310, 1e-12);
  // swapping the groups flips the sign only
  const ProportionTest s = TwoProportionZ(30, 100, 45, 100);
  EXPECT_NEAR(s.z, -t.z, 1e-15);
  EXPECT_DOUBLE_EQ(s.p_value, t.p_value);
}

TEST(StatsTwoProportionZ, UndefinedCasesGiveZeroAndOne) {
  for (const auto& [s1, n1, s2, n2] :
       {std::array{0, 0, 3, 10}, std::array{3, 10, 0, 0}, std::array{0, 10, 0, 20},
        std::array{10, 10, 20, 20}, std::array{0, 0, 0, 0}}) {
    const ProportionTest t = TwoProportionZ(s1, n1, s2, n2);
    EXPECT_EQ(t.z, 0.0) << s1 << "/" << n1 << " " << s2 << "/" << n2;
    EXPECT_EQ(t.p_value, 1.0);
  }
  EXPECT_DOUBLE_EQ(TwoProportionZ(0, 0, 3, 10).p2, 0.3);
  EXPECT_EQ(TwoProportionZ(5, 10, 5, 10).p_value, 1.0);
}

TEST(StatsTwoProportionZ, RejectsBadCounts) {
  EXPECT_THROW(TwoProportionZ(-1, 10, 1, 10), std::invalid_argument);
  EXPECT_THROW(TwoProportionZ(1, 10, 11, 10), std::invalid_argument);
  EXPECT_THROW(TwoProportionZ(1, -1, 1, 10), std::invalid_argument);
}

TEST(StatsFisher, KnownValues) {
  // Fisher's tea-tasting experiment: 3 of 4 cups right, p = 34/70
  EXPECT_NEAR(FisherExactTwoSided(3, 4, 1, 4), 0.4857, 5e-5);
  EXPECT_NEAR(FisherExactTwoSided(3, 4, 1, 4), 34.0 / 70.0, 1e-13);
  // [[1, 9], [11, 3]] (the Wikipedia example)
  EXPECT_NEAR(FisherExactTwoSided(1, 10, 11, 14), 0.002759, 5e-7);
}

TEST(StatsFisher, MatchesExactReferences) {
  struct Case {
    int s1, n1, s2, n2;
    double p;  // exact
  };
  const Case cases[] = {
      {3, 4, 1, 4, 0.48571428571428571},
      {1, 10, 11, 14, 0.0027594561852200835},
      {0, 5, 5, 5, 0.0079365079365079365},  // 2 / C(10, 5)
      {10, 20, 10, 20, 1.0},
      {45, 100, 30, 100, 0.040534006514982609},
      {7, 12, 2, 15, 0.036918382913806255},
      {0, 3, 0, 5, 1.0},
      {600, 1000, 400, 1000, 4.2999524250478665e-19},
      {5200, 10000, 5000, 10000, 0.0048787957689068291},
  };
  for (const Case& c : cases) {
    const double p = FisherExactTwoSided(c.s1, c.n1, c.s2, c.n2);
    EXPECT_NEAR(p / c.p, 1.0, 1e-9) << c.s1 << "/" << c.n1 << " vs " << c.s2 << "/" << c.n2;
    // the test does not depend on which group is first, nor on success vs failure
    EXPECT_NEAR(FisherExactTwoSided(c.s2, c.n2, c.s1, c.n1) / c.p, 1.0, 1e-9);
    EXPECT_NEAR(FisherExactTwoSided(c.n1 - c.s1, c.n1, c.n2 - c.s2, c.n2) / c.p, 1.0, 1e-9);
  }
}

TEST(StatsFisher, LargeSamplesStayExactAndFast) {
  // mpmath, full support
  EXPECT_NEAR(FisherExactTwoSided(101000, 200000, 99000, 200000) / 2.5912969440008353e-10, 1.0,
              1e-8);
  EXPECT_NEAR(FisherExactTwoSided(1000, 1000000, 1100, 1000000) / 0.030633077741938639, 1.0, 1e-8);
  // ten million trials: finite, in (0, 1], close to the z-test where that is accurate, quick
  const auto start = std::chrono::steady_clock::now();
  const double p = FisherExactTwoSided(5'001'000, 10'000'000, 4'999'000, 10'000'000);
  const double z = TwoProportionZ(5'001'000, 10'000'000, 4'999'000, 10'000'000).p_value;
  EXPECT_GT(p, 0.0);
  EXPECT_LE(p, 1.0);
  EXPECT_NEAR(p / z, 1.0, 1e-3);
  EXPECT_EQ(FisherExactTwoSided(5'000'000, 10'000'000, 5'000'000, 10'000'000), 1.0);
  EXPECT_LT(FisherExactTwoSided(10'000'000, 10'000'000, 0, 10'000'000), 1e-300);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0);
}

TEST(StatsFisher, DegenerateTablesAndBadInput) {
  EXPECT_EQ(FisherExactTwoSided(0, 0, 0, 0), 1.0);
  EXPECT_EQ(FisherExactTwoSided(0, 0, 3, 7), 1.0);
  EXPECT_EQ(FisherExactTwoSided(0, 10, 0, 10), 1.0);
  EXPECT_EQ(FisherExactTwoSided(10, 10, 10, 10), 1.0);
  EXPECT_THROW(FisherExactTwoSided(-1, 4, 1, 4), std::invalid_argument);
  EXPECT_THROW(FisherExactTwoSided(5, 4, 1, 4), std::invalid_argument);
  EXPECT_THROW(FisherExactTwoSided(1, 4, 1, -4), std::invalid_argument);
}

TEST(StatsHolm, Example) {
  // R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02
  const std::vector<double> adj = HolmAdjust({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_NEAR(adj[0], 0.03, 1e-15);
  EXPECT_NEAR(adj[1], 0.06, 1e-15);
  EXPECT_NEAR(adj[2], 0.06, 1e-15);
  EXPECT_NEAR(adj[3], 0.02, 1e-15);
}

TEST(StatsHolm, CapsAtOneKeepsTiesAndEmpty) {
  EXPECT_EQ(HolmAdjust({0.6, 0.9}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(HolmAdjust({0.2, 0.2, 0.2}), (std::vector<double>{3 * 0.2, 3 * 0.2, 3 * 0.2}));
  EXPECT_EQ(HolmAdjust({0.0, 1.0}), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(HolmAdjust({0.04}), (std::vector<double>{0.04}));
  EXPECT_TRUE(HolmAdjust({}).empty());
}

TEST(StatsHolm, RejectsValuesOutsideZeroOne) {
  EXPECT_THROW(HolmAdjust({0.1, 1.5}), std::invalid_argument);
  EXPECT_THROW(HolmAdjust({-0.01}), std::invalid_argument);
  EXPECT_THROW(HolmAdjust({std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
}

}  // namespace
}  // namespace imbbop::experiment
