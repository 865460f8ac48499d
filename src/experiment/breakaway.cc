#include "imbbop/experiment/breakaway.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/game_loop.h"
#include "imbbop/sim/step.h"

namespace imbbop::experiment {
namespace {

constexpr int kStriker = SlotOf(Side::kLeft, 9);
constexpr int kGoalie = SlotOf(Side::kRight, 1);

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
  TrainerChangeMode(params, w, PlayMode::kPlayOn);
  TrainerMoveBall(w, ball, still);
  TrainerMovePlayer(params, w, kStriker, striker, &striker_body, &still);
  TrainerMovePlayer(params, w, kGoalie, goalie, &goalie_body, &still);
  TrainerRecover(params, w);
}

void TrialJudge::Begin(const World& w, std::uint64_t seed) {
  rec_ = TrialRecord{};
  rec_.seed = seed;
  trial_start_ = w.time;
  rec_.start_x = w.ball.pos.x;
  rec_.start_y = w.ball.pos.y;
  released_ = rebound_ = post_ = false;
  shot_time_ = -1;
}

bool TrialJudge::Observe(const Params& params, const TrialSetup& setup, const World& w,
                         const Events& ev, const std::optional<agent::ShotRecord>& shot) {
  ++rec_.cycles;
  if (!released_ && shot && shot->release_time >= 0) {
    // the final kick was this cycle's: the speed it gave (before this cycle's decay)
    released_ = true;
    shot_time_ = shot->time;
    rec_.shot_speed = w.ball.vel.r() / params.ball_decay;
  } else if (released_ && shot && shot->time != shot_time_) {
    rebound_ = true;  // the striker shot again
  }
  if (released_) {
    // anything that touches the ball after the shot makes a later catch a rebound's
    if (ev.ball_hit_post) post_ = rebound_ = true;
    for (const Player& p : w.players) rebound_ = rebound_ || (p.enabled && p.collided_ball);
  }
  if (ev.goal == Side::kLeft) {
    rec_.cause = Cause::kGoal;
  } else if (w.ball_catcher == kGoalie) {
    rec_.cause = !released_ ? Cause::kCaughtBeforeShot
                 : rebound_ ? Cause::kCaughtAfterRebound
                            : Cause::kCaughtFromShot;
    rec_.goalie_x = w.ball.pos.x;
    rec_.goalie_y = w.ball.pos.y;
  } else if (w.play_mode != PlayMode::kPlayOn) {
    // over the attacked goal line outside the goal: a goal kick, or a corner off the goalie
    const bool over_goal_line =
        w.play_mode == PlayMode::kGoalKickRight || w.play_mode == PlayMode::kCornerKickLeft;
    rec_.cause = !released_       ? Cause::kOutOfPlay
                 : post_          ? Cause::kPost
                 : over_goal_line ? Cause::kWide
                                  : Cause::kOutOfPlay;
  } else if (rec_.cycles >= setup.trial_cycle_limit) {
    rec_.cause = Cause::kTimeout;
  } else {
    return false;
  }
  if (shot) {
    rec_.shot = true;
    rec_.decision_cycle = shot->time - trial_start_;
    rec_.decision_distance = shot->goal_distance;
    rec_.shot_margin = shot->shot_margin;
    rec_.cycles_to_steal = shot->cycles_to_steal;
    rec_.model_shot_speed = shot->model_speed;
    rec_.model_kicks = shot->model_kicks;
    rec_.kicks = shot->kicks;
  }
  return true;
}

namespace {

// The seed of trial index of a shard seeded shard_seed.
std::uint64_t TrialSeed(std::uint64_t shard_seed, std::uint64_t index) {
  Rng r = Rng::ForStream(shard_seed, index);
  return r.Next();
}

// A striker and a goalie playing trials one after another.
class TrialRunner {
 public:
  TrialRunner(const Params& params, const agent::StrategySpec& striker,
              const agent::StrategySpec& goalie, const TrialSetup& setup)
      : params_(params),
        setup_(setup),
        striker_(agent::MakeStartedAgent(params, striker)),
        goalie_(agent::MakeStartedAgent(params, goalie)),
        seats_{agent::Seat(kStriker, striker_.get()), agent::Seat(kGoalie, goalie_.get())},
        reporter_(dynamic_cast<agent::BreakawayStriker*>(striker_.get())) {}

