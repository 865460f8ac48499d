#include "imbbop/io/server_conf.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "imbbop/sim/server_real.h"

namespace imbbop::io {
namespace {

namespace fs = std::filesystem;

const std::string kData = IMBBOP_TEST_DATA;
const std::string kServerConf = kData + "/conf/server.conf";
const std::string kPlayerConf = kData + "/conf/player.conf";

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// every field of a and b equal, each named on failure
void ExpectSameParams(const Params& a, const Params& b) {
  for (const ParamInfo& info : Params::Table()) {
    EXPECT_EQ(a.*info.member, b.*info.member) << info.name;
  }
  EXPECT_EQ(a.noise_model, b.noise_model);
  EXPECT_EQ(a.omni_dash, b.omni_dash);
  EXPECT_EQ(a.profile, b.profile);
  EXPECT_EQ(a.other, b.other);
}

// ApplyConfText's ConfError message for text, or "" if it applied
std::string ConfErrorOf(const std::string& text, const std::string& source = "bad.conf") {
  Params p;
  std::vector<std::string> warnings;
  try {
    ApplyConfText(text, source, p, warnings);
  } catch (const ConfError& e) {
    return e.what();
  }
  return "";
}

// The `prefix::name = value` lines of an rcssserver conf file, read independently of the parser
// under test (the real files have one per line, and only /* */ comments on lines of their own).
std::map<std::string, std::string> RawEntries(const std::string& path) {
  std::map<std::string, std::string> out;
  std::istringstream in(ReadAll(path));
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (line.rfind("server::", 0) != 0 && line.rfind("player::", 0) != 0) continue;
    if (eq == std::string::npos) continue;
    out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

// a fresh temporary directory per test, removed afterwards
class ServerConfFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "imbbop_conf_test_XXXXXX").string();
    ASSERT_NE(mkdtemp(templ.data()), nullptr);
    dir_ = templ;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// reading rcssserver's own files

TEST(ServerConfTest, RealFilesGiveTheRcss19DefaultsWithoutWarnings) {
  Params p = Params::Era1999();  // start elsewhere so that every value must come from the files
  std::vector<std::string> warnings;
  ApplyConfFile(kServerConf, p, warnings);
  ApplyConfFile(kPlayerConf, p, warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();

  const Params d = Params::Rcss19();
  const auto raw = RawEntries(kServerConf);
  for (const ParamInfo& info : Params::Table()) {
    EXPECT_EQ(p.*info.member, d.*info.member) << info.name;
    const auto it = raw.find("server::" + std::string(info.name));
    ASSERT_NE(it, raw.end()) << info.name << " is not in server.conf";
    double file_value = 0;
    if (it->second == "true") {
      file_value = 1;
    } else if (it->second == "false") {
      file_value = 0;
    } else {
      file_value = *ServerReal(it->second);  // as the server reads its file
    }
    EXPECT_EQ(p.*info.member, file_value) << info.name << " = " << it->second;
  }
  // the profile's non-server settings are untouched by the files
  EXPECT_EQ(p.profile, "era1999");
  EXPECT_FALSE(p.omni_dash);
}

TEST(ServerConfTest, RealFilesKeepEveryOtherKeyAsWritten) {
  Params p;
  std::vector<std::string> warnings;
  ApplyConfFile(kServerConf, p, warnings);
  ApplyConfFile(kPlayerConf, p, warnings);
  auto raw = RawEntries(kServerConf);
  for (const auto& [k, v] : RawEntries(kPlayerConf)) raw[k] = v;
  std::size_t expected = 0;
  for (const auto& [key, value] : raw) {
    if (key.rfind("server::", 0) == 0 && Params::Find(key.substr(8)) != nullptr) continue;
    ++expected;
    bool found = false;
    for (const auto& [k, v] : p.other) {
      if (k == key) {
        EXPECT_EQ(v, value) << key;
        found = true;
      }
    }
    EXPECT_TRUE(found) << key;
  }
  EXPECT_EQ(p.other.size(), expected);
  // 91 server keys imbbop does not simulate (the time, offside, tackle, penalty, illegal
  // defence, keepaway, goal-kick and start-goal ones are Params) and 30 player keys
  EXPECT_EQ(p.other.size(), 91u + 30u);
  EXPECT_EQ(p.other.front(), (std::pair<std::string, std::string>{"server::version", "'19.0.0'"}));
}

// ---------------------------------------------------------------------------------------------
// syntax

TEST(ServerConfTest, RealFilesHaveNoEffectlessValues) {
  // rcssserver 19's own files set every kept key to its default: nothing to warn about, over
  // either profile
  for (const Params& base : {Params::Rcss19(), Params::Era1999()}) {
    Params p = base;
    std::vector<std::string> warnings;
    ApplyConfFile(kServerConf, p, warnings);
    ApplyConfFile(kPlayerConf, p, warnings);
    ASSERT_GT(p.other.size(), 120u);
    const std::vector<std::string> w = UnsimulatedWarnings(p, base);
    EXPECT_TRUE(w.empty()) << base.profile << ": " << w.front();
  }
}

TEST(ServerConfTest, UnsimulatedValuesAreWarnings) {
  const Params base = Params::Era1999();
  Params p = base;
  std::vector<std::string> warnings;
  // a simulated parameter changed: no warning
  ApplyOption("server::ball_decay", "0.9", "--set", p, warnings);
  EXPECT_TRUE(UnsimulatedWarnings(p, base).empty());
  // every unsimulated one, named with its reason
  for (const UnsimulatedParam& u : kUnsimulatedParams) {
    Params q = base;
    const ParamInfo* info = Params::Find(u.name);
    ASSERT_NE(info, nullptr) << u.name;
    q.*(info->member) = q.*(info->member) + 1;
    const std::vector<std::string> w = UnsimulatedWarnings(q, base);
    ASSERT_EQ(w.size(), 1u) << u.name;
    EXPECT_EQ(w[0].rfind("server::" + std::string(u.name) + " = ", 0), 0u) << w[0];
    EXPECT_NE(w[0].find("is not simulated (" + std::string(u.reason) + "); it has no effect"),
              std::string::npos)
        << w[0];
  }
  // kept keys against rcssserver 19's defaults, in any spelling of the same value
  Params k = base;
  ApplyOption("server::text_logging", "on", "--set", k, warnings);      // default true
  ApplyOption("server::port", "6000.0", "--set", k, warnings);          // default 6000
  ApplyOption("server::game_log_dir", "\"./\"", "--set", k, warnings);  // default './'
  ApplyOption("server::version", "'17.0.0'", "--set", k, warnings);     // never warned
  EXPECT_TRUE(UnsimulatedWarnings(k, base).empty()) << UnsimulatedWarnings(k, base).front();
  ApplyOption("server::text_logging", "false", "--set", k, warnings);
  ApplyOption("player::pt_max", "3", "--set", k, warnings);
  EXPECT_EQ(UnsimulatedWarnings(k, base),
            (std::vector<std::string>{
                "server::text_logging = false is not simulated (rcssserver 19's default is true); "
                "it has no effect",
                "player::pt_max = 3 is not simulated (rcssserver 19's default is 1); it has no "
                "effect"}));
  // beyond max_named: one line counts the rest
  const std::vector<std::string> few = UnsimulatedWarnings(k, base, 1);
  ASSERT_EQ(few.size(), 2u);
  EXPECT_EQ(few[1].rfind("and 1 more parameter that", 0), 0u) << few[1];
}

TEST(ServerConfTest, CommentsBlankLinesAndValueForms) {
  const std::string text =
      "/* header */\r\n"
      "\n"
      "   # a comment with 'quotes' and server::ball_decay = 2\n"
      "// another comment\n"
      "/* a block comment\n"
      "   server::ball_decay = 5\n"
      "   over three lines */\n"
      "server::ball_decay = 0.9   # trailing comment\n"
      "\tserver::ball_rand=0.01\t// trailing comment\n"
      "server::player_rand = +0.2 /* trailing block */\n"
      "/* before */ server::kick_rand = 1e-2\n"
      "server::back_passes = false\n"
      "server::free_kick_faults = 0\n"
      "server::half_time = true\n"
      "server::coach_msg_file = 'a # b /* c'\n"
      "server::game_log_dir = \"/tmp/x y\"\n"
      "server::port = 6000\n"
      "server::port = 7000\r\n"
      "player::player_types = 1";  // no newline at the end
  Params p;
  std::vector<std::string> warnings;
  ApplyConfText(text, "t.conf", p, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(p.ball_decay, 0.9);
  EXPECT_EQ(p.ball_rand, 0.01);
  EXPECT_EQ(p.player_rand, 0.2);
  EXPECT_EQ(p.kick_rand, 0.01);
  EXPECT_EQ(p.back_passes, 0.0);
  EXPECT_EQ(p.free_kick_faults, 0.0);
  EXPECT_EQ(p.half_time, 1.0);
  const std::vector<std::pair<std::string, std::string>> other = {
      {"server::coach_msg_file", "'a # b /* c'"},
      {"server::game_log_dir", "\"/tmp/x y\""},
      {"server::port", "7000"},  // the later value replaces the earlier one
      {"player::player_types", "1"},
  };
  EXPECT_EQ(p.other, other);
}

TEST(ServerConfTest, EmptyTextChangesNothing) {
  Params p;
  std::vector<std::string> warnings;
  ApplyConfText("", "empty.conf", p, warnings);
  ApplyConfText("\n\n# only comments\n/* */\n", "empty.conf", p, warnings);
  EXPECT_TRUE(warnings.empty());
  ExpectSameParams(p, Params::Rcss19());
}

TEST(ServerConfTest, UnknownKeysWarnWithFileAndLine) {
  Params p;
  std::vector<std::string> warnings{"earlier"};
  ApplyConfText(
      "# one\n"
      "server::foo = 1\n"
      "player::ball_decay = 0.5\n"  // a server parameter under the player prefix
      "server::player_types = 3\n"  // a player parameter under the server prefix
      "coach::bar = 'x'\n",
      "x.conf", p, warnings);
  const std::vector<std::string> expected = {
      "earlier",
      "x.conf:2: unknown key 'server::foo' (ignored)",
      "x.conf:3: unknown key 'player::ball_decay' (ignored)",
      "x.conf:4: unknown key 'server::player_types' (ignored)",
      "x.conf:5: unknown key 'coach::bar' (ignored)",
  };
  EXPECT_EQ(warnings, expected);
  ExpectSameParams(p, Params::Rcss19());
}

TEST(ServerConfTest, MalformedLinesNameFileLineAndKey) {
  struct Case {
    std::string line;
    std::string key;
  };
  const Case cases[] = {
      {"server::ball_decay 0.9", "server::ball_decay"},
      {"server::ball_decay = abc", "server::ball_decay"},
      {"server::ball_decay = -1", "server::ball_decay"},
      {"server::ball_decay = 1.5", "server::ball_decay"},
      {"server::player_speed_max = 0", "server::player_speed_max"},
      {"server::ball_decay =", "server::ball_decay"},
      {"server::ball_decay = 0.9 0.8", "server::ball_decay"},
      {"server::ball_decay = '0.9'", "server::ball_decay"},
      {"server::ball_decay = true", "server::ball_decay"},
      {"server::ball_decay = 1e999", "server::ball_decay"},
      {"server::ball_decay = nan", "server::ball_decay"},
      {"server::ball_decay = 0x1", "server::ball_decay"},
      {"server::ball_decay = +-1", "server::ball_decay"},
      {"server::back_passes = 2", "server::back_passes"},
      {"server::half_time = 2.5", "server::half_time"},
      {"server::version = '19", "server::version"},
      {"server::version = '19' x", "server::version"},
      {"server::version =", "server::version"},
      {"ball_decay = 0.9", "ball_decay"},
      {"server:: = 0.9", "server::"},
      {"garbage", "garbage"},
  };
  for (const Case& c : cases) {
    const std::string msg = ConfErrorOf("# comment\n\n" + c.line + "\n", "dir/bad.conf");
    EXPECT_EQ(msg.rfind("dir/bad.conf:3: ", 0), 0u) << c.line << " -> " << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.line << " -> " << msg;
  }
  EXPECT_EQ(ConfErrorOf("server::ball_decay = -1\n", "a.conf"),
            "a.conf:1: server::ball_decay = -1: must be in [0, 1]");
  EXPECT_EQ(ConfErrorOf("server::player_speed_max = 0\n", "a.conf"),
            "a.conf:1: server::player_speed_max = 0: must be > 0");
  EXPECT_EQ(ConfErrorOf("x\n/* open\n\n", "a.conf").rfind("a.conf:1: ", 0), 0u);
  EXPECT_EQ(ConfErrorOf("\n/* never closed\nserver::ball_decay = 0.5\n", "a.conf"),
            "a.conf:2: unterminated /* comment");
}

TEST(ServerConfTest, RelationsAreCheckedAfterTheWholeFile) {
  // minpower above maxpower is fine while the file raises maxpower later
  Params p;
  std::vector<std::string> warnings;
  ApplyConfText("server::minpower = 150\nserver::maxpower = 200\n", "ok.conf", p, warnings);
  EXPECT_EQ(p.minpower, 150.0);
  EXPECT_EQ(p.maxpower, 200.0);
  EXPECT_EQ(ConfErrorOf("server::minpower = 150\n", "r.conf"),
            "r.conf: minpower = 150: must be <= maxpower = 100");
}

TEST(ServerConfTest, AFailedFileChangesNothing) {
  Params p;
  std::vector<std::string> warnings;
  EXPECT_THROW(ApplyConfText("server::ball_decay = 0.5\nserver::foo = 1\nserver::port = 1\n"
                             "server::ball_rand = -1\n",
                             "f.conf", p, warnings),
               ConfError);
  EXPECT_TRUE(warnings.empty());
  ExpectSameParams(p, Params::Rcss19());
}

TEST_F(ServerConfFileTest, ApplyConfFileReadsFilesAndNamesThemInErrors) {
  Params p;
  std::vector<std::string> warnings;
  const std::string good = Write("good.conf", "server::ball_decay = 0.5\nserver::foo = 1\n");
  ApplyConfFile(good, p, warnings);
  EXPECT_EQ(p.ball_decay, 0.5);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], good + ":2: unknown key 'server::foo' (ignored)");

  const std::string bad = Write("bad.conf", "\n\n\nserver::ball_decay = abc\n");
  try {
    ApplyConfFile(bad, p, warnings);
    FAIL() << "no exception";
  } catch (const ConfError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":4: server::ball_decay: 'abc' is not a number");
  }

