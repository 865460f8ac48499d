#include "imbbop/sim/rng.h"

namespace imbbop {
namespace {

__extension__ typedef unsigned __int128 U128;

std::uint64_t SplitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

void Rng::Seed(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& w : s_) w = SplitMix64(x);
}

std::uint64_t Rng::Below(std::uint64_t n) {
  // Lemire: multiply-shift with rejection of the biased low range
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

Rng Rng::ForStream(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t x = seed ^ (0xd1b54a32d192ed03ULL * (k + 1));
  return Rng(SplitMix64(x));
}

}  // namespace imbbop
