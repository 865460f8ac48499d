// Hardening (issue 8, items 2, 3, 6, 9, 10, 13): every bad input gives one escaped error line
// on stderr and exit 2 (or a correct result), never a signal, a hang or a silent wrong answer.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../test_util.h"

namespace {

namespace fs = std::filesystem;
using imbbop::test::CliResult;
using imbbop::test::Fresh;
using imbbop::test::Lines;
using imbbop::test::ReadFile;
using imbbop::test::RunImbbop;

// `PREFIX imbbop ARGS` run by sh (PREFIX: e.g. "ulimit -v 600000;"), at most 10 s, output captured
CliResult RunWith(const std::string& prefix, const std::string& args) {
  const fs::path out = Fresh("out");
  const fs::path err = Fresh("err");
  const std::string inner = prefix + " exec timeout 10 " + IMBBOP_BINARY + " " + args;
  std::string quoted = "'";
  for (const char c : inner) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string cmd =
      "sh -c " + quoted + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  return r;
}

// `imbbop ARGS` within 10 s
CliResult Cli(const std::string& args) { return RunWith("", args); }

// exit 2 with exactly one line on stderr, printable ASCII only, that contains needle
void ExpectOneErrorLine(const CliResult& r, const std::string& needle, const std::string& what) {
  EXPECT_EQ(r.rc, 2) << what << "\n" << r.err.substr(0, 2000);
  EXPECT_EQ(Lines(r.err).size(), 1u) << what << "\n" << r.err.substr(0, 2000);
  EXPECT_EQ(r.err.rfind("imbbop: error: ", 0), 0u) << what << "\n" << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find(needle), std::string::npos) << what << "\n" << r.err.substr(0, 2000);
  for (std::size_t i = 0; i + 1 < r.err.size(); ++i) {
    const auto c = static_cast<unsigned char>(r.err[i]);
    ASSERT_TRUE(c >= 0x20 && c < 0x7f) << what << ": byte " << static_cast<int>(c) << " at " << i;
  }
}

void ExpectBad(const std::string& args, const std::string& needle) {
  ExpectOneErrorLine(Cli(args), needle, args);
}

