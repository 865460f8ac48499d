// io::ReadInputFile (regular files of bounded size only, never blocking) and io::Escaped.
#include "imbbop/io/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../test_util.h"
#include "imbbop/io/escape.h"

namespace {

using imbbop::io::Escaped;
using imbbop::io::InputFileError;
using imbbop::io::ReadInputFile;

std::string ErrorOf(const std::string& path, std::size_t max_bytes) {
  try {
    ReadInputFile(path, max_bytes);
  } catch (const InputFileError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ReadsARegularFileWithinTheBound) {
  const auto p = imbbop::test::Fresh("regular");
  std::ofstream(p, std::ios::binary) << std::string("a\0b\n", 4);
  EXPECT_EQ(ReadInputFile(p.string(), 4), std::string("a\0b\n", 4));
  EXPECT_EQ(ErrorOf(p.string(), 3),
            "cannot read " + p.string() + ": larger than the limit of 3 bytes");
}

TEST(InputFile, RefusesWhatIsNotARegularFile) {
  const auto fifo = imbbop::test::Fresh("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // no writer: returns at once instead of waiting for one
  EXPECT_NE(ErrorOf(fifo.string(), 100).find("not a regular file"), std::string::npos);
  EXPECT_NE(ErrorOf("/dev/zero", 100).find("not a regular file"), std::string::npos);
  EXPECT_NE(ErrorOf("/", 100).find("is a directory"), std::string::npos);
  EXPECT_NE(ErrorOf("/nonexistent/x", 100).find("No such file"), std::string::npos);
}

TEST(Escaped, ShowsNonPrintableBytesAsHexAndShortens) {
  EXPECT_EQ(Escaped("plain text"), "plain text");
  EXPECT_EQ(Escaped(std::string("a\x1b[2J\0\n\xff", 8)), "a\\x1b[2J\\x00\\x0a\\xff");
  EXPECT_EQ(Escaped(std::string(100, 'x')), std::string(80, 'x') + "...");
  EXPECT_EQ(Escaped("abcdef", 3), "abc...");
  EXPECT_EQ(Escaped(""), "");
}

}  // namespace
