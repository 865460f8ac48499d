#include "imbbop/experiment/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace imbbop::experiment {
namespace {

constexpr double kSqrt2 = 1.4142135623730950488;
constexpr double kSqrt2Pi = 2.5066282746310005024;

void CheckCounts(int s, int n, const char* what) {
  if (n < 0 || s < 0 || s > n) {
    throw std::invalid_argument(std::string(what) + ": need 0 <= successes <= trials, got " +
                                std::to_string(s) + " / " + std::to_string(n));
  }
}

// Acklam's rational approximation of the lower-tail quantile, relative error < 1.15e-9.
double AcklamQuantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double q = p - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

// log(v!) in long double. glibc's lgamma writes the global signgam (a data race when trials are
// analysed on several threads), so use its reentrant form there.
long double LogFactorial(std::int64_t v) {
  const long double x = static_cast<long double>(v) + 1.0L;
#if defined(__GLIBC__)
  int sign = 0;
  return lgammal_r(x, &sign);
#else
  return std::lgamma(x);
#endif
}

// Sum of exp(f(k) - ref) for k = start, start + step, ... up to and including end, where the
// terms do not increase along the way (one tail of a log-concave pmf). Stops once the terms
// left are provably below 1e-18 of the sum (the ratio of successive terms only falls further
// out, so a geometric series with the current ratio bounds the rest).
template <typename F>
long double TailSum(const F& f, std::int64_t start, std::int64_t end, int step, long double ref) {
  long double sum = 0.0L;
  long double prev = 0.0L;
  for (std::int64_t k = start; step > 0 ? k <= end : k >= end; k += step) {
    const long double term = std::exp(f(k) - ref);
    sum += term;
    if (term == 0.0L) break;
    if (prev > 0.0L) {
      const long double r = term / prev;
      if (r < 1.0L && term * r / (1.0L - r) <= sum * 1e-18L) break;
    }
    prev = term;
  }
  return sum;
}

}  // namespace

Interval Wilson(int successes, int trials, double z) {
  CheckCounts(successes, trials, "Wilson");
  if (!(z > 0.0) || !std::isfinite(z)) {
    throw std::invalid_argument("Wilson: z must be a positive finite number");
  }
  if (trials == 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  Interval out{std::max(0.0, center - half), std::min(1.0, center + half)};
  if (successes == 0) out.lo = 0.0;
  if (successes == trials) out.hi = 1.0;
  return out;
}

Interval NewcombeDifference(int s1, int n1, int s2, int n2, double z) {
  const Interval w1 = Wilson(s1, n1, z);
  const Interval w2 = Wilson(s2, n2, z);
  if (n1 == 0 || n2 == 0) return {-1.0, 1.0};
  const double p1 = static_cast<double>(s1) / n1;
  const double p2 = static_cast<double>(s2) / n2;
  const double d = p1 - p2;
  const double lo = d - std::sqrt((p1 - w1.lo) * (p1 - w1.lo) + (w2.hi - p2) * (w2.hi - p2));
  const double hi = d + std::sqrt((w1.hi - p1) * (w1.hi - p1) + (p2 - w2.lo) * (p2 - w2.lo));
  return {std::max(-1.0, lo), std::min(1.0, hi)};
}

double NormalCdf(double x) {
  return 0.5 * std::erfc(-x / kSqrt2);
}

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument("NormalQuantile: p must be in (0, 1), got " + std::to_string(p));
  }
  // work in the lower tail, where the CDF has no cancellation; 1 - p is exact for p >= 0.5
  if (p > 0.5) return -NormalQuantile(1.0 - p);
  double x = AcklamQuantile(p);
  // one Halley step on NormalCdf(x) - p
  const double e = NormalCdf(x) - p;
  const double u = e * kSqrt2Pi * std::exp(x * x / 2.0);
  x -= u / (1.0 + x * u / 2.0);
  return x;
}

