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
                               " --cycles 3000 --scale 2 --threads 2 --profile rcss19 --seed 5",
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
  EXPECT_EQ(j["studies"][0]["findings"].size(), 3u);
  EXPECT_TRUE(j.contains("distance_sweep"));
  for (const auto& f : j["studies"][1]["findings"]) {
    const std::string v = f["verdict"];
    EXPECT_TRUE(v == "supported" || v == "contradicted" || v == "not significant") << v;
  }
  const std::string report = Read(out / "report.md");
  EXPECT_NE(report.find("## The paper's findings, tested"), std::string::npos);
  EXPECT_NE(report.find("Holm"), std::string::npos);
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
                " --cycles 3000 --scale 2 --threads 1 --profile rcss19 --seed 5",
            dir_ / "stdout2", dir_ / "stderr2");
  auto j2 = nlohmann::json::parse(Read(out2 / "reproduce.json"));
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(j["studies"][k]["cells"], j2["studies"][k]["cells"]);
    EXPECT_EQ(j["studies"][k]["findings"], j2["studies"][k]["findings"]);
  }
}

TEST_F(ReproduceCliTest, BadInputIsOneLineAndExitTwo) {
  for (const std::string& args :
       {std::string("reproduce --cycles 0"), std::string("reproduce --scale 0"),
        std::string("reproduce --profile nosuch"), std::string("reproduce --threads 0"),
        std::string("reproduce --out /proc/nope --cycles 100 --scale 1")}) {
    EXPECT_EQ(RunImbbop(args, dir_ / "o", dir_ / "e"), 2) << args;
    const std::string err = Read(dir_ / "e");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << args << ": " << err;
    EXPECT_EQ(Read(dir_ / "o"), "") << args;
  }
}

}  // namespace
