#include "imbbop/io/trace.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../test_util.h"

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
  const ConformanceResult r = ReplayTrace(LoadTrace(kData + "/traces/stamina_dash100_300.jsonl"));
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
  const ConformanceResult r = ReplayTrace(LoadTrace(path));
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.pos.step, 1);
  EXPECT_EQ(RunImbbop("conformance " + path), 1);
  fs::remove(path);
}

TEST(TraceTest, TheServersCommandCountersAreChecked) {
  // the server counts the commands it accepted; a record claiming one dash fewer than l1 sent
  // by step 5 fails on the counters alone (every position and velocity still matches)
  std::ifstream in(kData + "/traces/dash_fwd100_30.jsonl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = TempFile("counts.jsonl", text);
  EXPECT_TRUE(ReplayTrace(LoadTrace(path)).passed());
  const std::string from = "\"counts\": {\"kick\": 0, \"dash\": 5,";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"counts\": {\"kick\": 0, \"dash\": 4,");
  const std::string bad = TempFile("counts_bad.jsonl", text);
  const ConformanceResult r = ReplayTrace(LoadTrace(bad));
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.count_mismatches, 1);
  EXPECT_EQ(r.first_count_mismatch, 5);
  EXPECT_NE(r.count_detail.find("l1"), std::string::npos) << r.count_detail;
  EXPECT_LE(r.pos.ratio, 1.0);
  EXPECT_EQ(RunImbbop("conformance " + bad), 1);
  fs::remove(path);
  fs::remove(bad);
}

