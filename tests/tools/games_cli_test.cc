// imbbop games end to end on tiny games (short halves): the files it promises and bad input (one
// error line, exit 2); reproduce's Table 1. (That the thread count does not enter the results is
// tested on real games in tests/experiment/games_test.cc.)
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../test_util.h"

namespace {

namespace fs = std::filesystem;
using imbbop::test::Fresh;
using imbbop::test::Lines;
using imbbop::test::ReadFile;
using imbbop::test::RunImbbop;

// games of 2 x 10 s halves (200 cycles): a few hundredths of a second each
const std::string kTiny = " --set half_time=10 --games 2 --scale 2";

TEST(GamesCli, TinyRunWritesJsonCsvFigureAndReport) {
  const fs::path out = Fresh("games_out");
  const auto r =
      RunImbbop("games" + kTiny + " --threads 2 --seed 3 --out " + out.string() + " --report");
  // exit 1 only if the figure could not be drawn (no matplotlib); the rest must be there
  ASSERT_TRUE(r.rc == 0 || r.rc == 1) << r.err;
  EXPECT_NE(r.out.find("Table 1, 2 games per row (the paper's budget"), std::string::npos);
  EXPECT_NE(r.out.find("Table 1, 4 games per row (scale 2"), std::string::npos);
  EXPECT_NE(r.out.find("1-3 > 4-5: "), std::string::npos);
  const auto j = nlohmann::json::parse(ReadFile(out / "games.json"));
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["config"]["cycles_per_game"], 200);
  EXPECT_EQ(j["config"]["games_per_row"], 4);
  ASSERT_EQ(j["rows"].size(), 7u);  // 5 versions, 2 self-play rows
  ASSERT_EQ(j["games"].size(), 7u * 4u);
  ASSERT_EQ(j["tables"].size(), 2u);
  EXPECT_EQ(j["tables"][0]["rows"][1]["paper"]["mean"], 10.6);
  EXPECT_EQ(j["tables"][1]["claims"].size(), 4u);
  // games.csv: a header and one line per game, the scores as in the JSON
  const std::vector<std::string> csv = Lines(ReadFile(out / "games.csv"));
  ASSERT_EQ(csv.size(), 1u + 28u);
  EXPECT_EQ(csv[0].rfind("row,team,opponent,game,seed,team_side,goals_for,goals_against", 0), 0u);
  const std::string first = fmt::format(
      "cmu99(s1) vs cmu98,cmu99,cmu98,0,{},left,{},{},", j["games"][0]["seed"].get<std::uint64_t>(),
      j["games"][0]["score"][0].get<int>(), j["games"][0]["score"][1].get<int>());
  EXPECT_EQ(csv[1].rfind(first, 0), 0u) << csv[1] << "\n" << first;
  const std::string report = ReadFile(out / "report.md");
  EXPECT_NE(report.find("## Table 1: CMUnited-99's breakaway strategies against CMUnited-98"),
            std::string::npos);
  EXPECT_NE(report.find("cmu98 never scores"), std::string::npos);
  if (r.rc == 0) {
    EXPECT_GT(fs::file_size(out / "table1.png"), 10000u);
    EXPECT_NE(report.find("![Table 1](table1.png)"), std::string::npos);
  }
  EXPECT_TRUE(fs::exists(out / "MANIFEST.json"));
}

TEST(GamesCli, BadInputIsOneLineAndExitTwo) {
  for (const std::string& args :
       {std::string("games --games 0"), std::string("games --games abc"),
        std::string("games --scale 0"), std::string("games --threads 0"),
        std::string("games --versions nosuch"),
        std::string("games --versions 'cmu99(breakaway=s9)'"),
        std::string("games --opponent 'cmu98(x=1)'"), std::string("games --report"),
        std::string("games --profile nosuch"), std::string("games --games 100000 --scale 100000"),
        std::string("games --out ''"), std::string("reproduce --games-scale 0"),
        std::string("reproduce --games 0")}) {
    const auto r = RunImbbop(args);
    EXPECT_EQ(r.rc, 2) << args;
    const std::vector<std::string> lines = Lines(r.err);
    ASSERT_EQ(lines.size(), 1u) << args << ": " << r.err;
    EXPECT_EQ(lines[0].rfind("imbbop: error: ", 0), 0u) << lines[0];
  }
}

TEST(GamesCli, ReproduceWritesTableOne) {
  const fs::path out = Fresh("reproduce_games");
  const auto r = RunImbbop("reproduce --out " + out.string() +
                           " --cycles 500 --scale 1 --no-sweep --profile era1999 --threads 2"
                           " --set half_time=5 --table1 --games 2 --games-scale 2");
  ASSERT_TRUE(r.rc == 0 || r.rc == 1) << r.err;
  const auto j = nlohmann::json::parse(ReadFile(out / "games.json"));
  EXPECT_EQ(j["config"]["games"], 2);
  EXPECT_EQ(j["config"]["scale"], 2);
  EXPECT_EQ(j["games"].size(), 28u);
  EXPECT_TRUE(fs::exists(out / "reproduce.json"));
  const std::string report = ReadFile(out / "report.md");
  const std::size_t table1 = report.find("## Table 1");
  ASSERT_NE(table1, std::string::npos);
  EXPECT_LT(report.find("## The paper's findings, tested"), table1);
  EXPECT_LT(table1, report.find("## What differs from the paper"));
  EXPECT_NE(r.out.find("Table 1 claims (4 games per row):"), std::string::npos);
  EXPECT_NE(j["command"].get<std::string>().find(" --table1 --games 2 --games-scale 2"),
            std::string::npos);
  if (r.rc == 0) {
    EXPECT_GT(fs::file_size(out / "table1.png"), 10000u);
  }
}

}  // namespace
