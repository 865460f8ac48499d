// The text helpers the spec parsers share (internal): strategy specs (strategy.cc) and team
// specs (team.cc).
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>

namespace imbbop::agent::detail {

// The shortest text that reads back as v (so distinct values never print alike).
inline std::string SpecNumber(double v) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc()) return "?";
  return std::string(buf.data(), end);
}

// The whole of text as a finite number into out, or false (out untouched).
inline bool ParseSpecNumber(std::string_view text, double& out) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
    return false;
  }
  out = v;
  return true;
}

// s without its leading and trailing spaces and tabs.
inline std::string_view TrimSpec(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace imbbop::agent::detail
