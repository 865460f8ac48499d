// imbbop params output reads back: kept values with quotes, comment markers and spaces are
// written so that --conf of the output gives the same values; a value with a newline or another
// control character (which would inject a line) is an input error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../test_util.h"
#include "imbbop/io/server_conf.h"
#include "imbbop/sim/params.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using test::Fresh;
using test::ReadFile;
using test::RunImbbop;

// hostile values of a key the simulator keeps as read (server::log_date_format)
const std::vector<std::string> kHostile = {
    "it's",       "say \"hi\"", "'a'b'",     "\"x",        "x'",          "a#b",   "a//b",
    "/*c*/",      "a b",        "'in # one'", "\"it's\"",  "'say \"hi\"'", "a\tb",  "=",
    "server::ball_decay = 0.1", "''",       "%Y%m%d-"};

TEST(ParamsRoundTrip, HostileKeptValuesReadBackAsThemselves) {
  for (const std::string& v : kHostile) {
    Params p = Params::Profile("rcss19");
    std::vector<std::string> warnings;
    io::ApplyOption("server::log_date_format", v, "--set", p, warnings);
    const std::string text = io::FormatServerConf(p);
    Params q = Params::Profile("rcss19");
    ASSERT_NO_THROW(io::ApplyConfText(text, "out.conf", q, warnings)) << v << "\n" << text;
    // the same output again: nothing was lost or added
    EXPECT_EQ(io::FormatServerConf(q), text) << v;
    EXPECT_EQ(q.ball_decay, p.ball_decay) << v;
  }
}

TEST(ParamsRoundTrip, AValueWithAControlCharacterOrBothQuotesIsAnInputError) {
  for (const std::string& v :
       {std::string("x\nserver::ball_decay = 0.1"), std::string("a\rb"), std::string("\x1b[31m"),
        std::string("a\x7f"), std::string("a'b\"c")}) {
    Params p = Params::Profile("rcss19");
    std::vector<std::string> warnings;
    EXPECT_THROW(io::ApplyOption("server::log_date_format", v, "--set", p, warnings),
                 io::ConfError)
        << v;
    EXPECT_TRUE(p.other.empty() || p.other.front().second.find('\n') == std::string::npos);
  }
}

TEST(ParamsCli, OutputReadsBackThroughConf) {
  const fs::path dir = Fresh("params");
  fs::create_directories(dir);
  for (const char* v : {"it's", "say \"hi\"", "a#b c", "'a'b'"}) {
    // the value through a file, so that the shell does not interpret it
    std::ofstream(dir / "value") << "server::log_date_format=" << v;
    const std::string set = "--set \"$(cat " + (dir / "value").string() + ")\"";
    const test::CliResult first = RunImbbop("params " + set);
    ASSERT_EQ(first.rc, 0) << v << first.err;
    std::ofstream(dir / "out.conf") << first.out;
    const test::CliResult again = RunImbbop("params --conf " + (dir / "out.conf").string());
    ASSERT_EQ(again.rc, 0) << v << again.err;
    EXPECT_EQ(again.out, first.out) << v;
  }
}

TEST(ParamsCli, ANewlineInASetValueIsOneLineErrorNotAnInjectedLine) {
  const fs::path dir = Fresh("params");
  fs::create_directories(dir);
  std::ofstream(dir / "value") << "server::log_date_format=x\nserver::ball_decay = 0.1";
  const test::CliResult r =
      RunImbbop("params --set \"$(cat " + (dir / "value").string() + ")\"");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_EQ(r.out.find("server::ball_decay = 0.1\n"), std::string::npos);
  EXPECT_EQ(test::Lines(r.err).size(), 1u) << r.err;
}

}  // namespace
}  // namespace imbbop