  // Runs the trial seeded seed for at most budget cycles; false if the budget ran out first (the
  // trial is then not counted). used receives the cycles. start_time is the trial's place on
  // the pairing's clock: an observer sees the world with that clock and the pairing's score.
  bool Run(std::uint64_t seed, int start_time, std::int64_t budget, CycleObserver* observer,
           TrialRecord* rec, std::int64_t* used) {
    // a fresh world per trial, so a trial replays from its seed alone
    World& w = world_;
    w = MakeWorld(params_, seed);
    AddPlayer(params_, w, Side::kLeft, 9, false, {0.0, 0.0}, 0.0);
    AddPlayer(params_, w, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
    StartTrial(params_, setup_, w);
    striker_->Reset();
    goalie_->Reset();
    for (agent::Seat& seat : seats_) seat.world_model.Forget();
    // the striker records its decisions only for an observer that wants them
    const bool decisions =
        observer != nullptr && reporter_ != nullptr && observer->WantsDecisions();
    if (reporter_ != nullptr) reporter_->RecordDecisions(decisions);
    TrialJudge judge;
    judge.Begin(w, seed);
    Commands cmds{};
    *used = 0;
    while (*used < budget) {
      if (decisions) before_ = w;  // the world the agents decide on
      const Events ev = agent::PlayCycle(params_, w, seats_, cmds);
      ++*used;
      if (observer != nullptr) {
        // the game log's view: the pairing's clock and score run on from trial to trial
        World shown = w;
        shown.time += start_time;
        shown.score[0] += score_[0];
        shown.score[1] += score_[1];
        observer->OnCycle(shown);
        if (decisions) {
          if (const agent::DecisionRecord* d = reporter_->last_decision(); d != nullptr) {
            before_.time += start_time;
            before_.score[0] += score_[0];
            before_.score[1] += score_[1];
            observer->OnDecision(before_, shown, *d);
          }
        }
      }
      if (judge.Observe(params_, setup_, w, ev,
                        reporter_ != nullptr ? reporter_->shot() : std::nullopt)) {
        *rec = judge.record();
        rec->start_time = start_time;
        score_[0] += w.score[0];
        score_[1] += w.score[1];
        return true;
      }
    }
    return false;
  }
  const World& world() const { return world_; }

 private:
  const Params& params_;
  const TrialSetup& setup_;
  std::unique_ptr<agent::Agent> striker_, goalie_;
  World world_;
  std::array<agent::Seat, 2> seats_;   // the striker's and the goalie's
  agent::BreakawayStriker* reporter_;  // the striker's reports (nullptr: it has none)
  World before_;                       // with decisions observed: the world before the step
  std::array<int, 2> score_{};         // the pairing's score before this trial
};

// a trial's fingerprint
std::uint64_t TrialHash(const TrialRecord& r) {
  std::uint64_t h = static_cast<std::uint64_t>(r.cause) | (std::uint64_t(r.cycles) << 8) |
                    (std::uint64_t(r.decision_cycle + 1) << 24) | (std::uint64_t(r.kicks) << 40);
  std::uint64_t bits = 0;
  static_assert(sizeof(bits) == sizeof(r.shot_speed));
  std::memcpy(&bits, &r.shot_speed, sizeof bits);
  return PairingResult::CombineHash(h, bits);
}

}  // namespace

std::string_view CauseName(Cause c) {
  switch (c) {
    case Cause::kGoal:
      return "goal";
    case Cause::kCaughtBeforeShot:
      return "caught_before_shot";
    case Cause::kCaughtFromShot:
      return "caught_from_shot";
    case Cause::kCaughtAfterRebound:
      return "caught_after_rebound";
    case Cause::kWide:
      return "wide";
    case Cause::kPost:
      return "post";
    case Cause::kOutOfPlay:
      return "out_of_play";
    case Cause::kTimeout:
      return "timeout";
  }
  return "?";
}

Outcome OutcomeOf(Cause c) {
  switch (c) {
    case Cause::kGoal:
      return Outcome::kGoal;
    case Cause::kCaughtBeforeShot:
    case Cause::kCaughtFromShot:
    case Cause::kCaughtAfterRebound:
      return Outcome::kCaught;
    case Cause::kWide:
    case Cause::kPost:
    case Cause::kOutOfPlay:
      return Outcome::kMissed;
    case Cause::kTimeout:
      return Outcome::kTimeout;
  }
  return Outcome::kTimeout;
}

std::string_view OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kGoal:
      return "goal";
    case Outcome::kCaught:
      return "caught";
    case Outcome::kMissed:
      return "missed";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "?";
}

int MarginBin(double m) {
  if (!std::isfinite(m)) return kMarginBins - 1;
  const double r = std::round(m);
  if (r <= kMarginBinMin) return 0;
  if (r >= kMarginBinMax) return kMarginBinMax - kMarginBinMin;
  return static_cast<int>(r) - kMarginBinMin;
}

PairingResult RunPairing(const Params& params, const agent::StrategySpec& striker_spec,
                         const agent::StrategySpec& goalie_spec, std::int64_t budget,
                         std::uint64_t seed, const TrialSetup& setup, CycleObserver* observer,
                         std::vector<TrialRecord>* trials) {
  PairingResult r;
  r.striker = striker_spec;
  r.goalie = goalie_spec;
  r.seed = seed;
  TrialRunner runner(params, striker_spec, goalie_spec, setup);
  std::int64_t c = 0;
  int time = 0;
  for (std::uint32_t index = 0; c < budget; ++index) {
    TrialRecord rec;
    std::int64_t used = 0;
    const bool done = runner.Run(TrialSeed(seed, index), time, budget - c, observer, &rec, &used);
    c += used;
    r.cycles += used;
    time += runner.world().time;  // the trial's clock (it stands still in stoppages)
    if (!done) break;             // cut off by the end of the budget: not counted
    rec.index = index;
    ++r.attempts;
    switch (OutcomeOf(rec.cause)) {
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
    ++r.causes[static_cast<int>(rec.cause)];
    if (rec.shot) {
      ++r.shots;
      r.shot_distance_sum += rec.decision_distance;
      const int bin = MarginBin(rec.shot_margin);
      ++r.margin_shots[bin];
      if (rec.cause == Cause::kGoal) ++r.margin_goals[bin];
    }
    r.trial_hash = PairingResult::CombineHash(r.trial_hash, TrialHash(rec));
    if (observer != nullptr) observer->OnTrialEnd(rec);
    if (trials != nullptr) trials->push_back(rec);
    // the trainer's pause before the next trial: nothing moves (the budget runs on)
    const std::int64_t pause = std::min<std::int64_t>(setup.reset_cycles, budget - c);
    c += pause;
    r.cycles += pause;
    time += static_cast<int>(pause);
  }
  return r;
}

TrialRecord ReplayTrial(const Params& params, const agent::StrategySpec& striker,
                        const agent::StrategySpec& goalie, std::uint64_t trial_seed, int start_time,
                        const TrialSetup& setup, CycleObserver* observer) {
  TrialRunner runner(params, striker, goalie, setup);
  TrialRecord rec;
  std::int64_t used = 0;
  runner.Run(trial_seed, start_time, setup.trial_cycle_limit, observer, &rec, &used);
  return rec;
}

void RunWorkers(int threads, const std::function<void()>& worker,
                const std::function<bool()>& report) {
  std::vector<std::thread> pool;
  // a thread the system cannot create is done without: the work does not depend on the count
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;
    }
  }
  std::thread reported;
  if (report) {
    try {
      reported = std::thread(worker);
    } catch (const std::system_error&) {
    }
  }
  if (reported.joinable()) {
    // the calling thread reports while the others work, then joins them
    while (report()) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    reported.join();
  } else {
    worker();
  }
  for (std::thread& t : pool) t.join();
}

