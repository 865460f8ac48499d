// Per-trial evidence: records that add up to the pairing's counts, replay from their seed, say
// what the model predicted and what was kicked, and the files that carry them.
#include "imbbop/experiment/trials.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "imbbop/experiment/breakaway.h"

namespace imbbop::experiment {
namespace {

agent::StrategySpec S(const char* s) {
  return agent::ParseStrategy(s, agent::Role::kStriker);
}
agent::StrategySpec G(const char* g) {
  return agent::ParseStrategy(g, agent::Role::kGoalie);
}

TEST(TrialsTest, RecordsAddUpToThePairing) {
  std::vector<TrialRecord> trials;
  const PairingResult r =
      RunPairing(Params::Era1999(), S("s1"), G("g3"), 20000, 5, {}, nullptr, &trials);
  ASSERT_EQ(static_cast<int>(trials.size()), r.attempts);
  int causes = 0, shots = 0, goals = 0, binned = 0;
  for (int k = 0; k < kCauseCount; ++k) causes += r.causes[k];
  for (int k = 0; k < kMarginBins; ++k) binned += r.margin_shots[k];
  EXPECT_EQ(causes, r.attempts);
  EXPECT_EQ(binned, r.shots);
  std::int64_t cycles = 0;
  for (const TrialRecord& t : trials) {
    cycles += t.cycles;
    shots += t.shot;
    goals += t.cause == Cause::kGoal;
    EXPECT_GE(t.cycles, 1);
    EXPECT_LE(t.cycles, TrialSetup{}.trial_cycle_limit);
    if (t.shot) {
      EXPECT_GE(t.decision_cycle, 0);
      EXPECT_LT(t.decision_cycle, t.cycles);
      EXPECT_GE(t.kicks, 1);
      EXPECT_GE(t.model_kicks, 1);
      EXPECT_LE(t.model_kicks, 4);
      EXPECT_GT(t.model_shot_speed, 0.0);
    }
    // a goal needs a shot that left the foot
    if (t.cause == Cause::kGoal) {
      EXPECT_GT(t.shot_speed, 0.0);
    }
    if (t.cause == Cause::kCaughtBeforeShot) {
      EXPECT_EQ(t.shot_speed, 0.0);
    }
  }
  EXPECT_EQ(shots, r.shots);
  EXPECT_EQ(goals, r.goals);
  EXPECT_LE(cycles, r.cycles);  // the rest: the trial the budget cut off
  EXPECT_GT(r.attempts, 200);
}

TEST(TrialsTest, ATrialReplaysFromItsSeed) {
  std::vector<TrialRecord> trials;
  RunPairing(Params::Rcss19(), S("s1"), G("g2"), 5000, 77, {}, nullptr, &trials);
  ASSERT_GT(trials.size(), 20u);
  for (const std::size_t k : {std::size_t{0}, trials.size() / 2, trials.size() - 1}) {
    const TrialRecord& t = trials[k];
    const TrialRecord again = ReplayTrial(Params::Rcss19(), S("s1"), G("g2"), t.seed, t.start_time);
    EXPECT_EQ(again.cause, t.cause) << k;
    EXPECT_EQ(again.cycles, t.cycles) << k;
    EXPECT_EQ(again.decision_cycle, t.decision_cycle) << k;
    EXPECT_EQ(again.shot_speed, t.shot_speed) << k;
    EXPECT_EQ(again.start_x, t.start_x) << k;
  }
}

TEST(TrialsTest, TheExecutedShotIsTheOneTheModelRated) {
  // era1999 (no kick noise; ball noise only): the speed kicked is within 5% of the plan's for
  // most shots, and the kicks sent are the plan's
  std::vector<TrialRecord> trials;
  RunPairing(Params::Era1999(), S("s1"), G("g1"), 30000, 3, {}, nullptr, &trials);
  std::vector<double> err;
  int same_kicks = 0, shots = 0;
  for (const TrialRecord& t : trials) {
    if (!t.shot || t.shot_speed <= 0.0) continue;
    ++shots;
    err.push_back(std::fabs(t.shot_speed - t.model_shot_speed) / t.model_shot_speed);
    same_kicks += t.kicks == t.model_kicks;
  }
  ASSERT_GT(shots, 300);
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  EXPECT_LT(err[err.size() / 2], 0.05);
  EXPECT_GT(same_kicks, shots * 9 / 10);
}

TEST(TrialsTest, PausesBetweenTrialsCostCyclesNotResults) {
  TrialSetup paused;
  paused.reset_cycles = 40;
  const PairingResult a = RunPairing(Params::Era1999(), S("s2"), G("g1"), 20000, 8, {});
  const PairingResult b = RunPairing(Params::Era1999(), S("s2"), G("g1"), 20000, 8, paused);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_LT(b.attempts, a.attempts * 3 / 4);
  // each trial is its own world: the first trials are the same ones
  std::vector<TrialRecord> ta, tb;
  RunPairing(Params::Era1999(), S("s2"), G("g1"), 2000, 8, {}, nullptr, &ta);
  RunPairing(Params::Era1999(), S("s2"), G("g1"), 2000, 8, paused, nullptr, &tb);
  ASSERT_GT(tb.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(ta[k].seed, tb[k].seed);
    EXPECT_EQ(ta[k].cause, tb[k].cause);
    EXPECT_EQ(ta[k].cycles, tb[k].cycles);
  }
}

TEST(TrialsTest, MarginBins) {
  EXPECT_EQ(MarginBin(-100.0), 0);
  EXPECT_EQ(MarginBin(kMarginBinMin), 0);
  EXPECT_EQ(MarginBin(kMarginBinMin + 1), 1);
  EXPECT_EQ(MarginBin(0.0), -kMarginBinMin);
  EXPECT_EQ(MarginBin(kMarginBinMax), kMarginBinMax - kMarginBinMin);
  EXPECT_EQ(MarginBin(1e9), kMarginBinMax - kMarginBinMin);
  EXPECT_EQ(MarginBin(INFINITY), kMarginBins - 1);
  for (int c = 0; c < kCauseCount; ++c) {
    EXPECT_FALSE(CauseName(static_cast<Cause>(c)).empty());
  }
  EXPECT_EQ(OutcomeOf(Cause::kCaughtAfterRebound), Outcome::kCaught);
  EXPECT_EQ(OutcomeOf(Cause::kWide), Outcome::kMissed);
}

TEST(TrialsTest, CsvAndJsonlCarryEveryNamedColumn) {
  StudyConfig c;
  c.params = Params::Era1999();
  c.strikers = {S("s1"), S("imbbop(margin=2,steal=4)")};
  c.goalies = {G("g1")};
  c.cycles_per_pairing = 3000;
  c.keep_trials = true;
  const StudyResult r = RunStudy(c);
  ASSERT_FALSE(r.trials.empty());
  const std::string csv = TrialsCsv(c, r.trials);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  for (const char* name :
       {"pairing", "trial_index", "seed", "start_x", "start_y", "outcome", "cause", "cycles",
        "decision_cycle", "decision_distance", "shot_margin", "cycles_to_steal", "model_shot_speed",
        "shot_speed", "kicks", "goalie_x", "goalie_y"}) {
    EXPECT_NE(("," + header + ",").find(std::string(",") + name + ","), std::string::npos) << name;
  }
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, r.trials.size());
  // the spec with commas is quoted
  EXPECT_NE(csv.find("\"imbbop(margin=2,steal=4) vs g1\""), std::string::npos);
  const std::string jl = TrialsJsonl(c, r.trials);
  std::istringstream jin(jl);
  std::string first;
  std::getline(jin, first);
  const auto j = nlohmann::json::parse(first);
  EXPECT_EQ(j["pairing"], "s1 vs g1");
  EXPECT_EQ(j["trial_index"], 0);
  EXPECT_TRUE(j.contains("model_shot_speed"));
  // trials of a study: by cell, then shard, then index
  for (std::size_t k = 1; k < r.trials.size(); ++k) {
    EXPECT_LE(r.trials[k - 1].cell, r.trials[k].cell);
  }
}

// Trials without a shot (the goalie took the ball first) have every shot column empty and
// still their catch position in goalie_x/goalie_y: every row has every column, in place. (A
// row once had one shot column too few, which put goalie_x under "kicks".)
TEST(TrialsTest, TrialsWithoutAShotKeepEveryColumnInPlace) {
  StudyConfig c;
  c.params = Params::Era1999();
  c.strikers = {S("s4")};
  c.goalies = {G("g2")};
  c.cycles_per_pairing = 3000;
  c.keep_trials = true;
  const StudyResult r = RunStudy(c);
  const std::string jl = TrialsJsonl(c, r.trials);
  std::istringstream jin(jl);
  std::size_t k = 0, unshot_catches = 0;
  for (std::string line; std::getline(jin, line); ++k) {
    ASSERT_LT(k, r.trials.size());
    const TrialRecord& t = r.trials[k];
    const auto j = nlohmann::json::parse(line);
    ASSERT_EQ(j.size(), TrialColumns().size());
    if (t.shot) continue;
    for (const char* col : {"decision_cycle", "decision_distance", "shot_margin",
                            "cycles_to_steal", "model_shot_speed", "model_kicks", "shot_speed",
                            "kicks"}) {
      EXPECT_TRUE(j[col].is_null()) << col << " in " << line;
    }
    if (OutcomeOf(t.cause) == Outcome::kCaught) {
      ++unshot_catches;
      EXPECT_EQ(j["goalie_x"].get<double>(), t.goalie_x) << line;
      EXPECT_EQ(j["goalie_y"].get<double>(), t.goalie_y) << line;
    }
  }
  EXPECT_EQ(k, r.trials.size());
  EXPECT_GT(unshot_catches, 0u);  // g2 runs out and takes the ball before s4's 17 m
  std::istringstream in(TrialsCsv(c, r.trials));
  for (std::string line; std::getline(in, line);) {
    EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1,
              TrialColumns().size())
        << line;
  }
}

