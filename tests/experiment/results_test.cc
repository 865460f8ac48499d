// The study's result files: StudyJson of a small real study against the StudyResult and the
// statistics it is computed from, byte-identical output for the same seed, StudyCsv's layout,
// WriteFileAtomic's failure modes, and ShardSeed replaying RunStudy's shards.
#include "imbbop/experiment/results.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <nlohmann/json.hpp>
#include "../test_util.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/stats.h"
#include "imbbop/sim/params.h"

namespace imbbop::experiment {
namespace {

namespace fs = std::filesystem;
using imbbop::test::Lines;
using imbbop::test::ReadFile;
using imbbop::test::Scratch;
using nlohmann::json;

// 2 strikers x 2 goalies, 5000 cycles each
StudyConfig SmallConfig(int threads = 2) {
  StudyConfig c;
  c.strikers = agent::ParseStrategyList({"s1", "s4"}, agent::Role::kStriker);
  c.goalies = agent::ParseStrategyList({"g1", "g2"}, agent::Role::kGoalie);
  c.cycles_per_pairing = 5000;
  c.seed = 7;
  c.threads = threads;
  return c;
}

const StudyResult& SmallStudy() {
  static const StudyResult r = RunStudy(SmallConfig());
  return r;
}

StudyMeta Meta() {
  return {"0.0-test", "era1999", "imbbop breakaway --test"};
}

// a study result with made-up counts: strikers x goalies cells
StudyResult Synthetic(const StudyConfig& c,
                      const std::vector<std::pair<int, int>>& goals_attempts) {
  StudyResult r;
  const std::size_t ng = c.goalies.size();
  for (std::size_t i = 0; i < goals_attempts.size(); ++i) {
    PairingResult p;
    p.striker = c.strikers[i / ng];
    p.goalie = c.goalies[i % ng];
    p.goals = goals_attempts[i].first;
    p.attempts = goals_attempts[i].second;
    p.caught = p.attempts - p.goals;
    p.cycles = 1000;
    r.cells.push_back(p);
  }
  return r;
}

TEST(Results, JsonHasTheMetaSetupAndEveryParameter) {
  const StudyConfig c = SmallConfig();
  const json j = json::parse(StudyJson(c, SmallStudy(), Meta()));
  EXPECT_EQ(j["imbbop_version"], "0.0-test");
  EXPECT_EQ(j["command"], "imbbop breakaway --test");
  EXPECT_EQ(j["profile"], "era1999");
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 7u);
  EXPECT_EQ(j["cycles_per_pairing"].get<std::int64_t>(), 5000);
  EXPECT_EQ(j["threads"].get<int>(), 2);

  const json& s = j["setup"];
  EXPECT_EQ(s["start_distance"].get<double>(), c.setup.start_distance);
  EXPECT_EQ(s["distance_jitter"].get<double>(), c.setup.distance_jitter);
  EXPECT_EQ(s["angle_jitter"].get<double>(), c.setup.angle_jitter);
  EXPECT_EQ(s["goalie_depth"].get<double>(), c.setup.goalie_depth);
  EXPECT_EQ(s["trial_cycle_limit"].get<int>(), c.setup.trial_cycle_limit);
  EXPECT_EQ(s["reset_cycles"].get<int>(), c.setup.reset_cycles);
  EXPECT_EQ(s["shard_cycles"].get<std::int64_t>(), c.setup.shard_cycles);

  const json& p = j["params"];
  for (const ParamInfo& info : Params::Table()) {
    const std::string name(info.name);
    ASSERT_TRUE(p.contains(name)) << name;
    EXPECT_EQ(p[name].get<double>(), c.params.*info.member) << name;
  }
  EXPECT_EQ(p["noise_model"], "per_component");  // era1999
  EXPECT_EQ(p["omni_dash"].get<bool>(), c.params.omni_dash);

