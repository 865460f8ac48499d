// Breakaway cycles per second: physics and both agents' decisions, one pairing on one thread,
// and the paper's whole 5 x 3 study (15 x 10,000 cycles).
#include <benchmark/benchmark.h>

#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/trials.h"

namespace imbbop {
namespace {

// one pairing, arg: striker s1..s5 (0..4) against goalie g2
void BM_BreakawayPairing(benchmark::State& state) {
  const Params params = Params::Era1999();
  const char* strikers[] = {"s1", "s2", "s3", "s4", "s5"};
  const auto s = agent::ParseStrategy(strikers[state.range(0)], agent::Role::kStriker);
  const auto g = agent::ParseStrategy("g2", agent::Role::kGoalie);
  constexpr std::int64_t kCycles = 20000;
  std::int64_t cycles = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const auto r = experiment::RunPairing(params, s, g, kCycles, seed++);
    benchmark::DoNotOptimize(r.goals);
    cycles += r.cycles;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BreakawayPairing)->DenseRange(0, 4)->ArgName("striker")->Unit(benchmark::kMillisecond);

// the paper's whole study: 15 pairings x 10,000 cycles, arg: threads
void BM_PaperStudy(benchmark::State& state) {
  experiment::StudyConfig cfg;
  cfg.strikers = agent::ParseStrategyList({"all"}, agent::Role::kStriker);
  cfg.goalies = agent::ParseStrategyList({"all"}, agent::Role::kGoalie);
  cfg.cycles_per_pairing = 10000;
  cfg.threads = static_cast<int>(state.range(0));
  std::int64_t cycles = 0;
  for (auto _ : state) {
    const auto r = experiment::RunStudy(cfg);
    benchmark::DoNotOptimize(r.cells.data());
    cycles += 15 * cfg.cycles_per_pairing;
    ++cfg.seed;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperStudy)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// the same on one thread with every trial's record kept (imbbop breakaway --trials), and the
// records written as CSV
void BM_PaperStudyWithTrials(benchmark::State& state) {
  experiment::StudyConfig cfg;
  cfg.strikers = agent::ParseStrategyList({"all"}, agent::Role::kStriker);
  cfg.goalies = agent::ParseStrategyList({"all"}, agent::Role::kGoalie);
  cfg.cycles_per_pairing = 10000;
  cfg.keep_trials = true;
  std::size_t trials = 0;
  for (auto _ : state) {
    const auto r = experiment::RunStudy(cfg);
    const std::string csv = experiment::TrialsCsv(cfg, r.trials);
    benchmark::DoNotOptimize(csv.data());
    trials += r.trials.size();
    ++cfg.seed;
  }
  state.counters["trials/s"] =
      benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperStudyWithTrials)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace imbbop
