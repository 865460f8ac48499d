// ResultSet: a run's files published together with a manifest written last, the previous set
// kept on a failure, no temporaries left; PrivateTempDir, WriteNewFile and WriteFileAtomic
// never following links or sharing a temporary name.
#include "imbbop/experiment/result_set.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../test_util.h"
#include "imbbop/experiment/results.h"

namespace imbbop::experiment {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;
using test::Fresh;

// the names in dir that are temporaries (staging directories or .tmp files)
std::vector<std::string> Leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(kStagePrefix, 0) == 0 || n.find(".tmp") != std::string::npos) out.push_back(n);
  }
  return out;
}

// checks dir's manifest against the files: every listed file has its size and hash; the run id
nlohmann::json CheckManifest(const fs::path& dir) {
  const nlohmann::json m = nlohmann::json::parse(ReadFile(dir / std::string(kManifestName)));
  for (const auto& f : m["files"]) {
    const std::string bytes = ReadFile(dir / f["name"].get<std::string>());
    EXPECT_EQ(f["bytes"].get<std::uint64_t>(), bytes.size()) << f;
    EXPECT_EQ(f["fnv1a64"].get<std::string>(), fmt::format("{:016x}", Fnv1a64(bytes))) << f;
  }
  return m;
}

TEST(ResultSet, PublishesEveryFileThenTheManifest) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir);
  ResultSet set("imbbop test");
  const std::string staged = set.Write(dir.string(), "a.json", "{}\n");
  set.Write(dir.string(), "b.csv", "x,y\n");
  EXPECT_EQ(fs::path(staged).parent_path().filename().string().rfind(kStagePrefix, 0), 0u);
  EXPECT_FALSE(fs::exists(dir / "a.json"));  // nothing before the commit
  set.Commit();
  EXPECT_EQ(ReadFile(dir / "a.json"), "{}\n");
  EXPECT_EQ(ReadFile(dir / "b.csv"), "x,y\n");
  const nlohmann::json m = CheckManifest(dir);
  EXPECT_EQ(m["run"], set.id());
  EXPECT_EQ(m["command"], "imbbop test");
  ASSERT_EQ(m["files"].size(), 2u);
  EXPECT_EQ(m["files"][0]["name"], "a.json");
  EXPECT_TRUE(Leftovers(dir).empty());
  EXPECT_THROW(set.Commit(), std::logic_error);
}

TEST(ResultSet, RejectsABadOrRepeatedName) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir);
  ResultSet set("t");
  set.Add(dir.string(), "a");
  EXPECT_THROW(set.Add(dir.string(), "a"), std::invalid_argument);
  EXPECT_THROW(set.Add((dir / ".").string(), "a"), std::invalid_argument);  // the same directory
  for (const char* bad : {"", ".", "..", "x/y", "MANIFEST.json", ".imbbop-stage-1"}) {
    EXPECT_THROW(set.Add(dir.string(), bad), std::invalid_argument) << bad;
  }
}

// a first run's set, then a second whose commit fails at step: the first set stays as it was
void ExpectFailedCommitKeepsThePreviousSet(const std::string& step) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir);
  {
    ResultSet first("first");
    first.Write(dir.string(), "a", "first a\n");
    first.Write(dir.string(), "b", "first b\n");
    first.Commit();
  }
  const std::string manifest = ReadFile(dir / std::string(kManifestName));
  {
    ResultSet second("second");
    second.Write(dir.string(), "a", "second a\n");
    second.Write(dir.string(), "b", "second b\n");
    second.Write(dir.string(), "c", "second c\n");
    second.SetFaultHookForTesting([&](const std::string& s) {
      if (s == step) throw std::runtime_error("injected");
    });
    EXPECT_THROW(second.Commit(), std::runtime_error) << step;
  }
  EXPECT_EQ(ReadFile(dir / "a"), "first a\n") << step;
  EXPECT_EQ(ReadFile(dir / "b"), "first b\n") << step;
  EXPECT_FALSE(fs::exists(dir / "c")) << step;
  EXPECT_EQ(ReadFile(dir / std::string(kManifestName)), manifest) << step;
  EXPECT_TRUE(Leftovers(dir).empty()) << step;
}

TEST(ResultSet, AFailedCommitPutsThePreviousSetBack) {
  for (const char* step : {"rename a", "rename b", "rename c", "manifest"}) {
    ExpectFailedCommitKeepsThePreviousSet(step);
  }
}

TEST(ResultSet, ARunThatDoesNotCommitChangesNothing) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir);
  {
    ResultSet first("first");
    first.Write(dir.string(), "a", "first\n");
    first.Commit();
  }
  const std::string manifest = ReadFile(dir / std::string(kManifestName));
  {
    ResultSet failed("failed");
    failed.Write(dir.string(), "a", "failed\n");
  }  // e.g. an exception before the commit
  EXPECT_EQ(ReadFile(dir / "a"), "first\n");
  EXPECT_EQ(ReadFile(dir / std::string(kManifestName)), manifest);
  EXPECT_TRUE(Leftovers(dir).empty());
}

