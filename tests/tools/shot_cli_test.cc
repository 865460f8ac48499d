// imbbop shot, through the command-line program: its JSON equals what the library computes,
// the paper's verdicts, the picture files, and one-line errors for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "../test_util.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "imbbop/geom/vec2.h"
#include "imbbop/model/ball.h"
#include "imbbop/model/breakaway.h"
#include "imbbop/model/estimate.h"
#include "imbbop/model/shot.h"
#include "imbbop/model/steal.h"
#include "imbbop/sim/params.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using imbbop::test::Lines;
using imbbop::test::ReadFile;
using imbbop::test::Scratch;
using nlohmann::json;

struct Result {
  int rc = -1;
  std::string out;
  std::string err;
};

// runs `imbbop shot ARGS` (after the shell prefix env, e.g. "VAR=x") and captures its output
Result Shot(const std::string& args, const std::string& env = "") {
  static int n = 0;
  ++n;
  const fs::path out = Scratch() / ("out" + std::to_string(n));
  const fs::path err = Scratch() / ("err" + std::to_string(n));
  const std::string cmd = env + (env.empty() ? "" : " ") + IMBBOP_BINARY + " shot " + args + " >" +
                          out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

json ShotJson(const std::string& args) {
  const Result r = Shot(args + " --json");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return json::parse(r.out);
}

// a JSON number of cycles, null for never
double Cycles(const json& j) {
  return j.is_null() ? model::kNever : j.get<double>();
}

void ExpectPos(const json& j, Vec2 p, const std::string& what) {
  ASSERT_TRUE(j.is_array()) << what;
  EXPECT_EQ(j[0].get<double>(), p.x) << what;
  EXPECT_EQ(j[1].get<double>(), p.y) << what;
}

void ExpectShot(const json& j, const model::ShotEval& e, const std::string& what) {
  ASSERT_EQ(j["candidates"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const json& c = j["candidates"][i];
    const model::ShotExplain& x = e.candidates[i];
    const std::string w = what + " candidate " + std::to_string(i);
    ExpectPos(c["target"], x.target, w + " target");
    ExpectPos(c["goalie_best_case"], x.goalie, w + " goalie");
    ExpectPos(c["blocking_point"], x.blocking_point, w + " blocking point");
    EXPECT_EQ(c["path_distance_m"].get<double>(), x.path_distance) << w;
    EXPECT_EQ(Cycles(c["T_cycles"]), x.ball_to_goalie_cycles) << w;
    EXPECT_EQ(Cycles(c["t_cycles"]), x.goalie_to_ball_cycles) << w;
    EXPECT_EQ(Cycles(c["shot_margin_cycles"]), x.shot_margin()) << w;
    EXPECT_EQ(c["reaches_target"].get<bool>(), x.reaches_target) << w;
    EXPECT_EQ(c["chosen"].get<bool>(), i == e.chosen) << w;
  }
  EXPECT_EQ(j["chosen"].get<int>(), e.chosen) << what;
  ExpectPos(j["shot_target"], e.best().target, what + " shot-target");
  EXPECT_EQ(Cycles(j["shot_margin_cycles"]), e.shot_margin()) << what;
  EXPECT_EQ(j["unstoppable"].get<bool>(), e.unstoppable()) << what;
}

// one situation, as the command line gives it and as the library is called
struct Case {
  Params params = Params::Rcss19();
  model::ShotOptions options;
  model::StealOptions steal;
  model::ShotInput holder;
  Vec2 shooter;
  std::vector<Vec2> teammates;
};

// the whole JSON output against the library for c
void ExpectMatchesLibrary(const std::string& args, const Case& c) {
  const json j = ShotJson(args);
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j["params"]["profile"], c.params.profile);
  EXPECT_EQ(j["params"]["speed_m_per_cycle"].get<double>(), c.holder.speed);
  EXPECT_EQ(j["params"]["kicks"].get<int>(), c.holder.kick_cycles);
  EXPECT_EQ(j["params"]["unseen_cycles"].get<int>(), c.holder.goalie.unseen_cycles);
  EXPECT_DOUBLE_EQ(j["params"]["goalie_body_deg"].get<double>(), c.holder.goalie_body);
  const double reach = c.options.goalie_reach >= 0.0
                           ? c.options.goalie_reach
                           : std::hypot(c.params.catchable_area_l, c.params.catchable_area_w / 2);
  EXPECT_EQ(j["params"]["goalie_reach_m"].get<double>(), reach);
  ExpectPos(j["ball"], c.holder.ball, "ball");
  ExpectPos(j["shooter"], c.shooter, "shooter");
  ExpectPos(j["goalie"], c.holder.goalie.pos, "goalie");

  ExpectShot(j["shot"], model::EvaluateShot(c.params, c.holder, c.options), "holder");

  ASSERT_EQ(j["better_shot"].size(), c.teammates.size());
  for (std::size_t i = 0; i < c.teammates.size(); ++i) {
    const json& b = j["better_shot"][i];
    const model::BetterShotExplain x =
        model::BetterShot(c.params, c.holder, c.teammates[i], c.options);
    EXPECT_EQ(b["teammate"].get<int>(), static_cast<int>(i) + 1);
    ExpectPos(b["position"], c.teammates[i], "teammate");
    ExpectShot(b["teammate_shot"], x.teammate, "teammate " + std::to_string(i + 1));
    EXPECT_EQ(Cycles(b["holder_advantage_cycles"]), x.holder_advantage);
    EXPECT_EQ(Cycles(b["teammate_advantage_cycles"]), x.teammate_advantage);
    EXPECT_EQ(b["teammate_beats_goalie"].get<bool>(), x.teammate_beats_goalie);
    EXPECT_EQ(b["exceeds_threshold"].get<bool>(), x.exceeds_threshold);
    EXPECT_EQ(b["better_shot"].get<bool>(), x.better_shot());
  }
  const int best = model::BestPassTarget(c.params, c.holder, c.teammates, c.options);
  if (best < 0) {
    EXPECT_TRUE(j["best_pass_teammate"].is_null());
  } else {
    EXPECT_EQ(j["best_pass_teammate"].get<int>(), best + 1);
  }

  const model::StealExplain st =
      model::CyclesToSteal(c.params, c.holder.ball, c.shooter, c.holder.goalie, c.steal);
  const json& js = j["cycles_to_steal"];
  ExpectPos(js["goalie_best_case"], st.opponent, "steal goalie");
  ExpectPos(js["steal_point"], st.steal_point, "steal point");
  EXPECT_EQ(js["distance_m"].get<double>(), st.distance);
  EXPECT_EQ(js["holder_in_way"].get<bool>(), st.holder_in_way);
  EXPECT_EQ(Cycles(js["run_cycles"]), st.run_cycles);
  EXPECT_EQ(Cycles(js["t_cycles"]), st.cycles_to_steal);
  EXPECT_EQ(Cycles(js["T_cycles"]), st.kick_away_cycles);
  EXPECT_EQ(Cycles(js["margin_cycles"]), st.margin());
  EXPECT_EQ(js["can_dribble"].get<bool>(), st.can_dribble);

  std::vector<Vec2> ours = {c.shooter};
  ours.insert(ours.end(), c.teammates.begin(), c.teammates.end());
  const std::array<Vec2, 1> theirs = {c.holder.goalie.pos};
  const model::BreakawayExplain br =
      model::OurBreakaway(c.params, c.holder.ball, ours, theirs, c.options.attacking);
  const json& jb = j["breakaway"];
  if (br.controlling_teammate < 0) {
    EXPECT_TRUE(jb["controlling_teammate"].is_null());
  } else {
    EXPECT_EQ(jb["controlling_teammate"].get<int>(), br.controlling_teammate);
  }
  EXPECT_EQ(jb["goalie_controls"].get<bool>(), br.controlling_opponent >= 0);
  EXPECT_EQ(jb["opponents_in_cone"].get<int>(), br.opponents_in_cone);
  EXPECT_EQ(jb["our_breakaway"].get<bool>(), br.breakaway());
}

// the defaults of imbbop shot: the ideal shot, the goalie facing the ball
Case DefaultCase(Vec2 ball, Vec2 goalie, int unseen = 0) {
  Case c;
  const model::KickPlan ideal = model::IdealShot(c.params);
  c.options.teammate_shot = ideal;
  c.holder.ball = ball;
  c.holder.speed = ideal.speed;
  c.holder.kick_cycles = ideal.kicks;
  c.holder.goalie = {goalie, unseen};
  c.holder.goalie_body = (ball - goalie).th_deg();
  c.shooter = ball;
  return c;
}

// whether the PNG renderer's python (as imbbop shot looks for it) has matplotlib
bool HaveMatplotlib() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = std::string(py) + " -c 'import matplotlib' >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  }
  return false;
}

