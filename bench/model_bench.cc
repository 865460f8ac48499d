// Model throughput: one shot evaluation (both targets), better-shot over 10 teammates,
// cycles-to-steal, and our-breakaway with 11 teammates and 11 opponents, ideal interception
// for 11 opponents and the race of 11 v 11, and pass_margin against 11 opponents (rcss19).
//
// Each benchmark cycles through 1024 precomputed random situations, so that neither the branch
// predictor nor a constant-folding compiler sees the same input twice in a row. Every one also
// reports allocs/iter: operator new is counted for the whole program below (it still allocates
// with malloc), and the target for the models is none.
#include <benchmark/benchmark.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <span>
#include <vector>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/intercept.h"
#include "imbbop/model/pass.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/rng.h"

namespace {
std::atomic<std::int64_t> g_allocs{0};
}  // namespace

// count every allocation of the program (the replaceable forms the others default to); kept
// out of line, or GCC sees new's malloc meet delete's free and warns of a mismatch
[[gnu::noinline]] void* operator new(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace imbbop {
namespace {

constexpr std::size_t kSituations = 1024;  // a power of two: i & (kSituations - 1)

// a uniformly random point of [x0, x1] x [y0, y1]
Vec2 Point(Rng& rng, double x0, double x1, double y0, double y1) {
  return {rng.Uniform(x0, x1), rng.Uniform(y0, y1)};
}

// allocations per iteration of the loop that started when allocs_before was read
void ReportAllocs(benchmark::State& state, std::int64_t allocs_before) {
  const auto n = static_cast<double>(g_allocs.load(std::memory_order_relaxed) - allocs_before);
  state.counters["allocs/iter"] = benchmark::Counter(
      n / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1)));
}

// a shot at the right goal: the ball in front of it, the goalie near it, mostly seen this
// cycle, sometimes a few cycles ago; the speed from a kick state between a poor and the
// ideal one
model::ShotInput RandomShot(Rng& rng, double ideal_speed) {
  model::ShotInput in;
  in.ball = Point(rng, 30.0, 48.0, -15.0, 15.0);
  in.speed = ideal_speed * rng.Uniform(0.6, 1.0);
  in.kick_cycles = rng.Uniform() < 0.8 ? 1 : 2;
  const int unseen = rng.Uniform() < 0.75 ? 0 : static_cast<int>(rng.Below(4));
  in.goalie = {Point(rng, 44.0, 52.0, -8.0, 8.0), unseen};
  in.goalie_body = rng.Uniform(-180.0, 180.0);
  return in;
}

std::vector<model::ShotInput> RandomShots(const Params& p, std::uint64_t seed) {
  Rng rng(seed);
  const double speed = model::IdealShot(p).speed;
  std::vector<model::ShotInput> v(kSituations);
  for (auto& in : v) in = RandomShot(rng, speed);
  return v;
}

// ShotModel::Evaluate (what an agent calls every cycle; the model built once): both
// shot-targets, the chosen one; arg 0 kClosestPoint, 1 kFirstReachable
void BM_EvaluateShot(benchmark::State& state) {
  const Params p = Params::Rcss19();
  const std::vector<model::ShotInput> shots = RandomShots(p, 1);
  model::ShotOptions o;
  o.rule = state.range(0) == 0 ? model::BlockingRule::kClosestPoint
                               : model::BlockingRule::kFirstReachable;
  o.teammate_shot = model::IdealShot(p);
  const model::ShotModel m(p, o);
  std::size_t i = 0;
  const std::int64_t allocs = g_allocs.load(std::memory_order_relaxed);
  for (auto _ : state) {
    model::ShotEval e = m.Evaluate(shots[i++ & (kSituations - 1)]);
    benchmark::DoNotOptimize(e);
  }
  ReportAllocs(state, allocs);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EvaluateShot)->Arg(0)->Arg(1)->ArgName("first_reachable");

// BestPassTarget over 10 teammates (better-shot for each), teammate_shot computed once
void BM_BetterShot10(benchmark::State& state) {
  const Params p = Params::Rcss19();
  const std::vector<model::ShotInput> holders = RandomShots(p, 2);
  Rng rng(3);
  std::vector<std::array<Vec2, 10>> mates(kSituations);
  for (auto& m : mates) {
    for (Vec2& t : m) t = Point(rng, 25.0, 50.0, -20.0, 20.0);
  }
  model::ShotOptions o;
  o.rule = state.range(0) == 0 ? model::BlockingRule::kClosestPoint
                               : model::BlockingRule::kFirstReachable;
  o.teammate_shot = model::IdealShot(p);
  const model::ShotModel m(p, o);
  std::size_t i = 0;
  const std::int64_t allocs = g_allocs.load(std::memory_order_relaxed);
  for (auto _ : state) {
    const std::size_t k = i++ & (kSituations - 1);
    int best = m.BestPass(holders[k], mates[k], 5.0);
    benchmark::DoNotOptimize(best);
  }
  ReportAllocs(state, allocs);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BetterShot10)->Arg(0)->Arg(1)->ArgName("first_reachable");

// CyclesToSteal: the ball at the holder's feet, an opponent 1-15 m away, now or unseen a while
void BM_CyclesToSteal(benchmark::State& state) {
  const Params p = Params::Rcss19();
  struct Case {
    Vec2 ball, holder;
    model::AgentEstimate opponent;
  };
  Rng rng(4);
  std::vector<Case> cases(kSituations);
  for (Case& c : cases) {
    c.holder = Point(rng, -40.0, 40.0, -25.0, 25.0);
    c.ball =
        c.holder + Vec2::FromPolar(rng.Uniform(0.4, p.kickable_area()), rng.Uniform(-kPi, kPi));
    const int unseen = rng.Uniform() < 0.75 ? 0 : static_cast<int>(rng.Below(4));
    c.opponent = {c.ball + Vec2::FromPolar(rng.Uniform(1.0, 15.0), rng.Uniform(-kPi, kPi)), unseen};
  }
  const model::StealOptions o;
  std::size_t i = 0;
  const std::int64_t allocs = g_allocs.load(std::memory_order_relaxed);
  for (auto _ : state) {
    const Case& c = cases[i++ & (kSituations - 1)];
    model::StealExplain e = model::CyclesToSteal(p, c.ball, c.holder, c.opponent, o);
    benchmark::DoNotOptimize(e);
  }
  ReportAllocs(state, allocs);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CyclesToSteal);

// OurBreakaway: 11 teammates and 11 opponents over the attacking half, the ball at the feet of
// a random teammate (or, one time in eight, loose)
void BM_OurBreakaway(benchmark::State& state) {
  const Params p = Params::Rcss19();
  struct Case {
    Vec2 ball;
    std::array<Vec2, 11> mates, opps;
  };
  Rng rng(5);
  std::vector<Case> cases(kSituations);
  for (Case& c : cases) {
    for (Vec2& m : c.mates) m = Point(rng, -5.0, 50.0, -30.0, 30.0);
    for (Vec2& o : c.opps) o = Point(rng, 0.0, 52.0, -30.0, 30.0);
    const Vec2 holder = c.mates[rng.Below(11)];
    c.ball = rng.Uniform() < 0.875 ? holder + Vec2{0.5, 0.0} : Point(rng, 0.0, 50.0, -30.0, 30.0);
  }
  std::size_t i = 0;
  const std::int64_t allocs = g_allocs.load(std::memory_order_relaxed);
  for (auto _ : state) {
    const Case& c = cases[i++ & (kSituations - 1)];
    model::BreakawayExplain e = model::OurBreakaway(p, c.ball, c.mates, c.opps, Side::kLeft);
    benchmark::DoNotOptimize(e);
  }
  ReportAllocs(state, allocs);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OurBreakaway);

// 11 players over the pitch, a quarter of them unseen for 1-3 cycles
std::array<model::InterceptPlayer, 11> RandomPlayers(Rng& rng) {
  std::array<model::InterceptPlayer, 11> v;
  for (auto& pl : v) {
    const int unseen = rng.Uniform() < 0.75 ? 0 : 1 + static_cast<int>(rng.Below(3));
    pl = {{Point(rng, -50.0, 50.0, -32.0, 32.0), unseen}, rng.Uniform(-180.0, 180.0), false};
  }
  return v;
}

// a loose ball anywhere, moving at up to 2.5 m/cycle
model::BallState RandomBall(Rng& rng) {
  return {Point(rng, -40.0, 40.0, -25.0, 25.0),
          Vec2::FromPolar(rng.Uniform(0.0, 2.5), rng.Uniform(-kPi, kPi))};
}

// runs call on kSituations cases made by make (from an Rng seeded with seed), one per
// iteration in turn, and reports allocs/iter
template <class Make, class Call>
void RunCases(benchmark::State& state, std::uint64_t seed, Make make, Call call) {
  Rng rng(seed);
  std::vector<decltype(make(rng))> cases;
  cases.reserve(kSituations);
  for (std::size_t k = 0; k < kSituations; ++k) cases.push_back(make(rng));
  std::size_t i = 0;
  const std::int64_t allocs = g_allocs.load(std::memory_order_relaxed);
  for (auto _ : state) call(cases[i++ & (kSituations - 1)]);
  ReportAllocs(state, allocs);
  state.SetItemsProcessed(state.iterations());
}

// InterceptModel::Explain for each of 11 opponents and a loose ball (ns per 11 calls)
void BM_IdealIntercept11(benchmark::State& state) {
  struct Case {
    model::BallState ball;
    std::array<model::InterceptPlayer, 11> opps;
  };
  const model::InterceptModel m(Params::Rcss19());
  RunCases(
      state, 6,
      [](Rng& rng) {
        return Case{RandomBall(rng), RandomPlayers(rng)};
      },
      [&](const Case& c) {
        for (const model::InterceptPlayer& o : c.opps) {
          model::InterceptExplain e = m.Explain(o, c.ball);
          benchmark::DoNotOptimize(e);
        }
      });
}
BENCHMARK(BM_IdealIntercept11);

// InterceptModel::Race: the fastest of 11 teammates and of 11 opponents (who goes for the ball)
void BM_InterceptRace11v11(benchmark::State& state) {
  struct Case {
    model::BallState ball;
    std::array<model::InterceptPlayer, 11> mates, opps;
  };
  const model::InterceptModel m(Params::Rcss19());
  RunCases(
      state, 7,
      [](Rng& rng) {
        const model::BallState ball = RandomBall(rng);
        const auto mates = RandomPlayers(rng);
        return Case{ball, mates, RandomPlayers(rng)};
      },
      [&](const Case& c) {
        model::InterceptRace r = m.Race(c.mates, c.opps, c.ball);
        benchmark::DoNotOptimize(r);
      });
}
BENCHMARK(BM_InterceptRace11v11);

// PassModel::Explain against 11 opponents: a 5-35 m pass at a speed that gets there; arg 0
// kClosestPoint, 1 kFirstReachable
void BM_PassMargin11(benchmark::State& state) {
  const Params p = Params::Rcss19();
  struct Case {
    model::PassInput in;
    std::array<model::InterceptPlayer, 11> opps;
  };
  model::PassOptions o;
  o.rule = state.range(0) == 0 ? model::BlockingRule::kClosestPoint
                               : model::BlockingRule::kFirstReachable;
  const model::PassModel m(p, o);
  RunCases(
      state, 8,
      [&](Rng& rng) {
        Case c;
        c.in.ball = Point(rng, -40.0, 40.0, -25.0, 25.0);
        const double d = rng.Uniform(5.0, 35.0);
        c.in.reception = c.in.ball + Vec2::FromPolar(d, rng.Uniform(-kPi, kPi));
        c.in.speed = rng.Uniform(std::max(1.0, 1.3 * d * (1.0 - p.ball_decay)), 2.7);
        c.in.receiver = {model::AgentEstimate::Exact(c.in.reception), 0.0, false};
        c.opps = RandomPlayers(rng);
        return c;
      },
      [&](const Case& c) {
        model::PassInput in = c.in;
        in.opponents = c.opps;
        model::PassExplain e = m.Explain(in);
        benchmark::DoNotOptimize(e);
      });
}
BENCHMARK(BM_PassMargin11)->Arg(0)->Arg(1)->ArgName("first_reachable");

}  // namespace
}  // namespace imbbop
