#include "imbbop/agent/formation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace imbbop::agent {
namespace {

// rcssserver's pitch (m): half length and half width
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;

// the 4-3-3's line of each unum (cmunited-teams.md: "Formation 4-3-3")
constexpr std::array<Line, 11> kLines = {Line::kGoalie,   Line::kDefense,  Line::kDefense,
                                         Line::kDefense,  Line::kDefense,  Line::kMidfield,
                                         Line::kMidfield, Line::kMidfield, Line::kForward,
                                         Line::kForward,  Line::kForward};

// the default shift rule and range of a line (ours)
HomeRole LineDefaults(Line line) {
  HomeRole r;
  r.line = line;
  switch (line) {
    case Line::kGoalie:
      r.shift = {0.05, 0.15};
      r.min_x = -51.0, r.max_x = -47.0, r.min_y = -6.0, r.max_y = 6.0;
      break;
    case Line::kDefense:
      // a far smaller shift than the other lines': the back four holds its line (x within
      // -37.9..-22.1 m for the full-backs) instead of dropping to the goal line with a ball in
      // our third, and a full-back is pushed outward by at most 5.1 m, so for a ball on its wing
      // level with our penalty area it is the nearest field player (tested). (0.5, 0.3), the
      // other lines' shift, sent full-back 2 to (-44, -28) for a ball at (-35, -20), 12 m
      // away, while midfielder 6 stood 7 m away: the full-backs touched nothing in most games.
      // x >= -44 m only binds for homes other than ours (FromHomes).
      r.shift = {0.15, 0.15};
      r.min_x = -44.0, r.max_x = -2.0, r.min_y = -32.0, r.max_y = 32.0;
      break;
    case Line::kMidfield:
      r.shift = {0.5, 0.3};
      r.min_x = -32.0, r.max_x = 28.0, r.min_y = -32.0, r.max_y = 32.0;
      break;
    case Line::kForward:
      r.shift = {0.5, 0.3};
      r.min_x = -16.0, r.max_x = 44.0, r.min_y = -32.0, r.max_y = 32.0;
      break;
  }
  return r;
}

// the default homes and kick-off positions (own frame, m; ours)
constexpr std::array<Vec2, 11> kHomes = {{{-49.0, 0.0},
                                          {-30.0, -22.0},
                                          {-32.0, -8.0},
                                          {-32.0, 8.0},
                                          {-30.0, 22.0},
                                          {-12.0, -18.0},
                                          {-14.0, 0.0},
                                          {-12.0, 18.0},
                                          {8.0, -20.0},
                                          {10.0, 0.0},
                                          {8.0, 20.0}}};
constexpr std::array<Vec2, 11> kKickOffAttack = {{{-50.0, 0.0},
                                                  {-36.0, -22.0},
                                                  {-38.0, -8.0},
                                                  {-38.0, 8.0},
                                                  {-36.0, 22.0},
                                                  {-20.0, -18.0},
                                                  {-12.0, 0.0},
                                                  {-20.0, 18.0},
                                                  {-2.0, -14.0},
                                                  {-0.5, 0.0},
                                                  {-2.0, 14.0}}};
constexpr std::array<Vec2, 11> kKickOffDefend = {{{-50.0, 0.0},
                                                  {-36.0, -22.0},
                                                  {-38.0, -8.0},
                                                  {-38.0, 8.0},
                                                  {-36.0, 22.0},
                                                  {-20.0, -18.0},
                                                  {-18.0, 0.0},
                                                  {-20.0, 18.0},
                                                  {-11.0, -16.0},
                                                  {-11.0, 0.0},
                                                  {-11.0, 16.0}}};

bool OnPitch(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kHalfLength &&
         std::abs(p.y) <= kHalfWidth;
}

std::string Where(Vec2 p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}

[[noreturn]] void Fail(int unum, const HomeRole& r, const std::string& what) {
  throw std::invalid_argument("formation role " + std::to_string(unum) + " (" + LineName(r.line) +
                              "): " + what);
}

void Validate(int unum, const HomeRole& r) {
  if ((unum == 1) != (r.line == Line::kGoalie)) {
    Fail(unum, r, "role 1 and only role 1 must be the goalie");
  }
  if (!OnPitch(r.home)) Fail(unum, r, "home " + Where(r.home) + " is off the pitch");
  if (!(r.min_x <= r.max_x && r.min_y <= r.max_y)) Fail(unum, r, "empty range");
  if (!OnPitch({r.min_x, r.min_y}) || !OnPitch({r.max_x, r.max_y})) {
    Fail(unum, r, "range is off the pitch");
  }
  if (r.home.x < r.min_x || r.home.x > r.max_x || r.home.y < r.min_y || r.home.y > r.max_y) {
    Fail(unum, r, "home " + Where(r.home) + " is outside its range");
  }
  if (!(r.shift.x >= 0.0 && r.shift.x <= 1.0 && r.shift.y >= 0.0 && r.shift.y <= 1.0)) {
    Fail(unum, r, "shift fractions must be in [0, 1]");
  }
  for (const bool attack : {true, false}) {
    const Vec2 k = attack ? r.kick_off_attack : r.kick_off_defend;
    const std::string name =
        attack ? "kick-off (attacking) position " : "kick-off (defending) position ";
    if (!OnPitch(k)) Fail(unum, r, name + Where(k) + " is off the pitch");
    if (k.x > 0.0) Fail(unum, r, name + Where(k) + " is in the opponents' half");
    if (!attack && k.r() < Formation::kKickOffMinDistance) {
      Fail(unum, r, name + Where(k) + " is in the centre circle");
    }
  }
}

}  // namespace

