// Learning-environment steps per second (imbbop/env/breakaway_env.h): one BreakawayEnv, and a
// VectorEnv of 1,024 worlds, on one thread; each step observes the learner too (as the Python
// module's step does). Random actions are drawn before the timed loop.
#include <benchmark/benchmark.h>

#include <vector>

#include "imbbop/env/breakaway_env.h"
#include "imbbop/sim/rng.h"

namespace imbbop::env {
namespace {

// The bench's config: the striker (seat 0) learns against g2. kind 0: low level without the
// model features, 1: low level with them, 2: high level.
EnvConfig BenchConfig(int kind) {
  EnvConfig c;
  c.mode = kind == 2 ? ActionMode::kHigh : ActionMode::kLow;
  c.model_features = kind != 0;
  c.learners = {0};
  return c;
}

// count random actions of seat 0 (uniform over its kinds and their ranges).
std::vector<double> RandomActions(const EnvConfig& c, std::size_t count, std::uint64_t seed) {
  Rng rng(seed);
  const Params& p = c.params;
  std::vector<double> a(count * kActionWidth, 0.0);
  for (std::size_t i = 0; i < count; ++i) {
    double* x = a.data() + i * kActionWidth;
    const auto kind = static_cast<int>(rng.Below(static_cast<std::uint64_t>(ActionCount(c, 0))));
    x[0] = kind;
    if (c.mode == ActionMode::kHigh) continue;
    if (kind == kDash) {
      x[1] = rng.Uniform(p.min_dash_power, p.max_dash_power);
      x[2] = rng.Uniform(p.min_dash_angle, p.max_dash_angle);
    } else if (kind == kTurn) {
      x[1] = rng.Uniform(p.minmoment, p.maxmoment);
    } else if (kind == kKick) {
      x[1] = rng.Uniform(0.0, p.maxpower);
      x[2] = rng.Uniform(-180.0, 180.0);
    }
  }
  return a;
}

const char* Label(int kind) {
  return kind == 0 ? "low" : kind == 1 ? "low+features" : "high";
}

// one environment: step, observe, reset when done
void BM_EnvStep(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const EnvConfig c = BenchConfig(kind);
  BreakawayEnv env(c);
  constexpr std::size_t kActions = 4096;
  const std::vector<double> actions = RandomActions(c, kActions, 1);
  std::vector<double> obs(static_cast<std::size_t>(ObservationSize(c)));
  std::uint64_t seed = 1;
  env.Reset(seed);
  std::size_t k = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    if (env.done()) env.Reset(++seed);
    env.Step(std::span<const double>(actions).subspan(k * kActionWidth, kActionWidth));
    env.Observe(0, obs);
    benchmark::DoNotOptimize(obs.data());
    k = (k + 1) % kActions;
    ++steps;
  }
  state.SetLabel(Label(kind));
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnvStep)->Arg(0)->Arg(1)->Arg(2)->ArgName("mode");

// 1,024 worlds stepped together (next-step autoreset); steps/s counts sub-environment steps
void BM_VectorEnvStep(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const EnvConfig c = BenchConfig(kind);
  constexpr int kWorlds = 1024;
  constexpr std::size_t kBatches = 8;
  VectorEnv v(c, kWorlds);
  const std::size_t n = kWorlds;
  const std::vector<double> actions = RandomActions(c, n * kBatches, 2);
  std::vector<double> obs(n * static_cast<std::size_t>(ObservationSize(c))), rewards(n);
  std::vector<std::uint8_t> terminated(n), truncated(n);
  v.Reset(1, obs);
  std::size_t k = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    v.Step(std::span<const double>(actions).subspan(k * n * kActionWidth, n * kActionWidth), obs,
           rewards, terminated, truncated);
    benchmark::DoNotOptimize(obs.data());
    k = (k + 1) % kBatches;
    steps += kWorlds;
  }
  state.SetLabel(kind == 0 ? "low" : "high");
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VectorEnvStep)->Arg(0)->Arg(2)->ArgName("mode")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace imbbop::env
