// Helpers shared by the tests that work with files: a scratch directory per test process
// (removed when the process's tests end), reading files back, and running the imbbop program.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace imbbop::test {

// A scratch directory of this test process, created on first use.
inline std::filesystem::path Scratch() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path p =
        std::filesystem::temp_directory_path() / ("imbbop_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return dir;
}

// Removes the scratch directory after the last test of the process.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(Scratch(), ec);
  }
};
inline const ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

// The whole content of a file ("" if it cannot be read).
inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The lines of text, without their newlines.
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A fresh path in the scratch directory (not created): stem plus a counter.
inline std::filesystem::path Fresh(const std::string& stem) {
  static int n = 0;
  return Scratch() / (stem + std::to_string(++n));
}

// What a run of the program gave: exit status (-1: killed by a signal), stdout, stderr.
struct CliResult {
  int rc = -1;
  std::string out;
  std::string err;
};

#ifdef IMBBOP_BINARY
// Runs `imbbop ARGS` (ARGS as a shell reads them, no standard input) and captures its output.
inline CliResult RunImbbop(const std::string& args) {
  const std::filesystem::path out = Fresh("stdout");
  const std::filesystem::path err = Fresh("stderr");
  const std::string cmd = std::string(IMBBOP_BINARY) + " " + args + " >" + out.string() + " 2>" +
                          err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  std::error_code ec;
  std::filesystem::remove(out, ec);
  std::filesystem::remove(err, ec);
  return r;
}
#endif

}  // namespace imbbop::test
