// Reading game logs back: the real server's ULG6 sample, RcgWriter's logs against
// ReplayRecorder, hand-written ULG5 and JSON logs, errors, and the viewer's columnar JSON.
#include "imbbop/io/rcg_read.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "imbbop/io/rcg.h"
#include "imbbop/io/replay_json.h"
#include "imbbop/sim/step.h"
#include "small_game.h"

namespace imbbop::io {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Data(const std::string& name) {
  return std::string(IMBBOP_TEST_DATA) + "/rcg/" + name;
}

const ReplayFrame& FrameAt(const Replay& r, int time) {
  for (const ReplayFrame& f : r.frames) {
    if (f.time == time) return f;
  }
  throw std::runtime_error("no frame at time " + std::to_string(time));
}

const ReplayPlayer& P(const ReplayFrame& f, Side side, int unum) {
  return f.players[static_cast<std::size_t>(SlotOf(side, unum))];
}

const std::string& ModeOf(const Replay& r, const ReplayFrame& f) {
  return r.modes.at(static_cast<std::size_t>(f.mode));
}

// The real server's log (rcssserver 19, ../shared/rcss/rcg/breakaway-sample.rcg); every value
// below is copied from the text of that file.
TEST(ReadReplayTest, RealServerSample) {
  const std::string path = Data("breakaway-sample.rcg");
  const Replay r = ReadReplay(ReadFile(path), path);
  EXPECT_EQ(r.log_format, "ULG6");
  EXPECT_EQ(r.title, "breakaway-sample.rcg");
  EXPECT_EQ(r.path, path);
  EXPECT_EQ(r.teams[0], "Striker");
  EXPECT_EQ(r.teams[1], "Keeper");
  EXPECT_DOUBLE_EQ(r.field.goal_width, 14.02);
  EXPECT_DOUBLE_EQ(r.field.ball_size, 0.085);
  EXPECT_DOUBLE_EQ(r.field.player_size, 0.3);
  EXPECT_DOUBLE_EQ(r.field.kickable_margin, 0.7);
  EXPECT_DOUBLE_EQ(r.field.catchable_area_l, 1.2);
  EXPECT_DOUBLE_EQ(r.field.catchable_area_w, 1.0);
  ASSERT_EQ(r.frames.size(), 150u);
  EXPECT_EQ((std::vector<std::string>{"kick_off_l", "play_on", "free_kick_r"}), r.modes);
  EXPECT_EQ(r.frames.front().time, 1);
  EXPECT_EQ(r.frames.back().time, 150);
  EXPECT_EQ(ModeOf(r, r.frames.front()), "kick_off_l");

  // (show 2 ((b) 2.5768 -0.0647 2.4221 -0.0608) ((l 1) 0 0x3 -0.5 0 ...) ... ((r 1) 0 0x9
  // 40.6053 -0.0071 0.2421 -0.0028 0 0 (v h 90) (fp 0 0) (s 7945 1 1 130555) ...
  const ReplayFrame& f2 = FrameAt(r, 2);
  EXPECT_EQ(ModeOf(r, f2), "play_on");
  EXPECT_DOUBLE_EQ(f2.ball.x, 2.5768);
  EXPECT_DOUBLE_EQ(f2.ball.y, -0.0647);
  EXPECT_DOUBLE_EQ(f2.ball_vel.x, 2.4221);
  EXPECT_DOUBLE_EQ(f2.ball_vel.y, -0.0608);
  EXPECT_EQ(P(f2, Side::kLeft, 1).state, kStateStand | kStateKick);
  EXPECT_DOUBLE_EQ(P(f2, Side::kLeft, 1).pos.x, -0.5);
  const ReplayPlayer& g2 = P(f2, Side::kRight, 1);
  EXPECT_EQ(g2.state, kStateStand | kStateGoalie);
  EXPECT_DOUBLE_EQ(g2.pos.x, 40.6053);
  EXPECT_DOUBLE_EQ(g2.pos.y, -0.0071);
  EXPECT_DOUBLE_EQ(g2.vel.x, 0.2421);
  EXPECT_DOUBLE_EQ(g2.vel.y, -0.0028);
  EXPECT_DOUBLE_EQ(g2.stamina, 7945.0);
  // (show 3 ... ((r 1) 0 0x9 40.844 -0.0094 0.0955 -0.0009 -82.668 0 ...
  EXPECT_DOUBLE_EQ(P(FrameAt(r, 3), Side::kRight, 1).body, -82.668);
  // (playmode 50 free_kick_r) then (show 50 ((b) 41.648 -3.0695 0 0) ... ((r 1) 0 0x19 41.9406
  // -2.8194 0 0 -139.474 0 ... (s 7770 1 1 129430)
  const ReplayFrame& f50 = FrameAt(r, 50);
  EXPECT_EQ(ModeOf(r, f50), "free_kick_r");
  EXPECT_EQ(ModeOf(r, FrameAt(r, 49)), "play_on");
  EXPECT_DOUBLE_EQ(f50.ball.x, 41.648);
  EXPECT_DOUBLE_EQ(f50.ball.y, -3.0695);
  const ReplayPlayer& g50 = P(f50, Side::kRight, 1);
  EXPECT_EQ(g50.state, kStateStand | kStateGoalie | kStateCatch);
  EXPECT_DOUBLE_EQ(g50.pos.x, 41.9406);
  EXPECT_DOUBLE_EQ(g50.pos.y, -2.8194);
  EXPECT_DOUBLE_EQ(g50.body, -139.474);
  EXPECT_DOUBLE_EQ(g50.stamina, 7770.0);
  // a disabled slot: ((l 2) 0 0 -6 -37 0 0 0 0 ...
  EXPECT_EQ(P(f50, Side::kLeft, 2).state, 0u);
  EXPECT_DOUBLE_EQ(P(f50, Side::kLeft, 2).pos.x, -6.0);
  EXPECT_DOUBLE_EQ(P(f50, Side::kLeft, 2).pos.y, -37.0);
  // (show 100 ((b) 16.9691 -4.9263 0.5433 0.0855) ((l 1) 0 0x1 13.3759 -5.0063 0.2912 0.0117
  // 0.818 0 ... ((r 1) 0 0x9 40.7617 -2.0334 0 -0 ...   (rcssserver's "-0" reads as 0)
  const ReplayFrame& f100 = FrameAt(r, 100);
  EXPECT_DOUBLE_EQ(f100.ball.x, 16.9691);
  EXPECT_DOUBLE_EQ(f100.ball_vel.y, 0.0855);
  EXPECT_DOUBLE_EQ(P(f100, Side::kLeft, 1).pos.x, 13.3759);
  EXPECT_DOUBLE_EQ(P(f100, Side::kLeft, 1).body, 0.818);
  EXPECT_EQ(P(f100, Side::kRight, 1).vel.y, 0.0);
  EXPECT_FALSE(std::signbit(P(f100, Side::kRight, 1).vel.y));
  // the score: (team 1 Striker Keeper 0 0) until the final (team 3000 ... 2 0) after the shows
  for (const ReplayFrame& f : r.frames) EXPECT_EQ(f.score, (std::array<int, 2>{0, 0}));
}

TEST(ReadReplayTest, LoadReplayReadsTheFile) {
  const Replay r = LoadReplay(Data("breakaway-sample.rcg"));
  EXPECT_EQ(r.frames.size(), 150u);
  EXPECT_THROW(LoadReplay(Data("no-such-file.rcg")), ReplayError);
}

// A small game, written by RcgWriter and recorded by ReplayRecorder from the same worlds: a kick,
// dashes, turns, a turn_neck, a score change, a catch, mode changes.
TEST(ReadReplayTest, WriterAndRecorderAgree) {
  const fs::path path = fs::temp_directory_path() / "imbbop_rcg_read_test_roundtrip.rcg";
  const Params params = Params::Rcss19();
  ReplayRecorder rec(params, "trial 1", "Striker", "");
  {
    RcgWriter out(path.string(), params, "Striker", "");
    const auto log = [&](const World& x) {
      out.Write(x);
      rec.Add(x);
    };
    World w = test::PlaySmallGame(params, log);
    const auto write = [&] { log(w); };
    // the goalie catches the ball in front of it
    TrainerChangeMode(params, w, PlayMode::kPlayOn);
    const Vec2 g = w.players[static_cast<std::size_t>(SlotOf(Side::kRight, 1))].pos;
    TrainerMoveBall(w, {g.x - 1.0, g.y});
    write();
    ASSERT_TRUE(ApplyBody(params, w, SlotOf(Side::kRight, 1), BodyCommand::Catch(0.0)));
    Step(params, w);
    write();
    Step(params, w);
    write();
    out.Close();
  }
  const Replay read = ReadReplay(ReadFile(path.string()), path.string());
  fs::remove(path);
  Replay& recorded = rec.replay();
  EXPECT_EQ(recorded.log_format, "imbbop-trial");
  EXPECT_EQ(recorded.title, "trial 1");
  EXPECT_EQ(recorded.path, "");
  EXPECT_EQ(read.teams, recorded.teams);  // "" is written "null" and read back as ""
  EXPECT_EQ(read.teams[1], "");
  EXPECT_EQ(read.modes, recorded.modes);
  EXPECT_DOUBLE_EQ(read.field.goal_width, recorded.field.goal_width);
  EXPECT_DOUBLE_EQ(read.field.ball_size, recorded.field.ball_size);
  EXPECT_DOUBLE_EQ(read.field.player_size, recorded.field.player_size);
  EXPECT_DOUBLE_EQ(read.field.kickable_margin, recorded.field.kickable_margin);
  EXPECT_DOUBLE_EQ(read.field.catchable_area_l, recorded.field.catchable_area_l);
  EXPECT_DOUBLE_EQ(read.field.catchable_area_w, recorded.field.catchable_area_w);
  ASSERT_EQ(read.frames.size(), recorded.frames.size());
  bool kick = false, caught = false;
  for (std::size_t i = 0; i < read.frames.size(); ++i) {
    const ReplayFrame& a = read.frames[i];
    const ReplayFrame& b = recorded.frames[i];
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_EQ(a.score, b.score);
    // to print precision: the recorder rounds as the writer prints, so the values are equal
    EXPECT_EQ(a.ball.x, b.ball.x);
    EXPECT_EQ(a.ball.y, b.ball.y);
    EXPECT_EQ(a.ball_vel.x, b.ball_vel.x);
    EXPECT_EQ(a.ball_vel.y, b.ball_vel.y);
    for (std::size_t s = 0; s < a.players.size(); ++s) {
      const ReplayPlayer& pa = a.players[s];
      const ReplayPlayer& pb = b.players[s];
      SCOPED_TRACE("slot " + std::to_string(s));
      EXPECT_EQ(pa.state, pb.state);
      EXPECT_EQ(pa.type, pb.type);
      EXPECT_EQ(pa.pos.x, pb.pos.x);
      EXPECT_EQ(pa.pos.y, pb.pos.y);
      EXPECT_EQ(pa.vel.x, pb.vel.x);
      EXPECT_EQ(pa.vel.y, pb.vel.y);
      EXPECT_EQ(pa.body, pb.body);
      EXPECT_EQ(pa.neck, pb.neck);
      EXPECT_EQ(pa.stamina, pb.stamina);
      kick = kick || (pb.state & kStateKick) != 0;
      caught = caught || (pb.state & kStateCatch) != 0;
    }
  }
  EXPECT_TRUE(kick);
  EXPECT_TRUE(caught);
  EXPECT_EQ(recorded.frames.back().score, (std::array<int, 2>{1, 0}));
}

// tests/data/rcg/small-ulg5.rcg, written by hand in the layout rcssserver's log version 5 has:
// "ULG5" (src/initsenderlogger.cpp, InitSenderLoggerV5), shows by DispSenderLoggerV4
// (src/dispsender.cpp) with the monitor serializer of version 4 (src/logger.cpp: log version - 1;
// src/serializermonitor.cpp, SerializerMonitorStdv4): no (fp ...), (s stamina effort recovery
// capacity), 11 counts; a pointing arm's two numbers after the neck and a (f side unum) focus;
// a team graphic as a (msg ...) (DispSenderLoggerV1::sendTeamGraphic, SerializerMonitorStdv1).
TEST(ReadReplayTest, Ulg5) {
  const std::string path = Data("small-ulg5.rcg");
  const Replay r = ReadReplay(ReadFile(path), path);
  EXPECT_EQ(r.log_format, "ULG5");
  EXPECT_EQ(r.teams[0], "Alpha");
  EXPECT_EQ(r.teams[1], "Beta");
  EXPECT_DOUBLE_EQ(r.field.goal_width, 12.5);
  EXPECT_DOUBLE_EQ(r.field.ball_size, 0.09);
  EXPECT_DOUBLE_EQ(r.field.catchable_area_l, 1.3);
  EXPECT_DOUBLE_EQ(r.field.catchable_area_w, 1.1);
  EXPECT_DOUBLE_EQ(r.field.player_size, 0.35);  // player_type 0 over server_param
  EXPECT_DOUBLE_EQ(r.field.kickable_margin, 0.75);
  EXPECT_EQ((std::vector<std::string>{"before_kick_off", "play_on"}), r.modes);
  ASSERT_EQ(r.frames.size(), 4u);
  const ReplayFrame& f1 = r.frames[1];
  EXPECT_EQ(f1.time, 1);
  EXPECT_EQ(ModeOf(r, f1), "play_on");
  EXPECT_DOUBLE_EQ(f1.ball.x, 1.5);
  EXPECT_DOUBLE_EQ(f1.ball_vel.y, -0.15);
  const ReplayPlayer& l1 = P(f1, Side::kLeft, 1);
  EXPECT_EQ(l1.type, 1);
  EXPECT_EQ(l1.state, 0x3u);
  EXPECT_DOUBLE_EQ(l1.pos.x, -9.6);
  EXPECT_DOUBLE_EQ(l1.pos.y, 5.1);
  EXPECT_DOUBLE_EQ(l1.body, 44.5);
  EXPECT_DOUBLE_EQ(l1.neck, -20.0);
  EXPECT_DOUBLE_EQ(l1.stamina, 7950.5);
  EXPECT_DOUBLE_EQ(P(f1, Side::kRight, 1).body, -179.999);
  EXPECT_EQ(P(r.frames[2], Side::kRight, 1).state, 0x19u);
  EXPECT_EQ(r.frames[2].score, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(r.frames[3].score, (std::array<int, 2>{0, 1}));
}

// tests/data/rcg/small.json, written by hand in the layout of rcssserver's JSON game log
// (game_log_version -1): "[" and one object per line (src/initsenderlogger.cpp,
// InitSenderLoggerJSON; src/initsender.cpp, InitSenderCommonJSON; src/serializercommonjson.cpp),
// shows by DispSenderLoggerJSON (src/dispsender.cpp) with SerializerMonitorJSON
// (src/serializermonitor.cpp): "time" and, in a stoppage, "stime"; state in decimal; a team
// name null when the team has none.
TEST(ReadReplayTest, Json) {
  const std::string path = Data("small.json");
  const Replay r = ReadReplay(ReadFile(path), path);
  EXPECT_EQ(r.log_format, "JSON");
  EXPECT_EQ(r.teams[0], "Alpha");
  EXPECT_EQ(r.teams[1], "Beta");
  EXPECT_DOUBLE_EQ(r.field.goal_width, 14.02);
  EXPECT_DOUBLE_EQ(r.field.player_size, 0.3);  // type 0's, not type 1's 0.25
  EXPECT_EQ((std::vector<std::string>{"before_kick_off", "kick_off_l", "play_on"}), r.modes);
  ASSERT_EQ(r.frames.size(), 4u);
  EXPECT_EQ(ModeOf(r, r.frames[0]), "before_kick_off");
  EXPECT_EQ(ModeOf(r, r.frames[1]), "kick_off_l");
  const ReplayFrame& f = r.frames[2];
  EXPECT_EQ(f.time, 2);
  EXPECT_EQ(ModeOf(r, f), "play_on");
  EXPECT_DOUBLE_EQ(f.ball.x, 1.6);
  EXPECT_DOUBLE_EQ(f.ball_vel.x, 1.504);
  const ReplayPlayer& l1 = P(f, Side::kLeft, 1);
  EXPECT_EQ(l1.state, 3u);
  EXPECT_DOUBLE_EQ(l1.vel.y, -0.05);
  EXPECT_DOUBLE_EQ(l1.neck, 15.5);
  EXPECT_DOUBLE_EQ(l1.stamina, 7985.5);
  EXPECT_DOUBLE_EQ(P(f, Side::kRight, 1).pos.x, 44.9);
  EXPECT_EQ(r.frames[3].time, 2);  // the stoppage's show keeps the time
  EXPECT_DOUBLE_EQ(r.frames[3].ball.x, 3.0138);
  EXPECT_EQ(P(r.frames[3], Side::kLeft, 2).state, 0u);
}

// what() of the ReplayError text throws, checked to be one line
std::string ErrorOf(const std::string& text, const std::string& path = "x.rcg") {
  try {
    ReadReplay(text, path);
  } catch (const ReplayError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error for " << text.substr(0, 60);
  return "";
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string Join(const std::vector<std::string>& lines, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

TEST(ReadReplayTest, Errors) {
  const std::string sample = ReadFile(Data("breakaway-sample.rcg"));
  const std::vector<std::string> lines = Lines(sample);
  ASSERT_EQ(lines.size(), 180u);

  EXPECT_EQ(ErrorOf(""),
            "x.rcg:1: not a game log: the file is empty (expected ULG5, ULG6 or a JSON log)");
  EXPECT_EQ(ErrorOf("hello world\nmore\n"),
            "x.rcg:1: not a game log: it starts with 'hello world' (expected ULG5, ULG6 or a "
            "JSON log)");
  EXPECT_EQ(ErrorOf(std::string("ULG\x03\x00\x01\x02\xff", 8)),
            "x.rcg:1: unsupported game log version 3 (imbbop reads ULG5, ULG6 and JSON logs)");
  EXPECT_EQ(ErrorOf("ULG7\n" + Join(lines, 180).substr(5)),
            "x.rcg:1: unsupported game log version 7 (imbbop reads ULG5, ULG6 and JSON logs)");
  EXPECT_EQ(ErrorOf("ULG4\n(show 1 ((b) 0 0 0 0))\n"),
            "x.rcg:1: unsupported game log version 4 (imbbop reads ULG5, ULG6 and JSON logs)");
  EXPECT_EQ(ErrorOf("ULG6\n(playmode 1 play_on)\n"), "x.rcg: no (show ...) in the log");

  // a file cut in the middle of its line 100, a show
  ASSERT_EQ(lines[99].rfind("(show ", 0), 0u);
  const std::string cut = Join(lines, 99) + lines[99].substr(0, lines[99].size() / 2);
  EXPECT_EQ(ErrorOf(cut), "x.rcg:100: truncated show line");
  // ... and cut right after a player's closing parenthesis
  const std::string cut2 = Join(lines, 99) + lines[99].substr(0, lines[99].find(")) ((l 3)") + 2);
  EXPECT_EQ(ErrorOf(cut2), "x.rcg:100: truncated show line");
  // a header line cut short
  EXPECT_EQ(ErrorOf("ULG6\n" + lines[1].substr(0, 300)), "x.rcg:2: truncated server_param line");

  // a value that is not a number, on line 26: (show 2 ((b) 2.5768 ...
  std::vector<std::string> bad = lines;
  ASSERT_EQ(bad[25].rfind("(show 2 ((b) 2.5768 ", 0), 0u);
  bad[25].replace(13, 6, "2.5x68");
  EXPECT_EQ(ErrorOf(Join(bad, bad.size())), "x.rcg:26: ball x '2.5x68' is not a number");
  bad = lines;
  bad[25].replace(13, 6, "nan");
  EXPECT_NE(ErrorOf(Join(bad, bad.size())).find("x.rcg:26: ball x "), std::string::npos);
  bad = lines;
  bad[25].replace(13, 6, "1e9");
  EXPECT_EQ(ErrorOf(Join(bad, bad.size())), "x.rcg:26: ball x 1e9 is out of range (beyond 1000)");
  bad = lines;
  bad[25].replace(bad[25].find("0x3"), 3, "0xg");
  EXPECT_EQ(ErrorOf(Join(bad, bad.size())),
            "x.rcg:26: show: player l 1 state '0xg' is not a hexadecimal integer");

  // JSON: truncated, a value not a number, too deep
  const std::vector<std::string> js = Lines(ReadFile(Data("small.json")));
  ASSERT_EQ(js[14].rfind("{\"show\"", 0), 0u);
  EXPECT_EQ(ErrorOf(Join(js, 14) + js[14].substr(0, 500), "x.json"),
            "x.json:15: truncated show entry");
  EXPECT_EQ(ErrorOf(Join(js, js.size() - 1), "x.json"),
            "x.json:" + std::to_string(js.size() - 1) +
                ": truncated JSON log: it ends before its closing ']'");
  std::vector<std::string> jbad = js;
  jbad[14].replace(jbad[14].find("\"x\":1.6"), 7, "\"x\":\"a\"");
  EXPECT_EQ(ErrorOf(Join(jbad, jbad.size()), "x.json"),
            "x.json:15: show: ball \"x\" is not a number");
  EXPECT_NE(ErrorOf("[\n{\"a\":" + std::string(100000, '['), "x.json")
                .find("x.json:2: JSON nested deeper than"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[\n{\"show\":{\"time\":1,}}\n]\n", "x.json").find("x.json:2: not a JSON"),
            std::string::npos);
}

// Cut at every few bytes and with random bytes changed, the parser reads or throws ReplayError,
// never anything else.
TEST(ReadReplayTest, DamagedInputIsAnErrorNeverACrash) {
  for (const std::string name : {"breakaway-sample.rcg", "small.json", "small-ulg5.rcg"}) {
    const std::string text = ReadFile(Data(name));
    std::mt19937 rng(42);
    const auto attempt = [&](const std::string& t) {
      try {
        const Replay r = ReadReplay(t, name);
        EXPECT_FALSE(r.frames.empty());
      } catch (const ReplayError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      }
    };
    const std::size_t step = std::max<std::size_t>(1, text.size() / 250);
    for (std::size_t n = 0; n < text.size(); n += step) attempt(text.substr(0, n));
    std::uniform_int_distribution<std::size_t> at(0, text.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 250; ++i) {
      std::string t = text;
      for (int k = 0; k < 3; ++k) t[at(rng)] = static_cast<char>(byte(rng));
      attempt(t);
    }
  }
}

TEST(ReplayToJsonTest, Sample) {
  const std::string path = Data("breakaway-sample.rcg");
  const Replay r = ReadReplay(ReadFile(path), path);
  const nlohmann::json trial = {{"outcome", "goal"}};
  const nlohmann::json j = ReplayToJson(r, nullptr, trial);
  const std::size_t n = 150, np = 2;  // l 1 and r 1 are the only slots in the game
  EXPECT_EQ(j.at("n"), n);
  EXPECT_EQ(j.at("title"), "breakaway-sample.rcg");
  EXPECT_EQ(j.at("log_format"), "ULG6");
  EXPECT_EQ(j.at("teams"), nlohmann::json::array({"Striker", "Keeper"}));
  EXPECT_EQ(j.at("modes"), nlohmann::json::array({"kick_off_l", "play_on", "free_kick_r"}));
  EXPECT_DOUBLE_EQ(j.at("field").at("goal_width").get<double>(), 14.02);
  EXPECT_EQ(j.at("time").size(), n);
  EXPECT_EQ(j.at("mode").size(), n);
  EXPECT_EQ(j.at("score").size(), 2 * n);
  EXPECT_EQ(j.at("ball").size(), 4 * n);
  ASSERT_EQ(j.at("players").size(), np);
  EXPECT_EQ(j.at("players")[0], (nlohmann::json{{"side", "l"}, {"unum", 1}}));
  EXPECT_EQ(j.at("players")[1], (nlohmann::json{{"side", "r"}, {"unum", 1}}));
  EXPECT_EQ(j.at("state").size(), n * np);
  EXPECT_EQ(j.at("pos").size(), 2 * n * np);
  EXPECT_EQ(j.at("body").size(), n * np);
  EXPECT_EQ(j.at("neck").size(), n * np);
  EXPECT_EQ(j.at("stamina").size(), n * np);
  EXPECT_TRUE(j.at("annotations").is_null());
  EXPECT_EQ(j.at("trial"), trial);
  // frame 1 is (show 2 ...): ball 2.5768 -0.0647 2.4221 -0.0608, r 1 at 40.6053 -0.0071
  EXPECT_DOUBLE_EQ(j.at("ball")[4 * 1 + 0].get<double>(), 2.5768);
  EXPECT_DOUBLE_EQ(j.at("ball")[4 * 1 + 3].get<double>(), -0.0608);
  EXPECT_EQ(j.at("time")[1], 2);
  EXPECT_EQ(j.at("state")[1 * np + 0], 3);
  EXPECT_DOUBLE_EQ(j.at("pos")[2 * (1 * np + 1)].get<double>(), 40.6053);
  EXPECT_DOUBLE_EQ(j.at("pos")[2 * (1 * np + 1) + 1].get<double>(), -0.0071);
  EXPECT_DOUBLE_EQ(j.at("stamina")[1 * np + 1].get<double>(), 7945.0);
  // frame 49 is (show 50 ...): the catch, body -139.474, mode free_kick_r
  EXPECT_EQ(j.at("state")[49 * np + 1], 0x19);
  EXPECT_DOUBLE_EQ(j.at("body")[49 * np + 1].get<double>(), -139.474);
  EXPECT_EQ(j.at("modes")[j.at("mode")[49].get<std::size_t>()], "free_kick_r");
}

TEST(ReplayToJsonTest, FullGameIsFast) {
  Replay r;
  r.modes = {"play_on"};
  r.frames.resize(6000);
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    ReplayFrame& f = r.frames[i];
    f.time = static_cast<int>(i);
    for (std::size_t s = 0; s < f.players.size(); ++s) {
      f.players[s].state = kStateStand;
      f.players[s].pos = {0.123456 * static_cast<double>(s),
                          -0.654321 * static_cast<double>(i % 50)};
      f.players[s].body = 12.34567;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json j = ReplayToJson(r, nullptr, nullptr);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(j.at("state").size(), 6000u * 22u);
  EXPECT_DOUBLE_EQ(j.at("pos")[2].get<double>(), 0.1235);
  EXPECT_DOUBLE_EQ(j.at("body")[0].get<double>(), 12.346);
  EXPECT_TRUE(j.at("trial").is_null());
  EXPECT_LT(seconds, 1.0);
  std::printf("ReplayToJson of 6000 frames x 22 players: %.3f s\n", seconds);
}

}  // namespace
}  // namespace imbbop::io