bool OneLine(const std::string& s) {
  return !s.empty() && s.back() == '\n' && s.find('\n') == s.size() - 1;
}

TEST(ShotCliJson, MatchesTheLibrary) {
  Case c = DefaultCase({38.0, 9.0}, {50.5, 2.0}, 2);
  c.teammates = {{44.0, -9.0}, {47.0, 6.0}, {30.0, 0.0}};
  ExpectMatchesLibrary(
      "--ball 38,9 --goalie 50.5,2 --unseen 2 --teammate 44,-9 --teammate 47,6 "
      "--teammate 30,0",
      c);
}

TEST(ShotCliJson, MatchesTheLibraryWithEveryOption) {
  Case c;
  c.params = Params::Era1999();
  c.options.rule = model::BlockingRule::kFirstReachable;
  c.options.bound = model::Bound::kDynamics;
  c.options.attacking = Side::kRight;
  c.options.goalie_reach = 1.5;
  c.options.teammate_shot = model::IdealShot(c.params);
  c.steal.bound = model::Bound::kDynamics;
  c.holder.ball = {-35.0, -12.5};
  c.holder.speed = 2.2;
  c.holder.kick_cycles = 2;
  c.holder.goalie = {{-50.0, -3.0}, 1};
  c.holder.goalie_body = 30.0;
  c.shooter = {-34.5, -12.0};
  c.teammates = {{-41.0, 8.0}};
  ExpectMatchesLibrary(
      "--profile era1999 --rule first --bound dynamics --attack right "
      "--goalie-reach 1.5 --ball -35,-12.5 --speed 2.2 --kicks 2 "
      "--goalie=-50,-3 --unseen 1 --goalie-body 30 --shooter -34.5,-12 "
      "--teammate -41,8",
      c);
}

