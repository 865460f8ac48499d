// The striker's recorded reasoning and the annotations built from it: the records are what the
// striker did (its shot's record at the decision), recording them changes no trial, and the
// ANNOTATIONS object has the keys docs/viewer-format.md gives.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/experiment/annotate.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/model/imbbop.h"

namespace imbbop::experiment {
namespace {

using nlohmann::json;

// every decision of one run, and the trials' records, as an observer sees them
class Recorder : public CycleObserver {
 public:
  explicit Recorder(bool wants = true) : decisions(1), wants_(wants) {}
  void OnCycle(const World& w) override { last_shown_ = w.time; }
  void OnTrialEnd(const TrialRecord& r) override {
    trials.push_back(r);
    decisions.emplace_back();
  }
  bool WantsDecisions() const override { return wants_; }
  void OnDecision(const World& before, const World& shown,
                  const agent::DecisionRecord& d) override {
    EXPECT_TRUE(wants_);
    EXPECT_EQ(shown.time, last_shown_);  // after this cycle's OnCycle
    // it decided on the world before the step, where it had the ball
    EXPECT_LE(before.player(d.side, d.unum).pos.dist(before.ball.pos), 1.1);
    EXPECT_EQ(before.ball.pos.x, d.ball.x);
    decisions.back().push_back(d);
  }
  std::vector<TrialRecord> trials;
  // decisions[k]: trial k's (a trial cut off by the budget leaves the last one without a record)
  std::vector<std::vector<agent::DecisionRecord>> decisions;

 private:
  bool wants_;
  int last_shown_ = -1;
};

bool SameNumber(double a, double b) {
  return a == b || (std::isinf(a) && std::isinf(b));
}

void ExpectSame(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.start_time, b.start_time);
  EXPECT_EQ(a.cause, b.cause);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.shot, b.shot);
  EXPECT_EQ(a.decision_cycle, b.decision_cycle);
  EXPECT_EQ(a.decision_distance, b.decision_distance);
  EXPECT_TRUE(SameNumber(a.shot_margin, b.shot_margin)) << a.shot_margin << " " << b.shot_margin;
  EXPECT_TRUE(SameNumber(a.cycles_to_steal, b.cycles_to_steal));
  EXPECT_EQ(a.model_shot_speed, b.model_shot_speed);
  EXPECT_EQ(a.model_kicks, b.model_kicks);
  EXPECT_EQ(a.shot_speed, b.shot_speed);
  EXPECT_EQ(a.kicks, b.kicks);
  EXPECT_EQ(a.goalie_x, b.goalie_x);
  EXPECT_EQ(a.goalie_y, b.goalie_y);
}

agent::StrategySpec Striker(const char* s) {
  return agent::ParseStrategy(s, agent::Role::kStriker);
}
agent::StrategySpec Goalie(const char* g) {
  return agent::ParseStrategy(g, agent::Role::kGoalie);
}

