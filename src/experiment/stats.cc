#include "imbbop/experiment/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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

// log(Gamma(x)) for x > 0; glibc's lgamma writes the global signgam (a data race on several
// threads), so use its reentrant form there.
double LogGamma(double x) {
#if defined(__GLIBC__)
  int sign = 0;
  return lgamma_r(x, &sign);
#else
  return std::lgamma(x);
#endif
}

constexpr double kTiny = 1e-300;
constexpr double kEps = 1e-16;
constexpr int kMaxIterations = 1000000;

// The continued fraction of the incomplete beta function (Numerical Recipes' betacf, modified
// Lentz), for x < (a + 1) / (a + b + 2), where it converges fast.
double BetaContinuedFraction(double a, double b, double x) {
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return h;
}

// I_x(a, b) given x and y = 1 - x (both passed so that either can be exact).
double BetaXY(double x, double y, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double log_bt =
      LogGamma(a + b) - LogGamma(a) - LogGamma(b) + a * std::log(x) + b * std::log(y);
  const double bt = std::exp(log_bt);
  if (x < (a + 1.0) / (a + b + 2.0)) return bt * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - bt * BetaContinuedFraction(b, a, y) / b;
}

// P(T > t) for t >= 0: I_{df/(df+t^2)}(df/2, 1/2) / 2, with both arguments of I computed
// without cancellation.
double StudentTUpper(double t, double df) {
  if (std::isinf(t)) return 0.0;
  const double t2 = t * t;
  const double x = df / (df + t2);
  const double y = t2 / (df + t2);
  return 0.5 * BetaXY(x, y, df / 2.0, 0.5);
}

// Regularized incomplete gamma P(a, x) and Q(a, x) = 1 - P (Numerical Recipes' gser / gcf).
void GammaPQ(double a, double x, double* p, double* q) {
  if (x <= 0.0) {
    *p = 0.0;
    *q = 1.0;
    return;
  }
  const double log_front = -x + a * std::log(x) - LogGamma(a);
  if (x < a + 1.0) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < kMaxIterations; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * kEps) break;
    }
    *p = std::min(1.0, sum * std::exp(log_front));
    *q = 1.0 - *p;
    return;
  }
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i <= kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  *q = std::min(1.0, std::exp(log_front) * h);
  *p = 1.0 - *q;
}

void CheckLevel(double level, const char* what) {
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument(std::string(what) + ": level must be in (0, 1), got " +
                                std::to_string(level));
  }
}

// The x in [0, hi0 * 2^k] where the non-increasing f crosses target, by bisection on a
// bracket doubled out from hi0 until f(hi) < target.
template <typename F>
double Decreasing(const F& f, double target, double hi0) {
  double lo = 0.0, hi = hi0;
  for (int i = 0; i < 2000 && f(hi) >= target; ++i) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 400 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) >= target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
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

double RegularizedBeta(double x, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0) || std::isinf(a) || std::isinf(b)) {
    throw std::invalid_argument("RegularizedBeta: need a, b > 0 finite and x in [0, 1]");
  }
  return BetaXY(x, 1.0 - x, a, b);
}

double RegularizedGammaP(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0) || std::isinf(a)) {
    throw std::invalid_argument("RegularizedGammaP: need a > 0 finite and x >= 0");
  }
  if (std::isinf(x)) return 1.0;
  double p = 0.0, q = 1.0;
  GammaPQ(a, x, &p, &q);
  return p;
}

double StudentTCdf(double t, double df) {
  if (!(df > 0.0) || std::isnan(t)) {
    throw std::invalid_argument("StudentTCdf: need df > 0 and t not NaN");
  }
  if (std::isinf(df)) return NormalCdf(t);
  return t < 0.0 ? StudentTUpper(-t, df) : 1.0 - StudentTUpper(t, df);
}

double StudentTQuantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument("StudentTQuantile: p must be in (0, 1), got " + std::to_string(p));
  }
  if (!(df > 0.0)) throw std::invalid_argument("StudentTQuantile: df must be > 0");
  if (std::isinf(df)) return NormalQuantile(p);
  if (p < 0.5) return -StudentTQuantile(1.0 - p, df);
  if (p == 0.5) return 0.0;
  const double upper = 1.0 - p;  // exact for p >= 0.5
  return Decreasing([&](double t) { return StudentTUpper(t, df); }, upper, 1.0);
}

SampleSummary Summarize(const std::vector<double>& xs) {
  SampleSummary s;
  s.n = xs.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (const double x : xs) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0.0;
  for (const double x : xs) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  return s;
}

