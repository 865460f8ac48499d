#include "imbbop/experiment/breakaway.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "imbbop/agent/belief.h"
#include "imbbop/sim/step.h"

namespace imbbop::experiment {
namespace {

constexpr int kStriker = SlotOf(Side::kLeft, 9);
constexpr int kGoalie = SlotOf(Side::kRight, 1);

void Recover(const Params& params, Player& p) {
  p.stamina = params.stamina_max;
  p.effort = params.effort_init;
  p.recovery = params.recover_init;
  p.capacity = params.stamina_capacity;
  p.catch_ban = 0;
}

}  // namespace

void StartTrial(const Params& params, const TrialSetup& setup, World& w) {
  const Vec2 goal{Params::kPitchLength * 0.5, 0.0};
  const double dist = setup.start_distance + w.rng.Uniform(-1.0, 1.0) * setup.distance_jitter;
  const double bearing = 180.0 + w.rng.Uniform(-1.0, 1.0) * setup.angle_jitter;
  const Vec2 ball = goal + Vec2::FromPolarDeg(dist, bearing);
  const Vec2 striker = goal + Vec2::FromPolarDeg(dist + 0.5, bearing);
  const double striker_body = NormalizeDeg(bearing + 180.0);
  const Vec2 goalie{goal.x - setup.goalie_depth, 0.0};
  const double goalie_body = 180.0;
  const Vec2 still{};
  w.ball_catcher = -1;
  TrainerChangeMode(params, w, PlayMode::kPlayOn);
  TrainerMoveBall(w, ball, still);
  TrainerMovePlayer(params, w, kStriker, striker, &striker_body, &still);
  TrainerMovePlayer(params, w, kGoalie, goalie, &goalie_body, &still);
  if (setup.recover_stamina) {
    Recover(params, w.players[kStriker]);
    Recover(params, w.players[kGoalie]);
  }
  w.referee.prev_ball_pos = ball;
}

PairingResult RunPairing(const Params& params, const agent::StrategySpec& striker_spec,
                         const agent::StrategySpec& goalie_spec, std::int64_t budget,
                         std::uint64_t seed, const TrialSetup& setup, CycleObserver* observer) {
  PairingResult r;
  r.striker = striker_spec;
  r.goalie = goalie_spec;
  r.seed = seed;
  World w = MakeWorld(params, seed);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(params, w, Side::kLeft, 9, false, {0.0, 0.0}, 0.0);
  AddPlayer(params, w, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
  const auto striker = agent::MakeAgent(params, striker_spec);
  const auto goalie = agent::MakeAgent(params, goalie_spec);
  StartTrial(params, setup, w);
  Commands cmds{};
  agent::Belief bs, bg;  // kept across cycles: only what changes is updated
  int trial_cycles = 0;
  for (std::int64_t c = 0; c < budget; ++c) {
    agent::UpdateExactBelief(w, kStriker, bs);
    agent::UpdateExactBelief(w, kGoalie, bg);
    cmds[kStriker] = striker->Act(params, bs);
    cmds[kGoalie] = goalie->Act(params, bg);
    const Events ev = Step(params, w, cmds);
    ++r.cycles;
    ++trial_cycles;
    if (observer != nullptr) observer->OnCycle(w);
    Outcome outcome;
    if (ev.goal == Side::kLeft) {
      outcome = Outcome::kGoal;
    } else if (w.ball_catcher == kGoalie) {
      outcome = Outcome::kCaught;
    } else if (w.play_mode != PlayMode::kPlayOn) {
      outcome = Outcome::kMissed;
    } else if (trial_cycles >= setup.trial_cycle_limit) {
      outcome = Outcome::kTimeout;
    } else {
      continue;
    }
    // the trial is over: count it, then the trainer sets up the next one
    ++r.attempts;
    switch (outcome) {
      case Outcome::kGoal:
        ++r.goals;
        break;
      case Outcome::kCaught:
        ++r.caught;
        break;
      case Outcome::kMissed:
        ++r.missed;
        break;
      case Outcome::kTimeout:
        ++r.timeouts;
        break;
    }
    if (const auto shot = striker->shot()) {
      ++r.shots;
      r.shot_distance_sum += shot->goal_distance;
    }
    if (observer != nullptr) observer->OnTrialEnd(outcome);
    StartTrial(params, setup, w);
    striker->Reset();
    goalie->Reset();
    trial_cycles = 0;
  }
  return r;
}

std::uint64_t ShardSeed(std::uint64_t study_seed, std::size_t cell, std::uint64_t shard) {
  Rng r = Rng::ForStream(study_seed, (static_cast<std::uint64_t>(cell) << 32) | shard);
  return r.Next();
}

StudyResult RunStudy(const StudyConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  struct Work {
    std::size_t cell;
    std::int64_t budget;
    std::uint64_t seed;
  };
  const std::size_t ng = cfg.goalies.size();
  const std::size_t cells = cfg.strikers.size() * ng;
  const std::int64_t shard = std::max<std::int64_t>(1, cfg.setup.shard_cycles);
  std::vector<Work> work;
  for (std::size_t i = 0; i < cells; ++i) {
    std::int64_t left = cfg.cycles_per_pairing;
    for (std::uint64_t k = 0; left > 0; ++k) {
      const std::int64_t b = std::min(left, shard);
      // seed of (study seed, cell, shard): independent of how the work is scheduled
      work.push_back({i, b, ShardSeed(cfg.seed, i, k)});
      left -= b;
    }
  }
  std::vector<PairingResult> parts(work.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  const std::int64_t total = cfg.cycles_per_pairing * static_cast<std::int64_t>(cells);
  auto worker = [&] {
    for (;;) {
      const std::size_t w = next.fetch_add(1);
      if (w >= work.size()) return;
      const Work& item = work[w];
      parts[w] = RunPairing(cfg.params, cfg.strikers[item.cell / ng], cfg.goalies[item.cell % ng],
                            item.budget, item.seed, cfg.setup);
      done += item.budget;
    }
  };
  const int threads = std::max(1, std::min<int>(cfg.threads, static_cast<int>(work.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  if (cfg.progress) {
    // the calling thread reports progress while the others work, then joins them
    std::thread main_worker(worker);
    while (done.load() < total && next.load() <= work.size()) {
      cfg.progress(done.load(), total);
      if (done.load() >= total) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (next.load() >= work.size() && done.load() >= total) break;
    }
    main_worker.join();
    cfg.progress(total, total);
  } else {
    worker();
  }
  for (std::thread& t : pool) t.join();

  StudyResult out;
  out.cells.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    out.cells[i].striker = cfg.strikers[i / ng];
    out.cells[i].goalie = cfg.goalies[i % ng];
    out.cells[i].seed = cfg.seed;
  }
  for (std::size_t w = 0; w < work.size(); ++w) out.cells[work[w].cell].Add(parts[w]);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace imbbop::experiment