  ASSERT_EQ(j["strikers"].size(), 2u);
  EXPECT_EQ(j["strikers"][0]["label"], "s1");
  EXPECT_EQ(j["strikers"][0]["spec"], "imbbop(margin=1,steal=6)");
  EXPECT_EQ(j["strikers"][1]["label"], "s4");
  EXPECT_EQ(j["strikers"][1]["spec"], "distance(d=17)");
  ASSERT_EQ(j["goalies"].size(), 2u);
  EXPECT_EQ(j["goalies"][0]["label"], "g1");
  EXPECT_EQ(j["goalies"][0]["spec"], "wait");
  EXPECT_EQ(j["goalies"][1]["label"], "g2");
  EXPECT_EQ(j["goalies"][1]["spec"], "runout(at=24)");
}

TEST(Results, JsonCellsEqualTheStudy) {
  const StudyConfig c = SmallConfig();
  const StudyResult& r = SmallStudy();
  const json j = json::parse(StudyJson(c, r, Meta()));
  ASSERT_EQ(j["cells"].size(), r.cells.size());
  int attempts = 0;
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const json& e = j["cells"][i];
    const PairingResult& cell = r.cells[i];
    const std::string what = "cell " + std::to_string(i);
    EXPECT_EQ(e["striker"], c.strikers[i / 2].Label()) << what;
    EXPECT_EQ(e["striker_spec"], c.strikers[i / 2].ToString()) << what;
    EXPECT_EQ(e["goalie"], c.goalies[i % 2].Label()) << what;
    EXPECT_EQ(e["goalie_spec"], c.goalies[i % 2].ToString()) << what;
    EXPECT_EQ(e["cycles"].get<std::int64_t>(), cell.cycles) << what;
    EXPECT_EQ(e["cycles"].get<std::int64_t>(), 5000) << what;
    EXPECT_EQ(e["attempts"].get<int>(), cell.attempts) << what;
    EXPECT_EQ(e["goals"].get<int>(), cell.goals) << what;
    EXPECT_EQ(e["caught"].get<int>(), cell.caught) << what;
    EXPECT_EQ(e["missed"].get<int>(), cell.missed) << what;
    EXPECT_EQ(e["timeouts"].get<int>(), cell.timeouts) << what;
    EXPECT_EQ(e["shots"].get<int>(), cell.shots) << what;
    EXPECT_EQ(e["goals"].get<int>() + e["caught"].get<int>() + e["missed"].get<int>() +
                  e["timeouts"].get<int>(),
              cell.attempts)
        << what;
    EXPECT_EQ(e["mean_shot_distance_m"].get<double>(), cell.mean_shot_distance()) << what;
    EXPECT_EQ(e["goal_rate"].get<double>(), cell.goal_rate()) << what;
    const Interval w = Wilson(cell.goals, cell.attempts);
    ASSERT_EQ(e["wilson95"].size(), 2u) << what;
    EXPECT_EQ(e["wilson95"][0].get<double>(), w.lo) << what;
    EXPECT_EQ(e["wilson95"][1].get<double>(), w.hi) << what;
    attempts += cell.attempts;
  }
  EXPECT_GT(attempts, 0);
}

