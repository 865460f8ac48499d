#include "imbbop/sim/rng.h"

namespace imbbop {
namespace {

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

Rng Rng::ForStream(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t x = seed ^ (0xd1b54a32d192ed03ULL * (k + 1));
  return Rng(SplitMix64(x));
}

}  // namespace imbbop
