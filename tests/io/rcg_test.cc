// The .rcg writer: file layout, shows that read back to the world written, flags, and the
// .tmp-then-rename life cycle.
#include "imbbop/io/rcg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "imbbop/io/server_conf.h"
#include "imbbop/sim/step.h"
#include "small_game.h"

namespace imbbop::io {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("imbbop_rcg_test_" + name + ".rcg");
  fs::remove(p);
  fs::remove(p.string() + ".tmp");
  return p.string();
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// The most digits after a decimal point anywhere in s.
int MaxDecimals(const std::string& s) {
  int most = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '.') continue;
    int n = 0;
    while (i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '9') ++n, ++i;
    most = std::max(most, n);
  }
  return most;
}

// A parsed s-expression: an atom, or a list of nodes.
struct Node {
  std::string atom;
  std::vector<Node> kids;
  const Node& operator[](std::size_t i) const { return kids.at(i); }
  double num(std::size_t i) const { return std::stod(kids.at(i).atom); }
};

Node ParseNode(const std::string& s, std::size_t& i) {
  while (i < s.size() && s[i] == ' ') ++i;
  Node n;
  if (s.at(i) == '(') {
    ++i;
    while (true) {
      while (i < s.size() && s[i] == ' ') ++i;
      if (s.at(i) == ')') {
        ++i;
        return n;
      }
      n.kids.push_back(ParseNode(s, i));
    }
  }
  while (i < s.size() && s[i] != ' ' && s[i] != '(' && s[i] != ')') n.atom += s[i++];
  return n;
}

Node Parse(const std::string& s) {
  std::size_t i = 0;
  Node n = ParseNode(s, i);
  EXPECT_EQ(i, s.size()) << "trailing text in " << s.substr(0, 60);
  return n;
}

// The show lines of a log.
std::vector<std::string> Shows(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& l : lines) {
    if (StartsWith(l, "(show ")) out.push_back(l);
  }
  return out;
}

// A small game: a striker kicks off and runs, the goalie steps out, a second left player
// walks; every cycle is written and the worlds are kept for comparison.
struct Game {
  Params params = Params::Rcss19();
  std::vector<World> written;

  void Run(RcgWriter& out) {
    test::PlaySmallGame(params, [&](const World& w) {
      out.Write(w);
      written.push_back(w);
    });
  }
};

TEST(RcgWriterTest, FileLayout) {
  const std::string path = TempPath("layout");
  Game g;
  {
    RcgWriter out(path, g.params, "Striker", "Keeper");
    g.Run(out);
    out.Close();
  }
  const std::vector<std::string> lines = ReadLines(path);
  ASSERT_GT(lines.size(), 21u);
  EXPECT_EQ(lines[0], "ULG6");
  int server = 0, player = 0, types = 0;
  for (const std::string& l : lines) {
    server += StartsWith(l, "(server_param ");
    player += StartsWith(l, "(player_param ");
    if (StartsWith(l, "(player_type ")) {
      EXPECT_TRUE(StartsWith(l, "(player_type (id " + std::to_string(types) + ")")) << l;
      ++types;
    }
  }
  EXPECT_EQ(server, 1);
  EXPECT_EQ(player, 1);
  EXPECT_EQ(types, 18);
  EXPECT_TRUE(StartsWith(lines[1], "(server_param "));
  EXPECT_TRUE(StartsWith(lines[2], "(player_param "));
  EXPECT_TRUE(StartsWith(lines[3], "(player_type (id 0)"));

  const std::vector<std::string> shows = Shows(lines);
  ASSERT_EQ(shows.size(), g.written.size());
  for (const std::string& s : shows) {
    const Node show = Parse(s);
    ASSERT_EQ(show.kids.size(), 2u + 1u + 22u) << s.substr(0, 80);
    EXPECT_EQ(show[0].atom, "show");
    EXPECT_EQ(show[2][0][0].atom, "b");
    for (int slot = 0; slot < kMaxPlayers; ++slot) {
      const Node& p = show[3 + slot];
      ASSERT_EQ(p.kids.size(), 13u);
      EXPECT_EQ(p[0][0].atom, slot < kTeamSize ? "l" : "r");
      EXPECT_EQ(p[0][1].atom, std::to_string(slot % kTeamSize + 1));
      EXPECT_EQ(p[1].atom, "0");  // player type
      EXPECT_EQ(p[9][0].atom, "v");
      EXPECT_EQ(p[10][0].atom, "fp");
      EXPECT_EQ(p[11][0].atom, "s");
      EXPECT_EQ(p[11].kids.size(), 5u);
      EXPECT_EQ(p[12][0].atom, "c");
      EXPECT_EQ(p[12].kids.size(), 13u);  // 12 counters, as rcssserver 19 writes them
    }
  }
  // nothing prints a negative zero or more decimals than rcssserver does
  for (const std::string& s : shows) {
    EXPECT_EQ(s.find(" -0 "), std::string::npos);
    EXPECT_LE(MaxDecimals(s), 4) << s.substr(0, 80);
  }
}

