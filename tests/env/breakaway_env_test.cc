// (the counting operator new below is malloc-based: GCC's inlining check cannot tell)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include "imbbop/env/breakaway_env.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "imbbop/agent/world_model.h"
#include "imbbop/sim/rng.h"

// every allocation of this test program counted (Step and Observe must make none)
namespace {
std::size_t g_allocations = 0;
}  // namespace

// every plain form replaced, so that none is paired with a sanitizer's own (ASan reports a
// nothrow new freed by a replaced delete as a mismatch)
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept {
  return operator new(n, t);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace imbbop::env {
namespace {

using experiment::Cause;
using experiment::OutcomeOf;
using experiment::TrialRecord;

// Index of a feature by name.
int Feature(const EnvConfig& c, int seat, const std::string& name) {
  const std::vector<std::string> names = FeatureNames(c, seat);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no feature " << name;
  return 0;
}

// The study's trials of s1 against goalie.
std::vector<TrialRecord> StudyTrials(const Params& params, std::int64_t budget,
                                     const char* goalie = "g2") {
  std::vector<TrialRecord> trials;
  experiment::RunPairing(params, agent::ParseStrategy("s1", agent::Role::kStriker),
                         agent::ParseStrategy(goalie, agent::Role::kGoalie), budget, 7, {}, nullptr,
                         &trials);
  return trials;
}

class StudyEquality : public ::testing::TestWithParam<const char*> {};

// high mode: the policy "shoot iff shot_margin < 1 or cycles_to_steal < 6" on Observe's features
// is strategy s1 = imbbop(margin=1,steal=6), trial for trial
TEST_P(StudyEquality, HighLevelThresholdPolicyIsS1) {
  for (const char* goalie : {"g2", "g1", "g3"}) {
    SCOPED_TRACE(goalie);
    EnvConfig c;
    c.params = Params::Profile(GetParam());
    c.goalie = goalie;
    BreakawayEnv env(c);
    const int margin = Feature(c, 0, "shot_margin");
    const int steal = Feature(c, 0, "cycles_to_steal");
    const std::vector<TrialRecord> trials = StudyTrials(c.params, 30000, goalie);
    ASSERT_GE(trials.size(), 200u);
    std::vector<double> obs(static_cast<std::size_t>(ObservationSize(c)));
    int shots = 0;
    for (const TrialRecord& want : trials) {
      env.Reset(want.seed);
      while (!env.done()) {
        env.Observe(0, obs);
        const bool shoot = obs[std::size_t(margin)] < 1.0 || obs[std::size_t(steal)] < 6.0;
        const std::array<double, 3> a{shoot ? 1.0 : 0.0, 0.0, 0.0};
        env.Step(a);
      }
      const TrialRecord& got = env.record();
      ASSERT_EQ(got.cause, want.cause) << "seed " << want.seed;
      ASSERT_EQ(got.cycles, want.cycles) << "seed " << want.seed;
      ASSERT_EQ(got.shot, want.shot) << "seed " << want.seed;
      ASSERT_EQ(got.decision_cycle, want.decision_cycle) << "seed " << want.seed;
      ASSERT_EQ(got.shot_margin, want.shot_margin) << "seed " << want.seed;
      ASSERT_EQ(got.shot_speed, want.shot_speed) << "seed " << want.seed;
      ASSERT_EQ(got.kicks, want.kicks) << "seed " << want.seed;
      ASSERT_EQ(got.cycles_to_steal, want.cycles_to_steal) << "seed " << want.seed;
      ASSERT_EQ(got.model_shot_speed, want.model_shot_speed) << "seed " << want.seed;
      ASSERT_EQ(got.goalie_x, want.goalie_x) << "seed " << want.seed;
      shots += got.shot ? 1 : 0;
    }
    EXPECT_GT(shots, 100);
  }
}

// low mode: a learner replaying the study striker's own commands plays the study's trial
TEST_P(StudyEquality, LowLevelReplayOfStudyStrikerIsTheStudysTrial) {
  EnvConfig c;
  c.params = Params::Profile(GetParam());
  c.mode = ActionMode::kLow;
  c.model_features = false;
  BreakawayEnv env(c);
  const std::vector<TrialRecord> trials = StudyTrials(c.params, 30000);
  ASSERT_GE(trials.size(), 200u);
  auto striker =
      agent::MakeStartedAgent(c.params, agent::ParseStrategy("s1", agent::Role::kStriker));
  agent::WorldModel wm(env.slot(0));
  const std::vector<ActionBound> bounds = ActionBounds(c, 0);
  for (const TrialRecord& want : trials) {
    env.Reset(want.seed);
    striker->Reset();
    wm.Forget();
    while (!env.done()) {
      wm.UpdateFromFullState(env.world());
      const BodyCommand cmd = striker->Act(wm.belief()).body;
      std::array<double, 3> a{0.0, 0.0, 0.0};
      switch (cmd.kind) {
        case BodyCommand::Kind::kDash:
          a = {double(kDash), cmd.a, cmd.b};
          break;
        case BodyCommand::Kind::kTurn:
          a = {double(kTurn), cmd.a, 0.0};
          break;
        case BodyCommand::Kind::kKick:
          a = {double(kKick), cmd.a, cmd.b};
          break;
        case BodyCommand::Kind::kNone:
          break;
        default:
          FAIL() << "unexpected command kind";
      }
      env.Step(a);
    }
    const TrialRecord& got = env.record();
    ASSERT_EQ(got.cycles, want.cycles) << "seed " << want.seed;
    ASSERT_EQ(OutcomeOf(got.cause), OutcomeOf(want.cause)) << "seed " << want.seed;
    ASSERT_EQ(got.goalie_x, want.goalie_x) << "seed " << want.seed;
    ASSERT_EQ(got.goalie_y, want.goalie_y) << "seed " << want.seed;
    // a low-level striker reports no shot
    EXPECT_FALSE(got.shot);
    if (OutcomeOf(got.cause) == experiment::Outcome::kCaught) {
      EXPECT_EQ(got.cause, Cause::kCaughtBeforeShot);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Profiles, StudyEquality, ::testing::Values("era1999", "rcss19"));

// A random valid action for seat (uniform over its kinds and their ranges).
std::array<double, 3> RandomAction(const EnvConfig& c, int seat, Rng& rng) {
  const int count = ActionCount(c, seat);
  const int kind = static_cast<int>(rng.Below(static_cast<std::uint64_t>(count)));
  std::array<double, 3> a{double(kind), 0.0, 0.0};
  if (c.mode == ActionMode::kHigh) return a;
  const Params& p = c.params;
  switch (kind) {
    case kDash:
      a[1] = rng.Uniform(p.min_dash_power, p.max_dash_power);
      a[2] = rng.Uniform(p.min_dash_angle, p.max_dash_angle);
      break;
    case kTurn:
      a[1] = rng.Uniform(p.minmoment, p.maxmoment);
      break;
    case kKick:
      a[1] = rng.Uniform(0.0, p.maxpower);
      a[2] = rng.Uniform(-180.0, 180.0);
      break;
    case kCatch:
      a[1] = rng.Uniform(p.min_catch_angle, p.max_catch_angle);
      break;
    default:
      break;
  }
  return a;
}

std::vector<EnvConfig> Configs() {
  std::vector<EnvConfig> out;
  for (ActionMode mode : {ActionMode::kHigh, ActionMode::kLow}) {
    for (int strikers : {1, 2}) {
      EnvConfig c;
      c.mode = mode;
      c.strikers = strikers;
      c.learners = strikers == 1 ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2};
      out.push_back(c);
      EnvConfig g = c;
      g.learners = {strikers};  // the goalie alone learns
      out.push_back(g);
    }
  }
  return out;
}

// Steps env with random actions until done (or max), from rng.
void RandomSteps(BreakawayEnv& env, Rng& rng, int max_steps) {
  const EnvConfig& c = env.config();
  std::vector<double> a(c.learners.size() * kActionWidth);
  for (int k = 0; k < max_steps && !env.done(); ++k) {
    for (std::size_t l = 0; l < c.learners.size(); ++l) {
      const std::array<double, 3> x = RandomAction(c, c.learners[l], rng);
      std::copy(x.begin(), x.end(), a.begin() + static_cast<std::ptrdiff_t>(l * kActionWidth));
    }
    env.Step(a);
  }
}

TEST(BreakawayEnv, SameSeedSameWorld) {
  for (const EnvConfig& c : Configs()) {
    BreakawayEnv a(c), b(c);
    for (std::uint64_t seed : {1u, 2u, 99u}) {
      Rng ra(seed), rb(seed);
      a.Reset(seed);
      b.Reset(seed);
      EXPECT_EQ(Hash(a.world()), Hash(b.world()));
      RandomSteps(a, ra, 40);
      RandomSteps(b, rb, 40);
      EXPECT_EQ(Hash(a.world()), Hash(b.world()));
      EXPECT_EQ(a.cycles(), b.cycles());
      // a different seed starts differently
      b.Reset(seed + 1000);
      EXPECT_NE(Hash(a.world()), Hash(b.world()));
    }
  }
}

TEST(BreakawayEnv, FeaturesWithinObservationBounds) {
  for (EnvConfig c : Configs()) {
    for (bool model : {true, false}) {
      c.model_features = model;
      BreakawayEnv env(c);
      const std::vector<ActionBound> bounds = ObservationBounds(c);
      ASSERT_EQ(bounds.size(), std::size_t(ObservationSize(c)));
      for (int seat = 0; seat <= c.strikers; ++seat) {
        ASSERT_EQ(FeatureNames(c, seat).size(), bounds.size());
      }
      std::vector<double> obs(bounds.size());
      Rng rng(5);
      int steps = 0;
      for (std::uint64_t seed = 0; seed < 12; ++seed) {
        env.Reset(seed);
        while (!env.done()) {
          for (int seat = 0; seat <= c.strikers; ++seat) {
            env.Observe(seat, obs);
            for (std::size_t i = 0; i < obs.size(); ++i) {
              ASSERT_TRUE(std::isfinite(obs[i]));
              ASSERT_GE(obs[i], bounds[i].low) << FeatureNames(c, seat)[i];
              ASSERT_LE(obs[i], bounds[i].high) << FeatureNames(c, seat)[i];
            }
          }
          RandomSteps(env, rng, 1);
          ++steps;
        }
      }
      EXPECT_GT(steps, 100);
    }
  }
}

TEST(BreakawayEnv, StepAndObserveAllocateNothing) {
  for (const EnvConfig& c : Configs()) {
    const std::size_t built = g_allocations;
    BreakawayEnv env(c);
    ASSERT_GT(g_allocations, built);  // the counter counts
    std::vector<double> obs(static_cast<std::size_t>(ObservationSize(c)));
    std::vector<double> a(c.learners.size() * kActionWidth);
    Rng rng(2);
    std::size_t during = 0;
    int steps = 0;
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      env.Reset(seed);
      while (!env.done()) {
        for (std::size_t l = 0; l < c.learners.size(); ++l) {
          const std::array<double, 3> x = RandomAction(c, c.learners[l], rng);
          std::copy(x.begin(), x.end(), a.begin() + static_cast<std::ptrdiff_t>(l * kActionWidth));
        }
        const std::size_t before = g_allocations;
        env.Step(a);
        for (int seat = 0; seat <= c.strikers; ++seat) env.Observe(seat, obs);
        during += g_allocations - before;
        ++steps;
      }
    }
    EXPECT_EQ(during, 0u) << "over " << steps << " steps";
  }
}

TEST(BreakawayEnv, FeatureNames) {
  EnvConfig c;
  c.strikers = 2;
  const std::vector<std::string> n = FeatureNames(c, 0);
  ASSERT_EQ(n.size(), std::size_t(ObservationSize(c)));
  EXPECT_EQ(n[0], "self_x");
  EXPECT_EQ(n[9], "ball_vx");
  EXPECT_EQ(n[13], "shot_margin");
  EXPECT_EQ(n[19], "other0_x");
  EXPECT_EQ(n[23], "other0_better_shot_gain");
  EXPECT_EQ(n[25], "other1_x");
  EXPECT_EQ(FeatureNames(c, 2)[18], "holding");
}

// The message of the invalid_argument Step throws for action a of learner 0 (else "").
std::string StepError(BreakawayEnv& env, std::vector<double> a) {
  try {
    env.Step(a);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(BreakawayEnv, RejectsBadActionsNamingThem) {
  const double nan = std::nan("");
  EnvConfig low;
  low.mode = ActionMode::kLow;
  low.learners = {0, 1};
  BreakawayEnv env(low);
  env.Reset(3);
  const std::uint64_t before = Hash(env.world());
  const std::string s = "learner 0 (striker, left 9): ";
  const std::string g = "learner 1 (goalie, right 1): ";
  const std::vector<double> ok{0, 0, 0};
  auto both = [&](std::vector<double> striker, std::vector<double> goalie) {
    striker.insert(striker.end(), goalie.begin(), goalie.end());
    return striker;
  };
  EXPECT_EQ(StepError(env, both({1, 250, 0}, ok)), s + "dash power 250 is outside [-100, 100]");
  EXPECT_EQ(StepError(env, both({1, 50, 200}, ok)), s + "dash dir 200 is outside [-180, 180]");
  EXPECT_EQ(StepError(env, both({2, -181, 0}, ok)), s + "turn moment -181 is outside [-180, 180]");
  EXPECT_EQ(StepError(env, both({3, -1, 0}, ok)), s + "kick power -1 is outside [0, 100]");
  EXPECT_EQ(StepError(env, both({3, 50, 181}, ok)), s + "kick dir 181 is outside [-180, 180]");
  EXPECT_EQ(StepError(env, both({4, 0, 0}, ok)), s + "catch (kind 4) is the goalie's only");
  EXPECT_EQ(StepError(env, both(ok, {4, 91, 0})), g + "catch dir 91 is outside [-90, 90]");
  EXPECT_EQ(StepError(env, both(ok, {5, 0, 0})), g + "kind 5 is outside [0, 4]");
  EXPECT_EQ(StepError(env, both({1.5, 0, 0}, ok)), s + "kind 1.5 is not an integer");
  EXPECT_EQ(StepError(env, both({-1, 0, 0}, ok)), s + "kind -1 is outside [0, 3]");
  EXPECT_EQ(StepError(env, both({0, nan, 0}, ok)), s + "action component 1 is not finite (nan)");
  EXPECT_EQ(StepError(env, both({0, 0, INFINITY}, ok)),
            s + "action component 2 is not finite (inf)");
  EXPECT_NE(StepError(env, {0, 0, 0}).find("expected 6"), std::string::npos);
  // nothing stepped
  EXPECT_EQ(Hash(env.world()), before);
  EXPECT_EQ(env.cycles(), 0);
  // unused components are ignored; the bounds' edges are accepted
  EXPECT_EQ(StepError(env, both({0, 1e9, -1e9}, {2, 180, 1e9})), "");
  EXPECT_EQ(StepError(env, both({1, 100, -180}, {4, -90, 0})), "");

  EnvConfig high;
  high.learners = {0, 1};
  BreakawayEnv h(high);
  h.Reset(3);
  EXPECT_EQ(StepError(h, {2, 0, 0, 0, 0, 0}),
            s + "pass (choice 2) needs a teammate (strikers = 1)");
  EXPECT_EQ(StepError(h, {3, 0, 0, 0, 0, 0}), s + "choice 3 is outside [0, 1]");
  EXPECT_EQ(StepError(h, {0, 0, 0, 2, 0, 0}), g + "choice 2 is outside [0, 1]");
  EXPECT_EQ(StepError(h, {0.5, 0, 0, 0, 0, 0}), s + "choice 0.5 is not an integer");
  EXPECT_EQ(StepError(h, {1, 7, 7, 1, 7, 7}), "");

  // after the end
  BreakawayEnv e(high);
  e.Reset(4);
  while (!e.done()) e.Step(std::vector<double>{0, 0, 0, 0, 0, 0});
  EXPECT_EQ(StepError(e, {0, 0, 0, 0, 0, 0}), "step after the trial ended: call reset");
  BreakawayEnv fresh(high);
  EXPECT_EQ(StepError(fresh, {0, 0, 0, 0, 0, 0}), "step after the trial ended: call reset");
}

TEST(BreakawayEnv, ActionBoundsAreAccepted) {
  for (const EnvConfig& c : Configs()) {
    for (int seat : c.learners) {
      const std::vector<ActionBound> b = ActionBounds(c, seat);
      ASSERT_EQ(b.size(), std::size_t(kActionWidth));
      EXPECT_EQ(b[0].low, 0.0);
      EXPECT_EQ(b[0].high, ActionCount(c, seat) - 1);
    }
  }
  EnvConfig low;
  low.mode = ActionMode::kLow;
  low.learners = {0, 1};
  EXPECT_EQ(ActionCount(low, 0), 4);
  EXPECT_EQ(ActionCount(low, 1), 5);
  EnvConfig high;
  high.strikers = 2;
  EXPECT_EQ(ActionCount(high, 0), 4);
  EXPECT_EQ(ActionCount(high, 2), 2);
}

TEST(BreakawayEnv, RejectsBadConfigs) {
  EnvConfig c;
  c.strikers = 3;
  EXPECT_THROW(ValidateConfig(c), std::invalid_argument);
  c = {};
  c.learners = {};
  EXPECT_THROW(ValidateConfig(c), std::invalid_argument);
  c = {};
  c.learners = {2};
  EXPECT_THROW(ValidateConfig(c), std::invalid_argument);
  c = {};
  c.learners = {1, 0};
  EXPECT_THROW(ValidateConfig(c), std::invalid_argument);
  c = {};
  c.goalie = "s1";  // a striker
  EXPECT_THROW(ValidateConfig(c), agent::StrategyError);
  c = {};
  c.learners = {1};
  c.striker = "nonsense";
  EXPECT_THROW(BreakawayEnv{c}, agent::StrategyError);
  for (const double d : {5.0, 50.5, std::nan("")}) {
    c = {};
    c.setup.start_distance = d;
    EXPECT_THROW(ValidateConfig(c), std::invalid_argument) << d;
  }
  c = {};
  c.setup.angle_jitter = -1.0;
  EXPECT_THROW(ValidateConfig(c), std::invalid_argument);
  c = {};
  c.setup.start_distance = 50.0;
  EXPECT_NO_THROW(ValidateConfig(c));
  c = {};
  EXPECT_NO_THROW(ValidateConfig(c));
}

TEST(BreakawayEnv, RewardsAndEnds) {
  EnvConfig c;
  c.learners = {0, 1};
  BreakawayEnv env(c);
  int goals = 0, catches = 0, timeouts = 0;
  Rng rng(11);
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    env.Reset(seed);
    StepOutcome out;
    while (!env.done()) {
      const std::vector<double> a{double(rng.Below(2)), 0, 0, double(rng.Below(2)), 0, 0};
      out = env.Step(a);
      if (!env.done()) {
        EXPECT_EQ(env.reward(0), 0.0);
        EXPECT_EQ(env.reward(1), 0.0);
      }
    }
    const experiment::Outcome o = OutcomeOf(env.record().cause);
    EXPECT_NE(out.terminated, out.truncated);
    EXPECT_EQ(out.truncated, o == experiment::Outcome::kTimeout);
    EXPECT_EQ(env.reward(0), o == experiment::Outcome::kGoal ? 1.0 : 0.0);
    EXPECT_EQ(env.reward(1), o == experiment::Outcome::kGoal     ? -1.0
                             : o == experiment::Outcome::kCaught ? 1.0
                                                                 : 0.0);
    goals += o == experiment::Outcome::kGoal;
    catches += o == experiment::Outcome::kCaught;
    timeouts += o == experiment::Outcome::kTimeout;
  }
  EXPECT_GT(goals, 0);
  EXPECT_GT(catches, 0);
  // a low-level striker that never moves times out
  EnvConfig idle;
  idle.mode = ActionMode::kLow;
  idle.setup.trial_cycle_limit = 30;
  idle.goalie = "runout(at=0)";
  BreakawayEnv e(idle);
  e.Reset(1);
  StepOutcome out;
  while (!e.done()) out = e.Step(std::vector<double>{0, 0, 0});
  EXPECT_TRUE(out.truncated);
  EXPECT_FALSE(out.terminated);
  EXPECT_EQ(e.cycles(), 30);
  EXPECT_EQ(e.record().cause, Cause::kTimeout);
  (void)timeouts;
}

// The goalie learning: intercepting catches more of s1's shots than never leaving the line does
// not matter here; the learner goalie must catch (it always catches when it can) and report
// leaving the line.
TEST(BreakawayEnv, GoalieLearnerCatches) {
  EnvConfig c;
  c.learners = {1};
  c.striker = "s1";
  BreakawayEnv env(c);
  std::vector<double> obs(static_cast<std::size_t>(ObservationSize(c)));
  const int holding = Feature(c, 1, "holding");
  int catches = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    env.Reset(seed);
    while (!env.done()) env.Step(std::vector<double>{1, 0, 0});  // intercept
    if (OutcomeOf(env.record().cause) == experiment::Outcome::kCaught) {
      ++catches;
      EXPECT_EQ(env.reward(0), 1.0);
      env.Observe(1, obs);
      EXPECT_EQ(obs[std::size_t(holding)], 1.0);
    }
  }
  EXPECT_GT(catches, 5);
}

TEST(BreakawayEnv, TwoStrikersPassReachesTheTeammate) {
  EnvConfig c;
  c.strikers = 2;
  c.learners = {0};
  BreakawayEnv env(c);
  std::vector<double> obs(static_cast<std::size_t>(ObservationSize(c)));
  const int kickable = Feature(c, 0, "ball_kickable");
  const Params& p = c.params;
  int received = 0, passes = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    env.Reset(seed);
    bool passed = false;
    while (!env.done()) {
      env.Observe(0, obs);
      const bool pass = !passed && obs[std::size_t(kickable)] == 1.0;
      passed = passed || pass;
      passes += pass ? 1 : 0;
      env.Step(std::vector<double>{pass ? 2.0 : 0.0, 0, 0});
      const Player& mate = env.world().player(Side::kLeft, 10);
      if (passed && mate.pos.dist(env.world().ball.pos) <= p.kickable_area()) {
        ++received;
        break;
      }
    }
  }
  EXPECT_GT(passes, 20);
  EXPECT_GT(received, 5);
}

// stepping VectorEnv(n) equals n BreakawayEnvs driven with the same seed streams, autoreset
// included
TEST(VectorEnv, EqualsSingleEnvsWithAutoreset) {
  for (ActionMode mode : {ActionMode::kLow, ActionMode::kHigh}) {
    EnvConfig c;
    c.mode = mode;
    c.learners = {0, 1};
    c.setup.trial_cycle_limit = 40;  // many resets
    const int n = 8;
    const std::size_t L = 2, O = std::size_t(ObservationSize(c));
    VectorEnv v(c, n);
    std::vector<std::unique_ptr<BreakawayEnv>> singles;
    std::vector<Rng> streams;
    for (int i = 0; i < n; ++i) {
      singles.push_back(std::make_unique<BreakawayEnv>(c));
      streams.push_back(Rng::ForStream(77, std::uint64_t(i)));
      singles.back()->Reset(streams.back().Next());
    }
    std::vector<double> obs(n * L * O), one(O), rewards(n * L), actions(n * L * kActionWidth);
    std::vector<std::uint8_t> term(n), trunc(n);
    v.Reset(77, obs);
    for (int i = 0; i < n; ++i) {
      for (std::size_t l = 0; l < L; ++l) {
        singles[std::size_t(i)]->Observe(c.learners[l], one);
        for (std::size_t k = 0; k < O; ++k) ASSERT_EQ(obs[(i * L + l) * O + k], one[k]);
      }
    }
    Rng rng(3);
    std::vector<bool> reset_next(n, false);
    int resets = 0;
    for (int step = 0; step < 200; ++step) {
      for (int i = 0; i < n; ++i) {
        for (std::size_t l = 0; l < L; ++l) {
          const std::array<double, 3> a = RandomAction(c, c.learners[l], rng);
          std::copy(a.begin(), a.end(), actions.begin() + std::ptrdiff_t((i * L + l) * 3));
        }
      }
      v.Step(actions, obs, rewards, term, trunc);
      for (int i = 0; i < n; ++i) {
        BreakawayEnv& e = *singles[std::size_t(i)];
        if (reset_next[std::size_t(i)]) {
          e.Reset(streams[std::size_t(i)].Next());
          ++resets;
          EXPECT_EQ(term[std::size_t(i)], 0);
          EXPECT_EQ(trunc[std::size_t(i)], 0);
          EXPECT_EQ(rewards[i * L], 0.0);
          EXPECT_EQ(v.env(i).cycles(), 0);
          reset_next[std::size_t(i)] = false;
        } else {
          const StepOutcome out =
              e.Step(std::span<const double>(actions).subspan(i * L * 3, L * 3));
          EXPECT_EQ(term[std::size_t(i)], out.terminated ? 1 : 0);
          EXPECT_EQ(trunc[std::size_t(i)], out.truncated ? 1 : 0);
          for (std::size_t l = 0; l < L; ++l) EXPECT_EQ(rewards[i * L + l], e.reward(int(l)));
          reset_next[std::size_t(i)] = out.terminated || out.truncated;
        }
        ASSERT_EQ(Hash(e.world()), Hash(v.env(i).world())) << "step " << step << " env " << i;
        for (std::size_t l = 0; l < L; ++l) {
          e.Observe(c.learners[l], one);
          for (std::size_t k = 0; k < O; ++k) ASSERT_EQ(obs[(i * L + l) * O + k], one[k]);
        }
      }
    }
    EXPECT_GT(resets, 20);
  }
}

// batch size independence: sub-environment i of VectorEnv(8) and of VectorEnv(3) (i < 3) run
// the same trials
TEST(VectorEnv, SubEnvironmentsDoNotDependOnTheBatchSize) {
  EnvConfig c;
  c.mode = ActionMode::kLow;
  c.setup.trial_cycle_limit = 30;
  VectorEnv big(c, 8), small(c, 3);
  const std::size_t O = std::size_t(ObservationSize(c));
  std::vector<double> ob(8 * O), os(3 * O), rb(8), rs(3), ab(8 * 3, 0.0), as(3 * 3, 0.0);
  std::vector<std::uint8_t> tb(8), trb(8), ts(3), trs(3);
  big.Reset(5, ob);
  small.Reset(5, os);
  for (int step = 0; step < 100; ++step) {
    for (int i = 0; i < 3; ++i) {
      // dash straight on
      ab[std::size_t(i) * 3] = as[std::size_t(i) * 3] = 1.0;
      ab[std::size_t(i) * 3 + 1] = as[std::size_t(i) * 3 + 1] = 60.0 + 10 * i;
    }
    big.Step(ab, ob, rb, tb, trb);
    small.Step(as, os, rs, ts, trs);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(Hash(big.env(i).world()), Hash(small.env(i).world()));
      ASSERT_EQ(tb[std::size_t(i)], ts[std::size_t(i)]);
    }
    for (std::size_t k = 0; k < 3 * O; ++k) ASSERT_EQ(ob[k], os[k]);
  }
  EXPECT_THROW(VectorEnv(c, 0), std::invalid_argument);
  // a bad action names its sub-environment
  std::vector<double> bad(8 * 3, 0.0);
  bad[5 * 3] = 9;
  try {
    big.Step(bad, ob, rb, tb, trb);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sub-environment 5: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace imbbop::env
