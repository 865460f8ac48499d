// Every verdict rule of the findings on synthetic cells: each rule gives each of its verdicts
// (supported, contradicted, not significant) and handles identical trials, with counts far from
// the rule's borders; plus the margin x steal grid and that evidence comes from comparisons.
#include "imbbop/experiment/findings.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/breakaway.h"

namespace imbbop::experiment {
namespace {

// a study of synthetic cells: every cell starts at rate/attempts, then Set overrides cells
class Synth {
 public:
  Synth(const std::vector<std::string>& strikers, const std::vector<std::string>& goalies,
        int goals, int attempts) {
    config.strikers = agent::ParseStrategyList(strikers, agent::Role::kStriker);
    config.goalies = agent::ParseStrategyList(goalies, agent::Role::kGoalie);
    for (const auto& s : config.strikers) {
      for (const auto& g : config.goalies) {
        PairingResult p;
        p.striker = s;
        p.goalie = g;
        result.cells.push_back(p);
      }
    }
    for (std::size_t i = 0; i < config.strikers.size(); ++i) {
      for (std::size_t j = 0; j < config.goalies.size(); ++j) Set(i, j, goals, attempts);
    }
  }
  // cell (striker i, goalie j) gets goals/attempts; hash 0 means "no fingerprint"; the
  // fingerprint is unique per cell unless given
  Synth& Set(std::size_t i, std::size_t j, int goals, int attempts, std::uint64_t hash = 0) {
    PairingResult& p = result.cells[i * config.goalies.size() + j];
    p.goals = goals;
    p.attempts = attempts;
    p.caught = attempts - goals;
    p.causes = {};
    p.causes[static_cast<int>(Cause::kGoal)] = goals;
    p.causes[static_cast<int>(Cause::kCaughtFromShot)] = attempts - goals;
    p.cycles = 100000;
    p.trial_hash = hash != 0 ? hash : 1000 + i * 100 + j;
    return *this;
  }
  // every striker but the first at goalie j gets goals/attempts
  Synth& Others(std::size_t j, int goals, int attempts) {
    for (std::size_t i = 1; i < config.strikers.size(); ++i) Set(i, j, goals, attempts);
    return *this;
  }
  StudyConfig config;
  StudyResult result;
};

// s1..s5 x g1..g3, every cell at goals/attempts
Synth Paper(int goals, int attempts) {
  return Synth({"all"}, {"all"}, goals, attempts);
}

constexpr std::size_t S1 = 0, S2 = 1, S3 = 2, S4 = 3, S5 = 4;
constexpr std::size_t G1 = 0, G2 = 1, G3 = 2;

// a copy: callers pass temporaries
Finding ById(const std::vector<Finding>& fs, const std::string& id) {
  for (const Finding& f : fs) {
    if (f.id == id) return f;
  }
  throw std::runtime_error("no finding " + id);
}

Verdict VerdictOf(const Synth& s, const std::string& id) {
  return ById(EvaluateFindings(s.result), id).verdict;
}

// s1 at 60%, every other strategy at 40%, 2000 attempts each: s1 clearly better everywhere
Synth S1Best() {
  Synth s = Paper(800, 2000);
  for (std::size_t g : {G1, G2, G3}) s.Set(S1, g, 1200, 2000);
  return s;
}

TEST(Findings, OrderIdsAndEvidenceFromComparisons) {
  const std::vector<Finding> fs = EvaluateFindings(S1Best().result);
  ASSERT_EQ(fs.size(), 4u);
  EXPECT_EQ(fs[0].id, "1");
  EXPECT_EQ(fs[1].id, "1-tie-aware");
  EXPECT_EQ(fs[2].id, "2");
  EXPECT_EQ(fs[3].id, "3");
  EXPECT_EQ(fs[0].comparisons.size(), 12u);
  EXPECT_EQ(fs[1].comparisons.size(), 12u);
  EXPECT_EQ(fs[2].comparisons.size(), 12u);
  EXPECT_TRUE(fs[3].comparisons.empty());
  EXPECT_EQ(fs[3].context.size(), 3u);
  for (const Finding& f : fs) {
    ASSERT_EQ(f.evidence.size(), f.comparisons.size() + f.context.size()) << f.id;
    for (std::size_t k = 0; k < f.comparisons.size(); ++k) {
      EXPECT_EQ(f.evidence[k], ComparisonText(f.comparisons[k])) << f.id;
    }
  }
  // the first comparison is s1 vs s2 at g1, with its counts
  const Comparison& c = fs[0].comparisons[0];
  EXPECT_EQ(c.a, "s1");
  EXPECT_EQ(c.b, "s2");
  EXPECT_EQ(c.goalie, "g1");
  EXPECT_EQ(c.goals_a, 1200);
  EXPECT_EQ(c.attempts_b, 2000);
  EXPECT_DOUBLE_EQ(c.rate_a, 0.6);
  EXPECT_DOUBLE_EQ(c.rate_b, 0.4);
  EXPECT_LT(c.p_holm, 1e-10);
  EXPECT_GE(c.p_holm, c.p);
  EXPECT_EQ(c.relation, Relation::kBetter);
}

TEST(Findings, RejectsAStudyWithoutThePapersStrategies) {
  Synth s({"s1", "s2"}, {"g1"}, 10, 20);
  EXPECT_THROW(EvaluateFindings(s.result), std::invalid_argument);
}

// --- finding 1, strict ---

TEST(Finding1Strict, Supported) {
  EXPECT_EQ(VerdictOf(S1Best(), "1"), Verdict::kSupported);
}

TEST(Finding1Strict, ContradictedWhenAnotherIsSignificantlyBetterSomewhere) {
  Synth s = S1Best();
  s.Set(S2, G2, 1500, 2000);  // s2 75% against g2, s1 60%
  const Finding f = ById(EvaluateFindings(s.result), "1");
  EXPECT_EQ(f.verdict, Verdict::kContradicted);
  int against = 0;
  for (const Comparison& c : f.comparisons) {
    if (!c.against) continue;
    ++against;
    EXPECT_EQ(c.b, "s2");
    EXPECT_EQ(c.goalie, "g2");
    EXPECT_EQ(c.relation, Relation::kWorse);
  }
  EXPECT_EQ(against, 1);
}

TEST(Finding1Strict, NotSignificantWhenNoDifferenceIsResolved) {
  // 50% against 49.5% with 2000 attempts each: no test is significant
  Synth s = Paper(990, 2000);
  for (std::size_t g : {G1, G2, G3}) s.Set(S1, g, 1000, 2000);
  EXPECT_EQ(VerdictOf(s, "1"), Verdict::kNotSignificant);
}

TEST(Finding1Strict, IdenticalTrialsAreExcludedWithTheirReason) {
  // s1 and s2 play the same trials against g2 and g3 (same fingerprint, same counts)
  Synth s = S1Best();
  for (std::size_t g : {G2, G3}) {
    s.Set(S1, g, 1200, 2000, 77 + g);
    s.Set(S2, g, 1200, 2000, 77 + g);
  }
  const Finding f = ById(EvaluateFindings(s.result), "1");
  EXPECT_EQ(f.verdict, Verdict::kSupported);
  int identical = 0;
  for (const Comparison& c : f.comparisons) {
    if (c.relation != Relation::kIdenticalTrials) continue;
    ++identical;
    EXPECT_EQ(c.b, "s2");
    EXPECT_NE(c.goalie, "g1");
    EXPECT_EQ(c.p, 1.0);
  }
  EXPECT_EQ(identical, 2);
  ASSERT_EQ(f.notes.size(), 2u);
  EXPECT_NE(f.notes[0].find("identical trials (same decisions"), std::string::npos) << f.notes[0];
  EXPECT_NE(f.notes[0].find("excluded"), std::string::npos) << f.notes[0];
  // the same counts without a shared fingerprint are a tie by chance: not supported
  Synth chance = S1Best();
  for (std::size_t g : {G2, G3}) {
    chance.Set(S1, g, 1200, 2000);
    chance.Set(S2, g, 1200, 2000);
  }
  EXPECT_EQ(VerdictOf(chance, "1"), Verdict::kNotSignificant);
  // a fingerprint of 0 means none was computed: never identical
  PairingResult a, b;
  a.attempts = b.attempts = 10;
  EXPECT_FALSE(IdenticalTrials(a, b));
  a.trial_hash = b.trial_hash = 5;
  EXPECT_TRUE(IdenticalTrials(a, b));
  b.causes[0] = 1;
  EXPECT_FALSE(IdenticalTrials(a, b));
}

// --- finding 1, tie-aware (non-inferiority, delta = 2 points) ---

TEST(Finding1TieAware, SupportedWhenEqualOnLargeSamples) {
  // everyone at 50% with 20000 attempts: strict not significant, tie-aware supported
  const Synth s = Paper(10000, 20000);
  const std::vector<Finding> fs = EvaluateFindings(s.result);
  EXPECT_EQ(ById(fs, "1").verdict, Verdict::kNotSignificant);
  const Finding f = ById(fs, "1-tie-aware");
  EXPECT_EQ(f.verdict, Verdict::kSupported);
  for (const Comparison& c : f.comparisons) {
    EXPECT_TRUE(c.non_inferior);
    EXPECT_FALSE(c.inferior);
    EXPECT_DOUBLE_EQ(c.delta, 0.02);
    EXPECT_GT(c.diff_lo, -0.015);  // about -0.0082
    EXPECT_LT(c.diff_lo, 0.0);
  }
}

TEST(Finding1TieAware, ASmallSignificantDeficitWithinTheMarginIsNonInferior) {
  // s1 49% against 50% with 100000 attempts: significantly worse (strict: contradicted), but
  // by less than 2 points (tie-aware: supported)
  Synth s = Paper(50000, 100000);
  for (std::size_t g : {G1, G2, G3}) s.Set(S1, g, 49000, 100000);
  const std::vector<Finding> fs = EvaluateFindings(s.result);
  EXPECT_EQ(ById(fs, "1").verdict, Verdict::kContradicted);
  EXPECT_EQ(ById(fs, "1-tie-aware").verdict, Verdict::kSupported);
}

TEST(Finding1TieAware, ContradictedWhenWorseByMoreThanTheMargin) {
  // s2 60% against g1, s1 50%, 2000 attempts: 10 points worse
  Synth s = Paper(10000, 20000);
  s.Set(S1, G1, 1000, 2000).Set(S2, G1, 1200, 2000);
  const Finding f = ById(EvaluateFindings(s.result), "1-tie-aware");
  EXPECT_EQ(f.verdict, Verdict::kContradicted);
  EXPECT_TRUE(f.comparisons[0].inferior);
  EXPECT_TRUE(f.comparisons[0].against);
  EXPECT_LT(f.comparisons[0].diff_hi, -0.05);
}

TEST(Finding1TieAware, NotSignificantOnSmallSamples) {
  // everyone at 50% with 200 attempts: the interval of the difference reaches past -delta and
  // past +delta, so neither non-inferiority nor inferiority is shown
  const Synth s = Paper(100, 200);
  const Finding f = ById(EvaluateFindings(s.result), "1-tie-aware");
  EXPECT_EQ(f.verdict, Verdict::kNotSignificant);
  for (const Comparison& c : f.comparisons) {
    EXPECT_FALSE(c.non_inferior);
    EXPECT_FALSE(c.inferior);
    EXPECT_LT(c.diff_lo, -0.05);
    EXPECT_GT(c.diff_hi, 0.05);
  }
}

TEST(Finding1TieAware, IdenticalTrialsCountAsNonInferior) {
  // small samples everywhere, but s1 plays the same trials as every other strategy
  Synth s = Paper(100, 200);
  for (std::size_t g : {G1, G2, G3}) {
    for (std::size_t i = S1; i <= S5; ++i) s.Set(i, g, 100, 200, 900 + g);
  }
  const Finding f = ById(EvaluateFindings(s.result), "1-tie-aware");
  EXPECT_EQ(f.verdict, Verdict::kSupported);
  EXPECT_EQ(f.notes.size(), 12u);
  for (const Comparison& c : f.comparisons) {
    EXPECT_EQ(c.relation, Relation::kIdenticalTrials);
    EXPECT_TRUE(c.non_inferior);
  }
}

// --- finding 2 ---

TEST(Finding2, SupportedWhenASingleModelIsWorseSomewhere) {
  Synth s = Paper(1000, 2000);
  s.Set(S2, G1, 600, 2000);  // s2 30% against g1, the distance strategies 50%
  EXPECT_EQ(VerdictOf(s, "2"), Verdict::kSupported);
}

// s2, s3 at 60%, s4, s5 at 40%, 2000 attempts each
Synth SingleModelsBetter() {
  Synth s = Paper(1000, 2000);
  for (std::size_t g : {G1, G2, G3}) {
    s.Set(S2, g, 1200, 2000).Set(S3, g, 1200, 2000).Set(S4, g, 800, 2000).Set(S5, g, 800, 2000);
  }
  return s;
}

TEST(Finding2, ContradictedWhenTheSingleModelsAreBetterEverywhere) {
  const Finding f = ById(EvaluateFindings(SingleModelsBetter().result), "2");
  EXPECT_EQ(f.verdict, Verdict::kContradicted);
  for (const Comparison& c : f.comparisons) EXPECT_TRUE(c.against);
}

TEST(Finding2, NotSignificantWithoutDifferences) {
  EXPECT_EQ(VerdictOf(Paper(1000, 2000), "2"), Verdict::kNotSignificant);
}

TEST(Finding2, IdenticalTrialsAreExcluded) {
  // s3 and s4 play the same trials against g1 (both 50%); every tested comparison is better
  Synth s = SingleModelsBetter();
  s.Set(S3, G1, 1000, 2000, 4242).Set(S4, G1, 1000, 2000, 4242);
  const Finding f = ById(EvaluateFindings(s.result), "2");
  EXPECT_EQ(f.verdict, Verdict::kContradicted);
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("s3 and s4"), std::string::npos) << f.notes[0];
  // without the shared fingerprint the 50% vs 50% is an untested tie: not significant
  Synth chance = SingleModelsBetter();
  chance.Set(S3, G1, 1000, 2000).Set(S4, G1, 1000, 2000);
  EXPECT_EQ(VerdictOf(chance, "2"), Verdict::kNotSignificant);
}

// --- finding 3 ---

TEST(Finding3, NotTestedWithoutASweepWithS4S5AsContext) {
  Synth s = Paper(1000, 2000);
  s.Set(S4, G1, 1200, 2000).Set(S5, G2, 1200, 2000);
  const Finding f = ById(EvaluateFindings(s.result), "3");
  EXPECT_EQ(f.verdict, Verdict::kNotTested);
  ASSERT_EQ(f.context.size(), 3u);
  EXPECT_EQ(f.context[0].relation, Relation::kBetter);  // s4 > s5 at g1
  EXPECT_EQ(f.context[1].relation, Relation::kWorse);   // s4 < s5 at g2
  EXPECT_EQ(f.context[2].relation, Relation::kNoDifference);
}

// distance(d=5), (d=17), (d=29) against g1..g3, every cell 40% of 2000
Synth Sweep() {
  return Synth({"distance(d=5)", "distance(d=17)", "distance(d=29)"}, {"all"}, 800, 2000);
}
constexpr std::size_t D5 = 0, D17 = 1, D29 = 2;

TEST(Finding3, SupportedWhenEachGoaliesBestBeatsAnothersBest) {
  Synth s = Sweep();
  s.Set(D5, G1, 1200, 2000).Set(D29, G2, 1200, 2000).Set(D5, G3, 1200, 2000);
  const Finding f = EvaluateThresholdFinding(s.config, s.result);
  EXPECT_EQ(f.verdict, Verdict::kSupported);
  const std::vector<BestThreshold> best = BestPerGoalie(s.config, s.result);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best[0].striker, D5);
  EXPECT_EQ(best[1].striker, D29);
  EXPECT_EQ(best[2].striker, D5);
  // g1 vs d=29, g2 vs d=5 (g1's and g3's best, once), g3 vs d=29
  ASSERT_EQ(f.comparisons.size(), 3u);
  for (const Comparison& c : f.comparisons) EXPECT_EQ(c.relation, Relation::kBetter);
  EXPECT_EQ(f.comparisons[0].a, "distance(d=5)");
  EXPECT_EQ(f.comparisons[0].b, "distance(d=29)");
  EXPECT_EQ(f.comparisons[0].goalie, "g1");
}

