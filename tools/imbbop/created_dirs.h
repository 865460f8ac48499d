// Directories a subcommand creates for its output, removed again (when still empty) if the run
// fails before it keeps them: a failed run leaves no empty directories behind.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/core.h>

#include "commands.h"
#include "imbbop/io/escape.h"

namespace imbbop::cli {

// The directories created for the output (deepest last); the destructor removes those still
// empty unless Keep() was called.
class CreatedDirs {
 public:
  CreatedDirs() = default;
  CreatedDirs(const CreatedDirs&) = delete;
  CreatedDirs& operator=(const CreatedDirs&) = delete;
  // removes the created directories that are still empty, deepest first, unless kept
  ~CreatedDirs() {
    if (keep_) return;
    std::error_code ec;
    for (auto it = dirs_.rbegin(); it != dirs_.rend(); ++it) std::filesystem::remove(*it, ec);
  }
  // creates dir and its missing parents; InputError naming opt if it cannot be written
  void EnsureWritable(const char* opt, const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const std::string shown = io::Escaped(dir);
    // the missing ancestors, deepest first
    std::vector<fs::path> missing;
    for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(p, ec);
         p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (fs::is_directory(*it)) dirs_.push_back(*it);
    }
    if (ec) {
      throw InputError(
          fmt::format("{} {}: cannot create the directory: {}", opt, shown, ec.message()));
    }
    if (!fs::is_directory(dir, ec)) {
      throw InputError(fmt::format("{} {}: not a directory", opt, shown));
    }
    // a probe file, so that a long run does not fail at its end
    const std::string probe =
        (fs::path(dir) / fmt::format(".imbbop-probe-{}", static_cast<long>(getpid()))).string();
    std::FILE* f = std::fopen(probe.c_str(), "wb");
    if (f == nullptr) {
      throw InputError(fmt::format("{} {}: cannot write in the directory: {}", opt, shown,
                                   std::strerror(errno)));
    }
    std::fclose(f);
    fs::remove(probe, ec);
  }
  // keeps the directories: the run has written into them
  void Keep() { keep_ = true; }

 private:
  std::vector<std::filesystem::path> dirs_;
  bool keep_ = false;
};

}  // namespace imbbop::cli
