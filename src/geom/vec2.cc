#include "imbbop/geom/vec2.h"

namespace imbbop {

double NormalizeRad(double rad) {
  if (!std::isfinite(rad)) return 0.0;
  if (std::fabs(rad) > 2.0 * kPi) rad = std::fmod(rad, 2.0 * kPi);
  while (rad > kPi) rad -= 2.0 * kPi;
  while (rad <= -kPi) rad += 2.0 * kPi;
  return rad;
}

double NormalizeDeg(double deg) {
  if (!std::isfinite(deg)) return 0.0;
  if (std::fabs(deg) > 360.0) deg = std::fmod(deg, 360.0);
  while (deg > 180.0) deg -= 360.0;
  while (deg <= -180.0) deg += 360.0;
  return deg;
}

}  // namespace imbbop