TEST(ShotCliJson, NeverIsNullAndTextSaysNever) {
  // a ball this slow stops long before the goal: T is never
  Case c = DefaultCase({20.0, 0.0}, {52.0, 0.0});
  c.holder.speed = 0.3;
  c.holder.kick_cycles = 1;
  ExpectMatchesLibrary("--ball 20,0 --goalie 52,0 --speed 0.3", c);
  const json j = ShotJson("--ball 20,0 --goalie 52,0 --speed 0.3");
  EXPECT_TRUE(j["shot"]["candidates"][0]["T_cycles"].is_null());
  EXPECT_TRUE(j["shot"]["shot_margin_cycles"].is_null());
  EXPECT_FALSE(j["shot"]["unstoppable"].get<bool>());
  const Result r = Shot("--ball 20,0 --goalie 52,0 --speed 0.3");
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("never"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
}

TEST(ShotCliVerdict, AGoalieFarOffCannotStopIt) {
  // the paper's shot-margin < 0: the ideal goalie could not reach the ball in time
  const json j = ShotJson("--ball 40,0 --goalie 52,30");
  EXPECT_TRUE(j["shot"]["unstoppable"].get<bool>());
  EXPECT_LT(j["shot"]["shot_margin_cycles"].get<double>(), 0.0);
  const Result r = Shot("--ball 40,0 --goalie 52,30");
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("verdict: unstoppable by the ideal goalie (shot-margin "), std::string::npos)
      << r.out;
}

