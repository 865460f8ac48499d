#include "imbbop/sim/params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "imbbop/sim/server_real.h"

namespace imbbop {
namespace {

// what Validate says about p, or "" if p is valid
std::string ValidateMessage(const Params& p) {
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParamsTest, Rcss19MatchesRcssserverTable) {
  const Params p = Params::Rcss19();
  EXPECT_EQ(p.profile, "rcss19");
  EXPECT_EQ(p.noise_model, NoiseModel::kPolar);
  EXPECT_TRUE(p.omni_dash);
  EXPECT_TRUE(p.other.empty());
  // rcssserver.md, rcss19 column
  EXPECT_EQ(p.ball_decay, *ServerReal("0.94"));  // as the server reads it
  EXPECT_NE(p.ball_decay, 0.94);
  EXPECT_EQ(p.ball_speed_max, 3.0);
  EXPECT_EQ(p.ball_accel_max, 2.7);
  EXPECT_EQ(p.ball_rand, 0.05);
  EXPECT_EQ(p.ball_size, 0.085);
  EXPECT_EQ(p.player_decay, 0.4);
  EXPECT_EQ(p.player_speed_max, 1.05);
  EXPECT_EQ(p.player_accel_max, 1.0);
  EXPECT_EQ(p.player_rand, 0.1);
  EXPECT_EQ(p.player_size, *ServerReal("0.3"));  // as the server reads it
  EXPECT_NE(p.player_size, 0.3);
  EXPECT_EQ(p.dash_power_rate, 0.006);
  EXPECT_EQ(p.maxpower, 100.0);
  EXPECT_EQ(p.minpower, -100.0);
  EXPECT_EQ(p.max_dash_power, 100.0);
  EXPECT_EQ(p.min_dash_power, 0.0);
  EXPECT_EQ(p.kick_power_rate, 0.027);
  EXPECT_EQ(p.kickable_margin, *ServerReal("0.7"));  // as the server reads it
  EXPECT_NE(p.kickable_margin, 0.7);
  EXPECT_EQ(p.kick_rand, 0.1);
  EXPECT_EQ(p.catchable_area_l, 1.2);
  EXPECT_EQ(p.catchable_area_w, 1.0);
  EXPECT_EQ(p.catch_probability, 1.0);
  EXPECT_EQ(p.catch_ban_cycle, 5.0);
  EXPECT_EQ(p.goalie_max_moves, 2.0);
  EXPECT_EQ(p.goal_width, 14.02);
  EXPECT_EQ(p.stamina_max, 8000.0);
  EXPECT_EQ(p.stamina_inc_max, 45.0);
  EXPECT_EQ(p.effort_dec_thr, *ServerReal("0.3"));  // as the server reads it
  EXPECT_NE(p.effort_dec_thr, 0.3);
  EXPECT_EQ(p.effort_dec, 0.005);
  EXPECT_EQ(p.effort_min, *ServerReal("0.6"));  // as the server reads it
  EXPECT_NE(p.effort_min, 0.6);
  EXPECT_EQ(p.effort_inc_thr, *ServerReal("0.6"));  // as the server reads it
  EXPECT_NE(p.effort_inc_thr, 0.6);
  EXPECT_EQ(p.effort_inc, 0.01);
  EXPECT_EQ(p.recover_dec_thr, *ServerReal("0.3"));  // as the server reads it
  EXPECT_NE(p.recover_dec_thr, 0.3);
  EXPECT_EQ(p.recover_dec, 0.002);
  EXPECT_EQ(p.recover_min, 0.5);
  EXPECT_EQ(p.extra_stamina, 50.0);
  EXPECT_EQ(p.stamina_capacity, 130600.0);
  EXPECT_EQ(p.inertia_moment, 5.0);
  EXPECT_EQ(p.visible_angle, 90.0);
  EXPECT_EQ(p.visible_distance, 3.0);
  EXPECT_EQ(p.simulator_step, 100.0);
  EXPECT_EQ(p.half_time, 300.0);
  EXPECT_EQ(p.back_dash_rate, *ServerReal("0.7"));  // as the server reads it
  EXPECT_NE(p.back_dash_rate, 0.7);
  EXPECT_EQ(p.side_dash_rate, 0.4);
  // rcssserver.md: "1.085 m in rcss19"
  EXPECT_NEAR(p.kickable_area(), 1.085, 1e-12);
}

TEST(ParamsTest, Era1999DiffersOnlyWhereTheTableSays) {
  const Params e = Params::Era1999();
  const Params r = Params::Rcss19();
  EXPECT_EQ(e.profile, "era1999");
  EXPECT_EQ(e.noise_model, NoiseModel::kPerComponent);
  EXPECT_FALSE(e.omni_dash);
  EXPECT_EQ(e.ball_speed_max, 2.7);
  EXPECT_EQ(e.ball_accel_max, 1.6);
  EXPECT_EQ(e.player_speed_max, 1.0);
  EXPECT_EQ(e.kick_power_rate, 0.016);
  EXPECT_EQ(e.kick_rand, 0.0);
  EXPECT_EQ(e.catchable_area_l, 2.0);
  EXPECT_EQ(e.catchable_area_w, 1.0);
  EXPECT_EQ(e.stamina_max, 3500.0);
  EXPECT_EQ(e.stamina_inc_max, 35.0);
  EXPECT_EQ(e.min_dash_power, -100.0);
  EXPECT_EQ(e.max_dash_power, 100.0);
  EXPECT_EQ(e.extra_stamina, 0.0);
  EXPECT_LT(e.stamina_capacity, 0.0);  // unlimited

  // every other parameter keeps its rcss19 value
  const std::set<std::string> changed = {
      "ball_speed_max",  "ball_accel_max",   "player_speed_max",
      "kick_power_rate", "kick_rand",        "catchable_area_l",
      "stamina_max",     "stamina_inc_max",  "min_dash_power",
      "extra_stamina",   "stamina_capacity", "penalty_shoot_outs"};  // no shoot-outs before v9
  for (const ParamInfo& info : Params::Table()) {
    if (changed.count(std::string(info.name)) != 0) {
      EXPECT_NE(e.*info.member, r.*info.member) << info.name;
    } else {
      EXPECT_EQ(e.*info.member, r.*info.member) << info.name;
    }
  }
}

TEST(ParamsTest, ProfileByName) {
  EXPECT_EQ(Params::ProfileNames(), (std::vector<std::string>{"rcss19", "era1999"}));
  for (const std::string& name : Params::ProfileNames()) {
    EXPECT_EQ(Params::Profile(name).profile, name);
  }
  EXPECT_EQ(Params::Profile("era1999").ball_speed_max, 2.7);
  EXPECT_EQ(Params::Profile("rcss19").ball_speed_max, 3.0);
  try {
    Params::Profile("x");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown profile 'x' (known: rcss19, era1999)");
  }
  EXPECT_THROW(Params::Profile(""), std::invalid_argument);
  EXPECT_THROW(Params::Profile("RCSS19"), std::invalid_argument);
}

TEST(ParamsTest, TableDescribesEveryMember) {
  const auto& table = Params::Table();
  EXPECT_EQ(&table, &Params::Table());  // built once
  ASSERT_FALSE(table.empty());
  const Params p = Params::Rcss19();
  std::set<std::string_view> names;
  std::vector<double Params::*> members;
  for (const ParamInfo& info : table) {
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate " << info.name;
    EXPECT_EQ(std::find(members.begin(), members.end(), info.member), members.end())
        << "duplicate member " << info.name;
    members.push_back(info.member);
    EXPECT_EQ(p.*info.member, info.rcss19_default) << info.name;
    EXPECT_TRUE(SatisfiesCheck(info.check, info.rcss19_default)) << info.name;
    EXPECT_FALSE(info.doc.empty()) << info.name;
    EXPECT_EQ(info.name.find("::"), std::string_view::npos) << info.name;
    EXPECT_EQ(Params::Find(info.name), &info);
  }
  // declaration order
  EXPECT_EQ(table.front().name, "ball_decay");
  EXPECT_EQ(table.front().member, &Params::ball_decay);
  EXPECT_EQ(Params::Find("ball_decay")->check, ParamCheck::kUnitInterval);
  EXPECT_EQ(Params::Find("half_time")->check, ParamCheck::kInteger);
  EXPECT_EQ(Params::Find("back_passes")->check, ParamCheck::kBool);
  EXPECT_EQ(Params::Find("nosuch"), nullptr);
  EXPECT_EQ(Params::Find("server::ball_decay"), nullptr);
  EXPECT_EQ(Params::Find(""), nullptr);
}

TEST(ParamsTest, ChecksAndTheirDescriptions) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kAny, -1e300));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kAny, nan));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kAny, inf));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kPositive, 1e-300));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kPositive, 0.0));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kPositive, inf));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kNonNegative, 0.0));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kNonNegative, -1e-300));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kUnitInterval, 0.0));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kUnitInterval, 1.0));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kUnitInterval, 1.0000001));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kUnitInterval, -0.1));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kInteger, -3.0));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kInteger, 2.5));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kInteger, nan));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kBool, 0.0));
  EXPECT_TRUE(SatisfiesCheck(ParamCheck::kBool, 1.0));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kBool, 2.0));
  EXPECT_FALSE(SatisfiesCheck(ParamCheck::kBool, 0.5));

  EXPECT_EQ(DescribeCheck(ParamCheck::kPositive), "must be > 0");
  EXPECT_EQ(DescribeCheck(ParamCheck::kNonNegative), "must be >= 0");
  EXPECT_EQ(DescribeCheck(ParamCheck::kUnitInterval), "must be in [0, 1]");
  EXPECT_EQ(DescribeCheck(ParamCheck::kInteger), "must be an integer");
  EXPECT_FALSE(DescribeCheck(ParamCheck::kBool).empty());
  EXPECT_FALSE(DescribeCheck(ParamCheck::kAny).empty());
}

