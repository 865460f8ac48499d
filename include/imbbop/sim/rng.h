// The simulator's random generator: xoshiro256** seeded by splitmix64, identical on every
// platform and compiler (no std:: distributions, whose output is implementation-defined).
#pragma once

#include <array>
#include <cstdint>

namespace imbbop {

class Rng {
 public:
  // A generator whose whole sequence is determined by seed.
  explicit Rng(std::uint64_t seed = 0) { Seed(seed); }
  // Restarts the sequence from seed.
  void Seed(std::uint64_t seed);
  // The next 64 random bits.
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi) (lo when lo == hi), as rcssserver's drand(lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // A uniformly random unit vector (x, y), drawn without trigonometry (Marsaglia's polar
  // method: a point of the unit disc by rejection, its angle doubled).
  void UnitVector(double& x, double& y) {
    for (;;) {
      const double u = Uniform(-1.0, 1.0);
      const double v = Uniform(-1.0, 1.0);
      const double s = u * u + v * v;
      if (s > 0.0 && s < 1.0) {
        x = (u * u - v * v) / s;
        y = 2.0 * u * v / s;
        return;
      }
    }
  }
  // True with probability p (p <= 0: never draws true; p >= 1: always).
  bool Bernoulli(double p) { return Uniform() < p; }
  // Uniform integer in [0, n) for n > 0 (Lemire's method, unbiased). Inline: the command
  // order's shuffle calls it for every player every cycle.
  std::uint64_t Below(std::uint64_t n) {
    // multiply-shift with rejection of the biased low range
    __extension__ typedef unsigned __int128 U128;
    U128 m = static_cast<U128>(Next()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<U128>(Next()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }
  // A generator for stream k of this seed, independent of the draws made so far.
  static Rng ForStream(std::uint64_t seed, std::uint64_t k);

  bool operator==(const Rng&) const = default;

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace imbbop
