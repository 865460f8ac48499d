// Plane vectors and angles in rcssserver's frame: x toward the right goal, y toward the bottom
// touchline, angles atan2(dy, dx).
#pragma once

#include <cmath>
#include <numbers>

namespace imbbop {

inline constexpr double kPi = std::numbers::pi;

// Degrees to radians.
constexpr double Deg2Rad(double deg) {
  return deg * (kPi / 180.0);
}
// Radians to degrees.
constexpr double Rad2Deg(double rad) {
  return rad * (180.0 / kPi);
}
// An angle in radians mapped to (-pi, pi].
double NormalizeRad(double rad);
// An angle in degrees mapped to (-180, 180].
double NormalizeDeg(double deg);

// A 2-D vector (m, m/cycle or m/cycle^2, by use).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  // The vector of length r (any unit) at direction th_rad (rad).
  static Vec2 FromPolar(double r, double th_rad) {
    return {r * std::cos(th_rad), r * std::sin(th_rad)};
  }
  // The vector of length r at direction th_deg (deg).
  static Vec2 FromPolarDeg(double r, double th_deg) { return FromPolar(r, Deg2Rad(th_deg)); }

  // Length.
  double r() const { return std::sqrt(x * x + y * y); }
  // Squared length.
  double r2() const { return x * x + y * y; }
  // Direction (rad); 0 for the zero vector.
  double th() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x); }
  // Direction (deg); 0 for the zero vector.
  double th_deg() const { return Rad2Deg(th()); }
  // Distance to p.
  double dist(Vec2 p) const { return (*this - p).r(); }
  // Squared distance to p.
  double dist2(Vec2 p) const { return (*this - p).r2(); }
  // Dot product.
  double dot(Vec2 p) const { return x * p.x + y * p.y; }
  // z of the cross product.
  double cross(Vec2 p) const { return x * p.y - y * p.x; }
  // This vector scaled to length len (unchanged if it is zero), as rcssserver's normalize.
  Vec2 with_length(double len) const {
    const double l = r();
    return l == 0.0 ? *this : Vec2{x * (len / l), y * (len / l)};
  }
  // This vector rotated by ang_rad (rad), in rcssserver's polar form (length kept).
  Vec2 rotated(double ang_rad) const { return FromPolar(r(), th() + ang_rad); }

  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator-() const { return {-x, -y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2 operator/(double s) const { return {x / s, y / s}; }
  Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  Vec2& operator/=(double s) {
    x /= s;
    y /= s;
    return *this;
  }
  bool operator==(const Vec2&) const = default;
};

inline Vec2 operator*(double s, Vec2 v) {
  return v * s;
}

}  // namespace imbbop
