// The strategy registry, and that each strategy does what its name says.
#include "imbbop/agent/strategy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "imbbop/agent/breakaway_report.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/model/imbbop.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

TEST(StrategyRegistryTest, ThePapersStrategiesExist) {
  std::vector<std::string> names;
  for (const StrategyInfo& i : Strategies()) {
    names.push_back(i.name + "/" + std::string(RoleName(i.role)));
  }
  for (const char* n : {"imbbop/striker", "steal/striker", "margin/striker", "distance/striker",
                        "wait/goalie", "runout/goalie"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  EXPECT_EQ(ParseStrategy("s1", Role::kStriker).ToString(), "imbbop(margin=1,steal=6)");
  EXPECT_EQ(ParseStrategy("s2", Role::kStriker).ToString(), "steal(steal=6)");
  EXPECT_EQ(ParseStrategy("s3", Role::kStriker).ToString(), "margin(margin=1)");
  EXPECT_EQ(ParseStrategy("s4", Role::kStriker).ToString(), "distance(d=17)");
  EXPECT_EQ(ParseStrategy("s5", Role::kStriker).ToString(), "distance(d=25)");
  EXPECT_EQ(ParseStrategy("g1", Role::kGoalie).ToString(), "wait");
  EXPECT_EQ(ParseStrategy("g2", Role::kGoalie).ToString(), "runout(at=24)");
  EXPECT_EQ(ParseStrategy("g3", Role::kGoalie).ToString(), "runout(at=35)");
  EXPECT_EQ(ParseStrategy("s4", Role::kStriker).Label(), "s4");
  EXPECT_EQ(ParseStrategyList({"all"}, Role::kStriker).size(), 5u);
  EXPECT_EQ(ParseStrategyList({"all"}, Role::kGoalie).size(), 3u);
}

TEST(StrategyRegistryTest, ParametersAndDefaults) {
  const StrategySpec s = ParseStrategy(" imbbop( steal = 4 ) ", Role::kStriker);
  EXPECT_EQ(s.params.at("steal"), 4.0);
  EXPECT_EQ(s.params.at("margin"), 1.0);  // default kept
  EXPECT_EQ(ParseStrategy("runout(at=12.5)", Role::kGoalie).params.at("at"), 12.5);
  EXPECT_EQ(ParseStrategy("distance()", Role::kStriker).params.at("d"), 17.0);
}

TEST(StrategyRegistryTest, BadStrategiesAreClearErrors) {
  const auto message = [](const char* text, Role role) -> std::string {
    try {
      ParseStrategy(text, role);
    } catch (const StrategyError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message("nosuch", Role::kStriker).find("unknown striker strategy 'nosuch'"),
            std::string::npos);
  EXPECT_NE(message("wait", Role::kStriker).find("goalie strategy"), std::string::npos);
  EXPECT_NE(message("imbbop(foo=1)", Role::kStriker).find("unknown parameter 'foo'"),
            std::string::npos);
  EXPECT_NE(message("imbbop(steal=x)", Role::kStriker).find("not a number"), std::string::npos);
  EXPECT_NE(message("distance(d=-5)", Role::kStriker).find("out of range"), std::string::npos);
  EXPECT_NE(message("runout(at=24", Role::kGoalie).find("missing ')'"), std::string::npos);
  EXPECT_NE(message("imbbop(steal)", Role::kStriker).find("key=value"), std::string::npos);
  EXPECT_NE(message("wait(x=1)", Role::kGoalie).find("takes none"), std::string::npos);
}

// the ToString() of each spec ParseStrategyList gives for items
std::vector<std::string> Expanded(const std::vector<std::string>& items, Role role) {
  std::vector<std::string> out;
  for (const StrategySpec& s : ParseStrategyList(items, role)) out.push_back(s.ToString());
  return out;
}

// the StrategyError of ParseStrategyList(items, role), or "no error"
std::string ListError(const std::vector<std::string>& items, Role role) {
  try {
    ParseStrategyList(items, role);
  } catch (const StrategyError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StrategySweepTest, RangesExpandToEveryCombinationLastParameterFastest) {
  // registry order is margin, steal whatever order they are written in
  const std::vector<std::string> got =
      Expanded({"imbbop(steal=2:6:2,margin=-1:0:1)"}, Role::kStriker);
  EXPECT_EQ(got,
            (std::vector<std::string>{"imbbop(margin=-1,steal=2)", "imbbop(margin=-1,steal=4)",
                                      "imbbop(margin=-1,steal=6)", "imbbop(margin=0,steal=2)",
                                      "imbbop(margin=0,steal=4)", "imbbop(margin=0,steal=6)"}));
  // the example: 7 margins x 6 steals
  EXPECT_EQ(ParseStrategyList({"imbbop(margin=-3:3:1,steal=2:12:2)"}, Role::kStriker).size(), 42u);
  // a sweep next to plain specs keeps the list's order; defaults fill the rest
  EXPECT_EQ(Expanded({"s4", "distance(d=10:12:1)"}, Role::kStriker),
            (std::vector<std::string>{"distance(d=17)", "distance(d=10)", "distance(d=11)",
                                      "distance(d=12)"}));
  EXPECT_EQ(Expanded({"imbbop(steal=3:4:1)"}, Role::kStriker),
            (std::vector<std::string>{"imbbop(margin=1,steal=3)", "imbbop(margin=1,steal=4)"}));
  // HI off the grid is not included; LO == HI is one value
  EXPECT_EQ(Expanded({"runout(at=20:25:2)"}, Role::kGoalie),
            (std::vector<std::string>{"runout(at=20)", "runout(at=22)", "runout(at=24)"}));
  EXPECT_EQ(Expanded({"runout(at=20:20:1)"}, Role::kGoalie),
            (std::vector<std::string>{"runout(at=20)"}));
  // expanded specs carry no alias: their labels are their strings
  for (const StrategySpec& s : ParseStrategyList({"distance(d=10:11:1)"}, Role::kStriker)) {
    EXPECT_EQ(s.Label(), s.ToString());
  }
}

TEST(StrategySweepTest, DecimalStepsAreExact) {
  const std::vector<StrategySpec> specs =
      ParseStrategyList({"margin(margin=0:1:0.1)"}, Role::kStriker);
  ASSERT_EQ(specs.size(), 11u);  // 1 is on the grid despite 10 * 0.1 rounding
  EXPECT_EQ(specs[3].ToString(), "margin(margin=0.3)");  // not 0.30000000000000004
  EXPECT_EQ(specs[3].params.at("margin"), 0.3);
  EXPECT_EQ(specs[7].params.at("margin"), 0.7);
  EXPECT_EQ(specs[10].params.at("margin"), 1.0);
  const std::vector<std::string> neg = Expanded({"margin(margin=-0.3:0.3:0.15)"}, Role::kStriker);
  EXPECT_EQ(neg, (std::vector<std::string>{"margin(margin=-0.3)", "margin(margin=-0.15)",
                                           "margin(margin=0)", "margin(margin=0.15)",
                                           "margin(margin=0.3)"}));
}

TEST(StrategySweepTest, BadRangesAreClearErrors) {
  const auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:0)"}, Role::kStriker), "STEP must be > 0"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:-1)"}, Role::kStriker), "STEP must be > 0"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=3:0:1)"}, Role::kStriker), "LO must be <= HI"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=a:3:1)"}, Role::kStriker), "LO 'a' is not a number"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:x:1)"}, Role::kStriker), "HI 'x' is not a number"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:)"}, Role::kStriker), "STEP '' is not a number"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3)"}, Role::kStriker), "LO:HI:STEP"));
  EXPECT_TRUE(has(ListError({"imbbop(margin=0:3:1:1)"}, Role::kStriker), "LO:HI:STEP"));
  // each value is checked against the parameter's range
  EXPECT_TRUE(
      has(ListError({"distance(d=-2:2:1)"}, Role::kStriker), "-2 is out of range [0, 120]"));
  // too many combinations, counted
  EXPECT_TRUE(has(ListError({"imbbop(margin=-50:50:1,steal=0:50:0.5)"}, Role::kStriker),
                  "expands to 10201 combinations"));
  EXPECT_TRUE(has(ListError({"distance(d=0:120:0.001)"}, Role::kStriker), "120001 values"));
  EXPECT_TRUE(has(ListError({"distance(d=0:100:1e-300)"}, Role::kStriker), "more than the 10000"));
  EXPECT_EQ(ParseStrategyList({"imbbop(margin=-49:50:1,steal=0:49.5:0.5)"}, Role::kStriker).size(),
            10000u);  // exactly the limit is fine
  // a single spec cannot stand for several strategies
  try {
    ParseStrategy("imbbop(margin=0:1:1)", Role::kStriker);
    ADD_FAILURE() << "no error";
  } catch (const StrategyError& e) {
    EXPECT_TRUE(has(e.what(), "has a range")) << e.what();
  }
}