TEST(RcgWriterTest, ShowsReadBackToTheWorldsWritten) {
  const std::string path = TempPath("readback");
  Game g;
  {
    RcgWriter out(path, g.params, "Striker", "Keeper");
    g.Run(out);
    out.Close();
  }
  const std::vector<std::string> shows = Shows(ReadLines(path));
  ASSERT_EQ(shows.size(), g.written.size());
  for (std::size_t i = 0; i < shows.size(); ++i) {
    const World& w = g.written[i];
    const Node show = Parse(shows[i]);
    EXPECT_EQ(show[1].atom, std::to_string(w.time));
    const Node& b = show[2];
    EXPECT_NEAR(b.num(1), w.ball.pos.x, 1e-4);
    EXPECT_NEAR(b.num(2), w.ball.pos.y, 1e-4);
    EXPECT_NEAR(b.num(3), w.ball.vel.x, 1e-4);
    EXPECT_NEAR(b.num(4), w.ball.vel.y, 1e-4);
    for (int slot = 0; slot < kMaxPlayers; ++slot) {
      const Player& pl = w.players[slot];
      const Node& p = show[3 + slot];
      const unsigned long state = std::stoul(p[2].atom, nullptr, 0);
      const Node& stamina = p[11];
      const Node& counts = p[12];
      if (!pl.enabled) {
        // rcssserver's parking spot, fresh stamina
        EXPECT_EQ(p[2].atom, "0");
        EXPECT_EQ(p.num(3), -3.0 * (slot % kTeamSize + 1) * (slot < kTeamSize ? 1 : -1));
        EXPECT_EQ(p.num(4), -37.0);
        EXPECT_EQ(stamina.num(1), g.params.stamina_max);
        continue;
      }
      EXPECT_EQ(state & 0x1, 0x1u);
      EXPECT_EQ((state & 0x8) != 0, pl.goalie);
      EXPECT_EQ((state & 0x2) != 0, pl.kicked);
      EXPECT_NEAR(p.num(3), pl.pos.x, 1e-4) << "slot " << slot << " show " << i;
      EXPECT_NEAR(p.num(4), pl.pos.y, 1e-4);
      EXPECT_NEAR(p.num(5), pl.vel.x, 1e-4);
      EXPECT_NEAR(p.num(6), pl.vel.y, 1e-4);
      EXPECT_NEAR(p.num(7), pl.body, 1e-3);
      EXPECT_NEAR(p.num(8), pl.neck, 1e-3);
      EXPECT_NEAR(stamina.num(1), pl.stamina, 1e-2);
      EXPECT_NEAR(stamina.num(2), pl.effort, 1e-6);
      EXPECT_NEAR(stamina.num(3), pl.recovery, 1e-6);
      EXPECT_NEAR(stamina.num(4), pl.capacity, 1.0);
      EXPECT_EQ(counts.num(1), pl.counts.kick);
      EXPECT_EQ(counts.num(2), pl.counts.dash);
      EXPECT_EQ(counts.num(3), pl.counts.turn);
      EXPECT_EQ(counts.num(4), pl.counts.catch_);
      EXPECT_EQ(counts.num(5), pl.counts.move);
      EXPECT_EQ(counts.num(6), pl.counts.turn_neck);
    }
  }
  // the game did move things: the kick shows, the ball and the runners left their spots
  const Node kick = Parse(shows[2]);
  EXPECT_EQ(kick[3][2].atom, "0x3");  // stand | kick
  EXPECT_GT(Parse(shows.back())[2].num(1), 5.0);
  EXPECT_EQ(Parse(shows.back())[3 + SlotOf(Side::kRight, 1)][2].atom, "0x9");  // goalie
}

