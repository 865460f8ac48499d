#include "imbbop/io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include <fmt/core.h>

#include "imbbop/io/escape.h"
#include "imbbop/io/fd.h"

namespace imbbop::io {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& why) {
  throw InputFileError(fmt::format("cannot read {}: {}", Escaped(path), why));
}

}  // namespace

std::string ReadInputFile(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once (checked below), never waits
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) Fail(path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) Fail(path, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) Fail(path, "is a directory");
  if (!S_ISREG(st.st_mode)) Fail(path, "not a regular file (a FIFO, device or socket)");
  const auto too_large = [&] {
    Fail(path, fmt::format("larger than the limit of {} bytes", max_bytes));
  };
  if (st.st_size < 0 || static_cast<std::uintmax_t>(st.st_size) > max_bytes) too_large();
  std::string out;
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  char extra = 0;
  for (;;) {
    // read up to the size fstat gave, then one byte more to see that the file has not grown
    char* dst = got < out.size() ? out.data() + got : &extra;
    const std::size_t want = got < out.size() ? out.size() - got : 1;
    const ssize_t n = ::read(fd.get(), dst, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail(path, std::strerror(errno));
    }
    if (n == 0) break;
    if (got >= out.size()) {
      // the file grew after fstat: keep reading within the bound
      if (out.size() >= max_bytes) too_large();
      out.push_back(extra);
      ++got;
      continue;
    }
    got += static_cast<std::size_t>(n);
  }
  out.resize(got);
  return out;
}

}  // namespace imbbop::io