TEST(StrategySweepTest, AParameterGivenTwiceIsAnError) {
  for (const char* text : {"imbbop(margin=1,margin=2)", "imbbop(margin=1, margin =1)",
                           "imbbop(margin=0:1:1,margin=2)"}) {
    const std::string m = ListError({text}, Role::kStriker);
    EXPECT_NE(m.find("parameter margin is given twice"), std::string::npos) << text << ": " << m;
  }
  EXPECT_THROW(ParseStrategy("runout(at=1,at=2)", Role::kGoalie), StrategyError);
}

TEST(StrategySweepTest, OneStrategyGivenTwiceIsAnError) {
  // an alias and its full string, or a sweep that covers an alias
  EXPECT_NE(ListError({"s1", "imbbop(margin=1,steal=6)"}, Role::kStriker)
                .find("'imbbop(margin=1,steal=6)' is given twice (as s1 and "
                      "imbbop(margin=1,steal=6))"),
            std::string::npos);
  EXPECT_NE(
      ListError({"g2", "runout(at=20:30:2)"}, Role::kGoalie).find("'runout(at=24)' is given twice"),
      std::string::npos);
  EXPECT_NE(ListError({"s1", "s1"}, Role::kStriker).find("is given twice"), std::string::npos);
  EXPECT_NE(ListError({"all", "s3"}, Role::kStriker).find("is given twice"), std::string::npos);
  EXPECT_NE(ListError({"margin", "margin(margin=1)"}, Role::kStriker).find("is given twice"),
            std::string::npos);
  EXPECT_EQ(ListError({"s1", "imbbop(margin=1,steal=5)"}, Role::kStriker), "no error");
}