TEST(RcgWriterTest, PlaymodeAndTeamLinesWhenTheyChange) {
  const std::string path = TempPath("modes");
  Game g;
  {
    RcgWriter out(path, g.params, "Striker", "Keeper");
    g.Run(out);
    out.Close();
  }
  const std::vector<std::string> lines = ReadLines(path);
  std::vector<std::string> events;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (StartsWith(l, "(playmode ") || StartsWith(l, "(team ")) {
      events.push_back(l);
      // each is followed by the show of the same cycle (possibly after the other one)
      std::size_t j = i + 1;
      while (j < lines.size() && !StartsWith(lines[j], "(show ")) ++j;
      ASSERT_LT(j, lines.size());
      const std::string t = Parse(l)[1].atom;
      EXPECT_TRUE(StartsWith(lines[j], "(show " + t + " ")) << l << " then " << lines[j];
    }
  }
  const std::string after_kick = std::to_string(g.written[2].time);
  const std::string scored = std::to_string(g.written[8].time);
  const std::vector<std::string> expected = {
      "(playmode 0 before_kick_off)",
      "(team 0 Striker Keeper 0 0)",
      "(playmode 0 kick_off_l)",
      "(playmode " + after_kick + " play_on)",
      "(team " + scored + " Striker Keeper 1 0)",
  };
  EXPECT_EQ(events, expected);
}

TEST(RcgWriterTest, CatchFlag) {
  const std::string path = TempPath("catch");
  const Params params = Params::Rcss19();
  World w = MakeWorld(params, 3);
  const int goalie = SlotOf(Side::kRight, 1);
  AddPlayer(params, w, Side::kRight, 1, true, {45.0, 0.0}, 180.0);
  TrainerChangeMode(params, w, PlayMode::kPlayOn);
  TrainerMoveBall(w, {44.0, 0.0});
  {
    RcgWriter out(path, params, "L", "R");
    out.Write(w);
    ASSERT_TRUE(ApplyBody(params, w, goalie, BodyCommand::Catch(0.0)));
    Step(params, w);
    ASSERT_EQ(w.players[goalie].counts.catch_, 1);
    out.Write(w);
    Step(params, w);
    out.Write(w);
    out.Close();
  }
  const std::vector<std::string> shows = Shows(ReadLines(path));
  ASSERT_EQ(shows.size(), 3u);
  EXPECT_EQ(Parse(shows[0])[3 + goalie][2].atom, "0x9");
  EXPECT_EQ(Parse(shows[1])[3 + goalie][2].atom, "0x19");  // stand | goalie | catch
  EXPECT_EQ(Parse(shows[2])[3 + goalie][2].atom, "0x9");
}

