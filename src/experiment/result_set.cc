#include "imbbop/experiment/result_set.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imbbop/io/fd.h"

namespace imbbop::experiment {
namespace {

using io::Fd;

namespace fs = std::filesystem;

constexpr std::string_view kBackupPrefix = ".imbbop-prev-";
constexpr std::string_view kStagedManifest = ".imbbop-manifest";

std::runtime_error Error(std::string_view what, const std::string& path, int err) {
  return std::runtime_error(fmt::format("cannot {} {}: {}", what, path, std::strerror(err)));
}

// true if path exists (not following a final link); *st gets its status
bool Exists(const std::string& path, struct stat* st) {
  return ::lstat(path.c_str(), st) == 0;
}

// an open directory (O_NOFOLLOW: a link is not entered), locked exclusively; throws naming it
int OpenLocked(const std::string& dir, bool wait) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw Error("open the directory", dir, errno);
  if (::flock(fd, wait ? LOCK_EX : LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (!wait && err == EWOULDBLOCK) return -1;
    throw Error("lock the directory", dir, err);
  }
  return fd;
}

std::string NewRunId() {
  std::random_device rd;
  const std::uint64_t bits = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  return fmt::format("{}-{}-{:016x}", stamp, static_cast<long>(::getpid()), bits);
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t Fnv1a64File(const std::string& path, std::uint64_t* size) {
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  if (fd.get() < 0) throw Error("read", path, errno);
  std::uint64_t h = 14695981039346656037ULL;
  std::uint64_t n = 0;
  char buf[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd.get(), buf, sizeof buf);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw Error("read", path, errno);
    }
    if (got == 0) break;
    for (ssize_t i = 0; i < got; ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ULL;
    }
    n += static_cast<std::uint64_t>(got);
  }
  if (size != nullptr) *size = n;
  return h;
}

void WriteNewFile(const std::string& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) throw Error("create", path, errno);
  int err = 0;
  std::size_t done = 0;
  while (err == 0 && done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno != EINTR) err = errno;
    } else {
      done += static_cast<std::size_t>(n);
    }
  }
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(path.c_str());
    throw Error("write", path, err);
  }
}

// --- PrivateTempDir --------------------------------------------------------------------------

PrivateTempDir::PrivateTempDir(std::string_view prefix) {
  const char* env = std::getenv("TMPDIR");
  std::string base = env != nullptr && *env != '\0' ? env : "/tmp";
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  std::string tmpl = fmt::format("{}/{}XXXXXX", base, prefix);
  if (::mkdtemp(tmpl.data()) == nullptr) {
    throw Error("make a private temporary directory in", base, errno);
  }
  path_ = std::move(tmpl);
}

PrivateTempDir::~PrivateTempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);  // removes links, never what they point to
}

// --- ResultSet -------------------------------------------------------------------------------

struct ResultSet::Dir {
  std::string path;           // as given
  std::string key;            // canonical, to find it again
  std::string stage;          // its staging directory
  int stage_fd = -1;          // the staging directory, locked while the run lives
  std::vector<std::string> names;
};

ResultSet::ResultSet(std::string command) : id_(NewRunId()), command_(std::move(command)) {}

ResultSet::~ResultSet() {
  for (const std::unique_ptr<Dir>& d : dirs_) {
    std::error_code ec;
    if (!d->stage.empty()) fs::remove_all(d->stage, ec);
    if (d->stage_fd >= 0) ::close(d->stage_fd);
  }
}

void ResultSet::SetFaultHookForTesting(std::function<void(const std::string&)> hook) {
  hook_ = std::move(hook);
}

ResultSet::Dir& ResultSet::DirOf(const std::string& dir) {
  std::error_code ec;
  const std::string key = fs::weakly_canonical(fs::absolute(dir.empty() ? "." : dir), ec).string();
  for (const std::unique_ptr<Dir>& d : dirs_) {
    if (d->key == key) return *d;
  }
  auto d = std::make_unique<Dir>();
  d->path = dir.empty() ? "." : dir;
  d->key = key;
  // under the directory's lock: no other run is between making its staging directory and
  // locking it, so an unlocked staging directory is one whose run is gone
  const Fd lock(OpenLocked(d->path, true));
  for (fs::directory_iterator it(d->path, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kStagePrefix, 0) != 0) continue;
    struct stat st{};
    if (!Exists(it->path().string(), &st) || !S_ISDIR(st.st_mode)) continue;
    int fd = -1;
    try {
      fd = OpenLocked(it->path().string(), false);
    } catch (const std::runtime_error&) {
      continue;  // not ours to judge
    }
    if (fd < 0) continue;  // a live run's
    std::error_code rm;
    fs::remove_all(it->path(), rm);
    ::close(fd);
  }
  std::string tmpl = (fs::path(d->path) / (std::string(kStagePrefix) + "XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw Error("make a staging directory in", d->path, errno);
  d->stage = tmpl;
  d->stage_fd = OpenLocked(d->stage, true);
  dirs_.push_back(std::move(d));
  return *dirs_.back();
}

std::string ResultSet::Add(const std::string& dir, const std::string& name) {
  if (committed_) throw std::logic_error("ResultSet::Add after Commit");
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
      name.rfind(".imbbop-", 0) == 0 || name == kManifestName) {
    throw std::invalid_argument(fmt::format("'{}' cannot be a result file's name", name));
  }
  Dir& d = DirOf(dir);
  for (const std::string& n : d.names) {
    if (n == name) {
      throw std::invalid_argument(
          fmt::format("{} is written twice by one run", (fs::path(d.path) / name).string()));
    }
  }
  d.names.push_back(name);
  return (fs::path(d.stage) / name).string();
}