TEST(StrategySweepTest, AllPicksTheAliasesOfTheRole) {
  std::vector<std::string> want_strikers, want_goalies;
  for (const auto& [alias, full] : Aliases()) {
    const std::string name = full.substr(0, full.find('('));
    for (const StrategyInfo& i : Strategies()) {
      if (i.name != name) continue;
      (i.role == Role::kStriker ? want_strikers : want_goalies).push_back(alias);
    }
  }
  std::vector<std::string> strikers, goalies;
  for (const StrategySpec& s : ParseStrategyList({"all"}, Role::kStriker)) {
    strikers.push_back(s.Label());
  }
  for (const StrategySpec& s : ParseStrategyList({"all"}, Role::kGoalie)) {
    goalies.push_back(s.Label());
  }
  EXPECT_EQ(strikers, want_strikers);
  EXPECT_EQ(goalies, want_goalies);
  EXPECT_EQ(strikers, (std::vector<std::string>{"s1", "s2", "s3", "s4", "s5"}));
  EXPECT_EQ(goalies, (std::vector<std::string>{"g1", "g2", "g3"}));
}

TEST(StrategySpecTest, OptionalParametersAreWrittenOnlyWhenSet) {
  // noise_z (the noise-aware aim) is optional: the paper's strings stay as they were
  EXPECT_EQ(ParseStrategy("s1", Role::kStriker).ToString(), "imbbop(margin=1,steal=6)");
  EXPECT_EQ(ParseStrategy("s1", Role::kStriker).params.at("noise_z"), 1.96);
  EXPECT_EQ(ParseStrategy("imbbop(noise_z=0)", Role::kStriker).ToString(),
            "imbbop(margin=1,steal=6,noise_z=0)");
  EXPECT_EQ(ParseStrategy("distance(d=20,noise_z=1)", Role::kStriker).ToString(),
            "distance(d=20,noise_z=1)");
  // and a set value reads back as itself
  const StrategySpec back =
      ParseStrategy(ParseStrategy("steal(noise_z=0.5)", Role::kStriker).ToString(), Role::kStriker);
  EXPECT_EQ(back.params.at("noise_z"), 0.5);
}

}  // namespace
}  // namespace imbbop::agent