TEST(RcgWriterTest, HeaderCarriesTheParams) {
  const std::string path = TempPath("params");
  Params params = Params::Era1999();
  std::vector<std::string> warnings;
  ApplyOption("server::use_offside", "false", "test", params, warnings);
  ApplyOption("server::game_log_dir", "'/tmp/my_logs'", "test", params, warnings);
  ApplyOption("server::port", "6100", "test", params, warnings);
  {
    RcgWriter out(path, params, "", "R");
    out.Write(MakeWorld(params, 1));
    out.Close();
  }
  const std::vector<std::string> lines = ReadLines(path);
  const Node server = Parse(lines.at(1));
  EXPECT_EQ(server[0].atom, "server_param");
  EXPECT_EQ(server.kids.size(), 1u + 202u);  // every key of rcssserver 19's line
  std::map<std::string, std::string> values;
  for (std::size_t i = 1; i < server.kids.size(); ++i) {
    ASSERT_EQ(server[i].kids.size(), 2u) << server[i][0].atom;
    values[server[i][0].atom] = server[i][1].atom;
  }
  for (const ParamInfo& info : Params::Table()) {
    ASSERT_TRUE(values.count(std::string(info.name))) << info.name;
    EXPECT_DOUBLE_EQ(std::stod(values[std::string(info.name)]), params.*(info.member)) << info.name;
  }
  EXPECT_EQ(values["ball_speed_max"], "2.7");
  EXPECT_EQ(values["use_offside"], "0");
  EXPECT_EQ(values["port"], "6100");
  EXPECT_EQ(values["coach_port"], "6001");  // kept from rcssserver 19
  // a quoted string from a server.conf is written in the log's double quotes
  EXPECT_EQ(values["game_log_dir"], "\"/tmp/my_logs\"");

  const Node type0 = Parse(lines.at(3));
  std::map<std::string, double> t0;
  for (std::size_t i = 1; i < type0.kids.size(); ++i) t0[type0[i][0].atom] = type0[i].num(1);
  EXPECT_EQ(t0["id"], 0.0);
  EXPECT_DOUBLE_EQ(t0["player_speed_max"], params.player_speed_max);
  EXPECT_DOUBLE_EQ(t0["stamina_inc_max"], params.stamina_inc_max);
  EXPECT_DOUBLE_EQ(t0["player_decay"], params.player_decay);
  EXPECT_DOUBLE_EQ(t0["inertia_moment"], params.inertia_moment);
  EXPECT_DOUBLE_EQ(t0["dash_power_rate"], params.dash_power_rate);
  EXPECT_DOUBLE_EQ(t0["player_size"], params.player_size);
  EXPECT_DOUBLE_EQ(t0["kickable_margin"], params.kickable_margin);
  EXPECT_DOUBLE_EQ(t0["kick_rand"], params.kick_rand);
  EXPECT_DOUBLE_EQ(t0["extra_stamina"], params.extra_stamina);
  EXPECT_DOUBLE_EQ(t0["effort_max"], params.effort_init);
  EXPECT_DOUBLE_EQ(t0["effort_min"], params.effort_min);
  EXPECT_DOUBLE_EQ(t0["kick_power_rate"], params.kick_power_rate);
  EXPECT_EQ(t0["catchable_area_l_stretch"], 1.0);
  EXPECT_EQ(t0["unum_far_length"], 20.0);  // kept from rcssserver 19

  // an empty team name is written as rcssserver writes it
  bool found = false;
  for (const std::string& l : lines) found = found || l == "(team 0 null R 0 0)";
  EXPECT_TRUE(found);
}

// rcssserver 19's own log, where it can be found (tests/data/rcg, or the shared reference copy).
std::string SamplePath() {
  for (const std::string& p :
       {std::string(IMBBOP_TEST_DATA) + "/rcg/breakaway-sample.rcg",
        std::string(IMBBOP_TEST_DATA) + "/../../../shared/rcss/rcg/breakaway-sample.rcg"}) {
    if (fs::exists(p)) return p;
  }
  return {};
}