TEST(Finding3, ContradictedWhenOneThresholdIsBestForEveryGoalie) {
  Synth s = Sweep();
  for (std::size_t g : {G1, G2, G3}) s.Set(D17, g, 1200, 2000);
  const Finding f = EvaluateThresholdFinding(s.config, s.result);
  EXPECT_EQ(f.verdict, Verdict::kContradicted);
  EXPECT_TRUE(f.comparisons.empty());
  EXPECT_NE(f.notes.back().find("distance(d=17) is the best threshold against every goalie"),
            std::string::npos)
      << f.notes.back();
}

TEST(Finding3, NotSignificantWhenTheBestsDifferByNoise) {
  Synth s = Sweep();
  s.Set(D5, G1, 810, 2000).Set(D29, G2, 810, 2000).Set(D5, G3, 810, 2000);
  const Finding f = EvaluateThresholdFinding(s.config, s.result);
  EXPECT_EQ(f.verdict, Verdict::kNotSignificant);
  EXPECT_EQ(f.comparisons.size(), 3u);
}

TEST(Finding3, IdenticalTrialsBetweenBestsAreNotABetterThreshold) {
  // g2: d=5 and d=29 play identical trials (50%), so its best (d=5, the first) does not beat
  // g3's best (d=29) there
  Synth s = Sweep();
  s.Set(D5, G1, 1200, 2000);
  s.Set(D5, G2, 1000, 2000, 31).Set(D29, G2, 1000, 2000, 31);
  s.Set(D29, G3, 1200, 2000);
  const Finding f = EvaluateThresholdFinding(s.config, s.result);
  EXPECT_EQ(f.verdict, Verdict::kNotSignificant);
  bool found = false;
  for (const Comparison& c : f.comparisons) {
    if (c.goalie == "g2") {
      EXPECT_EQ(c.relation, Relation::kIdenticalTrials);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  bool noted = false;
  for (const std::string& n : f.notes) noted = noted || n.find("identical trials") != n.npos;
  EXPECT_TRUE(noted);
}

TEST(Finding3, OnTheSweepInsideEvaluateFindings) {
  Synth s = Sweep();
  s.Set(D5, G1, 1200, 2000).Set(D29, G2, 1200, 2000).Set(D5, G3, 1200, 2000);
  const std::vector<Finding> fs = EvaluateFindings(Paper(1000, 2000).result, s.config, s.result);
  ASSERT_EQ(fs.size(), 4u);
  EXPECT_EQ(fs[3].verdict, Verdict::kSupported);
  EXPECT_EQ(fs[3].context.size(), 3u);  // s4 vs s5, evidence only
  EXPECT_EQ(fs[3].evidence.size(), fs[3].comparisons.size() + 3u);
}

TEST(Finding3, RejectsOneGoalieOrAMismatchedSweep) {
  Synth one({"distance(d=5)", "distance(d=17)"}, {"g1"}, 10, 20);
  EXPECT_THROW(EvaluateThresholdFinding(one.config, one.result), std::invalid_argument);
  Synth s = Sweep();
  s.result.cells.pop_back();
  EXPECT_THROW(EvaluateThresholdFinding(s.config, s.result), std::invalid_argument);
}

// --- the margin x steal grid ---

TEST(MarginStealGrid, BestCellAndThePapersCell) {
  Synth s({"imbbop(margin=0,steal=4)", "imbbop(margin=0,steal=6)", "imbbop(margin=1,steal=4)",
           "imbbop(margin=1,steal=6)"},
          {"g1", "g2"}, 800, 2000);
  s.Set(3, 0, 1200, 2000);  // g1: the paper's cell is the best
  s.Set(3, 1, 1000, 2000);  // g2: the paper's cell 50%, the best (margin=0, steal=6) 60%
  s.Set(1, 1, 1200, 2000);
  const std::vector<ThresholdGrid> grids = MarginStealGrids(s.config, s.result);
  ASSERT_EQ(grids.size(), 2u);
  EXPECT_EQ(grids[0].margins, (std::vector<double>{0, 1}));
  EXPECT_EQ(grids[0].steals, (std::vector<double>{4, 6}));
  EXPECT_EQ(grids[0].cell, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(grids[0].best, 3u);
  EXPECT_EQ(grids[0].paper, 3);
  EXPECT_TRUE(grids[0].paper_within_best_ci);
  EXPECT_EQ(grids[1].best, 1u);
  EXPECT_EQ(grids[1].paper, 3);
  EXPECT_FALSE(grids[1].paper_within_best_ci);
  EXPECT_EQ(grids[1].paper_vs_best.relation, Relation::kWorse);
  EXPECT_EQ(grids[1].paper_vs_best.a, "imbbop(margin=1,steal=6)");
  // a near miss: 59% against 60% is within the interval and not significantly worse
  s.Set(3, 1, 1180, 2000);
  const std::vector<ThresholdGrid> near = MarginStealGrids(s.config, s.result);
  EXPECT_TRUE(near[1].paper_within_best_ci);
  EXPECT_EQ(near[1].paper_vs_best.relation, Relation::kNoDifference);
  // only imbbop strikers make a grid
  Synth bad({"s4"}, {"g1"}, 1, 2);
  EXPECT_THROW(MarginStealGrids(bad.config, bad.result), std::invalid_argument);
}

TEST(Findings, Names) {
  EXPECT_EQ(VerdictName(Verdict::kSupported), "supported");
  EXPECT_EQ(VerdictName(Verdict::kContradicted), "contradicted");
  EXPECT_EQ(VerdictName(Verdict::kNotSignificant), "not significant");
  EXPECT_EQ(VerdictName(Verdict::kNotTested), "not tested");
  EXPECT_EQ(RelationName(Relation::kIdenticalTrials), "identical trials (same decisions)");
}

}  // namespace
}  // namespace imbbop::experiment
