// Step throughput: cycles per second with 1, 2 and 22 players and the ball, noise on.
#include <benchmark/benchmark.h>

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

namespace imbbop {
namespace {

// a world in play_on with n players spread over the pitch, each running (turn, then dash) to
// its own target that moves every 25 cycles, the one nearest to its home chasing the ball, and
// the ball kicked whenever someone can
void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Params params = Params::Rcss19();
  World w = MakeWorld(params, 42);
  w.play_mode = PlayMode::kPlayOn;
  for (int i = 0; i < n; ++i) {
    const Side side = i < kTeamSize ? Side::kLeft : Side::kRight;
    const int unum = i % kTeamSize + 1;
    AddPlayer(params, w, side, unum, unum == 1, {-40.0 + 7.5 * (i % 11), -25.0 + 5.0 * (i / 11)},
              0.0);
  }
  TrainerMoveBall(w, {0.0, 0.0}, {1.0, 0.5});
  Commands cmds{};
  std::array<Vec2, kMaxPlayers> home{}, target{};
  for (int s = 0; s < kMaxPlayers; ++s) home[s] = target[s] = w.players[s].pos;
  std::int64_t cycle = 0;
  Rng targets(7);
  for (auto _ : state) {
    if (cycle % 25 == 0) {
      for (int s = 0; s < kMaxPlayers; ++s) {
        target[s] = home[s] + Vec2{targets.Uniform(-8.0, 8.0), targets.Uniform(-8.0, 8.0)};
      }
      target[0] = w.ball.pos;
    }
    for (int s = 0; s < kMaxPlayers; ++s) {
      const Player& p = w.players[s];
      if (!p.enabled) continue;
      const Vec2 to_ball = (s == 0 ? w.ball.pos : target[s]) - p.pos;
      const double turn = NormalizeDeg(to_ball.th_deg() - p.body);
      if (Kickable(params, w, s)) {
        cmds[s].body = BodyCommand::Kick(60.0, NormalizeDeg(180.0 - p.body));
      } else if (to_ball.r2() < 1.0) {
        cmds[s].body = BodyCommand::Turn(0.0);
      } else if (std::fabs(turn) > 20.0) {
        cmds[s].body = BodyCommand::Turn(turn);
      } else {
        cmds[s].body = BodyCommand::Dash(80.0);
      }
    }
    benchmark::DoNotOptimize(Step(params, w, cmds));
    // keep the game going: the trainer puts the ball back when a play mode stops it
    if (w.play_mode != PlayMode::kPlayOn) {
      w.play_mode = PlayMode::kPlayOn;
      w.ball_catcher = -1;
      TrainerMoveBall(w, {0.0, 0.0}, {1.0, -0.5});
    }
    ++cycle;
  }
  state.SetItemsProcessed(cycle);
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(cycle),
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)->Arg(1)->Arg(2)->Arg(22)->ArgName("players");

}  // namespace
}  // namespace imbbop
