#include "imbbop/io/report_text.h"

#include <cmath>

#include <fmt/core.h>

namespace imbbop::io {
namespace {

double Tidy(double v) {
  return std::fabs(v) < 0.005 ? 0.0 : v;
}

}  // namespace

std::string CyclesText(double cycles) {
  if (!std::isfinite(cycles)) return "never";
  if (cycles == 0.0) return "0";  // and -0
  if (cycles == std::floor(cycles)) return fmt::format("{:.0f}", cycles);
  return fmt::format("{:.2f}", cycles);
}

std::string PositionText(Vec2 p) {
  return fmt::format("({:.2f}, {:.2f})", Tidy(p.x), Tidy(p.y));
}

}  // namespace imbbop::io