TEST(AnnotateTest, DecisionsAreWhatTheStrikerDid) {
  for (const Params& params : {Params::Era1999(), Params::Rcss19()}) {
    for (const char* s : {"s1", "s2", "s3", "s4", "s5"}) {
      for (const char* g : {"g1", "g2", "g3"}) {
        Recorder rec;
        RunPairing(params, Striker(s), Goalie(g), 3000, 11, {}, &rec);
        ASSERT_GT(rec.trials.size(), 10u) << s << g;
        for (std::size_t k = 0; k < rec.trials.size(); ++k) {
          const TrialRecord& t = rec.trials[k];
          const std::vector<agent::DecisionRecord>& ds = rec.decisions[k];
          ASSERT_FALSE(ds.empty()) << s << g << k;  // it has the ball at the start
          const agent::DecisionRecord* shot = nullptr;
          int last_time = -1;
          for (const agent::DecisionRecord& d : ds) {
            EXPECT_GT(d.time, last_time);
            last_time = d.time;
            EXPECT_TRUE(d.rated);
            EXPECT_EQ(d.side, Side::kLeft);
            EXPECT_EQ(d.unum, 9);
            EXPECT_TRUE(d.chosen == 0 || d.chosen == 1);
            EXPECT_EQ(d.aim.x, d.targets[d.chosen].x);
            EXPECT_LE(std::fabs(d.aim.y), std::fabs(d.targets[d.chosen].y));
            EXPECT_TRUE(d.has_blocking_point == d.planned);  // a goalie is always there
            if (d.has_blocking_point) {
              EXPECT_TRUE(SameNumber(d.shot_margin, model::Prediction{d.T, d.t}.margin()));
            }
            if (d.shoot) shot = &d;  // the record keeps the last shot
          }
          ASSERT_EQ(shot != nullptr, t.shot) << s << g << k;
          if (shot == nullptr) continue;
          // the trial's world starts at time 0: the decision's time is its decision_cycle
          EXPECT_EQ(shot->time, t.decision_cycle);
          EXPECT_TRUE(SameNumber(shot->shot_margin, t.shot_margin))
              << s << g << k << ": " << shot->shot_margin << " vs " << t.shot_margin;
          EXPECT_TRUE(SameNumber(shot->cycles_to_steal, t.cycles_to_steal));
          EXPECT_EQ(shot->goal_distance, t.decision_distance);
          EXPECT_EQ(shot->shot_speed, t.model_shot_speed);
          EXPECT_EQ(shot->shot_kicks, t.model_kicks);
        }
      }
    }
  }
}

TEST(AnnotateTest, RecordingChangesNoTrial) {
  for (const Params& params : {Params::Era1999(), Params::Rcss19()}) {
    for (const char* s : {"s1", "s2", "s3", "s4", "s5"}) {
      for (const char* g : {"g1", "g3"}) {
        std::vector<TrialRecord> off, on, observed_off;
        const PairingResult a =
            RunPairing(params, Striker(s), Goalie(g), 4000, 5, {}, nullptr, &off);
        Recorder recording(true), silent(false);
        const PairingResult b =
            RunPairing(params, Striker(s), Goalie(g), 4000, 5, {}, &recording, &on);
        const PairingResult c =
            RunPairing(params, Striker(s), Goalie(g), 4000, 5, {}, &silent, &observed_off);
        EXPECT_EQ(a.trial_hash, b.trial_hash) << s << g;
        EXPECT_EQ(a.trial_hash, c.trial_hash) << s << g;
        ASSERT_EQ(off.size(), on.size());
        for (std::size_t k = 0; k < off.size(); ++k) ExpectSame(off[k], on[k]);
        // a trial played again alone, recording, is its record too
        for (std::size_t k = 0; k < off.size(); k += 7) {
          Recorder again;
          TrialRecord want = off[k];
          want.start_time = 0;
          ExpectSame(ReplayTrial(params, Striker(s), Goalie(g), off[k].seed, 0, {}, &again), want);
        }
      }
    }
  }
}

std::set<std::string> Keys(const json& o) {
  std::set<std::string> k;
  for (const auto& [key, v] : o.items()) k.insert(key);
  return k;
}

