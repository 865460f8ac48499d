// imbbop reproduce end to end on a small budget: the files it promises, and bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

int RunImbbop(const std::string& args, const fs::path& out_file, const fs::path& err_file) {
  const std::string cmd = std::string(IMBBOP_BINARY) + " " + args + " >" + out_file.string() +
                          " 2>" + err_file.string();
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// the verdict a finding's own structured comparisons give by its rule (findings.h)
std::string RuleVerdict(const nlohmann::json& f, bool on_sweep) {
  const std::string id = f["id"];
  const auto& cs = f["comparisons"];
  int tested = 0, better = 0, worse = 0, ni = 0, inf = 0;
  for (const auto& c : cs) {
    const std::string rel = c["relation"];
    if (rel == "identical trials (same decisions)") {
      ++ni;
      continue;
    }
    ++tested;
    better += rel == "better";
    worse += rel == "worse";
    if (c.contains("non_inferior")) {
      ni += c["non_inferior"].get<bool>();
      inf += c["inferior"].get<bool>();
    }
  }
  const int n = static_cast<int>(cs.size());
  if (id == "1") {
    return worse > 0                        ? "contradicted"
           : tested > 0 && better == tested ? "supported"
                                            : "not significant";
  }
  if (id == "1-tie-aware") {
    return inf > 0 ? "contradicted" : ni == n ? "supported" : "not significant";
  }
  if (id == "2") {
    return worse > 0                        ? "supported"
           : tested > 0 && better == tested ? "contradicted"
                                            : "not significant";
  }
  if (id == "3") {
    if (!on_sweep) return "not tested";
    if (cs.empty()) return "contradicted";
    for (const char* g : {"g1", "g2", "g3"}) {
      bool some = false;
      for (const auto& c : cs) some = some || (c["goalie"] == g && c["relation"] == "better");
      if (!some) return "not significant";
    }
    return "supported";
  }
  return "unknown finding " + id;
}

class ReproduceCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("imbbop_reproduce_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReproduceCliTest, WritesTheTablesTheReportTheJsonAndTheFigure) {
  const fs::path out = dir_ / "out";
  const int rc = RunImbbop("reproduce --out " + out.string() +
                               " --cycles 3000 --scale 2 --threads 2 --profile rcss19 --seed 5"
                               " --sweep-cycles 1000",
                           dir_ / "stdout", dir_ / "stderr");
  const std::string stdout_text = Read(dir_ / "stdout");
  // exit 1 only if the figure could not be drawn (no matplotlib); the rest must be there
  ASSERT_TRUE(rc == 0 || rc == 1) << Read(dir_ / "stderr");
  EXPECT_NE(stdout_text.find("rcss19: 3000 cycles per pairing"), std::string::npos);
  EXPECT_NE(stdout_text.find("rcss19: 6000 cycles per pairing"), std::string::npos);
  EXPECT_NE(stdout_text.find("findings"), std::string::npos);
  const auto j = nlohmann::json::parse(Read(out / "reproduce.json"));
  ASSERT_EQ(j["studies"].size(), 2u);
  EXPECT_EQ(j["studies"][0]["cells"].size(), 15u);
  EXPECT_TRUE(j.contains("distance_sweep"));
  EXPECT_EQ(j["distance_sweep"]["cells"].size(), 7u * 3u);
  // every verdict is the one its comparisons give by the finding's rule; finding 3 is judged
  // on the sweep for the primary study (the larger budget) only
  const std::string report = Read(out / "report.md");
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& fs = j["studies"][k]["findings"];
    ASSERT_EQ(fs.size(), 4u);
    const std::vector<std::string> ids = {"1", "1-tie-aware", "2", "3"};
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(fs[i]["id"], ids[i]);
      const std::string v = fs[i]["verdict"];
      EXPECT_EQ(v, RuleVerdict(fs[i], k == 1)) << "study " << k << " finding " << ids[i];
      EXPECT_EQ(fs[i]["evidence"].size(), fs[i]["comparisons"].size() + fs[i]["context"].size());
      if (k == 1) {
        EXPECT_NE(report.find("**Finding " + ids[i] + ": " + v + "**"), std::string::npos) << v;
        EXPECT_NE(stdout_text.find("  " + ids[i] + " " + v + ": "), std::string::npos) << v;
      }
    }
    EXPECT_EQ(fs[0]["comparisons"].size(), 12u);
    EXPECT_EQ(fs[1]["comparisons"].size(), 12u);
    EXPECT_EQ(fs[1]["comparisons"][0]["delta"].get<double>(), 0.02);
    EXPECT_EQ(fs[3]["context"].size(), 3u);  // s4 vs s5, evidence only
  }
  EXPECT_NE(report.find("Finding 3 tested on the sweep: **" +
                        j["studies"][1]["findings"][3]["verdict"].get<std::string>() + "**"),
            std::string::npos);
  // the margin x steal sweep: 7 margins x 6 steals against 3 goalies, a grid per goalie
  ASSERT_TRUE(j.contains("margin_steal_sweep"));
  EXPECT_EQ(j["margin_steal_sweep"]["cells"].size(), 42u * 3u);
  EXPECT_EQ(j["margin_steal_sweep"]["cycles_per_pairing"].get<int>(), 1000);
  ASSERT_EQ(j["margin_steal_sweep"]["grids"].size(), 3u);
  EXPECT_EQ(j["margin_steal_sweep"]["grids"][0]["margins"].size(), 7u);
  EXPECT_EQ(j["margin_steal_sweep"]["grids"][0]["steals"].size(), 6u);
  EXPECT_EQ(j["margin_steal_sweep"]["grids"][0]["paper"], "imbbop(margin=1,steal=6)");
  EXPECT_TRUE(fs::exists(out / "rcss19_1000_margin_steal_sweep.csv"));
  EXPECT_TRUE(fs::exists(out / "rcss19_6000_distance_sweep.csv"));
  EXPECT_NE(stdout_text.find("margin x steal sweep, g1: best imbbop("), std::string::npos);
  // the cells' cause breakdown and calibration
  const auto& cell = j["studies"][1]["cells"][0];
  EXPECT_EQ(cell["causes"].size(), 8u);
  EXPECT_EQ(cell["trial_hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(j["studies"][1]["calibration_by_goalie"].size(), 3u);
  for (const char* section :
       {"## The paper's findings, tested", "## Outcomes by cause",
        "## Calibration: shot-margin at the decision against the goal rate",
        "## The margin x steal sweep", "### Against g1 `wait`",
        "**Finding 1-tie-aware: ", "non-inferiority margin delta = 2 percentage points", "Holm",
        "(best)", "## What differs from the paper"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  EXPECT_TRUE(fs::exists(out / "rcss19_3000.csv"));
  EXPECT_TRUE(fs::exists(out / "rcss19_6000.csv"));
  if (rc == 0) {
    EXPECT_GT(fs::file_size(out / "figure2.png"), 10000u);
    EXPECT_NE(report.find("![Figure 2](figure2.png)"), std::string::npos);
  }
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  // the same command gives the same JSON (the thread count does not enter the results)
  const fs::path out2 = dir_ / "out2";
  RunImbbop("reproduce --out " + out2.string() +
                " --cycles 3000 --scale 2 --threads 1 --profile rcss19 --seed 5"
                " --sweep-cycles 1000",
            dir_ / "stdout2", dir_ / "stderr2");
  auto j2 = nlohmann::json::parse(Read(out2 / "reproduce.json"));
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(j["studies"][k]["cells"], j2["studies"][k]["cells"]);
    EXPECT_EQ(j["studies"][k]["findings"], j2["studies"][k]["findings"]);
  }
  EXPECT_EQ(j["margin_steal_sweep"]["grids"], j2["margin_steal_sweep"]["grids"]);
}

TEST_F(ReproduceCliTest, BadInputIsOneLineAndExitTwo) {
  for (const std::string& args :
       {std::string("reproduce --cycles 0"), std::string("reproduce --scale 0"),
        std::string("reproduce --profile nosuch"), std::string("reproduce --threads 0"),
        std::string("reproduce --sweep-cycles 0"),
        std::string("reproduce --out /proc/nope --cycles 100 --scale 1")}) {
    EXPECT_EQ(RunImbbop(args, dir_ / "o", dir_ / "e"), 2) << args;
    const std::string err = Read(dir_ / "e");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << args << ": " << err;
    EXPECT_EQ(Read(dir_ / "o"), "") << args;
  }
}

}  // namespace
