// The striker's reasoning for the replay viewer: `imbbop breakaway --rcg DIR --annotate` (the
// annotations beside each game log, at the log's show times) and the trials of a --trials file
// played again (experiment::TrialsForView, src/experiment/trial_replays.cc: its frames,
// annotations and trial object, the round-robin choice, and the errors; what the page shows of
// them: tests/browser).
#include <gtest/gtest.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../test_util.h"
#include "imbbop/experiment/trial_replays.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::Fresh;
using test::ReadFile;
using test::RunImbbop;

// the show times of a .rcg
std::set<int> ShowTimes(const std::string& rcg) {
  // (no std::regex: GCC 12 warns inside libstdc++'s regex under the sanitizers)
  std::set<int> times;
  for (const std::string& line : test::Lines(rcg)) {
    if (line.rfind("(show ", 0) == 0) times.insert(std::stoi(line.substr(6)));
  }
  return times;
}

TEST(BreakawayAnnotateCli, WritesTheAnnotationsBesideEachLog) {
  const fs::path dir = Fresh("annotated");
  const test::CliResult r = RunImbbop(
      "breakaway --striker s1 s4 --goalie g1 --cycles 1500 "
      "--threads 2 --rcg " +
      dir.string() + " --annotate");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* name : {"s1-vs-g1", "s4-vs-g1"}) {
    const std::string text = ReadFile(dir / (std::string(name) + ".annotations.json"));
    ASSERT_FALSE(text.empty()) << name;
    const json a = json::parse(text);
    EXPECT_EQ(a["format"], "imbbop-annotations");
    EXPECT_EQ(a["version"], 1);
    EXPECT_EQ(a["goalie"], "wait");
    const std::set<int> shows = ShowTimes(ReadFile(dir / (std::string(name) + ".rcg")));
    ASSERT_GT(shows.size(), 1000u);
    ASSERT_GT(a["cycles"].size(), 100u) << name;
    int shots = 0;
    for (const json& c : a["cycles"]) {
      EXPECT_TRUE(shows.count(c["time"].get<int>())) << name << " " << c["time"];
      shots += c["decision"] == "shoot";
    }
    EXPECT_GT(shots, 10) << name;
  }
  const json s1 = json::parse(ReadFile(dir / "s1-vs-g1.annotations.json"));
  EXPECT_EQ(s1["thresholds"], (json{{"margin", 1}, {"steal", 6}}));
  EXPECT_EQ(s1["striker"], "imbbop(margin=1,steal=6)");
  const json s4 = json::parse(ReadFile(dir / "s4-vs-g1.annotations.json"));
  EXPECT_EQ(s4["thresholds"], (json{{"d", 17}}));
  // the manifest lists them with the logs
  const json manifest = json::parse(ReadFile(dir / "MANIFEST.json"));
  std::set<std::string> files;
  for (const json& f : manifest["files"]) files.insert(f["name"].get<std::string>());
  EXPECT_EQ(files,
            (std::set<std::string>{"s1-vs-g1.rcg", "s4-vs-g1.rcg", "s1-vs-g1.annotations.json",
                                   "s4-vs-g1.annotations.json"}));
}

TEST(BreakawayAnnotateCli, TheLogsAreTheSameWithAnnotations) {
  const fs::path plain = Fresh("plain"), annotated = Fresh("annotated");
  const std::string run = "breakaway --striker s1 s3 --goalie g3 --cycles 1000 --rcg ";
  ASSERT_EQ(RunImbbop(run + plain.string()).rc, 0);
  ASSERT_EQ(RunImbbop(run + annotated.string() + " --annotate").rc, 0);
  for (const char* name : {"s1-vs-g3.rcg", "s3-vs-g3.rcg"}) {
    EXPECT_EQ(ReadFile(plain / name), ReadFile(annotated / name)) << name;
  }
  EXPECT_FALSE(fs::exists(plain / "s1-vs-g3.annotations.json"));
}

TEST(BreakawayAnnotateCli, AnnotateWithoutRcgIsOneLineError) {
  const test::CliResult r = RunImbbop("breakaway --striker s1 --goalie g1 --annotate");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(test::Lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--annotate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--rcg"), std::string::npos) << r.err;
}

TEST(BreakawayAnnotateCli, HelpNamesAnnotate) {
  const test::CliResult r = RunImbbop("breakaway --help");
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("--annotate"), std::string::npos);
}

// a --trials file of a small study
std::pair<fs::path, std::string> TrialsFile(const std::string& ext, const std::string& args) {
  const fs::path dir = Fresh("trials");
  fs::create_directories(dir);
  const fs::path path = dir / ("t." + ext);
  const test::CliResult r = RunImbbop("breakaway " + args + " --trials " + path.string());
  EXPECT_EQ(r.rc, 0) << r.err;
  return {path, ReadFile(path)};
}