TEST(ResultSet, ARegisteredFileNotWrittenRemovesThePreviousOne) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir);
  {
    ResultSet first("first");
    first.Write(dir.string(), "figure.png", "old picture");
    first.Commit();
  }
  ResultSet second("second");
  second.Add(dir.string(), "figure.png");  // not drawn this time
  second.Write(dir.string(), "report.md", "no figure\n");
  second.Commit();
  EXPECT_FALSE(fs::exists(dir / "figure.png"));
  const nlohmann::json m = CheckManifest(dir);
  ASSERT_EQ(m["files"].size(), 1u);
  EXPECT_EQ(m["files"][0]["name"], "report.md");
}

TEST(ResultSet, RemovesTheStagingOfAGoneRunAndStaleTmpFilesButNotALiveRunsStaging) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir / (std::string(kStagePrefix) + "dead01") / "sub");
  std::ofstream(dir / "a.tmp") << "half-written by an older version";
  ResultSet live("live");
  live.Add(dir.string(), "x");  // its staging directory is locked while it lives
  ResultSet next("next");
  next.Write(dir.string(), "a", "a\n");
  EXPECT_FALSE(fs::exists(dir / (std::string(kStagePrefix) + "dead01")));
  next.Commit();
  EXPECT_FALSE(fs::exists(dir / "a.tmp"));
  // the live run's staging directory is still there
  EXPECT_EQ(Leftovers(dir).size(), 1u);
}

TEST(ResultSet, TwoConcurrentRunsLeaveOneConsistentSet) {
  const fs::path dir = Fresh("rs");
  fs::create_directories(dir);
  for (int round = 0; round < 20; ++round) {
    std::vector<std::thread> runs;
    for (int r = 0; r < 2; ++r) {
      runs.emplace_back([&, r] {
        ResultSet set(fmt::format("run {}", r));
        for (const char* name : {"a", "b", "c"}) {
          set.Write(dir.string(), name, fmt::format("{} of run {}\n", name, r));
        }
        set.Commit();
      });
    }
    for (std::thread& t : runs) t.join();
    const nlohmann::json m = CheckManifest(dir);
    const std::string who = m["command"].get<std::string>().substr(4);
    for (const char* name : {"a", "b", "c"}) {
      EXPECT_EQ(ReadFile(dir / name), fmt::format("{} of run {}\n", name, who));
    }
    EXPECT_TRUE(Leftovers(dir).empty());
  }
}

TEST(WriteNewFile, NeverFollowsOrReplacesAnExistingFileOrLink) {
  const fs::path dir = Fresh("wnf");
  fs::create_directories(dir);
  std::ofstream(dir / "victim") << "precious";
  fs::create_symlink(dir / "victim", dir / "link");
  EXPECT_THROW(WriteNewFile((dir / "link").string(), "evil"), std::runtime_error);
  EXPECT_THROW(WriteNewFile((dir / "victim").string(), "evil"), std::runtime_error);
  EXPECT_EQ(ReadFile(dir / "victim"), "precious");
  WriteNewFile((dir / "new").string(), "fresh");
  EXPECT_EQ(ReadFile(dir / "new"), "fresh");
}

TEST(PrivateTempDir, IsPrivateAndRemovedWithItsContentsNotFollowingLinks) {
  const fs::path outside = Fresh("outside");
  fs::create_directories(outside);
  std::ofstream(outside / "keep") << "keep";
  std::string path;
  {
    const PrivateTempDir tmp("imbbop-test-");
    path = tmp.path();
    struct stat st{};
    ASSERT_EQ(::lstat(path.c_str(), &st), 0);
    EXPECT_TRUE(S_ISDIR(st.st_mode));
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    std::ofstream(fs::path(path) / "f") << "x";
    fs::create_directory_symlink(outside, fs::path(path) / "link");
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(ReadFile(outside / "keep"), "keep");
}

TEST(WriteFileAtomic, ConcurrentWritersOfOnePathNeverShareATemporaryFile) {
  const fs::path dir = Fresh("wfa");
  fs::create_directories(dir);
  const std::string path = (dir / "study.json").string();
  std::vector<std::thread> writers;
  int failures = 0;
  std::mutex m;
  for (int w = 0; w < 4; ++w) {
    writers.emplace_back([&, w] {
      const std::string text(4096, static_cast<char>('a' + w));
      for (int k = 0; k < 200; ++k) {
        try {
          WriteFileAtomic(path, text);
        } catch (const std::runtime_error&) {
          const std::lock_guard<std::mutex> lock(m);
          ++failures;
        }
      }
    });
  }
  for (std::thread& t : writers) t.join();
  EXPECT_EQ(failures, 0);
  const std::string final_text = ReadFile(path);
  ASSERT_EQ(final_text.size(), 4096u);
  EXPECT_EQ(final_text.find_first_not_of(final_text[0]), std::string::npos);
  EXPECT_TRUE(Leftovers(dir).empty());
}

}  // namespace
}  // namespace imbbop::experiment
