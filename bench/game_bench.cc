// A full game's throughput: cycles per second of the game runner with 22 random agents
// (experiment/game.h), and of its parts: the game loop alone (every seat's world model and
// agent, then the step: agent::PlayCycle) and the step alone (the same game's commands,
// replayed). Each plays rcss19 games of two halves to time over (no extra halves, no penalty
// shoot-out), one after another. And whole matches of the teams of eleven (experiment/match.h:
// PlayMatch, teams built, played and summarised), a game per iteration.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "imbbop/agent/game_loop.h"
#include "imbbop/agent/random_agent.h"
#include "imbbop/agent/team.h"
#include "imbbop/experiment/game.h"
#include "imbbop/experiment/match.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

namespace imbbop {
namespace {

Params GameParams() {
  Params p = Params::Rcss19();
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = 0;
  return p;
}

// An agent that plays as its RandomAgent does and keeps what it sent, cycle by cycle.
class Recording : public agent::Agent {
 public:
  explicit Recording(std::uint64_t seed) : inner_(seed) {}
  void Reset() override {
    inner_.Reset();
    sent.clear();
  }
  std::string Spec() const override { return inner_.Spec(); }
  std::vector<PlayerCommands> sent;

 protected:
  void OnStart() override { inner_.Start(params()); }
  PlayerCommands Decide(const agent::Belief& b) override {
    sent.push_back(inner_.Act(b));
    return sent.back();
  }

 private:
  agent::RandomAgent inner_;
};

// Two sides of 11 agents of type A (RandomAgent, or Recording), seeded from seed.
template <class A>
struct Teams {
  Teams(const Params& params, std::uint64_t seed) {
    for (int slot = 0; slot < kMaxPlayers; ++slot) {
      agents.push_back(std::make_unique<A>(Rng::ForStream(seed, slot).Next()));
      agents.back()->Start(params);
      (slot < kTeamSize ? left : right)
          .players.push_back({UnumOfSlot(slot), UnumOfSlot(slot) == 1, agents.back().get(), {}});
    }
  }
  std::vector<std::unique_ptr<A>> agents;
  experiment::GameTeam left, right;
};

// One recorded game: the world before its first cycle, every cycle's commands, the cycles after
// which the runner started a kick-off, and the final world's hash.
struct Recorded {
  World start;
  std::vector<Commands> commands;
  std::vector<bool> kick_off_after;
  std::uint64_t hash = 0;
};

Recorded Record(const Params& params, std::uint64_t seed) {
  Teams<Recording> teams(params, seed);
  experiment::GameOptions o;
  o.seed = seed;
  experiment::GameRunner game(params, teams.left, teams.right, o);
  Recorded rec;
  rec.start = game.world();
  // the observer sees the world before the runner's start: a mode changed since is its start
  struct Seen : experiment::GameObserver {
    PlayMode mode = PlayMode::kNull;
    void OnCycle(const World& w, std::span<const experiment::GameEvent>) override {
      mode = w.play_mode;
    }
  } seen;
  while (game.Cycle(&seen)) rec.kick_off_after.push_back(game.world().play_mode != seen.mode);
  rec.commands.resize(static_cast<std::size_t>(game.cycles()));
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    const auto& sent = teams.agents[static_cast<std::size_t>(slot)]->sent;
    for (std::size_t c = 0; c < sent.size(); ++c) rec.commands[c][slot] = sent[c];
  }
  rec.hash = Hash(game.world());
  return rec;
}

// The whole runner: seats, agents, step, referee, events, kick-off starts; a new game (the same
// agents, reset, and the next World seed) whenever one ends.
void BM_Game22Random(benchmark::State& state) {
  const Params params = GameParams();
  Teams<agent::RandomAgent> teams(params, 1);
  std::uint64_t seed = 1;
  experiment::GameOptions o;
  o.seed = seed;
  auto game = std::make_unique<experiment::GameRunner>(params, teams.left, teams.right, o);
  std::int64_t cycles = 0, games = 0, events = 0;
  for (auto _ : state) {
    if (game->over()) {
      events += static_cast<std::int64_t>(game->events().size());
      ++games;
      o.seed = ++seed;
      game = std::make_unique<experiment::GameRunner>(params, teams.left, teams.right, o);
    }
    game->Cycle();
    ++cycles;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["games"] = static_cast<double>(games);
  if (games > 0) {
    state.counters["events/game"] = static_cast<double>(events) / static_cast<double>(games);
  }
}
BENCHMARK(BM_Game22Random);

// The game loop alone: the recorded game played again by its agents (reset: the same game) with
// agent::PlayCycle and the runner's kick-off starts at the same cycles, no events derived.
void BM_PlayCycle22Random(benchmark::State& state) {
  const Params params = GameParams();
  const Recorded rec = Record(params, 1);
  Teams<agent::RandomAgent> teams(params, 1);
  std::vector<agent::Seat> seats;
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    seats.emplace_back(slot, teams.agents[static_cast<std::size_t>(slot)].get());
  }
  const auto restart = [&](World& w) {
    w = rec.start;
    for (agent::Seat& s : seats) {
      s.agent->Reset();
      s.world_model.Forget();
    }
  };
  World w;
  restart(w);
  Commands cmds{};
  std::size_t c = 0;
  std::int64_t cycles = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent::PlayCycle(params, w, seats, cmds));
    if (rec.kick_off_after[c]) TrainerStart(params, w);
    ++cycles;
    if (++c == rec.commands.size()) {
      if (Hash(w) != rec.hash) state.SkipWithError("the game loop did not replay the game");
      restart(w);
      c = 0;
    }
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlayCycle22Random);

