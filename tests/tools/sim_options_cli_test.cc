// The parameter options every simulating subcommand shares (--profile, --conf, --set), through
// the command-line program: each subcommand takes them, --conf applies over --profile, bad
// values are one line and exit 2, the result files record what was applied, and a parameter the
// simulator does not simulate is a warning when given a value, never silently ignored.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../test_util.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/params.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using imbbop::test::Lines;
using imbbop::test::ReadFile;
using imbbop::test::Scratch;
using nlohmann::json;

using Result = test::CliResult;
using test::Fresh;

// runs `imbbop ARGS` and captures its output
Result Imbbop(const std::string& args) {
  return test::RunImbbop(args);
}

// a file in the scratch directory holding text
std::string WriteConf(const std::string& text) {
  const fs::path p = Fresh("conf");
  std::ofstream(p) << text;
  return p.string();
}

// each simulating subcommand, as a short run that takes the parameter options after it
const std::vector<std::string>& Subcommands() {
  static const std::vector<std::string> kRuns = {
      "demo --cycles 3",
      "breakaway --striker s1 --goalie g1 --cycles 200 --threads 1",
      "shot --ball 40,0 --goalie 50,0 --json",
      "params",
      "match cmu99 cmu98 --half-time 5 --set nr_extra_halfs=0",
      "games --games 1 --scale 1 --no-self-play --threads 1 --set half_time=5",
  };
  return kRuns;
}

TEST(SimOptionsCli, EverySimulatingSubcommandTakesProfileConfAndSet) {
  const std::string conf = WriteConf("server::ball_decay = 0.9\n");
  for (const std::string& run : Subcommands()) {
    const Result r = Imbbop(run + " --profile era1999 --conf " + conf +
                            " --set player_speed_max=0.9 "
                            "--set server::kick_rand=0");
    EXPECT_EQ(r.rc, 0) << run << ": " << r.err;
    EXPECT_EQ(r.err, "") << run;
  }
  // reproduce takes several profiles; --conf and --set apply over each, and the result files
  // record both in the command and in each study's profile
  const fs::path dir = Fresh("reproduce");
  const Result r = Imbbop("reproduce --out " + dir.string() +
                          " --cycles 200 --scale 1 --no-sweep --threads 2 --profile era1999 rcss19"
                          " --conf " +
                          conf + " --set player_speed_max=0.9");
  ASSERT_TRUE(r.rc == 0 || r.rc == 1) << r.err;  // 1: no matplotlib for the figure
  const json j = json::parse(ReadFile(dir / "reproduce.json"));
  const std::string command = j["command"].get<std::string>();
  EXPECT_NE(command.find("--profile era1999 rcss19 --conf " + conf + " --set player_speed_max=0.9"),
            std::string::npos)
      << command;
  ASSERT_EQ(j["studies"].size(), 2u);
  const char* bases[] = {"era1999", "rcss19"};
  for (int k = 0; k < 2; ++k) {
    const json& s = j["studies"][k];
    EXPECT_EQ(s["profile"],
              std::string(bases[k]) + " + conf " + conf + " + set player_speed_max=0.9");
    EXPECT_EQ(s["params"]["ball_decay"].get<double>(), 0.9);
    EXPECT_EQ(s["params"]["player_speed_max"].get<double>(), 0.9);
  }
  // the profiles' own values under the conf: era1999's and rcss19's
  EXPECT_EQ(j["studies"][0]["params"]["ball_speed_max"].get<double>(), 2.7);
  EXPECT_EQ(j["studies"][1]["params"]["ball_speed_max"].get<double>(), 3.0);
}

TEST(SimOptionsCli, ConfAppliesOverTheProfile) {
  // one changed value; every other is era1999's
  const std::string conf = WriteConf("server::ball_decay = 0.9\n");
  const Result r = Imbbop("params --profile era1999 --conf " + conf);
  ASSERT_EQ(r.rc, 0) << r.err;
  Params expected = Params::Era1999();
  expected.ball_decay = 0.9;
  EXPECT_EQ(r.out, io::FormatServerConf(expected));
  EXPECT_NE(r.out.find("\nserver::ball_speed_max = 2.7\n"), std::string::npos);  // era1999's
  // --set applies after --conf, with or without the server:: prefix
  const Result s = Imbbop("params --profile era1999 --conf " + conf +
                          " --set ball_decay=0.8 --set server::kick_rand=0.05");
  ASSERT_EQ(s.rc, 0) << s.err;
  expected.ball_decay = 0.8;
  expected.kick_rand = 0.05;
  EXPECT_EQ(s.out, io::FormatServerConf(expected));
}

