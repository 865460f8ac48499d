#include "imbbop/io/trace.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace imbbop::io {
namespace {

namespace fs = std::filesystem;

const std::string kData = IMBBOP_TEST_DATA;

std::string TempFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("imbbop_trace_test_" + name);
  std::ofstream(p) << text;
  return p.string();
}

// runs the imbbop program and returns its exit status
int RunImbbop(const std::string& args) {
  const std::string cmd = std::string(IMBBOP_BINARY) + " " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WEXITSTATUS(rc);
}

TEST(TraceTest, LoadsARealTrace) {
  const Trace t = LoadTrace(kData + "/traces/dash_fwd100_30.jsonl");
  EXPECT_EQ(t.scenario, "dash_fwd100_30");
  ASSERT_EQ(t.clients.size(), 1u);
  EXPECT_EQ(t.clients[0].side, Side::kLeft);
  EXPECT_EQ(t.cycles.size(), 30u);
  EXPECT_EQ(t.cycles[0].expected.players[0].stamina, 7945.0);
  EXPECT_FALSE(t.setup.empty());
}

TEST(TraceTest, ReplayOfARealTraceIsWithinPrintPrecision) {
  const ConformanceResult r = Replay(LoadTrace(kData + "/traces/stamina_dash100_300.jsonl"));
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.steps, 300);
  EXPECT_LE(r.pos.ratio, 1.0);
}

TEST(TraceTest, ACorruptedTraceFails) {
  // a trace whose recorded dash result is moved by 1 mm no longer passes
  std::ifstream in(kData + "/traces/dash_fwd100_30.jsonl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "\"pos\": [-19.4, 10.0]";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"pos\": [-19.401, 10.0]");
  const std::string path = TempFile("corrupt.jsonl", text);
  const ConformanceResult r = Replay(LoadTrace(path));
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.pos.step, 1);
  EXPECT_EQ(RunImbbop("conformance " + path), 1);
  fs::remove(path);
}

TEST(TraceTest, PrintTolerance) {
  EXPECT_DOUBLE_EQ(PrintTolerance(2.57675), std::max(0.5e-5 * (1 + 1e-6), 1e-6));
  EXPECT_NEAR(PrintTolerance(124415.0), 0.5, 1e-5);
  EXPECT_EQ(PrintTolerance(0.0), 1e-6);
}

TEST(TraceTest, BadTracesAreInputErrors) {
  const std::string not_json = TempFile("notjson.jsonl", "{\"kind\": \"header\"\nnot json\n");
  EXPECT_THROW(LoadTrace(not_json), TraceError);
  EXPECT_EQ(RunImbbop("conformance " + not_json), 2);
  EXPECT_THROW(LoadTrace("/nonexistent/trace.jsonl"), TraceError);
  EXPECT_EQ(RunImbbop("conformance /nonexistent/trace.jsonl"), 2);

  // a trace naming an unknown command: exit 2, and the message names the line
  std::ifstream in(kData + "/traces/dash_fwd100_30.jsonl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("[\"(dash 100)\"]");  // the first cycle's command (line 3)
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 2, 10, "(fly 100)");
  const std::string unknown = TempFile("unknown.jsonl", text);
  try {
    Replay(LoadTrace(unknown));
    ADD_FAILURE() << "no error for an unknown command";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fly"), std::string::npos) << e.what();
  }
  EXPECT_EQ(RunImbbop("conformance " + unknown), 2);
  fs::remove(not_json);
  fs::remove(unknown);
}

TEST(TraceTest, CliBadInput) {
  EXPECT_EQ(RunImbbop("nosuchcommand"), 2);
  EXPECT_EQ(RunImbbop("conformance --nosuchoption x"), 2);
  EXPECT_EQ(RunImbbop("conformance"), 2);
  EXPECT_EQ(RunImbbop("demo --profile nosuch"), 2);
  EXPECT_EQ(RunImbbop("demo --cycles 3"), 0);
  EXPECT_EQ(RunImbbop("--help"), 0);
}

}  // namespace
}  // namespace imbbop::io
