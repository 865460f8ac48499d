// A POSIX file descriptor owned by a scope (closed when it ends), for the code that opens files
// and directories itself (input files, result sets).
#pragma once

#include <unistd.h>

namespace imbbop::io {

// Owns a file descriptor (-1: none) and closes it on destruction.
class Fd {
 public:
  // Takes ownership of fd.
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  // The descriptor (-1 if none).
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace imbbop::io