std::string ResultSet::Write(const std::string& dir, const std::string& name,
                             std::string_view text) {
  const std::string staged = Add(dir, name);
  WriteNewFile(staged, text);
  return staged;
}

void ResultSet::Commit() {
  if (committed_) throw std::logic_error("ResultSet::Commit twice");
  committed_ = true;
  for (const std::unique_ptr<Dir>& d : dirs_) CommitDir(*d);
}

void ResultSet::CommitDir(Dir& d) {
  // what each file is, measured before the lock is taken
  struct Item {
    std::string name, staged, target, backup;
    bool written = false;      // the run wrote it (else the old one is removed)
    bool had_old = false;      // there was a file at target
    bool old_moved = false;    // the old file was renamed to backup (no link)
    bool old_linked = false;   // the old file was linked to backup
    bool published = false;    // target is now the run's file (or removed)
    std::uint64_t bytes = 0, hash = 0;
  };
  std::vector<Item> items;
  for (const std::string& name : d.names) {
    Item it;
    it.name = name;
    it.staged = (fs::path(d.stage) / name).string();
    it.target = (fs::path(d.path) / name).string();
    it.backup = (fs::path(d.stage) / (std::string(kBackupPrefix) + name)).string();
    struct stat st{};
    it.written = Exists(it.staged, &st);
    if (it.written) {
      if (!S_ISREG(st.st_mode)) {
        throw std::runtime_error(fmt::format("cannot publish {}: not a regular file", it.target));
      }
      it.hash = Fnv1a64File(it.staged, &it.bytes);
    }
    items.push_back(std::move(it));
  }

  const Fd lock(OpenLocked(d.path, true));
  const std::string manifest = (fs::path(d.path) / kManifestName).string();
  const std::string manifest_backup =
      (fs::path(d.stage) / (std::string(kBackupPrefix) + std::string(kManifestName))).string();
  bool manifest_moved = false;
  const auto rollback = [&] {
    for (auto it = items.rbegin(); it != items.rend(); ++it) {
      if (it->old_moved || it->old_linked) {
        if (it->published || it->old_moved) std::rename(it->backup.c_str(), it->target.c_str());
      } else if (it->published && it->written) {
        ::unlink(it->target.c_str());
      }
    }
    if (manifest_moved) std::rename(manifest_backup.c_str(), manifest.c_str());
  };
  try {
    struct stat st{};
    if (Exists(manifest, &st)) {
      if (std::rename(manifest.c_str(), manifest_backup.c_str()) != 0) {
        throw Error("move the old manifest", manifest, errno);
      }
      manifest_moved = true;
    }
    for (Item& it : items) {
      if (hook_) hook_("rename " + it.name);
      it.had_old = Exists(it.target, &st);
      if (it.had_old && S_ISDIR(st.st_mode)) {
        throw std::runtime_error(
            fmt::format("cannot write {}: a directory is in the way", it.target));
      }
      if (it.had_old) {
        if (::link(it.target.c_str(), it.backup.c_str()) == 0) {
          it.old_linked = true;
        } else if (std::rename(it.target.c_str(), it.backup.c_str()) == 0) {
          it.old_moved = true;
        } else {
          throw Error("keep the previous", it.target, errno);
        }
      }
      if (it.written) {
        if (std::rename(it.staged.c_str(), it.target.c_str()) != 0) {
          throw Error("write", it.target, errno);
        }
      } else if (it.old_linked && ::unlink(it.target.c_str()) != 0) {
        throw Error("remove the previous", it.target, errno);
      }
      it.published = true;
    }
    if (hook_) hook_("manifest");
    nlohmann::ordered_json j;
    j["imbbop_manifest"] = 1;
    j["run"] = id_;
    j["command"] = command_;
    j["files"] = nlohmann::ordered_json::array();
    for (const Item& it : items) {
      if (!it.written) continue;
      nlohmann::ordered_json f;
      f["name"] = it.name;
      f["bytes"] = it.bytes;
      f["fnv1a64"] = fmt::format("{:016x}", it.hash);
      j["files"].push_back(std::move(f));
    }
    const std::string staged_manifest = (fs::path(d.stage) / kStagedManifest).string();
    WriteNewFile(staged_manifest, j.dump(1) + "\n");
    if (std::rename(staged_manifest.c_str(), manifest.c_str()) != 0) {
      throw Error("write", manifest, errno);
    }
  } catch (...) {
    rollback();
    throw;
  }
  // the run's names as older versions staged them (NAME.tmp), left by a killed run
  for (const Item& it : items) {
    struct stat st{};
    const std::string legacy = it.target + ".tmp";
    if (Exists(legacy, &st) && S_ISREG(st.st_mode)) ::unlink(legacy.c_str());
  }
  ::fsync(lock.get());
  // the staging directory (now holding only the previous files' links) goes at once
  std::error_code ec;
  fs::remove_all(d.stage, ec);
  d.stage.clear();
  ::close(d.stage_fd);
  d.stage_fd = -1;
}

}  // namespace imbbop::experiment
