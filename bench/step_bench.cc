// Step throughput: cycles per second with 1, 2 and 22 players and the ball.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

namespace imbbop {
namespace {

// A world in play_on with n players spread over the pitch and the ball moving.
World StartWorld(const Params& params, int n) {
  World w = MakeWorld(params, 42);
  w.play_mode = PlayMode::kPlayOn;
  for (int i = 0; i < n; ++i) {
    const Side side = i < kTeamSize ? Side::kLeft : Side::kRight;
    const int unum = i % kTeamSize + 1;
    AddPlayer(params, w, side, unum, unum == 1, {-40.0 + 7.5 * (i % 11), -25.0 + 5.0 * (i / 11)},
              45.0 * i);
  }
  TrainerMoveBall(w, {-35.0, -25.0}, {0.5, 0.2});
  return w;
}

// Every player dashes, turning every 8th cycle (so that it runs in wide circles), and kicks the
// ball toward the centre whenever it can; when a play mode stops the game the trainer puts the
// ball back in play. The commands cost next to nothing, so the time measured is the
// simulator's. Returns whether the trainer restarted play.
bool Cycle(const Params& params, World& w, Commands& cmds, std::int64_t cycle) {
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
  if (w.play_mode == PlayMode::kPlayOn) return false;
  TrainerChangeMode(params, w, PlayMode::kPlayOn);
  w.ball_catcher = -1;
  TrainerMoveBall(w, {0.0, 0.0}, {0.3, -0.2});
  return true;
}

// The first benchmark, kept as it was so that its numbers stay comparable: one endless game,
// rcss19 noise on. Beyond the normal time (6,000 cycles) a draw goes to extra time and then to
// the penalty shoot-out, which the trainer's restarts turn back into play_on with the clock
// running on, so most of what it measures is a game's state that no game reaches (BM_StepGame
// below does not have this).
void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Params params = Params::Rcss19();
  World w = StartWorld(params, n);
  Commands cmds{};
  std::int64_t cycle = 0;
  std::int64_t restarts = 0;
  for (auto _ : state) {
    if (Cycle(params, w, cmds, cycle)) ++restarts;
    ++cycle;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycle), benchmark::Counter::kIsRate);
  state.counters["restarts"] = static_cast<double>(restarts);
}
BENCHMARK(BM_Step)->Arg(1)->Arg(2)->Arg(22)->ArgName("players");

// The same players and commands, in games of the normal length: every 6,000 cycles (two halves
// at the defaults) the world starts again from its first state, so that the clock, stamina and
// stamina capacity stay within a game's and the referee never leaves the normal time. noise 0:
// ball_rand, player_rand and kick_rand 0 (the server's noise off; a tackle's draws remain).
void BM_StepGame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Params params = Params::Rcss19();
  if (state.range(1) == 0) params.ball_rand = params.player_rand = params.kick_rand = 0.0;
  constexpr std::int64_t kGameCycles = 6000;
  const World start = StartWorld(params, n);
  World w = start;
  Commands cmds{};
  std::int64_t cycle = 0;
  std::int64_t restarts = 0;
  for (auto _ : state) {
    if (Cycle(params, w, cmds, cycle)) ++restarts;
    if (++cycle % kGameCycles == 0) w = start;  // one copy per game: about 1 ns a cycle
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycle), benchmark::Counter::kIsRate);
  state.counters["restarts"] = static_cast<double>(restarts);
}
BENCHMARK(BM_StepGame)->ArgsProduct({{1, 2, 22}, {1, 0}})->ArgNames({"players", "noise"});

}  // namespace
}  // namespace imbbop