TEST(Results, JsonComparisonsOfTheStudy) {
  const StudyConfig c = SmallConfig();
  const StudyResult& r = SmallStudy();
  const json j = json::parse(StudyJson(c, r, Meta()));
  // goalies * C(strikers, 2)
  ASSERT_EQ(j["comparisons"].size(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const json& e = j["comparisons"][g];
    const PairingResult& a = r.cells[0 * 2 + g];
    const PairingResult& b = r.cells[1 * 2 + g];
    EXPECT_EQ(e["goalie"], c.goalies[g].Label());
    EXPECT_EQ(e["a"], "s1");
    EXPECT_EQ(e["b"], "s4");
    EXPECT_EQ(e["rate_a"].get<double>(), a.goal_rate());
    EXPECT_EQ(e["rate_b"].get<double>(), b.goal_rate());
    const ProportionTest t = TwoProportionZ(a.goals, a.attempts, b.goals, b.attempts);
    EXPECT_EQ(e["z"].get<double>(), t.z);
    EXPECT_EQ(e["p_z"].get<double>(), t.p_value);
    const double fisher = FisherExactTwoSided(a.goals, a.attempts, b.goals, b.attempts);
    EXPECT_EQ(e["p_fisher"].get<double>(), fisher);
    EXPECT_EQ(e["p_holm"].get<double>(), fisher);  // a family of one
  }
}

TEST(Results, HolmAdjustsWithinEachGoaliesFamily) {
  StudyConfig c;
  c.strikers = agent::ParseStrategyList({"s1", "s2", "s3"}, agent::Role::kStriker);
  c.goalies = agent::ParseStrategyList({"g1", "g3"}, agent::Role::kGoalie);
  const StudyResult r =
      Synthetic(c, {{80, 100}, {30, 90}, {60, 100}, {25, 80}, {40, 100}, {5, 95}});
  const std::vector<StrikerComparison> cmp = CompareStrikers(c, r);
  ASSERT_EQ(cmp.size(), 2u * 3u);  // goalies * C(3, 2)
  const json j = json::parse(StudyJson(c, r, Meta()));
  ASSERT_EQ(j["comparisons"].size(), cmp.size());
  const std::size_t pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (std::size_t g = 0; g < 2; ++g) {
    std::vector<double> fisher;
    for (std::size_t k = 0; k < 3; ++k) {
      const StrikerComparison& x = cmp[g * 3 + k];
      EXPECT_EQ(x.goalie, g);
      EXPECT_EQ(x.a, pairs[k][0]);
      EXPECT_EQ(x.b, pairs[k][1]);
      const PairingResult& a = r.cells[x.a * 2 + g];
      const PairingResult& b = r.cells[x.b * 2 + g];
      EXPECT_EQ(x.p_fisher, FisherExactTwoSided(a.goals, a.attempts, b.goals, b.attempts));
      fisher.push_back(x.p_fisher);
    }
    const std::vector<double> holm = HolmAdjust(fisher);
    for (std::size_t k = 0; k < 3; ++k) {
      const json& e = j["comparisons"][g * 3 + k];
      EXPECT_EQ(cmp[g * 3 + k].p_holm, holm[k]);
      EXPECT_EQ(e["p_holm"].get<double>(), holm[k]);
      EXPECT_EQ(e["goalie"], c.goalies[g].Label());
      EXPECT_EQ(e["a"], c.strikers[pairs[k][0]].Label());
      EXPECT_EQ(e["b"], c.strikers[pairs[k][1]].Label());
      EXPECT_GE(holm[k], fisher[k]);
    }
  }
}

TEST(Results, JsonIsByteIdenticalForTheSameSeed) {
  const StudyConfig c = SmallConfig();
  const std::string a = StudyJson(c, RunStudy(c), Meta());
  const std::string b = StudyJson(c, RunStudy(c), Meta());
  EXPECT_EQ(a, b);
  // other thread counts give the same cells (the JSON differs only in "threads")
  const StudyConfig one = SmallConfig(1);
  json ja = json::parse(a);
  json jb = json::parse(StudyJson(one, RunStudy(one), Meta()));
  EXPECT_EQ(jb["threads"].get<int>(), 1);
  ja.erase("threads");
  jb.erase("threads");
  EXPECT_EQ(ja, jb);
  // another seed, other results
  StudyConfig other = SmallConfig();
  other.seed = 8;
  EXPECT_NE(json::parse(StudyJson(other, RunStudy(other), Meta()))["cells"], ja["cells"]);
}

TEST(Results, JsonRejectsAMismatchedResult) {
  const StudyConfig c = SmallConfig();
  StudyResult r = SmallStudy();
  r.cells.pop_back();
  EXPECT_THROW(StudyJson(c, r, Meta()), std::invalid_argument);
  EXPECT_THROW(CompareStrikers(c, r), std::invalid_argument);
}

TEST(Results, CsvHasTheHeaderAndOneRowPerCell) {
  const StudyResult& r = SmallStudy();
  const std::vector<std::string> lines = Lines(StudyCsv(r));
  ASSERT_EQ(lines.size(), 1 + r.cells.size());
  EXPECT_EQ(lines[0],
            "striker,goalie,cycles,attempts,goals,caught,missed,timeouts,goal_rate,wilson_lo,"
            "wilson_hi,mean_shot_distance_m,goal,caught_before_shot,caught_from_shot,"
            "caught_after_rebound,wide,post,out_of_play,timeout");
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const PairingResult& c = r.cells[i];
    std::vector<std::string> f;
    std::istringstream in(lines[i + 1]);
    for (std::string field; std::getline(in, field, ',');) f.push_back(field);
    ASSERT_EQ(f.size(), 12u + kCauseCount) << lines[i + 1];
    EXPECT_EQ(f[0], c.striker.Label());
    EXPECT_EQ(f[1], c.goalie.Label());
    EXPECT_EQ(std::stoll(f[2]), c.cycles);
    EXPECT_EQ(std::stoi(f[3]), c.attempts);
    EXPECT_EQ(std::stoi(f[4]), c.goals);
    EXPECT_EQ(std::stoi(f[5]), c.caught);
    EXPECT_EQ(std::stoi(f[6]), c.missed);
    EXPECT_EQ(std::stoi(f[7]), c.timeouts);
    // shortest round-trip form: parses back to the same double
    EXPECT_EQ(std::stod(f[8]), c.goal_rate());
    const Interval w = Wilson(c.goals, c.attempts);
    EXPECT_EQ(std::stod(f[9]), w.lo);
    EXPECT_EQ(std::stod(f[10]), w.hi);
    EXPECT_EQ(std::stod(f[11]), c.mean_shot_distance());
    for (int k = 0; k < kCauseCount; ++k) EXPECT_EQ(std::stoi(f[12 + k]), c.causes[k]) << k;
  }
}