ProportionTest TwoProportionZ(int s1, int n1, int s2, int n2) {
  CheckCounts(s1, n1, "TwoProportionZ");
  CheckCounts(s2, n2, "TwoProportionZ");
  ProportionTest t;
  t.p1 = n1 > 0 ? static_cast<double>(s1) / n1 : 0.0;
  t.p2 = n2 > 0 ? static_cast<double>(s2) / n2 : 0.0;
  t.diff = t.p1 - t.p2;
  if (n1 == 0 || n2 == 0) return t;
  const double n = static_cast<double>(n1) + static_cast<double>(n2);
  const double pooled = (static_cast<double>(s1) + static_cast<double>(s2)) / n;
  if (pooled <= 0.0 || pooled >= 1.0) return t;
  const double se = std::sqrt(pooled * (1.0 - pooled) * (1.0 / n1 + 1.0 / n2));
  t.z = t.diff / se;
  t.p_value = std::min(1.0, std::erfc(std::abs(t.z) / kSqrt2));
  return t;
}

double FisherExactTwoSided(int s1, int n1, int s2, int n2) {
  CheckCounts(s1, n1, "FisherExactTwoSided");
  CheckCounts(s2, n2, "FisherExactTwoSided");
  // X = s1 is hypergeometric given the margins: P(k) ~ C(n1, k) C(n2, K - k)
  const std::int64_t a = n1, b = n2;
  const std::int64_t big_k = static_cast<std::int64_t>(s1) + s2;
  const std::int64_t big_n = a + b;
  const std::int64_t lo = std::max<std::int64_t>(0, big_k - b);
  const std::int64_t hi = std::min(a, big_k);
  if (lo >= hi) return 1.0;
  // log P(k) up to a constant: -lgamma(k+1) - lgamma(a-k+1) - lgamma(K-k+1) - lgamma(b-K+k+1)
  const auto f = [&](std::int64_t k) -> long double {
    return -(LogFactorial(k) + LogFactorial(a - k) + LogFactorial(big_k - k) +
             LogFactorial(b - big_k + k));
  };
  // the mode; the pmf rises up to it and falls after it
  const std::int64_t mode = std::clamp<std::int64_t>(
      static_cast<std::int64_t>((static_cast<long double>(a + 1) * (big_k + 1)) / (big_n + 2)), lo,
      hi);
  const long double f_obs = f(s1);
  const long double f_mode = f(mode);
  const long double threshold = f_obs + std::log1p(1e-7L);

  // left of the mode (f non-decreasing): the included k are lo..t_left
  std::int64_t t_left = lo - 1;
  {
    std::int64_t l = lo, r = mode;  // last k in [l, r] with f(k) <= threshold
    while (l <= r) {
      const std::int64_t m = l + (r - l) / 2;
      if (f(m) <= threshold) {
        t_left = m;
        l = m + 1;
      } else {
        r = m - 1;
      }
    }
  }
  // right of the mode (f non-increasing): the included k are t_right..hi
  std::int64_t t_right = hi + 1;
  {
    std::int64_t l = mode + 1, r = hi;  // first k in [l, r] with f(k) <= threshold
    while (l <= r) {
      const std::int64_t m = l + (r - l) / 2;
      if (f(m) <= threshold) {
        t_right = m;
        r = m - 1;
      } else {
        l = m + 1;
      }
    }
  }

  // the normaliser, relative to the mode's probability (>= 1)
  const long double total = TailSum(f, mode, lo, -1, f_mode) + TailSum(f, mode + 1, hi, +1, f_mode);
  // the included tails, relative to the observed probability (so tiny p-values keep precision)
  long double tails = 0.0L;
  if (t_left >= lo) tails += TailSum(f, t_left, lo, -1, f_obs);
  if (t_right <= hi) tails += TailSum(f, t_right, hi, +1, f_obs);
  const long double p = tails * std::exp(f_obs - f_mode) / total;
  return std::min(1.0, static_cast<double>(p));
}

std::vector<double> HolmAdjust(std::vector<double> p_values) {
  for (const double p : p_values) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument("HolmAdjust: p-values must be in [0, 1], got " +
                                  std::to_string(p));
    }
  }
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return p_values[i] < p_values[j]; });
  double running = 0.0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    const std::size_t i = order[rank];
    running = std::max(running, std::min(1.0, static_cast<double>(m - rank) * p_values[i]));
    p_values[i] = running;
  }
  return p_values;
}

}  // namespace imbbop::experiment