std::string WriteText(const std::string& stem, const std::string& text) {
  const fs::path p = Fresh(stem);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// --- item 2: budgets ---------------------------------------------------------------------------

TEST(HardeningCli, ReproduceBudgetsAreBoundedAndCheckedForOverflow) {
  const std::string out = " --no-sweep --profile rcss19 --out " + Fresh("budget").string();
  // 1000 x (2^63 - 1) wraps to a negative budget: it ran and exited 0
  ExpectBad("reproduce --cycles 1000 --scale 9223372036854775807" + out, "--scale");
  ExpectBad("reproduce --cycles 3074457345618258603 --scale 3" + out, "--cycles");
  // no upper bound: work items in proportion until bad_alloc
  ExpectBad("reproduce --cycles 9000000000000000000 --scale 1" + out, "--cycles must be <=");
  ExpectBad("reproduce --cycles 2147483648 --scale 1" + out, "--cycles must be <= 2147483647");
  ExpectBad("reproduce --cycles 1000 --sweep-cycles 9000000000000000000 --profile rcss19",
            "--sweep-cycles must be <=");
  // each budget within bounds, the whole run beyond the total-work bound
  ExpectBad("reproduce --cycles 2000000000 --scale 1 --profile rcss19 era1999 --sweep-cycles "
            "2000000000",
            "cycles in all");
  ExpectBad("breakaway --striker 'imbbop(margin=-3:3:1,steal=2:12:2)' --cycles 2147483647",
            "cycles in all");
}

// --- item 3: inputs are regular files of bounded size -----------------------------------------

TEST(HardeningCli, FifosAndDevicesAreRefusedAtOnce) {
  const fs::path fifo = Fresh("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string f = fifo.string();
  ExpectBad("params --conf " + f, "not a regular file");
  ExpectBad("params --player-conf " + f, "not a regular file");
  ExpectBad("breakaway --conf " + f + " --cycles 100", "not a regular file");
  ExpectBad("conformance " + f, "not a regular file");
  ExpectBad("params --conf /dev/zero", "not a regular file");
  ExpectBad("conformance /dev/zero", "not a regular file");
  ExpectBad("params --conf " + fs::temp_directory_path().string(), "is a directory");
}

TEST(HardeningCli, AConfLargerThanTheLimitIsRefused) {
  const fs::path big = Fresh("big.conf");
  {
    std::ofstream out(big, std::ios::binary);
    const std::string line = "# a comment line of a large file, repeated\n";
    for (std::size_t n = 0; n <= (std::size_t{16} << 20); n += line.size()) out << line;
  }
  ExpectBad("params --conf " + big.string(), "larger than the limit of 16777216 bytes");
}

// --- item 6: threads ---------------------------------------------------------------------------

TEST(HardeningCli, ThreadsAreBounded) {
  ExpectBad("breakaway --threads 100000 --cycles 100", "--threads must be in [1, 256]");
  ExpectBad("reproduce --threads 257 --cycles 100", "--threads must be in [1, 256]");
  ExpectBad("breakaway --threads 0 --cycles 100", "--threads must be in [1, 256]");
}

TEST(HardeningCli, ThreadsTheSystemCannotCreateAreDoneWithout) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a virtual memory limit does not go with AddressSanitizer";
#else
  // 126 strikers x 3 goalies: 378 work items and game logs, so 200 threads are asked for; with
  // 900 MB of address space most of their 8 MB stacks cannot be mapped (it was std::terminate)
  const std::string study =
      "breakaway --striker 'imbbop(margin=-3:3:1,steal=2:12:2)' --goalie all --cycles 10 ";
  const fs::path few = Fresh("few");
  const fs::path many = Fresh("many");
  const CliResult one = Cli(study + "--threads 1 --out " + few.string());
  ASSERT_EQ(one.rc, 0) << one.err;
  const CliResult r = RunWith("ulimit -v 900000;", study + "--threads 200 --out " + many.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(ReadFile(few / "breakaway.csv"), ReadFile(many / "breakaway.csv"));
  // the game logs, one thread per log: done with fewer threads, or (memory being short, the
  // stacks taking it all) one clear error line; never std::terminate's exit 134
  const CliResult g = RunWith("ulimit -v 900000;", study + "--threads 200 --rcg " +
                                                       Fresh("logs").string() + " --rcg-cycles 5");
  if (g.rc != 0) ExpectOneErrorLine(g, "--rcg", "game logs");
#endif
}

// --- item 9: one integer parser ----------------------------------------------------------------

TEST(HardeningCli, IntegerOptionsAreDecimalAndRangeChecked) {
  ExpectBad("demo --seed -1", "--seed: -1 is out of range [0, 18446744073709551615]");
  ExpectBad("demo --seed 99999999999999999999", "out of range");
  ExpectBad("reproduce --seed -1", "--seed: -1 is out of range");
  ExpectBad("reproduce --seed 99999999999999999999", "out of range");
  ExpectBad("breakaway --seed -1", "--seed -1 is out of range");
  ExpectBad("demo --seed 0x10", "'0x10' is not a whole number");
  ExpectBad("breakaway --cycles 0x10", "'0x10' is not a whole number");
  ExpectBad("reproduce --cycles 0x10", "'0x10' is not a whole number");
  ExpectBad("breakaway --seed 0x10", "'0x10' is not a whole number");
  ExpectBad("shot --ball 40,0 --goalie 50,0 --kicks 0x2", "'0x2' is not a whole number");
  ExpectBad("demo --cycles ' 5'", "not a whole number");
  ExpectBad("demo --cycles 100001", "out of range [1, 100000]");
  // a leading zero is decimal, not octal: 010 cycles are 10 (CLI11 read 8)
  const CliResult r = Cli("demo --cycles 010");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(Lines(r.out).size(), 12u) << r.out;
}

// --- item 10: input in messages escaped and shortened; warnings summarised --------------------

TEST(HardeningCli, InputInMessagesIsEscapedAndShortened) {
  const std::string esc =
      WriteText("esc.conf", std::string("server::ball_decay = \x1b[31mred\0x\n", 32));
  const CliResult e = Cli("params --conf " + esc);
  ExpectOneErrorLine(e, "'\\x1b[31mred\\x00x' is not a number", "escape");

  const std::string long_value = WriteText("long.conf", "server::ball_decay = " +
                                                            std::string(1000000, '9') + "x\n");
  const CliResult l = Cli("params --conf " + long_value);
  ExpectOneErrorLine(l, "...' is not a number", "long value");
  EXPECT_LT(l.err.size(), 300u);

  const std::string long_line = WriteText("line.conf", std::string(1000000, 'z') + "\n");
  const CliResult ll = Cli("params --conf " + long_line);
  ExpectOneErrorLine(ll, "zzz...", "long line");
  EXPECT_LT(ll.err.size(), 300u);

  ExpectBad("breakaway --striker \"$(printf 'x\\033[2J')\"", "'x\\x1b[2J'");
  ExpectBad("breakaway --set \"$(printf 'ball_decay=0.9\\nserver::x')\"", "\\x0a");
  ExpectBad("shot --ball \"$(printf '1\\0332')\" --goalie 50,0", "'1\\x1b2'");
}

TEST(HardeningCli, RepeatedUnknownKeysAreSummarised) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "server::no_such_key_" + std::to_string(i) + " = 1\n";
  const CliResult r = Cli("params --conf " + WriteText("unknown.conf", text));
  ASSERT_EQ(r.rc, 0) << r.err.substr(0, 2000);
  const auto lines = Lines(r.err);
  ASSERT_EQ(lines.size(), 11u) << r.err.substr(0, 2000);
  EXPECT_NE(lines[0].find("unknown key 'server::no_such_key_0'"), std::string::npos);
  EXPECT_NE(lines[10].find("and 4990 more unknown keys"), std::string::npos) << lines[10];
}

// --- item 13: the command line ----------------------------------------------------------------

TEST(HardeningCli, AnUnknownWordIsNamed) {
  ExpectBad("nope", "unknown subcommand 'nope' (see imbbop --help)");
  ExpectBad("--bogus", "unknown option '--bogus' (see imbbop --help)");
}

TEST(HardeningCli, AnEmptyDirectoryNameIsAnError) {
  ExpectBad("breakaway --cycles 100 --out ''", "--out: the name is empty");
  ExpectBad("breakaway --cycles 100 --rcg ''", "--rcg: the name is empty");
  ExpectBad("reproduce --cycles 100 --out ''", "--out: the name is empty");
}

TEST(HardeningCli, AProfileGivenTwiceIsAnError) {
  const fs::path dir = Fresh("twice");
  ExpectBad("reproduce --cycles 100 --profile rcss19 rcss19 --out " + dir.string(),
            "--profile: 'rcss19' is given twice");
  EXPECT_FALSE(fs::exists(dir));
}

TEST(HardeningCli, ReproduceRemovesTheDirectoriesOfAFailedRun) {
  // writes beyond 1 block fail (EFBIG, SIGXFSZ ignored): reproduce.json cannot be written
  const fs::path top = Fresh("failed");
  const CliResult r = RunWith("trap '' XFSZ; ulimit -f 1;",
                              "reproduce --cycles 100 --scale 1 --no-sweep --threads 2 --profile "
                              "rcss19 --out " + (top / "sub").string() + " >/dev/null");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_FALSE(fs::exists(top)) << "left behind: " << top;
}

}  // namespace