TEST(TraceTest, TheReplayTakesATacklesOutcomeFromTheTrace) {
  // w2_tackle_free_ball's first cycle: l1 tackles the ball 0.5 m ahead and the server's draw
  // took it (failure probability 2.4e-4); the same record rewritten as a failed tackle (the
  // ball left at rest) replays as a failure, so neither outcome is the generator's
  std::ifstream in(kData + "/traces/w2_tackle_free_ball.jsonl");
  std::string header, initial, first;
  ASSERT_TRUE(std::getline(in, header) && std::getline(in, initial) && std::getline(in, first));
  const std::string taken = TempFile("tackle_taken.jsonl", header + "\n" + initial + "\n" + first);
  EXPECT_TRUE(ReplayTrace(LoadTrace(taken)).passed());
  nlohmann::json c = nlohmann::json::parse(first);
  ASSERT_EQ(c["commands"]["l1"][0], "(tackle 0)");
  c["ball"] = {0.5, 0.0, 0.0, 0.0};
  const std::string missed =
      TempFile("tackle_missed.jsonl", header + "\n" + initial + "\n" + c.dump());
  EXPECT_TRUE(ReplayTrace(LoadTrace(missed)).passed());
  // and a record no outcome explains still fails
  c["ball"] = {1.0, 0.0, 0.0, 0.0};
  const std::string neither =
      TempFile("tackle_neither.jsonl", header + "\n" + initial + "\n" + c.dump());
  EXPECT_FALSE(ReplayTrace(LoadTrace(neither)).passed());
  fs::remove(taken);
  fs::remove(missed);
  fs::remove(neither);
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
    ReplayTrace(LoadTrace(unknown));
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

// --- hostile traces (issue 8): each is one "FILE:LINE: what" error, exit 2, never a signal ---

using nlohmann::json;

// the first three records (header, initial, first cycle) of a real trace, as JSON
std::vector<json> SmallTrace() {
  std::ifstream in(kData + "/traces/dash_fwd100_30.jsonl");
  std::vector<json> out;
  for (std::string line; out.size() < 3 && std::getline(in, line);)
    out.push_back(json::parse(line));
  return out;
}

std::string Text(const std::vector<json>& records) {
  std::string s;
  for (const json& r : records) s += r.dump() + "\n";
  return s;
}

// LoadTrace and Replay of text throw TraceError naming the file and line and containing what;
// the program exits 2 with one error line
void ExpectBadTrace(const std::string& name, const std::string& text, int line,
                    const std::string& what) {
  const std::string path = (test::Scratch() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  try {
    ReplayTrace(LoadTrace(path));
    ADD_FAILURE() << name << ": no error";
  } catch (const TraceError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << name << ": " << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << name << ": " << msg;
  }
  const test::CliResult r = test::RunImbbop("conformance '" + path + "'");
  EXPECT_EQ(r.rc, 2) << name << ": " << r.err;
  EXPECT_EQ(test::Lines(r.err).size(), 1u) << name << ": " << r.err;
  EXPECT_NE(r.err.find(path + ":" + std::to_string(line) + ": "), std::string::npos) << r.err;
}

TEST(TraceTest, SmallTraceReplays) {
  const std::string path = (test::Scratch() / "small.jsonl").string();
  std::ofstream(path) << Text(SmallTrace());
  EXPECT_TRUE(ReplayTrace(LoadTrace(path)).passed());
}

TEST(TraceTest, DeeplyNestedCommandsAreErrorsNotStackOverflows) {
  auto t = SmallTrace();
  t[2]["commands"]["l1"] = {std::string(100000, '(')};
  ExpectBadTrace("deep_cmd.jsonl", Text(t), 3, "nested deeper than");
  t = SmallTrace();
  t[2]["trainer"] = {std::string(100000, '(')};
  ExpectBadTrace("deep_trainer.jsonl", Text(t), 3, "nested deeper than");
  t = SmallTrace();
  t[1]["setup"] = {{{"cmd", std::string(100000, '(')}}};
  ExpectBadTrace("deep_setup.jsonl", Text(t), 2, "nested deeper than");
}

TEST(TraceTest, DeeplyNestedJsonIsAnErrorNotAStackOverflow) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string header = SmallTrace()[0].dump();
  header.insert(header.find("\"server_options\":{") + 18, "\"x\":" + deep + ",");
  const auto t = SmallTrace();
  ExpectBadTrace("deep_json.jsonl", header + "\n" + t[1].dump() + "\n" + t[2].dump() + "\n", 1,
                 "nested deeper than");
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  ExpectBadTrace("deep_json_cycle.jsonl",
                 Text({t[0], t[1]}) + "{\"kind\": \"cycle\", \"x\": " + objects + "\n", 3,
                 "nested deeper than");
}

TEST(TraceTest, PlayersWithoutPosOrVelAreErrors) {
  for (const char* field : {"pos", "vel", "body", "stamina"}) {
    auto t = SmallTrace();
    t[2]["players"]["l1"].erase(field);
    ExpectBadTrace(std::string("no_") + field + ".jsonl", Text(t), 3, field);
  }
  auto t = SmallTrace();
  t[1]["players"]["l1"] = 5;
  ExpectBadTrace("player_number.jsonl", Text(t), 2, "l1");
  t = SmallTrace();
  t[2]["players"]["l1"]["pos"] = {1.0, "x"};
  ExpectBadTrace("pos_string.jsonl", Text(t), 3, "pos");
  t = SmallTrace();
  t[2]["ball"] = {1.0, 2.0, "x", 4.0};
  ExpectBadTrace("ball_string.jsonl", Text(t), 3, "ball");
  t = SmallTrace();
  t[1]["state_before_setup"]["players"]["l1"].erase("vel");
  ExpectBadTrace("setup_no_vel.jsonl", Text(t), 2, "vel");
}

TEST(TraceTest, IntegersOutOfRangeOrFractionalAreErrors) {
  struct Case {
    int record;
    const char* key;
    json value;
  };
  const Case cases[] = {
      {2, "t", 1e300},
      {2, "t", -1e300},
      {2, "t_next", 1e300},
      {2, "step", 1e300},
      {2, "step", -5},
      {2, "t", 4294967297},
      {2, "t", 1.5},
      {1, "t", 1e30},
      {2, "t_next", "3"},
      {2, "score", {1e300, 0}},
      {2, "score", {0, 4294967296}},
      {1, "score", {0.5, 0}},
      {2, "score", {-1, 0}},
  };
  for (const Case& c : cases) {
    auto t = SmallTrace();
    t[c.record][c.key] = c.value;
    ExpectBadTrace(std::string("int_") + c.key + "_" + c.value.dump() + ".jsonl", Text(t),
                   c.record + 1, c.key);
  }
}

TEST(TraceTest, BadClientsAreErrors) {
  auto t = SmallTrace();
  t[0]["clients"][0]["unum"] = 4294967297;  // wraps to 1 in a 32-bit int
  ExpectBadTrace("unum_wrap.jsonl", Text(t), 1, "unum");
  t = SmallTrace();
  t[0]["clients"][0]["unum"] = 1.5;
  ExpectBadTrace("unum_frac.jsonl", Text(t), 1, "unum");
  t = SmallTrace();
  t[0]["clients"].push_back(t[0]["clients"][0]);
  ExpectBadTrace("dup_client.jsonl", Text(t), 1, "twice");
  t = SmallTrace();
  t[0]["clients"].push_back(t[0]["clients"][0]);
  t[0]["clients"][1]["key"] = "l1b";  // the same player under another key
  ExpectBadTrace("dup_slot.jsonl", Text(t), 1, "twice");
  t = SmallTrace();
  t[2]["command_order"] = {"l1", "l1"};
  ExpectBadTrace("dup_order.jsonl", Text(t), 3, "twice");
  t = SmallTrace();
  ExpectBadTrace("two_headers.jsonl", Text({t[0], t[0], t[1], t[2]}), 2, "header");
}

TEST(TraceTest, NumberOverflowNamesFileAndLine) {
  const auto t = SmallTrace();
  std::string cycle = t[2].dump();
  cycle.replace(cycle.find("\"t\":1,"), 6, "\"t\":1e400,");
  ExpectBadTrace("overflow.jsonl", Text({t[0], t[1]}) + cycle + "\n", 3, "number");
}

TEST(TraceTest, ADirectoryIsNotATrace) {
  const std::string dir = (test::Scratch() / "trace_dir.jsonl").string();
  fs::create_directories(dir);
  try {
    LoadTrace(dir);
    ADD_FAILURE() << "no error for a directory";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
  const test::CliResult r = test::RunImbbop("conformance '" + dir + "'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace imbbop::io
