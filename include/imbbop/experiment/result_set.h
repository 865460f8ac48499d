// Publishing a run's result files together: every file of a run is written into a private
// staging directory beside its final place, then all are renamed into place and a manifest
// naming the run and each file (size, hash) is written LAST.
//
// The guarantee: while DIR/MANIFEST.json exists and names run X, every file it lists is the one
// run X wrote, with the listed size and FNV-1a hash (a commit first moves the old manifest
// away, then replaces the files, then puts its own manifest in place, under an exclusive lock
// on DIR, and a failed commit puts the previous files and manifest back). Files a manifest does
// not list belong to no run it vouches for. A run that fails or is killed before its commit
// leaves the previous set as it was; its staging directory is removed (by the next run into
// the directory when the process was killed).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace imbbop::experiment {

// The manifest's file name in each directory a ResultSet publishes into.
inline constexpr std::string_view kManifestName = "MANIFEST.json";

// Prefix of the staging directories (DIR/.imbbop-stage-XXXXXX, mode 0700).
inline constexpr std::string_view kStagePrefix = ".imbbop-stage-";

// The 64-bit FNV-1a hash of bytes (offset basis 14695981039346656037, prime 1099511628211).
std::uint64_t Fnv1a64(std::string_view bytes);

// The 64-bit FNV-1a hash of a file's bytes and its size in bytes; throws std::runtime_error
// naming the path if it cannot be read.
std::uint64_t Fnv1a64File(const std::string& path, std::uint64_t* size);

// Creates path with O_CREAT|O_EXCL|O_NOFOLLOW (mode 0666 less the umask), writes text and
// fsyncs it; throws std::runtime_error naming the path if any step fails (a file it created is
// removed). Never follows or replaces an existing file or link.
void WriteNewFile(const std::string& path, std::string_view text);

// A private temporary directory: made by mkdtemp as $TMPDIR/PREFIXXXXXXX (or /tmp), mode
// 0700, removed with everything in it (links removed, never followed) when destroyed.
class PrivateTempDir {
 public:
  // Makes the directory; throws std::runtime_error if it cannot.
  explicit PrivateTempDir(std::string_view prefix);
  PrivateTempDir(const PrivateTempDir&) = delete;
  PrivateTempDir& operator=(const PrivateTempDir&) = delete;
  ~PrivateTempDir();
  // The directory's path.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// One run's result files, in one or more directories, published together by Commit.
class ResultSet {
 public:
  // A run named by a fresh id (UTC time, process id, random bits); command is recorded in the
  // manifests (the command line that made the run).
  explicit ResultSet(std::string command);
  ResultSet(const ResultSet&) = delete;
  ResultSet& operator=(const ResultSet&) = delete;
  // Removes the staging directories (with whatever was not published).
  ~ResultSet();

  // Registers dir/name as a file of the run and returns the path to write it at (in dir's
  // staging directory, made on first use; dir must exist). On the first use of dir, staging
  // directories there of runs no longer alive are removed. A file registered but not written by
  // Commit time is removed from dir by Commit (the previous run's would not match this run).
  // Throws std::invalid_argument if dir/name is registered twice or name is not a plain file
  // name, std::runtime_error if the staging directory cannot be made.
  std::string Add(const std::string& dir, const std::string& name);

  // Add(dir, name), then WriteNewFile of text at the staged path; returns that path.
  std::string Write(const std::string& dir, const std::string& name, std::string_view text);

  // Publishes every registered file, directory by directory: under an exclusive lock on the
  // directory, moves its old manifest away, renames each staged file over its final name (and
  // removes the registered ones not written), removes stale NAME.tmp files of older versions,
  // then writes the manifest. On a failure the directory's previous files and manifest are put
  // back and std::runtime_error naming the file is thrown. A second Commit throws
  // std::logic_error.
  void Commit();

  // The run's id, as the manifests give it under "run".
  const std::string& id() const { return id_; }

  // Test hook: called with "rename NAME" before each file is published and "manifest" before
  // the manifest is; an exception it throws fails the commit as an I/O error would.
  void SetFaultHookForTesting(std::function<void(const std::string&)> hook);

 private:
  struct Dir;
  Dir& DirOf(const std::string& dir);
  void CommitDir(Dir& d);

  std::string id_;
  std::string command_;
  std::vector<std::unique_ptr<Dir>> dirs_;
  bool committed_ = false;
  std::function<void(const std::string&)> hook_;
};

}  // namespace imbbop::experiment
