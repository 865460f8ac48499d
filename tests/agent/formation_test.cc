// The formation: positions on the pitch and in their lines for any ball, the shift with the
// ball, the mirror for the right side, kick-off positions the simulator's referee accepts, and
// the validation errors.
#include "imbbop/agent/formation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "imbbop/sim/params.h"
#include "imbbop/sim/slot.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop::agent {
namespace {

constexpr double kHalfLength = Params::kPitchLength / 2.0;
constexpr double kHalfWidth = Params::kPitchWidth / 2.0;

// balls on a 1 m grid over the pitch and up to 2.5 m beyond it, then 20,000 random ones (fixed
// seed)
std::vector<Vec2> Balls() {
  std::vector<Vec2> balls;
  for (int x = -55; x <= 55; ++x) {
    for (int y = -36; y <= 36; ++y) balls.push_back({double(x), double(y)});
  }
  std::mt19937_64 gen(12);
  std::uniform_real_distribution<double> ux(-kHalfLength, kHalfLength);
  std::uniform_real_distribution<double> uy(-kHalfWidth, kHalfWidth);
  for (int i = 0; i < 20000; ++i) balls.push_back({ux(gen), uy(gen)});
  return balls;
}

bool OnPitch(Vec2 p) {
  return std::abs(p.x) <= kHalfLength && std::abs(p.y) <= kHalfWidth;
}

TEST(FormationTest, TheDefaultIsAFourThreeThreeWithTheGoalieFirst) {
  const Formation f = Formation::CMUnitedLike();
  std::array<int, 4> count{};
  for (int u = 1; u <= 11; ++u) ++count[static_cast<std::size_t>(f.role(u).line)];
  EXPECT_EQ(count, (std::array<int, 4>{1, 4, 3, 3}));
  EXPECT_EQ(f.role(1).line, Line::kGoalie);
  EXPECT_THROW(f.role(0), std::out_of_range);
  EXPECT_THROW(f.Position(12, {}), std::out_of_range);
  // with the ball at the centre spot every role is at its home
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(f.Position(u, {0, 0}), f.role(u).home) << u;
}

TEST(FormationTest, EveryPositionIsOnThePitchAndTheLinesStayOrdered) {
  const Formation f = Formation::CMUnitedLike();
  for (const Vec2 b : Balls()) {
    // the back-most and front-most x of each line
    std::array<double, 4> lo{1e9, 1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9, -1e9};
    for (int u = 1; u <= 11; ++u) {
      const Vec2 p = f.Position(u, b);
      ASSERT_TRUE(OnPitch(p)) << "unum " << u << " ball " << b.x << "," << b.y;
      const auto l = static_cast<std::size_t>(f.role(u).line);
      lo[l] = std::min(lo[l], p.x);
      hi[l] = std::max(hi[l], p.x);
      if (f.role(u).line == Line::kGoalie) {
        // near its goal: in front of the goal line, between the posts
        ASSERT_LE(p.x, -kHalfLength + 6.0);
        ASSERT_LE(std::abs(p.y), Params::kGoalAreaWidth / 2.0);
      }
      if (f.role(u).line == Line::kDefense) {
        ASSERT_LT(p.x, 0.0);  // never in their half
      }
    }
    for (std::size_t l = 1; l < 4; ++l) {
      ASSERT_LT(hi[l - 1], lo[l]) << "line " << l << " ball " << b.x << "," << b.y;
    }
  }
}

TEST(FormationTest, PositionsShiftWithTheBallMonotonically) {
  const Formation f = Formation::CMUnitedLike();
  for (int u = 1; u <= 11; ++u) {
    for (double y = -34; y <= 34; y += 17) {
      Vec2 prev = f.Position(u, {-kHalfLength, y});
      for (double x = -kHalfLength + 0.5; x <= kHalfLength; x += 0.5) {
        const Vec2 p = f.Position(u, {x, y});
        ASSERT_GE(p.x, prev.x) << u;  // never moves back when the ball moves forward
        ASSERT_EQ(p.y, prev.y) << u;  // and stays on its y
        prev = p;
      }
    }
    for (double x = -50; x <= 50; x += 25) {
      Vec2 prev = f.Position(u, {x, -kHalfWidth});
      for (double y = -kHalfWidth + 0.5; y <= kHalfWidth; y += 0.5) {
        const Vec2 p = f.Position(u, {x, y});
        ASSERT_GE(p.y, prev.y) << u;
        ASSERT_EQ(p.x, prev.x) << u;
        prev = p;
      }
    }
    // it really moves: forward and sideways from the centre spot
    const Vec2 home = f.Position(u, {0, 0});
    EXPECT_GT(f.Position(u, {10, 0}).x, home.x) << u;
    EXPECT_LT(f.Position(u, {-10, 0}).x, home.x) << u;
    EXPECT_GT(f.Position(u, {0, 10}).y, home.y) << u;
    EXPECT_LT(f.Position(u, {0, -10}).y, home.y) << u;
  }
  // the exact rule for a midfielder: home + (0.5, 0.3) * ball
  EXPECT_EQ(f.Position(7, {20, 10}), (Vec2{-14.0 + 10.0, 3.0}));
  // the defenders' rule, home + (0.15, 0.15) * ball, with the ball on their goal line and on ours
  EXPECT_DOUBLE_EQ(f.Position(3, {52.5, 0}).x, -32.0 + 0.15 * 52.5);
  EXPECT_DOUBLE_EQ(f.Position(3, {-52.5, 0}).x, -32.0 - 0.15 * 52.5);
  EXPECT_DOUBLE_EQ(f.Position(2, {-35.0, -20.0}).y, -22.0 - 3.0);
  // the goalie: -49 - 0.05 * 52.5 = -51.625 is clamped to its range, 1.5 m before the goal line
  EXPECT_EQ(f.Position(1, {-52.5, 0}).x, -51.0);
  EXPECT_EQ(f.Position(1, {-20.0, 0}).x, -49.0 - 0.05 * 20.0);
  EXPECT_EQ(f.Position(1, {52.5, 34}), (Vec2{-47.0, 0.15 * 34.0}));
  // a ball off the pitch counts as on its edge
  EXPECT_EQ(f.Position(9, {80, 60}), f.Position(9, {52.5, 34}));
}

// A ball on a wing in our third, level with our penalty area or deeper (x <= -34 m, outside
// the penalty area's width: |y| >= 20.16 m), is nearer the full-back of that wing (unum 2 for
// y < 0, 5 for y > 0) than any other field player's position. With the old rule (defenders
// shifting 0.5 / 0.3 like the other lines) the wide midfielder was nearer, e.g. for the ball
// at (-35, -20): full-back 2 at (-44, -28), 12 m away, midfielder 6 at (-29.5, -24), 7 m.
TEST(FormationTest, TheFullBackIsNearestABallOnItsWingInOurThird) {
  const Formation f = Formation::CMUnitedLike();
  const double wing = Params::kPenaltyAreaWidth / 2.0;
  int balls = 0;
  for (double x = -kHalfLength; x <= -34.0; x += 0.5) {
    for (double ay = wing; ay <= kHalfWidth; ay += 0.5) {
      for (const double y : {-ay, ay}) {
        const Vec2 ball{x, y};
        const int back = y < 0 ? 2 : 5;
        const double d = (f.Position(back, ball) - ball).r();
        for (int u = 2; u <= 11; ++u) {
          if (u == back) continue;
          ASSERT_LT(d, (f.Position(u, ball) - ball).r())
              << "ball " << x << "," << y << ": unum " << u << " is nearer than " << back;
        }
        ++balls;
      }
    }
  }
  EXPECT_GT(balls, 1000);
}

TEST(FormationTest, TheRightTeamsFormationMirrorsTheLeftTeams) {
  const Formation f = Formation::CMUnitedLike();
  EXPECT_EQ(OwnToGlobal(Side::kLeft, {3, -4}), (Vec2{3, -4}));
  EXPECT_EQ(OwnToGlobal(Side::kRight, {3, -4}), (Vec2{-3, 4}));
  for (const Vec2 b : Balls()) {
    ASSERT_EQ(GlobalToOwn(Side::kRight, OwnToGlobal(Side::kRight, b)), b);
    for (int u = 1; u <= 11; ++u) {
      const Vec2 l = OwnToGlobal(Side::kLeft, f.Position(u, GlobalToOwn(Side::kLeft, b)));
      const Vec2 r = OwnToGlobal(Side::kRight, f.Position(u, GlobalToOwn(Side::kRight, -b)));
      // the ball mirrored through the centre puts the right team's player at the mirror point
      ASSERT_EQ(l, -r) << u;
    }
  }
  // the right team's defenders are in the right (positive x) half
  EXPECT_GT(OwnToGlobal(Side::kRight, f.Position(2, {0, 0})).x, 0.0);
}

// both teams moved to their kick-off positions with the move command before kick-off, then one
// step in kick_off mode; returns how far the referee moved each of the 22 players (m)
std::array<double, kMaxPlayers> KickOffDisplacement(const Formation& f, Side kicker) {
  const Params p = Params::Rcss19();
  World w = MakeWorld(p, 7);
  for (const Side s : {Side::kLeft, Side::kRight}) {
    for (int u = 1; u <= 11; ++u) {
      // somewhere legal but not the target, facing the opponent's goal
      AddPlayer(p, w, s, u, u == 1, OwnToGlobal(s, {-40.0 + u, -30.0}), s == Side::kLeft ? 0 : 180);
    }
  }
  for (const Side s : {Side::kLeft, Side::kRight}) {
    for (int u = 1; u <= 11; ++u) {
      const Vec2 k = f.KickOffPosition(u, s == kicker);
      EXPECT_TRUE(ApplyBody(p, w, SlotOf(s, u), BodyCommand::Move(k.x, k.y)));
    }
  }
  std::array<Vec2, kMaxPlayers> before;
  for (int i = 0; i < kMaxPlayers; ++i) before[static_cast<std::size_t>(i)] = w.players[i].pos;
  TrainerChangeMode(p, w, kicker == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
  EXPECT_EQ(w.kick_off_side, kicker);
  Step(p, w);
  EXPECT_EQ(w.play_mode, kicker == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
  std::array<double, kMaxPlayers> moved;
  for (int i = 0; i < kMaxPlayers; ++i) {
    const auto k = static_cast<std::size_t>(i);
    moved[k] = w.players[i].pos.dist(before[k]);
  }
  // the kicking side's taker can kick the ball at once
  bool taker = false;
  for (int u = 1; u <= 11; ++u) taker = taker || Kickable(p, w, SlotOf(kicker, u));
  EXPECT_TRUE(taker);
  return moved;
}

TEST(FormationTest, KickOffPositionsAreLegalForTheReferee) {
  const Formation f = Formation::CMUnitedLike();
  for (int u = 1; u <= 11; ++u) {
    for (const bool we : {true, false}) {
      const Vec2 k = f.KickOffPosition(u, we);
      EXPECT_LE(k.x, 0.0) << u;  // own half
      EXPECT_TRUE(OnPitch(k)) << u;
      if (!we) {
        EXPECT_GT(k.r(), Params::kCenterCircleRadius + Params::Rcss19().player_size) << u;
      }
    }
  }
  // exactly one player at the ball when we kick off
  int at_ball = 0;
  for (int u = 1; u <= 11; ++u) at_ball += f.KickOffPosition(u, true).r() < 1.0 ? 1 : 0;
  EXPECT_EQ(at_ball, 1);
  for (const Side kicker : {Side::kLeft, Side::kRight}) {
    const auto moved = KickOffDisplacement(f, kicker);
    for (int i = 0; i < kMaxPlayers; ++i) {
      EXPECT_EQ(moved[static_cast<std::size_t>(i)], 0.0) << "slot " << i;
    }
  }
}

TEST(FormationTest, TheRefereeCheckCatchesAnIllegalKickOffPosition) {
  // the check above can fail: the right team's taker at its attacking position (0.5 m from the
  // ball) when the left kicks off is moved out of the circle by the referee
  const Formation f = Formation::CMUnitedLike();
  const Params p = Params::Rcss19();
  World w = MakeWorld(p, 7);
  AddPlayer(p, w, Side::kRight, 10, false, {10, 10}, 180);
  const Vec2 k = f.KickOffPosition(10, true);
  ASSERT_TRUE(ApplyBody(p, w, SlotOf(Side::kRight, 10), BodyCommand::Move(k.x, k.y)));
  ASSERT_EQ(w.player(Side::kRight, 10).pos, OwnToGlobal(Side::kRight, k));
  TrainerChangeMode(p, w, PlayMode::kKickOffLeft);
  Step(p, w);
  EXPECT_GT(w.player(Side::kRight, 10).pos.r(), Params::kCenterCircleRadius);
}

TEST(FormationTest, ValidationNamesTheRole) {
  const Formation d = Formation::CMUnitedLike();
  std::array<Vec2, 11> homes;
  for (int u = 1; u <= 11; ++u) homes[static_cast<std::size_t>(u - 1)] = d.role(u).home;
  EXPECT_NO_THROW(Formation::FromHomes(homes));
  const auto message = [](const auto& make) -> std::string {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  std::array<Vec2, 11> off = homes;
  off[5] = {60.0, 0.0};
  EXPECT_EQ(message([&] { Formation::FromHomes(off); }),
            "formation role 6 (midfielder): home (60.000000, 0.000000) is off the pitch");
  off = homes;
  off[2] = {-30.0, -40.0};
  EXPECT_NE(message([&] { Formation::FromHomes(off); }).find("role 3 (defender)"),
            std::string::npos);
  off = homes;
  off[0] = {0.0, std::nan("")};
  EXPECT_NE(message([&] { Formation::FromHomes(off); }).find("role 1 (goalie)"), std::string::npos);

  std::array<HomeRole, 11> roles;
  for (int u = 1; u <= 11; ++u) roles[static_cast<std::size_t>(u - 1)] = d.role(u);
  EXPECT_NO_THROW(Formation{roles});
  auto bad = roles;
  bad[9].kick_off_defend = {-5.0, 0.0};
  EXPECT_EQ(message([&] { Formation{bad}; }),
            "formation role 10 (forward): kick-off (defending) position (-5.000000, 0.000000) is "
            "in the centre circle");
  bad = roles;
  bad[8].kick_off_attack = {3.0, 0.0};
  EXPECT_NE(
      message([&] { Formation{bad}; }).find("role 9 (forward): kick-off (attacking) position"),
      std::string::npos);
  bad = roles;
  bad[4].line = Line::kGoalie;
  EXPECT_NE(message([&] { Formation{bad}; }).find("role 5 (goalie): role 1 and only role 1"),
            std::string::npos);
  bad = roles;
  bad[6].shift = {1.5, 0.0};
  EXPECT_NE(message([&] { Formation{bad}; }).find("role 7 (midfielder): shift"), std::string::npos);
  bad = roles;
  bad[3].min_x = 10.0;
  EXPECT_NE(message([&] { Formation{bad}; }).find("role 4 (defender): empty range"),
            std::string::npos);
  bad = roles;
  bad[3].max_x = 60.0;
  EXPECT_NE(message([&] { Formation{bad}; }).find("role 4 (defender): range is off the pitch"),
            std::string::npos);
}

}  // namespace
}  // namespace imbbop::agent