  const std::string missing = (dir_ / "missing.conf").string();
  try {
    ApplyConfFile(missing, p, warnings);
    FAIL() << "no exception";
  } catch (const ConfError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot read " + missing + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(ApplyConfFile(dir_.string(), p, warnings), ConfError);
  EXPECT_THROW(ApplyConfFile("/nonexistent", p, warnings), ConfError);
}

// ---------------------------------------------------------------------------------------------
// single options, as trace headers and the command line give them

TEST(ServerConfTest, ApplyOption) {
  Params p;
  std::vector<std::string> warnings;
  ApplyOption("server::ball_speed_max", "2.7", "trace", p, warnings);
  ApplyOption("server::catchable_area_l", "2.0", "trace", p, warnings);
  ApplyOption("server::free_kick_faults", "false", "trace", p, warnings);
  ApplyOption("player::player_types", "1", "trace", p, warnings);
  ApplyOption("server::synch_mode", "true", "trace", p, warnings);
  ApplyOption("server::game_log_dir", "./logs dir", "trace", p, warnings);
  ApplyOption("player::player_types", "2", "trace", p, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(p.ball_speed_max, 2.7);
  EXPECT_EQ(p.catchable_area_l, 2.0);
  EXPECT_EQ(p.free_kick_faults, 0.0);
  const std::vector<std::pair<std::string, std::string>> other = {
      {"player::player_types", "2"},
      {"server::synch_mode", "true"},
      {"server::game_log_dir", "./logs dir"},
  };
  EXPECT_EQ(p.other, other);

  ApplyOption("server::nosuch", "1", "trace", p, warnings);
  EXPECT_EQ(warnings, std::vector<std::string>{"trace: unknown key 'server::nosuch' (ignored)"});

  const Params before = p;
  try {
    ApplyOption("server::ball_decay", "-1", "trace", p, warnings);
    FAIL() << "no exception";
  } catch (const ConfError& e) {
    EXPECT_STREQ(e.what(), "trace: server::ball_decay = -1: must be in [0, 1]");
  }
  EXPECT_THROW(ApplyOption("server::ball_decay", "x", "trace", p, warnings), ConfError);
  EXPECT_THROW(ApplyOption("server::ball_decay", "", "trace", p, warnings), ConfError);
  EXPECT_THROW(ApplyOption("ball_decay", "0.5", "trace", p, warnings), ConfError);
  ExpectSameParams(p, before);
}

// ---------------------------------------------------------------------------------------------
// writing

TEST(ServerConfTest, FormatLooksLikeRcssserver) {
  const std::string text = FormatServerConf(Params::Rcss19());
  EXPECT_EQ(text.rfind("/* server Configuration file (imbbop profile rcss19) */\n", 0), 0u);
  EXPECT_NE(text.find("# server::ball_decay  (ball velocity kept per cycle)\n"
                      "server::ball_decay = 0.94\n\n"),
            std::string::npos);
  EXPECT_NE(text.find("\nserver::ball_speed_max = 3\n"), std::string::npos);
  EXPECT_NE(text.find("\nserver::back_passes = true\n"), std::string::npos);
  EXPECT_NE(text.find("\nserver::half_time = 300\n"), std::string::npos);
  EXPECT_NE(text.find("\nserver::stamina_capacity = 130600\n"), std::string::npos);
  EXPECT_NE(text.find("\nserver::min_dash_power = 0\n"), std::string::npos);
  for (const ParamInfo& info : Params::Table()) {
    EXPECT_NE(text.find("\nserver::" + std::string(info.name) + " = "), std::string::npos);
  }
  const std::string era = FormatServerConf(Params::Era1999());
  EXPECT_EQ(era.rfind("/* server Configuration file (imbbop profile era1999) */\n", 0), 0u);
  EXPECT_NE(era.find("\nserver::ball_speed_max = 2.7\n"), std::string::npos);
  EXPECT_NE(era.find("\nserver::stamina_capacity = -1\n"), std::string::npos);
}

TEST(ServerConfTest, FormatThenParseGivesBackTheSameParams) {
  for (const std::string& name : Params::ProfileNames()) {
    const Params original = Params::Profile(name);
    Params reread = Params::Profile(name);
    std::vector<std::string> warnings;
    ApplyConfText(FormatServerConf(original), "formatted", reread, warnings);
    EXPECT_TRUE(warnings.empty());
    ExpectSameParams(reread, original);

    // onto the other profile: every server parameter comes from the text
    Params onto = Params::Profile(name == "rcss19" ? "era1999" : "rcss19");
    ApplyConfText(FormatServerConf(original), "formatted", onto, warnings);
    for (const ParamInfo& info : Params::Table()) {
      EXPECT_EQ(onto.*info.member, original.*info.member) << info.name;
    }
  }

  // awkward values and kept keys survive too
  Params odd;
  std::vector<std::string> warnings;
  ApplyConfFile(kServerConf, odd, warnings);  // real other keys, quoted strings included
  odd.ball_decay = 0.1 + 0.2;
  odd.ball_rand = 1e-300;
  odd.wind_dir = -0.0;
  odd.stamina_max = 123456789.123456789;
  odd.player_size = 1.0 / 3.0;
  odd.maxpower = 1e17;
  odd.half_time = 1e15;
  odd.other.emplace_back("server::game_log_dir", "a b");  // unquoted with a space
  odd.other.emplace_back("server::team_l_start", "");
  Params reread;
  ApplyConfText(FormatServerConf(odd), "formatted", reread, warnings);
  EXPECT_TRUE(warnings.empty());
  for (const ParamInfo& info : Params::Table()) {
    EXPECT_EQ(reread.*info.member, odd.*info.member) << info.name;
  }
  // values that would not read back as one token are quoted
  auto expected_other = odd.other;
  expected_other.pop_back();
  expected_other.pop_back();
  for (auto& [k, v] : expected_other) {
    if (k == "server::game_log_dir") v = "'a b'";
    if (k == "server::team_l_start") v = "''";
  }
  EXPECT_EQ(reread.other, expected_other);
}

// ---------------------------------------------------------------------------------------------
// the imbbop params command

struct RunResult {
  int status = -1;
  std::string out, err;
};

class ParamsCliTest : public ServerConfFileTest {
 protected:
  RunResult Run(const std::string& args) {
    const std::string out = (dir_ / "out.txt").string();
    const std::string err = (dir_ / "err.txt").string();
    const std::string cmd =
        "'" + std::string(IMBBOP_BINARY) + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int raw = std::system(cmd.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = ReadAll(out);
    r.err = ReadAll(err);
    return r;
  }
};

std::size_t Lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST_F(ParamsCliTest, PrintsTheProfile) {
  const RunResult r = Run("params --profile era1999");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("server::ball_speed_max = 2.7\n"), std::string::npos);
  EXPECT_EQ(r.out, FormatServerConf(Params::Era1999()));

  const RunResult d = Run("params");
  EXPECT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(d.out, FormatServerConf(Params::Rcss19()));
}

TEST_F(ParamsCliTest, AppliesConfFilesAndSets) {
  const RunResult r = Run("params --profile era1999 --conf '" + kServerConf + "' --player-conf '" +
                          kPlayerConf + "' --set server::ball_decay=0.9 --set player::subs_max=5");
  EXPECT_EQ(r.status, 0) << r.err;
  // subs_max is kept, but nothing simulates it: a warning
  EXPECT_EQ(r.err,
            "imbbop: warning: player::subs_max = 5 is not simulated (rcssserver 19's default is "
            "3); it has no effect\n");
  Params expected = Params::Era1999();
  std::vector<std::string> warnings;
  ApplyConfFile(kServerConf, expected, warnings);
  ApplyConfFile(kPlayerConf, expected, warnings);
  ApplyOption("server::ball_decay", "0.9", "--set", expected, warnings);
  ApplyOption("player::subs_max", "5", "--set", expected, warnings);
  EXPECT_EQ(r.out, FormatServerConf(expected));
  EXPECT_NE(r.out.find("\nserver::ball_decay = 0.9\n"), std::string::npos);
}

TEST_F(ParamsCliTest, WarningsGoToStderr) {
  const std::string conf = Write("w.conf", "server::foo = 1\n");
  const RunResult r = Run("params --conf '" + conf + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, FormatServerConf(Params::Rcss19()));
  EXPECT_EQ(r.err, "imbbop: warning: " + conf + ":1: unknown key 'server::foo' (ignored)\n");
}

TEST_F(ParamsCliTest, BadInputExitsWithStatus2AndOneLine) {
  const std::string bad_conf = Write("bad.conf", "\nserver::ball_decay = -1\n");
  const std::string cases[] = {
      "params --profile nosuch",
      "params --conf /nonexistent",
      "params --player-conf /nonexistent",
      "params --conf '" + bad_conf + "'",
      "params --set server::ball_decay=-1",
      "params --set server::ball_decay",
      "params --set server::minpower=200",
      "params --set server::bar=2",  // a typed key must exist
      "params --profile",
  };
  for (const std::string& args : cases) {
    const RunResult r = Run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(Lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("imbbop: error: ", 0), 0u) << args << ": " << r.err;
  }
  EXPECT_NE(Run("params --profile nosuch")
                .err.find("unknown profile 'nosuch' (known: rcss19, "
                          "era1999)"),
            std::string::npos);
  EXPECT_NE(Run("params --conf /nonexistent").err.find("/nonexistent"), std::string::npos);
  EXPECT_NE(Run("params --conf '" + bad_conf + "'").err.find(bad_conf + ":2: server::ball_decay"),
            std::string::npos);
}

TEST_F(ParamsCliTest, HelpDescribesTheOptions) {
  const RunResult r = Run("params --help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--profile", "--conf", "--player-conf", "--set"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace
}  // namespace imbbop::io