// The step alone: the recorded game's commands applied again (Step with the server's shuffled
// order, the referee, the kick-off starts), bit for bit the same game.
void BM_Step22Random(benchmark::State& state) {
  const Params params = GameParams();
  const Recorded rec = Record(params, 1);
  World w = rec.start;
  std::size_t c = 0;
  std::int64_t cycles = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Step(params, w, rec.commands[c]));
    if (rec.kick_off_after[c]) TrainerStart(params, w);
    ++cycles;
    if (++c == rec.commands.size()) {
      if (Hash(w) != rec.hash) state.SkipWithError("the replayed commands did not replay the game");
      w = rec.start;  // one copy per game
      c = 0;
    }
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["cycles/game"] = static_cast<double>(rec.commands.size());
}
BENCHMARK(BM_Step22Random);

// One whole match per iteration (MakeTeam for both sides, the game to time over, the
// statistics with their lists, as `imbbop match` plays it): the paper's era1999 parameters with
// no extra halves, so every game is two halves of 3,000 cycles (plus the kick-off waits); each
// iteration the next world seed. The target: 0.2 s a game or less on one core.
void BM_Match(benchmark::State& state, const char* left, const char* right) {
  Params params = Params::Era1999();
  params.nr_extra_halfs = 0;
  const agent::TeamSpec l = agent::ParseTeam(left), r = agent::ParseTeam(right);
  experiment::MatchOptions o;
  std::int64_t cycles = 0, games = 0, goals = 0;
  for (auto _ : state) {
    o.seed = static_cast<std::uint64_t>(games) + 1;
    const experiment::MatchResult m = experiment::PlayMatch(params, l, r, o);
    if (!m.time_over) state.SkipWithError("a match did not reach time over");
    cycles += m.cycles;
    goals += m.score[0] + m.score[1];
    ++games;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["games/s"] =
      benchmark::Counter(static_cast<double>(games), benchmark::Counter::kIsRate);
  if (games > 0) {
    state.counters["cycles/game"] = static_cast<double>(cycles) / static_cast<double>(games);
    state.counters["goals/game"] = static_cast<double>(goals) / static_cast<double>(games);
  }
}
BENCHMARK_CAPTURE(BM_Match, cmu99_vs_cmu98, "cmu99", "cmu98")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Match, cmu98_vs_cmu98, "cmu98", "cmu98")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Match, cmu99_vs_cmu99, "cmu99", "cmu99")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace imbbop
