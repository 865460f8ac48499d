// Checks shared by the subcommands' options. Integer: the one parser of every integer option,
// decimal digits only (an optional '-' for a signed type), range-checked, one clear error
// (CLI11's own conversion would read 0x10 as 16, 010 as 8, wrap -1 into 2^64 - 1 for an
// unsigned type and saturate an over-long number silently). NonEmpty: a directory or file name
// given as '' is an error, never "none" or "the current directory".
#pragma once

#include <charconv>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "imbbop/io/escape.h"
#include "imbbop/io/limits.h"

namespace imbbop::cli {

// text as a decimal integer in [lo, hi], or nothing (not decimal, out of range, empty).
template <typename T>
std::optional<T> ParseDecimal(std::string_view text, T lo = std::numeric_limits<T>::min(),
                              T hi = std::numeric_limits<T>::max()) {
  // from_chars accepts a '-' for a signed type only, and neither '+', blanks nor a base prefix
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  if (v < lo || v > hi) return std::nullopt;
  return v;
}

// The error message of a value that is not a whole number in [lo, hi] (value escaped): out of
// range if it is decimal digits (after an optional '-'), else not a whole number.
template <typename T>
std::string NotAnInteger(std::string_view text, T lo, T hi) {
  const std::string_view digits = text.substr(!text.empty() && text.front() == '-' ? 1 : 0);
  const bool decimal = !digits.empty() && digits.find_first_not_of("0123456789") == digits.npos;
  if (decimal) return fmt::format("{} is out of range [{}, {}]", io::Escaped(text), lo, hi);
  return fmt::format("'{}' is not a whole number (decimal digits only)", io::Escaped(text));
}

// A CLI11 transform for an integer option of type T: accepts a decimal integer in [lo, hi]
// and hands CLI11 its canonical form; anything else is a ValidationError naming the option.
template <typename T>
CLI::Validator Integer(T lo = std::numeric_limits<T>::min(),
                       T hi = std::numeric_limits<T>::max()) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const std::optional<T> v = ParseDecimal<T>(text, lo, hi);
        if (!v) return NotAnInteger<T>(text, lo, hi);
        text = std::to_string(*v);
        return {};
      },
      "", "INTEGER");
}

// A CLI11 check that the value is not empty (an empty --out, --rcg, ... is an error).
inline CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return text.empty() ? "the name is empty (give a path)" : std::string();
      },
      "", "NONEMPTY");
}

// The thread count check every --threads shares: "" if threads is in [1, limits::kMaxThreads],
// else the error message naming opt.
inline std::string CheckThreads(int threads, const char* opt = "--threads") {
  if (threads >= 1 && threads <= limits::kMaxThreads) return {};
  return fmt::format("{} must be in [1, {}]", opt, limits::kMaxThreads);
}

}  // namespace imbbop::cli
