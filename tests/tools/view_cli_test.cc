// imbbop view from the command line: the page it writes holds the viewer and the data of every
// input (as docs/viewer-format.md gives it), bad input is one line and exit 2 with the page
// still naming it, and bad options are refused. (What the page draws: tests/browser.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../test_util.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::Fresh;
using test::ReadFile;
using test::RunImbbop;

const std::string kSample = std::string(IMBBOP_TEST_DATA) + "/rcg/breakaway-sample.rcg";

// The data object inlined in a page.
json PageData(const std::string& page) {
  const std::string open = R"(<script type="application/json" id="imbbop-data">)";
  const std::size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = page.find("</script>", a);
  return json::parse(page.substr(a + open.size(), b - a - open.size()));
}

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(ViewCli, WritesOnePageWithTheViewerAndEveryInputsData) {
  const fs::path dir = Fresh("view");
  fs::create_directories(dir);
  const fs::path page = dir / "p.html";
  const test::CliResult r =
      RunImbbop("view " + kSample + " " + std::string(IMBBOP_TEST_DATA) + "/rcg/small-ulg5.rcg " +
                std::string(IMBBOP_TEST_DATA) + "/rcg/small.json --out " + page.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, page.string() + "\n");
  EXPECT_EQ(r.err, "");
  const std::string text = ReadFile(page);
  EXPECT_NE(text.find("window.imbbopViewer"), std::string::npos);  // the script is inlined
  EXPECT_EQ(text.find("/*IMBBOP_"), std::string::npos);            // every placeholder filled
  const json d = PageData(text);
  EXPECT_EQ(d["format"], "imbbop-view");
  EXPECT_EQ(d["version"], 1);
  EXPECT_TRUE(d["errors"].empty());
  ASSERT_EQ(d["replays"].size(), 3u);
  EXPECT_EQ(d["replays"][0]["log_format"], "ULG6");
  EXPECT_EQ(d["replays"][1]["log_format"], "ULG5");
  EXPECT_EQ(d["replays"][2]["log_format"], "JSON");
  const json& s = d["replays"][0];
  const int n = s["n"].get<int>();
  EXPECT_EQ(n, 150);  // the sample's shows
  EXPECT_EQ(s["time"].size(), static_cast<std::size_t>(n));
  EXPECT_EQ(s["ball"].size(), static_cast<std::size_t>(4 * n));
  EXPECT_EQ(s["teams"], (json{"Striker", "Keeper"}));
  EXPECT_TRUE(s["annotations"].is_null());
  EXPECT_TRUE(s["trial"].is_null());
  // with no --out, the page goes beside the first input
  const fs::path copy = dir / "game.rcg";
  fs::copy_file(kSample, copy);
  const test::CliResult beside = RunImbbop("view " + copy.string());
  ASSERT_EQ(beside.rc, 0) << beside.err;
  EXPECT_EQ(beside.out, copy.string() + ".html\n");
  EXPECT_TRUE(fs::exists(copy.string() + ".html"));
}

TEST(ViewCli, ABadInputIsOneLineExit2AndTheReasonInThePage) {
  const fs::path dir = Fresh("view-bad");
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.rcg";
  Write(bad, "ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 -0.5 0 0 0 0");
  const fs::path page = dir / "p.html";
  const test::CliResult r =
      RunImbbop("view " + kSample + " " + bad.string() + " --out " + page.string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(test::Lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("imbbop: error: " + bad.string() + ":2: ", 0), 0u) << r.err;
  // the page still shows the sample and names the bad file with the same message
  const json d = PageData(ReadFile(page));
  ASSERT_EQ(d["replays"].size(), 1u);
  ASSERT_EQ(d["errors"].size(), 1u);
  EXPECT_EQ(d["errors"][0]["path"], bad.string());
  EXPECT_EQ("imbbop: error: " + d["errors"][0]["message"].get<std::string>() + "\n", r.err);

  // a missing file, a directory, a FIFO-free /dev/null device: each an error naming it
  for (const std::string& in :
       {(dir / "nothing.rcg").string(), dir.string(), std::string("/dev/zero")}) {
    const test::CliResult m = RunImbbop("view " + in + " --out " + (dir / "q.html").string());
    EXPECT_EQ(m.rc, 2) << in;
    EXPECT_EQ(test::Lines(m.err).size(), 1u) << m.err;
    EXPECT_NE(m.err.find(in), std::string::npos) << m.err;
  }
  // an annotations file beside a log that is not one
  const fs::path log = dir / "log.rcg";
  fs::copy_file(kSample, log);
  Write(dir / "log.annotations.json", "{\"format\": \"something else\"}");
  const test::CliResult a = RunImbbop("view " + log.string() + " --out " + page.string());
  EXPECT_EQ(a.rc, 2);
  EXPECT_NE(a.err.find("log.annotations.json: not an imbbop annotations file"), std::string::npos)
      << a.err;
}

TEST(ViewCli, RefusesBadOptions) {
  const fs::path dir = Fresh("view-opt");
  fs::create_directories(dir);
  for (const std::string& opts :
       {std::string("--serve 70000"), std::string("--serve -2"), std::string("--max-trials 0"),
        std::string("--serve 0x50"), std::string("--trial-limit 0"),
        std::string("--out ") + (dir / "no" / "such" / "dir.html").string(),
        std::string("--profile nope")}) {
    const test::CliResult r = RunImbbop("view " + kSample + " " + opts);
    EXPECT_EQ(r.rc, 2) << opts;
    EXPECT_EQ(test::Lines(r.err).size(), 1u) << opts << ": " << r.err;
  }
  const test::CliResult none = RunImbbop("view");
  EXPECT_EQ(none.rc, 2);
}

}  // namespace
}  // namespace imbbop
