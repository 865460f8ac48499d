// The picture path's temporary files (imbbop shot --picture X.png, reproduce's figure): a
// private directory made by mkdtemp, never a predictable one another user could plant, links
// never followed, nothing left afterwards.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../test_util.h"

namespace imbbop {
namespace {

namespace fs = std::filesystem;
using test::Fresh;
using test::ReadFile;

// a stand-in python3 that records its script's directory and that directory's mode
fs::path FakePython(const fs::path& dir) {
  const fs::path py = dir / "fake-python3";
  std::ofstream(py) << "#!/bin/sh\n"
                       "d=$(dirname \"$1\")\n"
                       "echo \"$d\" > " << (dir / "seen-dir").string() << "\n"
                       "stat -c %a \"$d\" > " << (dir / "seen-mode").string() << "\n"
                       "cat >/dev/null\n"
                       "exit 1\n";
  fs::permissions(py, fs::perms::owner_all);
  return py;
}

TEST(PythonTempDir, APlantedPredictableDirectoryOrLinkIsNeitherUsedNorFollowed) {
  const fs::path root = Fresh("pytmp");
  const fs::path tmp = root / "tmp";
  fs::create_directories(tmp);
  std::ofstream(root / "victim") << "precious";
  const fs::path elsewhere = root / "elsewhere";
  fs::create_directories(elsewhere);
  const fs::path py = FakePython(root);
  // the old name was TMPDIR/imbbop-py-PID: the shell's $$ is imbbop's pid after exec
  for (const bool link_dir : {false, true}) {
    const std::string plant =
        link_dir ? "ln -s " + elsewhere.string() + " \"$TMPDIR/imbbop-py-$$\""
                 : "mkdir \"$TMPDIR/imbbop-py-$$\" && ln -s " + (root / "victim").string() +
                       " \"$TMPDIR/imbbop-py-$$/script.py\"";
    const std::string cmd =
        "TMPDIR=" + tmp.string() + " IMBBOP_PYTHON=" + py.string() + " sh -c '" + plant +
        " && exec " + IMBBOP_BINARY + " shot --ball 40,0 --goalie 52,3 --picture " +
        (root / "shot.png").string() + "' >/dev/null 2>" + (root / "err").string();
    const int status = std::system(cmd.c_str());
    const std::string err = ReadFile(root / "err");
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << err;  // the fake python fails
    EXPECT_EQ(ReadFile(root / "victim"), "precious");
    EXPECT_TRUE(fs::is_empty(elsewhere));
    const std::string seen = ReadFile(root / "seen-dir");
    ASSERT_FALSE(seen.empty()) << err;
    EXPECT_EQ(seen.rfind(tmp.string() + "/imbbop-py-", 0), 0u) << seen;
    EXPECT_EQ(ReadFile(root / "seen-mode"), "700\n");
    // the private directory is gone; only the planted name is left
    int entries = 0;
    for (const auto& e : fs::directory_iterator(tmp)) {
      ++entries;
      EXPECT_NE(e.path().string() + "\n", seen) << "left behind";
    }
    EXPECT_EQ(entries, 1);
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    fs::remove(root / "seen-dir");
  }
}

}  // namespace
}  // namespace imbbop
