// Result sets through the command-line program: breakaway --out/--trials/--rcg and reproduce
// --out publish a run's files together with DIR/MANIFEST.json written last; two runs into one
// directory end with one consistent set; a failed run leaves the previous set intact and no
// temporaries.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../test_util.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::Fresh;
using test::ReadFile;
using test::RunImbbop;

std::string Fnv(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

// the temporaries in dir: staging directories and .tmp files
std::vector<std::string> Leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".imbbop-", 0) == 0 || n.find(".tmp") != std::string::npos) out.push_back(n);
  }
  return out;
}

// dir's manifest, with every listed file checked against its size and hash
json Manifest(const fs::path& dir) {
  const std::string text = ReadFile(dir / "MANIFEST.json");
  if (text.empty()) {
    ADD_FAILURE() << "no " << (dir / "MANIFEST.json");
    return json::object();
  }
  const json m = json::parse(text);
  for (const auto& f : m["files"]) {
    const std::string bytes = ReadFile(dir / f["name"].get<std::string>());
    EXPECT_EQ(f["bytes"].get<std::size_t>(), bytes.size()) << f;
    EXPECT_EQ(f["fnv1a64"].get<std::string>(), Fnv(bytes)) << f;
  }
  return m;
}

std::vector<std::string> Names(const json& m) {
  std::vector<std::string> out;
  if (m.contains("files")) {
    for (const auto& f : m["files"]) out.push_back(f["name"]);
  }
  return out;
}

std::string Breakaway(const fs::path& dir, int seed, const std::string& extra = "") {
  return fmt::format(
      "breakaway --striker s1 s2 --goalie g1 --cycles 3000 --threads 1 --seed {} --out {} "
      "--rcg {} --rcg-cycles 200 --trials {}{}",
      seed, dir.string(), dir.string(), (dir / "trials.csv").string(), extra);
}

TEST(ResultSetCli, BreakawayPublishesItsFilesWithAManifest) {
  const fs::path dir = Fresh("rscli");
  const test::CliResult r = RunImbbop(Breakaway(dir, 3));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json m = Manifest(dir);
  EXPECT_EQ(Names(m), (std::vector<std::string>{"breakaway.json", "breakaway.csv", "trials.csv",
                                                "s1-vs-g1.rcg", "s2-vs-g1.rcg"}));
  EXPECT_NE(m.value("command", std::string()).find("--seed 3"), std::string::npos);
  EXPECT_TRUE(Leftovers(dir).empty());
}

TEST(ResultSetCli, TwoConcurrentBreakawaysIntoOneDirectoryEndWithOneConsistentSet) {
  const fs::path dir = Fresh("rscli");
  fs::create_directories(dir);
  for (int round = 0; round < 3; ++round) {
    std::vector<std::thread> runs;
    std::vector<int> rcs(2, -1);
    for (int k = 0; k < 2; ++k) {
      runs.emplace_back([&, k] { rcs[k] = RunImbbop(Breakaway(dir, 10 + k)).rc; });
    }
    for (std::thread& t : runs) t.join();
    EXPECT_EQ(rcs[0], 0);
    EXPECT_EQ(rcs[1], 0);
    const json m = Manifest(dir);
    ASSERT_EQ(Names(m).size(), 5u);
    // the manifest's run is the one whose seed breakaway.json records
    const json study = json::parse(ReadFile(dir / "breakaway.json"));
    EXPECT_NE(m["command"].get<std::string>().find(fmt::format("--seed {}", study["seed"].get<int>())),
              std::string::npos);
    EXPECT_TRUE(Leftovers(dir).empty());
  }
}

TEST(ResultSetCli, AFailedPublishLeavesThePreviousSetIntactAndNoTemporaries) {
  const fs::path dir = Fresh("rscli");
  ASSERT_EQ(RunImbbop(Breakaway(dir, 4)).rc, 0);
  const std::string json_before = ReadFile(dir / "breakaway.json");
  const std::string csv_before = ReadFile(dir / "breakaway.csv");
  const std::string manifest_before = ReadFile(dir / "MANIFEST.json");
  // a second run, whose last file cannot be published: a directory is in its way
  fs::create_directories(dir / "late.csv" / "in-the-way");
  const test::CliResult r = RunImbbop(fmt::format(
      "breakaway --striker s1 s2 --goalie g1 --cycles 3000 --threads 1 --seed 5 --out {} "
      "--trials {}",
      dir.string(), (dir / "late.csv").string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(test::Lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(ReadFile(dir / "breakaway.json"), json_before);
  EXPECT_EQ(ReadFile(dir / "breakaway.csv"), csv_before);
  EXPECT_EQ(ReadFile(dir / "MANIFEST.json"), manifest_before);
  Manifest(dir);
  EXPECT_TRUE(Leftovers(dir).empty());
}

TEST(ResultSetCli, AStaleTmpOfAKilledOlderRunIsRemoved) {
  const fs::path dir = Fresh("rscli");
  fs::create_directories(dir);
  std::ofstream(dir / "breakaway.json.tmp") << "{\"half\":";
  ASSERT_EQ(RunImbbop(Breakaway(dir, 6)).rc, 0);
  EXPECT_TRUE(Leftovers(dir).empty());
}

TEST(ResultSetCli, ReproducePublishesItsFilesTogether) {
  const fs::path root = Fresh("rsrepro");
  const fs::path dir = root / "out";
  fs::create_directories(dir);
  // a previous run's figure: the new run draws none (no python), so it must not stay beside
  // the new report
  std::ofstream(dir / "figure2.png") << "an old figure";
  const std::string args = "reproduce --cycles 1000 --scale 1 --no-sweep --profile rcss19 "
                           "--threads 2 --out " + dir.string();
  const std::string cmd = "IMBBOP_PYTHON=/nonexistent/python3 " + std::string(IMBBOP_BINARY) +
                          " " + args + " >/dev/null 2>" + (root / "err").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << ReadFile(root / "err");
  const json m = Manifest(dir);
  EXPECT_EQ(Names(m), (std::vector<std::string>{"reproduce.json", "rcss19_1000.csv", "report.md"}));
  EXPECT_FALSE(fs::exists(dir / "figure2.png"));
  EXPECT_NE(ReadFile(dir / "report.md").find("python"), std::string::npos);
  EXPECT_TRUE(Leftovers(dir).empty());
  // with a figure drawn (a stand-in python writing its second argument), it is in the set
  const fs::path py = root / "fake-python3";
  std::ofstream(py) << "#!/bin/sh\nprintf 'PNG of %s' \"$2\" > \"$3\"\n";
  fs::permissions(py, fs::perms::owner_all);
  const std::string cmd2 = "IMBBOP_PYTHON=" + py.string() + " " + std::string(IMBBOP_BINARY) +
                           " " + args + " >/dev/null 2>" + (root / "err").string();
  const int status2 = std::system(cmd2.c_str());
  ASSERT_TRUE(WIFEXITED(status2) && WEXITSTATUS(status2) == 0) << ReadFile(root / "err");
  EXPECT_EQ(Names(Manifest(dir)), (std::vector<std::string>{"reproduce.json", "rcss19_1000.csv",
                                                           "figure2.png", "report.md"}));
  EXPECT_TRUE(Leftovers(dir).empty());
}

}  // namespace
}  // namespace imbbop
