// imbbop breakaway, through the command-line program: --list, the table, the result files (the
// same for any thread count), parameter strings with commas, the game logs (which replay the
// study), and one-line errors that leave nothing written for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "../test_util.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "imbbop/agent/strategy.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using imbbop::test::Lines;
using imbbop::test::ReadFile;
using imbbop::test::Scratch;
using nlohmann::json;

using Result = test::CliResult;
using test::Fresh;

// runs `imbbop breakaway ARGS` (ARGS as a shell reads them) and captures its output
Result Breakaway(const std::string& args) {
  return test::RunImbbop("breakaway " + args);
}

// the file names in dir
std::vector<std::string> Files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(BreakawayCli, ListNamesEveryStrategyAndAlias) {
  const Result r = Breakaway("--list");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const agent::StrategyInfo& s : agent::Strategies()) {
    EXPECT_NE(r.out.find("  " + s.name + " "), std::string::npos) << s.name;
    EXPECT_NE(r.out.find(s.doc), std::string::npos) << s.name;
    for (const agent::ParamSpec& p : s.params) {
      EXPECT_NE(r.out.find(p.doc), std::string::npos) << s.name << " " << p.name;
    }
  }
  for (const auto& [alias, spec] : agent::Aliases()) {
    EXPECT_NE(r.out.find("  " + alias + " "), std::string::npos) << alias;
    EXPECT_NE(r.out.find(spec), std::string::npos) << alias;
  }
}