// a synthetic result with causes, calibration counts and fingerprints
StudyResult WithCausesAndCalibration(const StudyConfig& c) {
  StudyResult r = Synthetic(c, {{3, 10}, {2, 8}, {5, 12}, {1, 9}});
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    PairingResult& p = r.cells[i];
    const int n = static_cast<int>(i);
    p.causes = {p.goals, 1, 1, 0, n % 2, 0, 0, p.attempts - p.goals - 2 - n % 2};
    p.margin_shots[0] = 4 + n;  // <=-5
    p.margin_goals[0] = 3;
    p.margin_shots[MarginBin(1.0)] = 2;
    p.margin_goals[MarginBin(1.0)] = n % 2;
    p.margin_shots[kMarginBins - 1] = 1;  // none
    p.trial_hash = 0xabc0 + i;
  }
  return r;
}

TEST(Results, MarginBinLabelsAndHashHex) {
  EXPECT_EQ(MarginBinLabel(0), "<=-5");
  EXPECT_EQ(MarginBinLabel(1), "-4");
  EXPECT_EQ(MarginBinLabel(5), "0");
  EXPECT_EQ(MarginBinLabel(kMarginBins - 3), "9");
  EXPECT_EQ(MarginBinLabel(kMarginBins - 2), ">=10");
  EXPECT_EQ(MarginBinLabel(kMarginBins - 1), "none");
  EXPECT_THROW(MarginBinLabel(-1), std::invalid_argument);
  EXPECT_THROW(MarginBinLabel(kMarginBins), std::invalid_argument);
  EXPECT_EQ(TrialHashHex(0x1234), "0000000000001234");
  EXPECT_EQ(TrialHashHex(0xfedcba9876543210ULL), "fedcba9876543210");
}