TEST(ParamsTest, BothProfilesAreValid) {
  for (const std::string& name : Params::ProfileNames()) {
    EXPECT_EQ(ValidateMessage(Params::Profile(name)), "") << name;
  }
}

TEST(ParamsTest, ValidateRejectsEachKindOfBadValue) {
  struct Case {
    double Params::*member;
    double value;
    std::string message;
  };
  const Case cases[] = {
      {&Params::ball_decay, -0.1, "ball_decay = -0.1: must be in [0, 1]"},
      {&Params::player_decay, 1.5, "player_decay = 1.5: must be in [0, 1]"},
      {&Params::ball_speed_max, 0.0, "ball_speed_max = 0: must be > 0"},
      {&Params::player_speed_max, -1.0, "player_speed_max = -1: must be > 0"},
      {&Params::ball_rand, -0.01, "ball_rand = -0.01: must be >= 0"},
      {&Params::catch_ban_cycle, 2.5, "catch_ban_cycle = 2.5: must be an integer"},
      {&Params::half_time, 0.1, "half_time = 0.1: must be an integer"},
      {&Params::back_passes, 2.0,
       "back_passes = 2: " + std::string(DescribeCheck(ParamCheck::kBool))},
      {&Params::wind_dir, std::numeric_limits<double>::quiet_NaN(),
       "wind_dir = nan: must be finite"},
      {&Params::maxpower, std::numeric_limits<double>::infinity(),
       "maxpower = inf: must be finite"},
  };
  for (const Case& c : cases) {
    Params p;
    p.*c.member = c.value;
    EXPECT_EQ(ValidateMessage(p), c.message);
  }
}