std::uint64_t ShardSeed(std::uint64_t study_seed, std::size_t cell, std::uint64_t shard) {
  Rng r = Rng::ForStream(study_seed, (static_cast<std::uint64_t>(cell) << 32) | shard);
  return r.Next();
}

StudyResult RunStudy(const StudyConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  struct Work {
    std::size_t cell;
    std::uint64_t shard;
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
      work.push_back({i, k, b, ShardSeed(cfg.seed, i, k)});
      left -= b;
    }
  }
  std::vector<PairingResult> parts(work.size());
  std::vector<std::vector<TrialRecord>> part_trials(cfg.keep_trials ? work.size() : 0);
  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  const std::int64_t total = cfg.cycles_per_pairing * static_cast<std::int64_t>(cells);
  auto worker = [&] {
    for (;;) {
      const std::size_t w = next.fetch_add(1);
      if (w >= work.size()) return;
      const Work& item = work[w];
      parts[w] = RunPairing(cfg.params, cfg.strikers[item.cell / ng], cfg.goalies[item.cell % ng],
                            item.budget, item.seed, cfg.setup, nullptr,
                            cfg.keep_trials ? &part_trials[w] : nullptr);
      if (cfg.keep_trials) {
        for (TrialRecord& t : part_trials[w]) {
          t.cell = static_cast<std::uint32_t>(item.cell);
          t.shard = static_cast<std::uint32_t>(item.shard);
        }
      }
      done += item.budget;
    }
  };
  const int threads = std::max(1, std::min<int>(cfg.threads, static_cast<int>(work.size())));
  std::function<bool()> report;
  if (cfg.progress) {
    report = [&] {
      if (done.load() >= total) return false;
      cfg.progress(done.load(), total);
      return true;
    };
  }
  RunWorkers(threads, worker, report);
  if (cfg.progress) cfg.progress(total, total);

  StudyResult out;
  out.cells.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    out.cells[i].striker = cfg.strikers[i / ng];
    out.cells[i].goalie = cfg.goalies[i % ng];
    out.cells[i].seed = cfg.seed;
  }
  for (std::size_t w = 0; w < work.size(); ++w) out.cells[work[w].cell].Add(parts[w]);
  if (cfg.keep_trials) {
    std::size_t n = 0;
    for (const auto& t : part_trials) n += t.size();
    out.trials.reserve(n);
    for (const auto& t : part_trials) out.trials.insert(out.trials.end(), t.begin(), t.end());
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace imbbop::experiment