TEST(Results, JsonHasCausesCalibrationAndTheFingerprint) {
  StudyConfig c;
  c.strikers = agent::ParseStrategyList({"s1", "s4"}, agent::Role::kStriker);
  c.goalies = agent::ParseStrategyList({"g1", "g2"}, agent::Role::kGoalie);
  const StudyResult r = WithCausesAndCalibration(c);
  const json j = json::parse(StudyJson(c, r, Meta()));
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const json& e = j["cells"][i];
    const PairingResult& p = r.cells[i];
    ASSERT_EQ(e["causes"].size(), static_cast<std::size_t>(kCauseCount));
    for (int k = 0; k < kCauseCount; ++k) {
      const std::string name(CauseName(static_cast<Cause>(k)));
      EXPECT_EQ(e["causes"][name].get<int>(), p.causes[k]) << name;
    }
    EXPECT_EQ(e["trial_hash"], TrialHashHex(p.trial_hash));
    const json& cal = e["calibration"];
    ASSERT_EQ(cal.size(), static_cast<std::size_t>(kMarginBins));
    for (int k = 0; k < kMarginBins; ++k) {
      EXPECT_EQ(cal[k]["margin"], MarginBinLabel(k));
      EXPECT_EQ(cal[k]["shots"].get<int>(), p.margin_shots[k]);
      EXPECT_EQ(cal[k]["goals"].get<int>(), p.margin_goals[k]);
      const Interval w = Wilson(p.margin_goals[k], p.margin_shots[k]);
      EXPECT_EQ(cal[k]["wilson95"][0].get<double>(), w.lo);
      EXPECT_EQ(cal[k]["wilson95"][1].get<double>(), w.hi);
    }
    EXPECT_DOUBLE_EQ(cal[0]["goal_rate"].get<double>(), 3.0 / (4 + static_cast<double>(i)));
  }
  // per goalie, summed over the strikers (cells g1: 0 and 2, g2: 1 and 3)
  const json& by = j["calibration_by_goalie"];
  ASSERT_EQ(by.size(), 2u);
  EXPECT_EQ(by[0]["goalie"], "g1");
  EXPECT_EQ(by[1]["goalie"], "g2");
  EXPECT_EQ(by[0]["calibration"][0]["shots"].get<int>(), 4 + 6);
  EXPECT_EQ(by[1]["calibration"][0]["shots"].get<int>(), 5 + 7);
  EXPECT_EQ(by[0]["calibration"][0]["goals"].get<int>(), 6);
  EXPECT_EQ(by[1]["calibration"][MarginBin(1.0)]["goals"].get<int>(), 2);
  EXPECT_EQ(by[0]["calibration"][MarginBin(1.0)]["goals"].get<int>(), 0);
  const std::vector<GoalieCalibration> cal = CalibrationByGoalie(c, r);
  ASSERT_EQ(cal.size(), 2u);
  EXPECT_EQ(cal[1].rows[0].shots, 12);
  EXPECT_DOUBLE_EQ(cal[1].rows[0].rate, 0.5);
  EXPECT_EQ(cal[0].rows[kMarginBins - 1].label, "none");
  EXPECT_EQ(cal[0].rows[kMarginBins - 1].shots, 2);
}

TEST(Results, CauseAndCalibrationTablesAsText) {
  StudyConfig c;
  c.strikers = agent::ParseStrategyList({"s1", "s4"}, agent::Role::kStriker);
  c.goalies = agent::ParseStrategyList({"g1", "g2"}, agent::Role::kGoalie);
  const StudyResult r = WithCausesAndCalibration(c);
  const std::vector<std::string> causes = Lines(CauseTable(c, r));
  ASSERT_EQ(causes.size(), 5u);
  for (int k = 0; k < kCauseCount; ++k) {
    EXPECT_NE(causes[0].find(std::string(CauseName(static_cast<Cause>(k)))), std::string::npos);
  }
  // s4 x g2: attempts 9, then the causes
  std::istringstream in(causes[4]);
  std::vector<std::string> f;
  for (std::string w; in >> w;) f.push_back(w);
  ASSERT_EQ(f.size(), 3u + kCauseCount) << causes[4];
  EXPECT_EQ(f[0], "s4");
  EXPECT_EQ(f[1], "g2");
  EXPECT_EQ(f[2], "9");
  for (int k = 0; k < kCauseCount; ++k) EXPECT_EQ(std::stoi(f[3 + k]), r.cells[3].causes[k]);
  // only bins with shots: <=-5, 1, none
  const std::vector<std::string> cal = Lines(CalibrationTable(c, r));
  ASSERT_EQ(cal.size(), 4u) << CalibrationTable(c, r);
  EXPECT_NE(cal[0].find("g1"), std::string::npos);
  EXPECT_EQ(cal[1].rfind("<=-5", 0), 0u) << cal[1];
  EXPECT_NE(cal[1].find("6/10 60.0%"), std::string::npos) << cal[1];
  EXPECT_EQ(cal[2].rfind("1 ", 0), 0u) << cal[2];
  EXPECT_EQ(cal[3].rfind("none", 0), 0u) << cal[3];
  EXPECT_NE(cal[3].find("0/2 0.0%"), std::string::npos) << cal[3];
}