TEST(TrialsTest, ShotsTheModelRatesUnstoppableScore) {
  // shot-margin < 0 means the ideal goalie cannot stop the shot. With the noise-aware aim (the
  // strikers' default) such shots score at least 90% against each goalie on both profiles;
  // observed 98-100% (s1, s3 and s5, 100,000 cycles each; the margin and distance strikers
  // take most such shots against the goalies that run out). Groups with fewer than 50 such shots
  // (g2, which leaves few unstoppable shots) are not judged: at 50 shots, 90% against an
  // observed 97-100% is more than 3 sd away
  int judged = 0;
  for (const Params& p : {Params::Era1999(), Params::Rcss19()}) {
    for (const char* g : {"g1", "g2", "g3"}) {
      int shots = 0, goals = 0;
      for (const char* st : {"s1", "s3", "s5"}) {
        std::vector<TrialRecord> trials;
        RunPairing(p, S(st), G(g), 100000, 21, {}, nullptr, &trials);
        for (const TrialRecord& t : trials) {
          if (!t.shot || !(t.shot_margin < 0.0)) continue;
          ++shots;
          goals += t.cause == Cause::kGoal;
        }
      }
      if (shots < 50) continue;
      ++judged;
      EXPECT_GE(goals, 0.9 * shots) << p.profile << " " << g << ": " << goals << "/" << shots;
    }
  }
  EXPECT_GE(judged, 4);
}

}  // namespace
}  // namespace imbbop::experiment