const char* LineName(Line line) {
  switch (line) {
    case Line::kGoalie:
      return "goalie";
    case Line::kDefense:
      return "defender";
    case Line::kMidfield:
      return "midfielder";
    case Line::kForward:
      return "forward";
  }
  return "?";
}

Formation::Formation(const std::array<HomeRole, 11>& roles) : roles_(roles) {
  for (int u = 1; u <= 11; ++u) Validate(u, roles_[static_cast<std::size_t>(u - 1)]);
}

Formation Formation::FromHomes(const std::array<Vec2, 11>& homes) {
  std::array<HomeRole, 11> roles;
  for (std::size_t i = 0; i < roles.size(); ++i) {
    HomeRole r = LineDefaults(kLines[i]);
    r.home = homes[i];
    // the range widened to hold the home (a home off the pitch is caught by the validation)
    if (std::isfinite(r.home.x) && std::isfinite(r.home.y)) {
      r.min_x = std::max(-kHalfLength, std::min(r.min_x, r.home.x));
      r.max_x = std::min(kHalfLength, std::max(r.max_x, r.home.x));
      r.min_y = std::max(-kHalfWidth, std::min(r.min_y, r.home.y));
      r.max_y = std::min(kHalfWidth, std::max(r.max_y, r.home.y));
    }
    r.kick_off_attack = kKickOffAttack[i];
    r.kick_off_defend = kKickOffDefend[i];
    roles[i] = r;
  }
  return Formation(roles);
}

Formation Formation::CMUnitedLike() {
  return FromHomes(kHomes);
}

const HomeRole& Formation::role(int unum) const {
  if (unum < 1 || unum > 11) {
    throw std::out_of_range("formation: unum " + std::to_string(unum) + " is not 1..11");
  }
  return roles_[static_cast<std::size_t>(unum - 1)];
}

Vec2 Formation::Position(int unum, Vec2 ball) const {
  const HomeRole& r = role(unum);
  // a ball off the pitch (out of play) counts as on its edge
  const double bx = std::clamp(ball.x, -kHalfLength, kHalfLength);
  const double by = std::clamp(ball.y, -kHalfWidth, kHalfWidth);
  return {std::clamp(r.home.x + r.shift.x * bx, r.min_x, r.max_x),
          std::clamp(r.home.y + r.shift.y * by, r.min_y, r.max_y)};
}

Vec2 Formation::KickOffPosition(int unum, bool we_kick_off) const {
  const HomeRole& r = role(unum);
  return we_kick_off ? r.kick_off_attack : r.kick_off_defend;
}

}  // namespace imbbop::agent
