// Reading an input file (a server.conf, a trace) safely: only a regular file, only up to a bound.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace imbbop::io {

// An input that cannot be read: what() is "cannot read PATH: reason" (PATH escaped).
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole content of the regular file at path, at most max_bytes bytes. Opens without blocking
// (a FIFO without a writer is refused at once, not waited on) and checks the opened file with
// fstat: a directory, FIFO, device or socket, a file larger than max_bytes (bytes) or a read
// error throws InputFileError.
std::string ReadInputFile(const std::string& path, std::size_t max_bytes);

}  // namespace imbbop::io