TEST(RcgWriterTest, MatchesRcssserversOwnLog) {
  const std::string sample_path = SamplePath();
  if (sample_path.empty()) GTEST_SKIP() << "breakaway-sample.rcg not found";
  const std::vector<std::string> sample = ReadLines(sample_path);
  const std::string path = TempPath("sample");
  Params params = Params::Rcss19();
  params.kick_off_wait = 10;  // the sample's server ran with kick_off_wait 10
  // ... and one half, no extra time, no penalties (a breakaway drill's settings)
  params.nr_normal_halfs = 1;
  params.nr_extra_halfs = 0;
  params.penalty_shoot_outs = 0;
  World w = MakeWorld(params, 1);
  AddPlayer(params, w, Side::kLeft, 1, false, {-0.5, 0.0}, 0.0);
  AddPlayer(params, w, Side::kRight, 1, true, {40.0, 0.0}, 0.0);
  TrainerChangeMode(params, w, PlayMode::kKickOffLeft);
  w.time = 1;
  // the sample's players were placed with 52 and 50 moves
  w.players[0].counts.move = 52;
  w.players[SlotOf(Side::kRight, 1)].counts.move = 50;
  {
    RcgWriter out(path, params, "Striker", "Keeper");
    out.Write(w);
    out.Close();
  }
  const std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), 24u);
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i], sample.at(i)) << "line " << i;
}

TEST(RcgWriterTest, NoTmpAfterClose) {
  const std::string path = TempPath("close");
  const Params params = Params::Rcss19();
  RcgWriter out(path, params, "L", "R");
  out.Write(MakeWorld(params, 1));
  EXPECT_TRUE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(path));
  out.Close();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  out.Close();  // a second Close does nothing
  EXPECT_THROW(out.Write(MakeWorld(params, 1)), std::logic_error);
  EXPECT_TRUE(fs::exists(path));
}

TEST(RcgWriterTest, DestroyedWithoutCloseLeavesNothing) {
  const std::string path = TempPath("abandon");
  const Params params = Params::Rcss19();
  {
    RcgWriter out(path, params, "L", "R");
    World w = MakeWorld(params, 1);
    // enough cycles that part of the log has already gone to the file
    for (int i = 0; i < 600; ++i) {
      w.time = i;
      out.Write(w);
    }
    EXPECT_GT(fs::file_size(path + ".tmp"), 0u);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(RcgWriterTest, MovedWriterKeepsOneFile) {
  const std::string path = TempPath("moved");
  const Params params = Params::Rcss19();
  RcgWriter a(path, params, "L", "R");
  a.Write(MakeWorld(params, 1));
  RcgWriter b = std::move(a);
  b.Write(MakeWorld(params, 1));
  b.Close();
  EXPECT_EQ(Shows(ReadLines(path)).size(), 2u);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(RcgWriterTest, UnwritablePathThrowsWithThePath) {
  const std::string path = "/nonexistent-imbbop-dir/sub/game.rcg";
  try {
    RcgWriter out(path, Params::Rcss19(), "L", "R");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(RcgWriter("", Params::Rcss19(), "L", "R"), std::runtime_error);
}

TEST(RcgWriterTest, RenameFailureThrowsWithThePath) {
  // the final path is a non-empty directory: the .tmp is written, the rename fails
  const fs::path dir = TempPath("rename_target");
  fs::remove_all(dir);
  fs::create_directories(dir / "child");
  {
    RcgWriter out(dir.string(), Params::Rcss19(), "L", "R");
    out.Write(MakeWorld(Params::Rcss19(), 1));
    try {
      out.Close();
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir.string() + ".tmp"));
  fs::remove_all(dir);
}

TEST(RcgWriterTest, RejectsTeamNamesThatBreakTheLog) {
  const std::string path = TempPath("names");
  for (const char* bad : {"two words", "par(en", "quo\"te", "tab\there"}) {
    EXPECT_THROW(RcgWriter(path, Params::Rcss19(), bad, "R"), std::invalid_argument) << bad;
    EXPECT_THROW(RcgWriter(path, Params::Rcss19(), "L", bad), std::invalid_argument) << bad;
  }
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

}  // namespace
}  // namespace imbbop::io