TEST(Results, CsvQuotesLabelsWithCommas) {
  StudyConfig c;
  c.strikers = agent::ParseStrategyList({"imbbop(margin=0.5,steal=4)"}, agent::Role::kStriker);
  c.goalies = agent::ParseStrategyList({"g1"}, agent::Role::kGoalie);
  const std::vector<std::string> lines = Lines(StudyCsv(Synthetic(c, {{1, 2}})));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].rfind("\"imbbop(margin=0.5,steal=4)\",g1,1000,2,1,1,0,0,0.5,", 0), 0u)
      << lines[1];
}

TEST(Results, WriteFileAtomicWritesAndReplaces) {
  const fs::path p = Scratch() / "atomic.txt";
  WriteFileAtomic(p.string(), "first\n");
  EXPECT_EQ(ReadFile(p), "first\n");
  WriteFileAtomic(p.string(), "second, longer\n");
  EXPECT_EQ(ReadFile(p), "second, longer\n");
  WriteFileAtomic(p.string(), "");
  EXPECT_TRUE(fs::exists(p));
  EXPECT_EQ(ReadFile(p), "");
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
}

TEST(Results, WriteFileAtomicThrowsNamingThePath) {
  // a directory that does not exist
  const std::string missing = (Scratch() / "no-such-dir" / "study.json").string();
  try {
    WriteFileAtomic(missing, "x");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + missing + ": "), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(missing + ".tmp"));
  // unwritable
  EXPECT_THROW(WriteFileAtomic("/proc/imbbop-forbidden/study.json", "x"), std::runtime_error);
  // the .tmp is written but cannot be renamed over a directory: it is removed
  const fs::path dir = Scratch() / "a-directory";
  fs::create_directories(dir / "inside");
  try {
    WriteFileAtomic(dir.string(), "x");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + dir.string() + ": "), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.string() + ".tmp"));
  EXPECT_TRUE(fs::is_directory(dir / "inside"));
}

TEST(Results, ShardSeedReplaysTheStudysShards) {
  StudyConfig c = SmallConfig();
  c.cycles_per_pairing = 2500;
  c.setup.shard_cycles = 1000;  // shards of 1000, 1000, 500 cycles
  const StudyResult r = RunStudy(c);
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    PairingResult sum;
    for (std::uint64_t k = 0; k < 3; ++k) {
      const std::int64_t budget = k < 2 ? 1000 : 500;
      sum.Add(RunPairing(c.params, c.strikers[i / 2], c.goalies[i % 2], budget,
                         ShardSeed(c.seed, i, k), c.setup));
    }
    const PairingResult& cell = r.cells[i];
    EXPECT_EQ(sum.cycles, cell.cycles) << i;
    EXPECT_EQ(sum.attempts, cell.attempts) << i;
    EXPECT_EQ(sum.goals, cell.goals) << i;
    EXPECT_EQ(sum.caught, cell.caught) << i;
    EXPECT_EQ(sum.missed, cell.missed) << i;
    EXPECT_EQ(sum.timeouts, cell.timeouts) << i;
    EXPECT_EQ(sum.shots, cell.shots) << i;
    EXPECT_EQ(sum.shot_distance_sum, cell.shot_distance_sum) << i;
  }
  // distinct streams
  EXPECT_NE(ShardSeed(1, 0, 0), ShardSeed(1, 0, 1));
  EXPECT_NE(ShardSeed(1, 0, 0), ShardSeed(1, 1, 0));
  EXPECT_NE(ShardSeed(1, 0, 0), ShardSeed(2, 0, 0));
}

}  // namespace
}  // namespace imbbop::experiment