TEST(ShotCliVerdict, AGoalieOnTheGoalLineCanStopIt) {
  // in the middle of the goal, against a shot from straight in front
  const json centre = ShotJson("--ball 40,0 --goalie 52,0");
  EXPECT_FALSE(centre["shot"]["unstoppable"].get<bool>());
  EXPECT_GE(centre["shot"]["shot_margin_cycles"].get<double>(), 0.0);
  // in front of the near post against an angled shot: the far target is chosen, and stopped
  const json near = ShotJson("--ball 36,-20 --goalie 52,-6.31");
  EXPECT_EQ(near["shot"]["chosen"].get<int>(), 1);
  EXPECT_FALSE(near["shot"]["unstoppable"].get<bool>());
  EXPECT_GE(near["shot"]["shot_margin_cycles"].get<double>(), 0.0);
  const Result r = Shot("--ball 36,-20 --goalie 52,-6.31");
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("verdict: the ideal goalie can stop it (shot-margin "), std::string::npos)
      << r.out;
}

TEST(ShotCliText, HasEverySection) {
  const Result r = Shot("--ball 36,12 --goalie 51,3 --unseen 3 --teammate 44,-9 --teammate 47,6");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* want : {"profile rcss19",
                           "rule closest",
                           "bound speed",
                           "goalie reach 1.30 m",
                           "2 kicks",
                           "unseen 3 cycles",
                           "goalie (best case)",
                           "path distance from goalie",
                           "blocking point",
                           "T ball-to-goalie-cycles",
                           "t goalie-to-ball-cycles",
                           "shot-margin T - t",
                           "<- this one",
                           "verdict: ",
                           "better-shot(1)",
                           "better-shot(2)",
                           "rule 1",
                           "rule 2",
                           "cycles-to-steal",
                           "steal point",
                           "holder in the way",
                           "can dribble",
                           "controlling teammate",
                           "opponents in cone",
                           "our-breakaway"}) {
    EXPECT_NE(r.out.find(want), std::string::npos) << "missing '" << want << "' in\n" << r.out;
  }
  // compact: no line wider than 100 columns
  std::size_t start = 0;
  while (start < r.out.size()) {
    const std::size_t end = r.out.find('\n', start);
    EXPECT_LE(end - start, 100u) << r.out.substr(start, end - start);
    start = end + 1;
  }
}

