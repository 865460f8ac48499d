// imbbop match from the command line: a short match prints its parameters, the score line and
// the summary; --json holds the whole result; --rcg writes a log imbbop view opens, with the
// players' decisions beside it under --annotate; bad input is one line and exit 2, nothing
// written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "../test_util.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::Fresh;
using test::ReadFile;
using test::RunImbbop;

// a short match: 30 s halves (300 cycles each), no extra halves
const std::string kShort = "match cmu99 cmu98 --half-time 30 --set nr_extra_halfs=0";

TEST(MatchCli, PrintsTheParametersScoreAndSummary) {
  const test::CliResult r = RunImbbop(kShort + " --seed 4 --shots");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("match: cmu99 (left) vs cmu98 (right), seed 4, parameters era1999"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("half_time 30 s (300 cycles a half)"), std::string::npos) << r.out;
  // the score line: "cmu99 N - M cmu98"
  // (no std::regex: GCC 12 warns inside libstdc++'s regex under the sanitizers)
  const std::size_t at = r.out.find("\ncmu99 ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
  int left = -1, right = -1;
  char tail[8] = {};
  EXPECT_EQ(std::sscanf(line.c_str(), "cmu99 %d - %d %7s", &left, &right, tail), 3) << line;
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EXPECT_STREQ(tail, "cmu98") << line;
  for (const char* row :
       {"shots (on target)", "passes (completed)", "breakaways", "possession (of play_on cycles)",
        "players who touched the ball", "set plays (dropped)", "own goals", "ball in play",
        "shots (", "passes (", "time over"}) {
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
  }
  // the clock ran 600 cycles: 2 x 300
  EXPECT_NE(r.out.find("of 600 clock cycles in play_on"), std::string::npos) << r.out;
}

TEST(MatchCli, JsonHoldsTheWholeResultAndRepeatsWithTheSeed) {
  const fs::path dir = Fresh("match-json");
  fs::create_directories(dir);
  const fs::path a = dir / "a.json", b = dir / "b.json";
  const test::CliResult ra = RunImbbop(kShort + " --seed 7 --json " + a.string());
  ASSERT_EQ(ra.rc, 0) << ra.err;
  const test::CliResult rb = RunImbbop(kShort + " --seed 7 --json " + b.string());
  ASSERT_EQ(rb.rc, 0) << rb.err;
  const json j = json::parse(ReadFile(a));
  EXPECT_EQ(j["format"], "imbbop-match");
  EXPECT_EQ(j["left"], "cmu99");
  EXPECT_EQ(j["right"], "cmu98");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["half_time"], 30);
  EXPECT_EQ(j["play_cycles"], 600);
  EXPECT_TRUE(j["time_over"].get<bool>());
  ASSERT_EQ(j["teams"].size(), 2u);
  for (const char* key : {"goals", "own_goals", "shots", "shots_on_target", "passes",
                          "passes_completed", "breakaways", "breakaway_ends", "possession_cycles",
                          "touches", "players_touched", "set_plays", "set_plays_dropped"}) {
    EXPECT_TRUE(j["teams"][0].contains(key)) << key;
  }
  EXPECT_EQ(j["teams"][0]["touches"].size(), 11u);
  EXPECT_EQ(j["score"][0], j["teams"][0]["goals"]);
  EXPECT_EQ(j["goals"].size(), j["score"][0].get<std::size_t>() + j["score"][1].get<std::size_t>());
  EXPECT_EQ(j["shots"].size(),
            j["teams"][0]["shots"].get<std::size_t>() + j["teams"][1]["shots"].get<std::size_t>());
  EXPECT_EQ(j["passes"].size(), j["teams"][0]["passes"].get<std::size_t>() +
                                    j["teams"][1]["passes"].get<std::size_t>());
  EXPECT_GE(j["ball_in_play"].get<double>(), 0.0);
  EXPECT_LE(j["ball_in_play"].get<double>(), 1.0);
  // the same seed: the same result
  EXPECT_EQ(ReadFile(a), ReadFile(b));
}

TEST(MatchCli, RcgWithAnnotationsOpensInView) {
  const fs::path dir = Fresh("match-rcg");
  fs::create_directories(dir);
  const fs::path log = dir / "m.rcg";
  const test::CliResult r = RunImbbop(kShort + " --rcg " + log.string() + " --annotate");
  ASSERT_EQ(r.rc, 0) << r.err;
  ASSERT_TRUE(fs::exists(log));
  const fs::path ann = dir / "m.annotations.json";
  ASSERT_TRUE(fs::exists(ann));
  const json a = json::parse(ReadFile(ann));
  EXPECT_EQ(a["format"], "imbbop-annotations");
  EXPECT_EQ(a["version"], 1);
  ASSERT_FALSE(a["cycles"].empty());
  const json& c = a["cycles"][0];
  for (const char* key : {"time", "decided_on", "holder", "decision", "breakaway"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  // no temporary file left
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 2);
  const fs::path page = dir / "m.html";
  const test::CliResult v = RunImbbop("view " + log.string() + " --out " + page.string());
  ASSERT_EQ(v.rc, 0) << v.err;
  const std::string text = ReadFile(page);
  const std::string open = R"(<script type="application/json" id="imbbop-data">)";
  const std::size_t b = text.find(open);
  ASSERT_NE(b, std::string::npos);
  const std::size_t e = text.find("</script>", b);
  const json d = json::parse(text.substr(b + open.size(), e - b - open.size()));
  ASSERT_EQ(d["replays"].size(), 1u);
  EXPECT_TRUE(d["errors"].empty());
  EXPECT_EQ(d["replays"][0]["teams"], (json{"cmu99", "cmu98"}));
  // the log runs to time over at 2 x 300 cycles
  ASSERT_FALSE(d["replays"][0]["time"].empty());
  EXPECT_EQ(d["replays"][0]["time"].back(), 600);
  EXPECT_FALSE(d["replays"][0]["annotations"].is_null());
}

TEST(MatchCli, BadInputIsOneLineAndExit2) {
  const fs::path dir = Fresh("match-bad");
  fs::create_directories(dir);
  const std::string json_out = (dir / "r.json").string();
  const struct {
    std::string args, says;
  } cases[] = {
      {"match cmu97 cmu98", "LEFT: team 'cmu97'"},
      {"match cmu99 'cmu98(nope=1)'", "RIGHT: team"},
      {"match cmu99 cmu98 --seed -1", "--seed"},
      {"match cmu99 cmu98 --half-time 0", "--half-time"},
      {"match cmu99 cmu98 --profile era2000", "--profile"},
      {"match cmu99 cmu98 --annotate", "--annotate"},
      {"match cmu99 cmu98 --rcg " + (dir / "no" / "m.rcg").string(), "--rcg"},
      {"match cmu99 cmu98 --json " + (dir / "no" / "r.json").string(), "--json"},
      {"match cmu99", "RIGHT"},
      {"match cmu99 cmu98 --rcg " + json_out, "--json"},
  };
  for (const auto& c : cases) {
    const test::CliResult r = RunImbbop(c.args + " --json " + json_out);
    EXPECT_EQ(r.rc, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_EQ(test::Lines(r.err).size(), 1u) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("imbbop: error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(json_out)) << c.args;
  }
  EXPECT_FALSE(fs::exists(dir / "no"));
}

TEST(MatchCli, HelpNamesTheOptions) {
  const test::CliResult r = RunImbbop("match --help");
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* opt : {"LEFT", "RIGHT", "--seed", "--profile", "--conf", "--set", "--rcg",
                          "--annotate", "--half-time", "--json", "--shots"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace
}  // namespace imbbop