TEST(ParamsTest, ValidateNamesEveryParameterThatBreaksItsCheck) {
  for (const ParamInfo& info : Params::Table()) {
    double bad = std::numeric_limits<double>::quiet_NaN();
    switch (info.check) {
      case ParamCheck::kAny:
        break;
      case ParamCheck::kPositive:
        bad = 0.0;
        break;
      case ParamCheck::kNonNegative:
        bad = -1.0;
        break;
      case ParamCheck::kUnitInterval:
        bad = 1.5;
        break;
      case ParamCheck::kInteger:
      case ParamCheck::kBool:
        bad = 0.5;
        break;
    }
    Params p;
    p.*info.member = bad;
    const std::string msg = ValidateMessage(p);
    EXPECT_EQ(msg.rfind(std::string(info.name) + " = ", 0), 0u) << info.name << ": " << msg;
  }
}

TEST(ParamsTest, ValidateChecksRelations) {
  struct Case {
    double Params::*lo;
    double Params::*hi;
    std::string lo_name, hi_name;
  };
  const Case cases[] = {
      {&Params::minpower, &Params::maxpower, "minpower", "maxpower"},
      {&Params::min_dash_power, &Params::max_dash_power, "min_dash_power", "max_dash_power"},
      {&Params::min_dash_angle, &Params::max_dash_angle, "min_dash_angle", "max_dash_angle"},
      {&Params::minmoment, &Params::maxmoment, "minmoment", "maxmoment"},
      {&Params::minneckmoment, &Params::maxneckmoment, "minneckmoment", "maxneckmoment"},
      {&Params::minneckang, &Params::maxneckang, "minneckang", "maxneckang"},
      {&Params::min_catch_angle, &Params::max_catch_angle, "min_catch_angle", "max_catch_angle"},
      {&Params::effort_min, &Params::effort_init, "effort_min", "effort_init"},
      {&Params::recover_min, &Params::recover_init, "recover_min", "recover_init"},
  };
  for (const Case& c : cases) {
    Params p;
    p.*c.lo = p.*c.hi;  // equal is fine
    EXPECT_EQ(ValidateMessage(p), "") << c.lo_name;
    p.*c.lo = p.*c.hi - 0.25;
    p.*c.hi = p.*c.hi - 0.5;  // now lo > hi, both still within their own checks
    const std::string msg = ValidateMessage(p);
    EXPECT_NE(msg.find(c.lo_name + " = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be <= " + c.hi_name + " = "), std::string::npos) << msg;
  }
  Params p;
  p.minpower = 200;
  EXPECT_EQ(ValidateMessage(p), "minpower = 200: must be <= maxpower = 100");
}

TEST(ParamsTest, UnsimulatedParametersAreParametersWithAReason) {
  std::set<std::string> seen;
  for (const UnsimulatedParam& u : kUnsimulatedParams) {
    EXPECT_NE(Params::Find(u.name), nullptr) << u.name << " is not a parameter";
    EXPECT_FALSE(u.reason.empty()) << u.name;
    EXPECT_TRUE(seen.insert(std::string(u.name)).second) << u.name << " is listed twice";
    EXPECT_EQ(UnsimulatedReason(u.name), u.reason);
  }
  EXPECT_EQ(UnsimulatedReason("wind_force"), "wind is not simulated");
  EXPECT_EQ(UnsimulatedReason("kick_off_wait"), "");  // the game runner's auto mode reads it
  EXPECT_EQ(UnsimulatedReason("half_time"), "");    // TimeRef reads it
  EXPECT_EQ(UnsimulatedReason("ball_decay"), "");   // simulated
  EXPECT_EQ(UnsimulatedReason("back_passes"), "");  // the referee's catch check reads it
  EXPECT_EQ(UnsimulatedReason("use_offside"), "");  // OffsideRef reads it
  EXPECT_EQ(UnsimulatedReason("no_such"), "");
}

}  // namespace
}  // namespace imbbop