TEST(ShotCliPicture, WritesAnSvgWithALegend) {
  const fs::path svg = Scratch() / "shot.svg";
  const Result r =
      Shot("--ball 36,12 --goalie 51,3 --unseen 3 --teammate 44,-9 --picture " + svg.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string text = ReadFile(svg);
  ASSERT_FALSE(text.empty());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  for (const char* word : {"legend", "goalie reach", "goalie uncertainty", "blocking point",
                           "shot-target", "breakaway cone", "teammate", "shot-margin"}) {
    EXPECT_NE(text.find(word), std::string::npos) << "missing '" << word << "'";
  }
  EXPECT_FALSE(fs::exists(svg.string() + ".tmp"));
  EXPECT_NE(r.out.find("picture: " + svg.string()), std::string::npos);
  fs::remove(svg);
}

TEST(ShotCliPicture, WritesAPngWithMatplotlib) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "python3 with matplotlib is not available";
  const fs::path png = Scratch() / "shot.png";
  const Result r =
      Shot("--ball 40,0 --goalie 52,3 --teammate 45,8 --json --picture " + png.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["picture"], png.string());
  const std::string bytes = ReadFile(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_FALSE(fs::exists(png.string() + ".tmp"));
  fs::remove(png);
}

TEST(ShotCliPicture, APngWithoutPythonIsOneLineError) {
  const fs::path png = Scratch() / "nopython.png";
  const Result r = Shot("--ball 40,0 --goalie 52,3 --picture " + png.string(),
                        "IMBBOP_PYTHON=/nonexistent/python3");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("python3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(png.string() + ".tmp"));
}

TEST(ShotCliPicture, AnUnwritablePathIsNamed) {
  for (const char* ext : {".svg", ".png"}) {
    const std::string path = "/nonexistent-dir/shot" + std::string(ext);
    const Result r = Shot("--ball 40,0 --goalie 52,3 --picture " + path);
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(OneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  }
}

TEST(ShotCliBadInput, EachExitsTwoWithOneLineNamingTheOption) {
  struct Bad {
    std::string args;
    std::string names;  // what the message must mention
  };
  const std::string ok = " --goalie 52,0";
  const std::vector<Bad> cases = {
      {"--ball 1,x" + ok, "--ball"},
      {"--ball 1" + ok, "--ball"},
      {"--ball 1,2,3" + ok, "--ball"},
      {"--ball nan,0" + ok, "--ball"},
      {"--ball 0,inf" + ok, "--ball"},
      {"--ball 58,0" + ok, "--ball"},
      {"--ball 0,-39.5" + ok, "57.5"},
      {"--ball 40,0 --goalie 52,x", "--goalie"},
      {"--ball 40,0 --goalie 52,40", "--goalie"},
      {"--ball 40,0 --shooter 70,0" + ok, "--shooter"},
      {"--ball 40,0 --teammate 4" + ok, "--teammate"},
      {"--ball 40,0 --teammate 4,-45" + ok, "--teammate"},
      {"--ball 40,0 --profile rcss7" + ok, "--profile"},
      {"--ball 40,0 --rule nearest" + ok, "--rule"},
      {"--ball 40,0 --bound time" + ok, "--bound"},
      {"--ball 40,0 --attack up" + ok, "--attack"},
      {"--ball 40,0 --speed 0" + ok, "--speed"},
      {"--ball 40,0 --speed -2" + ok, "--speed"},
      {"--ball 40,0 --speed nan" + ok, "--speed"},
      {"--ball 40,0 --speed fast" + ok, "--speed"},
      {"--ball 40,0 --unseen -1" + ok, "--unseen"},
      {"--ball 40,0 --kicks 0" + ok, "--kicks"},
      {"--ball 40,0 --goalie-reach -1" + ok, "--goalie-reach"},
      {"--ball 40,0 --picture shot.jpg" + ok, "--picture"},
      {"--ball 40,0 --picture shot" + ok, "--picture"},
      {ok, "--ball"},
  };
  for (const Bad& b : cases) {
    const Result r = Shot(b.args);
    EXPECT_EQ(r.rc, 2) << b.args;
    EXPECT_EQ(r.out, "") << b.args;
    EXPECT_TRUE(OneLine(r.err)) << b.args << ": " << r.err;
    EXPECT_NE(r.err.find(b.names), std::string::npos) << b.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists("shot.jpg"));
}

TEST(ShotCliHelp, ExplainsTheModel) {
  const Result r = Shot("--help");
  EXPECT_EQ(r.rc, 0);
  for (const char* want : {"ball-to-goalie-cycles", "goalie-to-ball-cycles", "shot-margin = T - t",
                           "closest", "first", "< 0", "unstoppable", "better-shot", "--picture"}) {
    EXPECT_NE(r.out.find(want), std::string::npos) << "missing '" << want << "'";
  }
}

}  // namespace
}  // namespace imbbop