Interval MeanInterval(const SampleSummary& s, double level) {
  CheckLevel(level, "MeanInterval");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (s.n < 2) return {-kInf, kInf};
  const double half = StudentTQuantile(0.5 + level / 2.0, static_cast<double>(s.n - 1)) * s.sd /
                      std::sqrt(static_cast<double>(s.n));
  return {s.mean - half, s.mean + half};
}

WelchTest Welch(const SampleSummary& a, const SampleSummary& b) {
  if (a.n < 2 || b.n < 2) {
    throw std::invalid_argument("Welch: each sample needs at least 2 values, got " +
                                std::to_string(a.n) + " and " + std::to_string(b.n));
  }
  WelchTest w;
  const double na = static_cast<double>(a.n), nb = static_cast<double>(b.n);
  const double va = a.sd * a.sd / na, vb = b.sd * b.sd / nb;
  w.diff = a.mean - b.mean;
  w.se = std::sqrt(va + vb);
  if (w.se == 0.0) {
    w.df = na + nb - 2.0;
    if (w.diff == 0.0) return w;  // t 0, p 1 / 0.5 / 0.5
    w.t = w.diff > 0.0 ? std::numeric_limits<double>::infinity()
                       : -std::numeric_limits<double>::infinity();
    w.p_two = 0.0;
    w.p_greater = w.diff > 0.0 ? 0.0 : 1.0;
    w.p_less = 1.0 - w.p_greater;
    return w;
  }
  w.t = w.diff / w.se;
  w.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  const double tail = StudentTUpper(std::abs(w.t), w.df);  // P(T > |t|)
  w.p_two = std::min(1.0, 2.0 * tail);
  w.p_greater = w.t >= 0.0 ? tail : 1.0 - tail;
  w.p_less = w.t <= 0.0 ? tail : 1.0 - tail;
  return w;
}

MannWhitneyTest MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("MannWhitneyU: empty sample");
  struct Item {
    double v;
    bool in_a;
  };
  std::vector<Item> all;
  all.reserve(a.size() + b.size());
  for (const double v : a) all.push_back({v, true});
  for (const double v : b) all.push_back({v, false});
  for (const Item& it : all) {
    if (std::isnan(it.v)) throw std::invalid_argument("MannWhitneyU: NaN in a sample");
  }
  std::sort(all.begin(), all.end(), [](const Item& x, const Item& y) { return x.v < y.v; });
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  const double n = n1 + n2;
  double rank_sum_a = 0.0, ties = 0.0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].v == all[i].v) ++j;
    const double t = static_cast<double>(j - i);
    const double rank = (static_cast<double>(i) + 1.0 + static_cast<double>(j)) / 2.0;
    for (std::size_t k = i; k < j; ++k) {
      if (all[k].in_a) rank_sum_a += rank;
    }
    ties += t * t * t - t;
    i = j;
  }
  MannWhitneyTest m;
  m.u = rank_sum_a - n1 * (n1 + 1.0) / 2.0;
  const double mu = n1 * n2 / 2.0;
  const double var = n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (!(var > 0.0)) return m;
  const double sigma = std::sqrt(var);
  m.z = (m.u - mu - 0.5) / sigma;
  m.p_greater = NormalCdf(-m.z);
  const double u_max = std::max(m.u, n1 * n2 - m.u);
  m.p_two = std::min(1.0, 2.0 * NormalCdf(-(u_max - mu - 0.5) / sigma));
  return m;
}

double PoissonCdf(std::int64_t k, double mu) {
  if (!(mu >= 0.0)) throw std::invalid_argument("PoissonCdf: mu must be >= 0");
  if (k < 0) return 0.0;
  if (mu == 0.0) return 1.0;
  if (std::isinf(mu)) return 0.0;
  double p = 0.0, q = 1.0;
  GammaPQ(static_cast<double>(k) + 1.0, mu, &p, &q);  // P(X <= k) = Q(k + 1, mu)
  return q;
}

double PoissonUpper(std::int64_t k, double level) {
  CheckLevel(level, "PoissonUpper");
  if (k < 0) throw std::invalid_argument("PoissonUpper: k must be >= 0");
  if (k == 0) return -std::log1p(-level);
  return Decreasing([&](double mu) { return PoissonCdf(k, mu); }, 1.0 - level,
                    static_cast<double>(k) + 1.0);
}

double PoissonLower(std::int64_t k, double level) {
  CheckLevel(level, "PoissonLower");
  if (k < 0) throw std::invalid_argument("PoissonLower: k must be >= 0");
  if (k == 0) return 0.0;
  // P(X >= k; mu) = 1 - P(X <= k - 1; mu) increases with mu: find where P(X <= k-1) = level
  return Decreasing([&](double mu) { return PoissonCdf(k - 1, mu); }, level,
                    static_cast<double>(k));
}

}  // namespace imbbop::experiment
