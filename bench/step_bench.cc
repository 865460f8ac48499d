// Step throughput: cycles per second with 1, 2 and 22 players and the ball, rcss19 noise on.
#include <benchmark/benchmark.h>

#include <cmath>

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

namespace imbbop {
namespace {

// A world in play_on with n players spread over the pitch. Every player dashes, turning every
// 8th cycle (so that it runs in wide circles), and kicks the ball toward the centre whenever it
// can; when a play mode stops the game the trainer puts the ball back in play. The commands
// cost next to nothing, so the time measured is the simulator's.
void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Params params = Params::Rcss19();
  World w = MakeWorld(params, 42);
  w.play_mode = PlayMode::kPlayOn;
  for (int i = 0; i < n; ++i) {
    const Side side = i < kTeamSize ? Side::kLeft : Side::kRight;
    const int unum = i % kTeamSize + 1;
    AddPlayer(params, w, side, unum, unum == 1, {-40.0 + 7.5 * (i % 11), -25.0 + 5.0 * (i / 11)},
              45.0 * i);
  }
  TrainerMoveBall(w, {-35.0, -25.0}, {0.5, 0.2});
  Commands cmds{};
  std::int64_t cycle = 0;
  std::int64_t restarts = 0;
  for (auto _ : state) {
    for (int s = 0; s < kMaxPlayers; ++s) {
      if (!w.players[s].enabled) continue;
      if (Kickable(params, w, s)) {
        cmds[s].body = BodyCommand::Kick(60.0, w.players[s].pos.x > 0.0 ? 180.0 : 0.0);
      } else if ((cycle + s) % 8 == 0) {
        cmds[s].body = BodyCommand::Turn(s % 2 == 0 ? 40.0 : -40.0);
      } else {
        cmds[s].body = BodyCommand::Dash(80.0);
      }
    }
    benchmark::DoNotOptimize(Step(params, w, cmds));
    if (w.play_mode != PlayMode::kPlayOn) {
      TrainerChangeMode(params, w, PlayMode::kPlayOn);
      w.ball_catcher = -1;
      TrainerMoveBall(w, {0.0, 0.0}, {0.3, -0.2});
      ++restarts;
    }
    ++cycle;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycle), benchmark::Counter::kIsRate);
  state.counters["restarts"] = static_cast<double>(restarts);
}
BENCHMARK(BM_Step)->Arg(1)->Arg(2)->Arg(22)->ArgName("players");

}  // namespace
}  // namespace imbbop