TEST(BreakawayCli, SmallRunPrintsTheTableAndWritesTheFiles) {
  const fs::path dir = Fresh("small");
  const Result r =
      Breakaway("--striker s1 s4 --goalie g1 --cycles 3000 --threads 1 --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");  // stderr is not a terminal: no progress
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_GE(lines.size(), 4u) << r.out;
  // the settings first
  EXPECT_NE(lines[0].find("seed 1"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("era1999"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("3000 cycles per pairing"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("1 thread"), std::string::npos) << lines[0];
  // then the table: a header with the goalie, a row per striker
  EXPECT_NE(lines[1].find("g1"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("s1 ", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("s4 ", 0), 0u) << lines[3];
  EXPECT_NE(lines[2].find("% ["), std::string::npos) << lines[2];
  EXPECT_NE(r.out.find("cycles/s"), std::string::npos) << r.out;

  EXPECT_EQ(Files(dir),
            (std::vector<std::string>{"MANIFEST.json", "breakaway.csv", "breakaway.json"}));
  const json j = json::parse(ReadFile(dir / "breakaway.json"));
  ASSERT_EQ(j["cells"].size(), 2u);
  EXPECT_EQ(j["cells"][0]["striker"], "s1");
  EXPECT_EQ(j["cells"][1]["striker"], "s4");
  EXPECT_EQ(j["cells"][0]["goalie"], "g1");
  EXPECT_EQ(j["cells"][0]["cycles"].get<int>(), 3000);
  EXPECT_EQ(j["profile"], "era1999");
  EXPECT_EQ(j["threads"].get<int>(), 1);
  // the table shows the file's numbers
  const int goals = j["cells"][0]["goals"].get<int>();
  const int attempts = j["cells"][0]["attempts"].get<int>();
  EXPECT_GT(attempts, 0);
  EXPECT_NE(lines[2].find(std::to_string(goals) + "/" + std::to_string(attempts)),
            std::string::npos)
      << lines[2];
  const std::vector<std::string> csv = Lines(ReadFile(dir / "breakaway.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("striker,goalie,cycles,attempts,goals,", 0), 0u);
  EXPECT_EQ(csv[1].rfind("s1,g1,3000,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("s4,g1,3000,", 0), 0u) << csv[2];
}

TEST(BreakawayCli, ThreadsDoNotChangeTheResults) {
  const fs::path one = Fresh("threads1");
  const fs::path four = Fresh("threads4");
  const std::string args = "--striker s1 s4 --goalie g1 g3 --cycles 3000 ";
  const Result a = Breakaway(args + "--threads 1 --out " + one.string());
  const Result b = Breakaway(args + "--threads 4 --out " + four.string());
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  json ja = json::parse(ReadFile(one / "breakaway.json"));
  json jb = json::parse(ReadFile(four / "breakaway.json"));
  EXPECT_EQ(ja["threads"].get<int>(), 1);
  EXPECT_EQ(jb["threads"].get<int>(), 4);
  EXPECT_EQ(ja["cells"], jb["cells"]);
  EXPECT_EQ(ja["comparisons"], jb["comparisons"]);
  for (json* j : {&ja, &jb}) {
    j->erase("threads");
    j->erase("command");
  }
  EXPECT_EQ(ja, jb);
  EXPECT_EQ(ReadFile(one / "breakaway.csv"), ReadFile(four / "breakaway.csv"));
}

TEST(BreakawayCli, SameCommandSameBytes) {
  const fs::path a = Fresh("same");
  const std::string args = "--striker s2 --goalie g2 --cycles 2000 --threads 2 --out " + a.string();
  ASSERT_EQ(Breakaway(args).rc, 0);
  const std::string first = ReadFile(a / "breakaway.json");
  ASSERT_EQ(Breakaway(args).rc, 0);
  EXPECT_EQ(ReadFile(a / "breakaway.json"), first);
}

TEST(BreakawayCli, ParameterStringWithCommasArrivesWhole) {
  const fs::path dir = Fresh("param");
  const Result r = Breakaway(
      "--striker 'imbbop(margin=0.5,steal=4)' s1 --goalie g1 'runout(at=30)' --cycles 1000 "
      "--threads 2 --out " +
      dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(ReadFile(dir / "breakaway.json"));
  ASSERT_EQ(j["strikers"].size(), 2u);
  EXPECT_EQ(j["strikers"][0]["spec"], "imbbop(margin=0.5,steal=4)");
  EXPECT_EQ(j["strikers"][1]["spec"], "imbbop(margin=1,steal=6)");
  ASSERT_EQ(j["goalies"].size(), 2u);
  EXPECT_EQ(j["goalies"][1]["spec"], "runout(at=30)");
  EXPECT_EQ(j["cells"].size(), 4u);
  EXPECT_NE(r.out.find("imbbop(margin=0.5,steal=4)"), std::string::npos) << r.out;
  // the command that reproduces it quotes the parentheses for the shell
  EXPECT_NE(j["command"].get<std::string>().find("'imbbop(margin=0.5,steal=4)'"), std::string::npos)
      << j["command"];
}

TEST(BreakawayCli, ConfFileOverTheProfile) {
  const fs::path dir = Fresh("conf");
  const std::string conf = std::string(IMBBOP_TEST_DATA) + "/conf/server.conf";
  const Result r = Breakaway("--striker s1 --goalie g1 --cycles 1000 --profile rcss19 --conf " +
                             conf + " --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(ReadFile(dir / "breakaway.json"));
  EXPECT_EQ(j["profile"], "rcss19 + conf " + conf);
  EXPECT_EQ(j["params"]["noise_model"], "polar");  // rcss19's
  EXPECT_NE(r.out.find(conf), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
  // over the default profile (era1999): the conf's values, era1999's noise model
  const fs::path dir1 = Fresh("conf");
  const Result e =
      Breakaway("--striker s1 --goalie g1 --cycles 500 --conf " + conf + " --out " + dir1.string());
  ASSERT_EQ(e.rc, 0) << e.err;
  const json je = json::parse(ReadFile(dir1 / "breakaway.json"));
  EXPECT_EQ(je["profile"], "era1999 + conf " + conf);
  EXPECT_EQ(je["params"]["noise_model"], "per_component");       // era1999's
  EXPECT_EQ(je["params"]["ball_speed_max"].get<double>(), 3.0);  // the conf's

  // a key rcssserver does not know: a warning on stderr, and the run goes on
  const fs::path odd = Fresh("odd.conf");
  std::ofstream(odd) << "server::ball_decay = 0.9\nserver::no_such_key = 3\n";
  const fs::path dir2 = Fresh("conf");
  const Result w = Breakaway("--striker s1 --goalie g1 --cycles 500 --conf " + odd.string() +
                             " --out " + dir2.string());
  ASSERT_EQ(w.rc, 0) << w.err;
  EXPECT_EQ(Lines(w.err).size(), 1u) << w.err;
  EXPECT_NE(w.err.find("warning"), std::string::npos) << w.err;
  EXPECT_NE(w.err.find("no_such_key"), std::string::npos) << w.err;
  EXPECT_EQ(json::parse(ReadFile(dir2 / "breakaway.json"))["params"]["ball_decay"].get<double>(),
            0.9);
}

TEST(BreakawayCli, SweepRunsEveryStrikerOfTheRange) {
  const fs::path dir = Fresh("sweep");
  const Result r = Breakaway(
      "--striker 'imbbop(margin=0:1:1,steal=6)' --goalie g1 --cycles 2000 --threads 2 --out " +
      dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("2 strikers x 1 goalie"), std::string::npos) << r.out;
  const json j = json::parse(ReadFile(dir / "breakaway.json"));
  ASSERT_EQ(j["strikers"].size(), 2u);
  EXPECT_EQ(j["strikers"][0]["spec"], "imbbop(margin=0,steal=6)");
  EXPECT_EQ(j["strikers"][1]["spec"], "imbbop(margin=1,steal=6)");
  EXPECT_EQ(j["cells"].size(), 2u);
  EXPECT_NE(r.out.find("imbbop(margin=0,steal=6)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("imbbop(margin=1,steal=6)"), std::string::npos) << r.out;
  // the recorded command names the expanded strikers
  EXPECT_NE(j["command"].get<std::string>().find(
                "--striker 'imbbop(margin=0,steal=6)' 'imbbop(margin=1,steal=6)'"),
            std::string::npos)
      << j["command"];
}

// the lines of a game log that start with prefix
int CountPrefix(const std::string& text, const std::string& prefix) {
  int n = 0;
  for (const std::string& line : Lines(text)) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

TEST(BreakawayCli, GameLogsPerPairing) {
  const fs::path dir = Fresh("rcg");
  const Result r = Breakaway(
      "--striker s1 'imbbop(margin=0.5,steal=4)' --goalie g1 --cycles 3000 --threads 2 --rcg " +
      dir.string() + " --rcg-cycles 500");
  ASSERT_EQ(r.rc, 0) << r.err;
  std::vector<std::string> names = Files(dir);
  EXPECT_EQ(names, (std::vector<std::string>{"MANIFEST.json",
                                             "imbbop_margin=0.5_steal=4_-vs-g1.rcg",
                                             "s1-vs-g1.rcg"}));
  names.erase(std::remove(names.begin(), names.end(), "MANIFEST.json"), names.end());
  for (const std::string& name : names) {
    const std::string log = ReadFile(dir / name);
    EXPECT_EQ(log.rfind("ULG6\n", 0), 0u) << name;
    EXPECT_EQ(CountPrefix(log, "(show "), 500) << name;
    EXPECT_NE(log.find("(team 1 Striker Goalie 0 0)"), std::string::npos) << name;
  }
}

TEST(BreakawayCli, GameLogsReplayTheStudy) {
  // with the whole budget logged, the log's final score is the cell's goals
  const fs::path dir = Fresh("replay");
  const Result r = Breakaway("--striker s1 s2 --goalie g1 g2 --cycles 1500 --threads 3 --out " +
                             dir.string() + " --rcg " + dir.string() + " --rcg-cycles 5000");
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(ReadFile(dir / "breakaway.json"));
  ASSERT_EQ(j["cells"].size(), 4u);
  for (const json& cell : j["cells"]) {
    const std::string name =
        cell["striker"].get<std::string>() + "-vs-" + cell["goalie"].get<std::string>() + ".rcg";
    const std::string log = ReadFile(dir / name);
    ASSERT_FALSE(log.empty()) << name;
    EXPECT_EQ(CountPrefix(log, "(show "), 1500) << name;
    std::string last_team;
    for (const std::string& line : Lines(log)) {
      if (line.rfind("(team ", 0) == 0) last_team = line;
    }
    // "(team T Striker Goalie L R)"
    std::istringstream in(last_team.substr(1, last_team.size() - 2));
    std::string word, left, right;
    int time = 0, score_l = -1, score_r = -1;
    in >> word >> time >> left >> right >> score_l >> score_r;
    EXPECT_EQ(score_l, cell["goals"].get<int>()) << name << ": " << last_team;
    EXPECT_EQ(score_r, 0) << name;
  }
}

// bad input: exit 2, one line on stderr, nothing on stdout, no output written
void ExpectBadInput(const std::string& args, const std::string& expect_in_message = "") {
  const fs::path out = Fresh("bad-out");
  const fs::path rcg = Fresh("bad-rcg");
  const Result r = Breakaway(args + " --out " + out.string() + " --rcg " + rcg.string());
  EXPECT_EQ(r.rc, 2) << args;
  EXPECT_EQ(r.out, "") << args;
  EXPECT_EQ(Lines(r.err).size(), 1u) << args << ": " << r.err;
  EXPECT_EQ(r.err.rfind("imbbop: error: ", 0), 0u) << args << ": " << r.err;
  EXPECT_EQ(r.err.back(), '\n') << args;
  EXPECT_NE(r.err.find(expect_in_message), std::string::npos) << args << ": " << r.err;
  EXPECT_FALSE(fs::exists(out)) << args;
  EXPECT_FALSE(fs::exists(rcg)) << args;
}

TEST(BreakawayCli, BadInputExitsTwoWithOneLine) {
  ExpectBadInput("--striker nope --cycles 1000", "nope");
  ExpectBadInput("--striker 'imbbop(foo=1)' --cycles 1000", "foo");
  ExpectBadInput("--striker 'distance(d=-1)' --cycles 1000", "out of range");
  ExpectBadInput("--striker 'imbbop(margin=1' --cycles 1000");
  ExpectBadInput("--goalie s1 --cycles 1000", "striker strategy");
  ExpectBadInput("--striker s1 s1 --cycles 1000", "twice");
  ExpectBadInput("--cycles 0", "--cycles must be > 0");
  ExpectBadInput("--cycles -5", "--cycles must be > 0");
  ExpectBadInput("--cycles lots");
  ExpectBadInput("--profile nope --cycles 1000", "nope");
  ExpectBadInput("--conf /nonexistent --cycles 1000", "/nonexistent");
  ExpectBadInput("--set no_such_key=1 --cycles 1000", "--set no_such_key=1: unknown key");
  ExpectBadInput("--striker 'imbbop(margin=0:3:0)' --cycles 1000", "STEP must be > 0");
  ExpectBadInput("--striker 'imbbop(margin=0:1:1)' s1 --cycles 1000", "given twice");
  ExpectBadInput("--striker s1 'imbbop(margin=1,steal=6)' --cycles 1000", "given twice");
  ExpectBadInput("--seed -1 --cycles 1000", "--seed");
  ExpectBadInput("--threads 0 --cycles 1000", "--threads");
  ExpectBadInput("--start-distance 5 --cycles 1000", "--start-distance");
  ExpectBadInput("--start-distance 50.5 --cycles 1000", "--start-distance");
  ExpectBadInput("--trial-limit 0 --cycles 1000", "--trial-limit");
  ExpectBadInput("--rcg-cycles 0 --cycles 1000", "--rcg-cycles");
}

TEST(BreakawayCli, UnwritableDirectoryExitsTwoBeforeRunning) {
  for (const char* opt : {"--out", "--rcg"}) {
    const Result r = Breakaway(std::string("--striker s1 --goalie g1 --cycles 1000 ") + opt +
                               " /proc/forbidden");
    EXPECT_EQ(r.rc, 2) << opt;
    EXPECT_EQ(r.out, "") << opt;
    EXPECT_EQ(Lines(r.err).size(), 1u) << opt << ": " << r.err;
    EXPECT_NE(r.err.find("/proc/forbidden"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists("/proc/forbidden"));
  }
  // a writable --out is not left behind (not even created) when --rcg cannot be written
  const fs::path out = Fresh("out-then-bad-rcg");
  const Result r = Breakaway("--striker s1 --goalie g1 --cycles 1000 --out " +
                             (out / "deeper").string() + " --rcg /proc/forbidden");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(Lines(r.err).size(), 1u) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // --out naming a file
  const fs::path file = Fresh("a-file");
  std::ofstream(file) << "x";
  const Result f = Breakaway("--striker s1 --goalie g1 --cycles 1000 --out " + file.string());
  EXPECT_EQ(f.rc, 2);
  EXPECT_EQ(Lines(f.err).size(), 1u) << f.err;
  EXPECT_EQ(ReadFile(file), "x");
}

}  // namespace
}  // namespace imbbop
