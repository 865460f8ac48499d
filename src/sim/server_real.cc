#include "imbbop/sim/server_real.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>

namespace imbbop {

namespace {

// digits accumulated into a double as spirit's positive accumulator does (n = n * 10 + d);
// the number of digits read, 0 if none
std::size_t Digits(std::string_view s, std::size_t& i, double& n) {
  const std::size_t start = i;
  n = 0.0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
    n = n * 10.0 + static_cast<double>(s[i] - '0');
    ++i;
  }
  return i - start;
}

}  // namespace

std::optional<double> ServerReal(std::string_view s) {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    neg = s[i] == '-';
    ++i;
  }
  double n = 0.0;
  const bool whole = Digits(s, i, n) > 0;
  if (neg) n = -n;
  bool any = whole;
  if (i < s.size() && s[i] == '.') {
    ++i;
    double frac = 0.0;
    const std::size_t len = Digits(s, i, frac);
    if (len > 0) {
      frac = frac * std::pow(10.0, -static_cast<double>(len));
      n = neg ? n - frac : n + frac;
      any = true;
    }
  }
  if (!any) return std::nullopt;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
      eneg = s[i] == '-';
      ++i;
    }
    double e = 0.0;
    if (Digits(s, i, e) == 0) return std::nullopt;
    n *= std::pow(10.0, eneg ? -e : e);
  }
  if (i != s.size()) return std::nullopt;
  return n;
}

double ServerConfRoundTrip(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 6);
  if (ec != std::errc()) return value;
  const std::optional<double> v =
      ServerReal(std::string_view(buf, static_cast<std::size_t>(end - buf)));
  return v ? *v : value;
}

}  // namespace imbbop