TEST(SimOptionsCli, BreakawayRecordsWhatWasApplied) {
  const std::string conf = WriteConf("server::ball_decay = 0.9\n");
  const fs::path dir = Fresh("out");
  const Result r = Imbbop("breakaway --striker s1 --goalie g1 --cycles 300 --threads 1 --conf " +
                          conf + " --set kick_rand=0.05 --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(ReadFile(dir / "breakaway.json"));
  EXPECT_EQ(j["profile"], "era1999 + conf " + conf + " + set kick_rand=0.05");
  EXPECT_EQ(j["params"]["ball_decay"].get<double>(), 0.9);
  EXPECT_EQ(j["params"]["kick_rand"].get<double>(), 0.05);
  EXPECT_EQ(j["params"]["ball_speed_max"].get<double>(), 2.7);  // era1999's
  const std::string command = j["command"].get<std::string>();
  EXPECT_NE(command.find(" --profile era1999 --conf " + conf + " --set kick_rand=0.05 "),
            std::string::npos)
      << command;
  EXPECT_NE(r.out.find("profile era1999 + conf " + conf), std::string::npos) << r.out;

  // the recorded command runs the same study again: the same cells
  const fs::path dir2 = Fresh("out");
  std::string again = command.substr(std::string("imbbop ").size());
  again = again.substr(0, again.find(" --out ")) + " --out " + dir2.string();
  const Result r2 = Imbbop(again);
  ASSERT_EQ(r2.rc, 0) << again << ": " << r2.err;
  EXPECT_EQ(json::parse(ReadFile(dir2 / "breakaway.json"))["cells"], j["cells"]);
}

TEST(SimOptionsCli, BadParameterOptionsAreOneLineAndExitTwo) {
  const std::string bad = WriteConf("\nserver::ball_decay = 2\n");
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"--set no_such_key=1", "--set no_such_key=1: unknown key 'server::no_such_key'"},
      {"--set server::no_such_key=1", "unknown key 'server::no_such_key'"},
      {"--set ball_decay", "--set 'ball_decay': expected KEY=VALUE"},
      {"--set =3", "expected KEY=VALUE"},
      {"--set ball_decay=fast",
       "--set ball_decay=fast: server::ball_decay: 'fast' is not a number"},
      {"--set ball_decay=2", "server::ball_decay = 2: must be in [0, 1]"},
      {"--set 'bad key=1'", "not a key of the form server::NAME"},
      {"--set minpower=200", "--set: minpower = 200: must be <= maxpower = 100"},
      {"--conf " + bad, "--conf: " + bad + ":2: server::ball_decay = 2"},
      {"--conf /nonexistent", "--conf: cannot read /nonexistent"},
      {"--profile nosuch", "--profile: unknown profile 'nosuch'"},
  };
  std::vector<std::string> runs = Subcommands();
  runs.push_back("reproduce --cycles 100 --scale 1 --no-sweep --out " + Fresh("r").string());
  for (const std::string& run : runs) {
    for (const auto& c : cases) {
      const Result r = Imbbop(run + " " + c.args);
      EXPECT_EQ(r.rc, 2) << run << " " << c.args;
      EXPECT_EQ(r.out, "") << run << " " << c.args;
      EXPECT_EQ(Lines(r.err).size(), 1u) << run << " " << c.args << ": " << r.err;
      EXPECT_EQ(r.err.rfind("imbbop: error: ", 0), 0u) << run << " " << c.args << ": " << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << run << " " << c.args << ": " << r.err;
    }
  }
}

TEST(SimOptionsCli, AnUnsimulatedParameterIsAWarningAndASimulatedOneIsNot) {
  for (const std::string& run : Subcommands()) {
    // simulated: no warning
    const Result quiet = Imbbop(run + " --set ball_decay=0.9");
    EXPECT_EQ(quiet.rc, 0) << run << ": " << quiet.err;
    EXPECT_EQ(quiet.err, "") << run;
    // not simulated: one warning naming it, and the run goes on
    const Result r = Imbbop(run + " --set wind_force=50");
    EXPECT_EQ(r.rc, 0) << run << ": " << r.err;
    EXPECT_EQ(r.err,
              "imbbop: warning: server::wind_force = 50 is not simulated (wind is not "
              "simulated); it has no effect\n")
        << run;
  }
  // the same value as the profile's is no warning; a key kept in Params::other is compared
  // with rcssserver 19's default
  EXPECT_EQ(Imbbop("params --set half_time=300 --set text_logging=true").err, "");
  const std::string conf = WriteConf("server::wind_force = 2\nserver::text_logging = false\n");
  const Result r = Imbbop("breakaway --striker s1 --goalie g1 --cycles 100 --conf " + conf);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(Lines(r.err),
            (std::vector<std::string>{
                "imbbop: warning: server::wind_force = 2 is not simulated (wind is not "
                "simulated); it has no effect",
                "imbbop: warning: server::text_logging = false is not simulated (rcssserver 19's "
                "default is true); it has no effect"}));
}

TEST(SimOptionsCli, ManyUnsimulatedValuesAreSummarised) {
  std::string text;
  for (int k = 0; k < 25; ++k) text += "server::clang_win_size = 1\n";  // one key, kept once
  text +=
      "server::audio_cut_dist = 3\nserver::clang_mess_delay = 1\nserver::connect_wait = 2\n"
      "server::control_radius = 1\nserver::keepaway_start = 1\nserver::keepaway_length = 1\n"
      "server::keepaway_width = 1\nserver::hear_max = 2\nserver::hear_inc = 2\n"
      "server::hear_decay = 2\nserver::say_msg_size = 1\nserver::port = 7000\n";
  const Result r = Imbbop("params --conf " + WriteConf(text));
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::vector<std::string> lines = Lines(r.err);
  ASSERT_EQ(lines.size(), 11u) << r.err;
  EXPECT_NE(lines[0].find("server::clang_win_size = 1 is not simulated (rcssserver 19's default "
                          "is 300)"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[10].find("and 3 more parameters"), std::string::npos) << lines[10];
}

}  // namespace
}  // namespace imbbop