TEST(AnnotateTest, AnnotationsHaveTheFormatsKeys) {
  const Params params = Params::Era1999();
  AnnotationBuilder builder(params, Striker("s1"), Goalie("g2"));
  AnnotatingObserver observer(builder);
  std::vector<TrialRecord> trials;
  RunPairing(params, Striker("s1"), Goalie("g2"), 1500, 3, {}, &observer, &trials);
  const json a = builder.Json();
  EXPECT_EQ(Keys(a), (std::set<std::string>{"format", "version", "striker", "goalie", "thresholds",
                                            "cycles"}));
  EXPECT_EQ(a["format"], "imbbop-annotations");
  EXPECT_EQ(a["version"], 1);
  EXPECT_EQ(a["striker"], "imbbop(margin=1,steal=6)");
  EXPECT_EQ(a["goalie"], "runout(at=24)");
  EXPECT_EQ(a["thresholds"], (json{{"margin", 1.0}, {"steal", 6.0}}));
  ASSERT_EQ(a["cycles"].size(), builder.cycles().size());
  ASSERT_GT(a["cycles"].size(), 100u);
  const std::set<std::string> cycle_keys = {
      "time",    "holder",    "targets",     "chosen",          "aim",           "blocking_point",
      "T",       "t",         "shot_margin", "cycles_to_steal", "goal_distance", "cone",
      "in_cone", "breakaway", "decision",    "decided_on"};
  int last = -1, shots = 0;
  for (const json& c : a["cycles"]) {
    EXPECT_EQ(Keys(c), cycle_keys);
    EXPECT_GT(c["time"].get<int>(), last);
    last = c["time"].get<int>();
    // decided on the world one cycle before the show it is drawn on
    EXPECT_EQ(c["decided_on"].get<int>(), last - 1);
    EXPECT_EQ(c["holder"], (json{{"side", "l"}, {"unum", 9}}));
    ASSERT_EQ(c["targets"].size(), 2u);
    EXPECT_EQ(c["targets"][0].size(), 2u);
    EXPECT_TRUE(c["chosen"] == 0 || c["chosen"] == 1);
    EXPECT_EQ(c["aim"].size(), 2u);
    EXPECT_TRUE(c["blocking_point"].is_null() || c["blocking_point"].size() == 2u);
    for (const char* k : {"T", "t", "shot_margin", "cycles_to_steal"}) {
      EXPECT_TRUE(c[k].is_null() || c[k].is_number()) << k;
    }
    EXPECT_TRUE(c["goal_distance"].is_number());
    EXPECT_EQ(Keys(c["cone"]),
              (std::set<std::string>{"vertex", "goal", "half_angle_deg", "min_distance"}));
    EXPECT_EQ(c["cone"]["goal"], json::array({52.5, 0.0}));
    EXPECT_GT(c["cone"]["half_angle_deg"].get<double>(), 0.0);
    EXPECT_TRUE(c["in_cone"].is_array());
    for (const json& p : c["in_cone"]) EXPECT_EQ(p, (json{{"side", "r"}, {"unum", 1}}));
    EXPECT_TRUE(c["breakaway"].is_boolean());
    EXPECT_TRUE(c["decision"] == "shoot" || c["decision"] == "dribble");
    shots += c["decision"] == "shoot";
  }
  EXPECT_EQ(builder.Dump(), a.dump());
  int trial_shots = 0;
  for (const TrialRecord& t : trials) trial_shots += t.shot;
  EXPECT_GE(shots, trial_shots);
}

TEST(AnnotateTest, ThresholdsAreTheStrategysOwn) {
  EXPECT_EQ(StrikerThresholds(Striker("s1")), (json{{"margin", 1.0}, {"steal", 6.0}}));
  EXPECT_EQ(StrikerThresholds(Striker("s2")), (json{{"steal", 6.0}}));
  EXPECT_EQ(StrikerThresholds(Striker("s3")), (json{{"margin", 1.0}}));
  EXPECT_EQ(StrikerThresholds(Striker("s5")), (json{{"d", 25.0}}));
  EXPECT_EQ(StrikerThresholds(Striker("imbbop(margin=0.5,steal=4,noise_z=0)")),
            (json{{"margin", 0.5}, {"steal", 4.0}}));
}

TEST(AnnotateTest, NoDecisionsWithoutAnObserverThatWantsThem) {
  Recorder silent(false);
  RunPairing(Params::Era1999(), Striker("s1"), Goalie("g1"), 1000, 2, {}, &silent);
  for (const auto& ds : silent.decisions) EXPECT_TRUE(ds.empty());
  EXPECT_FALSE(silent.trials.empty());
}

}  // namespace
}  // namespace imbbop::experiment