TEST(TrialsForView, PlaysTrialsAgainWithFramesAnnotationsAndTheirRecord) {
  for (const char* ext : {"jsonl", "csv"}) {
    const auto [path, text] =
        TrialsFile(ext, "--striker s1 'imbbop(margin=0.5,steal=4)' --goalie g1 g3 --cycles 2000");
    ASSERT_TRUE(experiment::IsTrialsFile(text)) << ext;
    const std::vector<experiment::ViewReplay> v =
        experiment::TrialsForView(path.string(), text, Params::Era1999(), {}, 12);
    ASSERT_EQ(v.size(), 12u) << ext;
    std::set<std::string> pairings;
    for (const experiment::ViewReplay& r : v) {
      const json& t = r.trial;
      pairings.insert(t["pairing"].get<std::string>());
      EXPECT_EQ(r.replay.title,
                fmt::format("{} #{} ({})", t["pairing"].get<std::string>(),
                            t["trial_index"].get<int>(), t["outcome"].get<std::string>()));
      EXPECT_EQ(r.replay.log_format, "imbbop-trial");
      EXPECT_EQ(r.replay.path, "");
      // one frame per cycle of the trial, from time 1
      ASSERT_EQ(r.replay.frames.size(), t["cycles"].get<std::size_t>()) << r.replay.title;
      EXPECT_EQ(r.replay.frames.front().time, 1);
      std::set<int> times;
      for (const io::ReplayFrame& f : r.replay.frames) times.insert(f.time);
      for (const char* k : {"pairing", "striker", "goalie", "trial_index", "seed", "outcome",
                            "cause", "cycles", "shot", "shot_margin", "cycles_to_steal"}) {
        EXPECT_TRUE(t.contains(k)) << k;
      }
      EXPECT_EQ(r.annotations["format"], "imbbop-annotations");
      ASSERT_FALSE(r.annotations["cycles"].empty());
      int shots = 0;
      for (const json& c : r.annotations["cycles"]) {
        EXPECT_TRUE(times.count(c["time"].get<int>()));
        shots += c["decision"] == "shoot";
      }
      EXPECT_EQ(shots > 0, t["shot"].get<bool>()) << r.replay.title;
      if (t["shot"].get<bool>() && t["shot_margin"].is_number()) {
        // the last shot's margin is the record's
        json last;
        for (const json& c : r.annotations["cycles"]) {
          if (c["decision"] == "shoot") last = c;
        }
        EXPECT_NEAR(last["shot_margin"].get<double>(), t["shot_margin"].get<double>(), 1e-4);
      }
    }
    EXPECT_EQ(pairings.size(), 4u) << ext;  // round-robin: every pairing is represented
  }
}

TEST(TrialsForView, TakesEachPairingAndCauseInTurn) {
  const auto [path, text] = TrialsFile("jsonl", "--striker s4 --goalie g1 g2 --cycles 3000");
  std::set<std::pair<std::string, std::string>> groups;
  for (const std::string& l : test::Lines(text)) {
    const json o = json::parse(l);
    groups.insert({o["pairing"].get<std::string>(), o["cause"].get<std::string>()});
  }
  ASSERT_GT(groups.size(), 2u);
  const std::vector<experiment::ViewReplay> v = experiment::TrialsForView(
      path.string(), text, Params::Era1999(), {}, static_cast<int>(groups.size()));
  std::set<std::pair<std::string, std::string>> got;
  for (const experiment::ViewReplay& r : v) {
    got.insert({r.trial["pairing"].get<std::string>(), r.trial["cause"].get<std::string>()});
  }
  EXPECT_EQ(got, groups);
}

TEST(TrialsForView, OtherParametersAreAnError) {
  const auto [path, text] = TrialsFile("csv", "--striker s1 --goalie g1 --cycles 2000");
  try {
    experiment::TrialsForView(path.string(), text, Params::Rcss19(), {}, 50);
    FAIL() << "replayed with other parameters";
  } catch (const experiment::TrialsFileError& e) {
    const std::string m = e.what();
    const std::string tail =
        " cycles): view it with the --profile/--conf/--set the study ran with";
    EXPECT_NE(m.find("t.csv:"), std::string::npos) << m;
    EXPECT_NE(m.find(": trial "), std::string::npos) << m;
    EXPECT_NE(m.find(" of s1 vs g1 does not replay as recorded (cause "), std::string::npos) << m;
    EXPECT_NE(m.find(" cycles; replayed "), std::string::npos) << m;
    ASSERT_GE(m.size(), tail.size());
    EXPECT_EQ(m.substr(m.size() - tail.size()), tail) << m;
  }
}

TEST(TrialsForView, MalformedRowsNameTheirLine) {
  const auto [path, text] = TrialsFile("jsonl", "--striker s1 --goalie g1 --cycles 1000");
  const std::vector<std::string> lines = test::Lines(text);
  ASSERT_GT(lines.size(), 3u);
  const auto error = [&](const std::string& file) -> std::string {
    try {
      experiment::TrialsForView("t.jsonl", file, Params::Era1999(), {}, 5);
    } catch (const experiment::TrialsFileError& e) {
      return e.what();
    }
    return "";
  };
  json bad = json::parse(lines[1]);
  bad["cause"] = "lost";
  EXPECT_EQ(error(lines[0] + "\n" + bad.dump() + "\n"), "t.jsonl:2: unknown cause 'lost'");
  bad = json::parse(lines[1]);
  bad["striker"] = "nosuch";
  EXPECT_EQ(error(lines[0] + "\n\n" + bad.dump() + "\n").rfind("t.jsonl:3: striker: ", 0), 0u);
  bad = json::parse(lines[1]);
  bad.erase("seed");
  EXPECT_EQ(error(lines[0] + "\n" + bad.dump() + "\n"), "t.jsonl:2: no seed");
  EXPECT_EQ(error(lines[0] + "\n{\"pairing\": \n"), "t.jsonl:2: not a JSON object");
  // CSV: a row with too few fields
  const auto [csv_path, csv] = TrialsFile("csv", "--striker s1 --goalie g1 --cycles 1000");
  const std::vector<std::string> rows = test::Lines(csv);
  EXPECT_EQ(error(rows[0] + "\n" + rows[1] + "\n1,2,3\n").rfind("t.jsonl:3: ", 0), 0u);
  EXPECT_FALSE(experiment::IsTrialsFile("ULG6\n"));
  EXPECT_FALSE(experiment::IsTrialsFile("{\"a\": 1}\n"));
  EXPECT_TRUE(experiment::IsTrialsFile(csv));
}

}  // namespace
}  // namespace imbbop
