// Determinism: a seed fixes the whole noisy simulation bit for bit, in any thread, and a World
// is a plain value (a copy steps exactly as the original).
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "imbbop/geom/vec2.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/play_mode.h"
#include "imbbop/sim/step.h"
#include "imbbop/sim/world.h"

namespace imbbop {
namespace {

constexpr std::uint64_t kSeed = 20240601;
constexpr int kCycles = 10000;

// Hash(world) after RunGame(Params::Rcss19(), kSeed, kCycles).
//
// A change of this value means the simulation changed (physics, referee, noise draws, command
// order, Hash itself, or the policy below): check that the change is intended, then regenerate
// it by running
//   ./build/tests/sim_determinism_test --gtest_filter='*SameSeedGivesGoldenHash*'
// and pasting the hash the failure message prints. The value was computed on x86-64 with
// glibc 2.36's libm (sin/cos/atan2 come from libm, whose last bits may differ on another libm
// or CPU variant: a mismatch on a new platform alone is a portability finding, not a bug in
// the change under review).
// (Changed with TimeRef: half time at cycle 3,000 and time over at 6,000 now interrupt the game;
// the policy's trainer restarts play each time; Hash now covers TimeRef's and OffsideRef's memory.)
// (Changed when the body direction became radians, as the server stores it, and Deg2Rad the
// server's a * (pi / 180): the turns, dashes and kicks change in their last bits.)
// (Changed when the rcss19 defaults became the values the server reads from its server.conf,
// player_size 0.30000000000000004 and seven more, and Hash came to cover the penalty and
// illegal-defence referees, the view, every command counter and FreeKickRef's goal-kick count.)
constexpr std::uint64_t kGoldenHash = 0x2ada672646cd921bULL;

// Both teams of 11, left goalie at its goal, field players spread over their halves.
void AddTeams(const Params& params, World& w) {
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const double s = Sign(side);
    AddPlayer(params, w, side, 1, true, {-50.0 * s, 0.0}, side == Side::kLeft ? 0.0 : 180.0);
    for (int unum = 2; unum <= kTeamSize; ++unum) {
      const int i = unum - 2;
      const Vec2 pos{-s * (8.0 + 9.0 * (i % 4)), -24.0 + 16.0 * (i / 4) + 3.0 * (i % 2)};
      AddPlayer(params, w, side, unum, false, pos, side == Side::kLeft ? 0.0 : 180.0);
    }
  }
}

// A simple deterministic policy: kick toward the opponent's goal when kickable, else turn
// toward the ball when it is more than 20 deg off the body, else dash 80.
Commands Policy(const Params& params, const World& w) {
  Commands cmds{};
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    const Player& p = w.players[slot];
    if (!p.enabled) continue;
    if (Kickable(params, w, slot)) {
      const Vec2 goal{Params::kPitchLength / 2.0 * Sign(p.side), 0.0};
      cmds[slot].body = BodyCommand::Kick(100.0, NormalizeDeg((goal - p.pos).th_deg() - p.body));
      continue;
    }
    const double turn = NormalizeDeg((w.ball.pos - p.pos).th_deg() - p.body);
    cmds[slot].body = std::fabs(turn) > 20.0 ? BodyCommand::Turn(turn) : BodyCommand::Dash(80.0);
  }
  return cmds;
}

// Steps w for cycles cycles under Policy; whenever the play mode leaves play_on the trainer
// puts the ball back at the centre and restarts play_on. Returns how many restarts it made.
int Play(const Params& params, World& w, int cycles) {
  int restarts = 0;
  for (int c = 0; c < cycles; ++c) {
    Step(params, w, Policy(params, w));
    if (w.play_mode != PlayMode::kPlayOn) {
      TrainerMoveBall(w, {0.0, 0.0});
      TrainerChangeMode(params, w, PlayMode::kPlayOn);
      ++restarts;
    }
  }
  return restarts;
}

World NewGame(const Params& params, std::uint64_t seed) {
  World w = MakeWorld(params, seed);
  AddTeams(params, w);
  TrainerChangeMode(params, w, PlayMode::kPlayOn);
  return w;
}

World RunGame(const Params& params, std::uint64_t seed, int cycles) {
  World w = NewGame(params, seed);
  Play(params, w, cycles);
  return w;
}

TEST(DeterminismTest, SameSeedGivesGoldenHash) {
  const Params params = Params::Rcss19();
  ASSERT_GT(params.ball_rand, 0.0);
  ASSERT_GT(params.player_rand, 0.0);
  ASSERT_GT(params.kick_rand, 0.0);
  World w = NewGame(params, kSeed);
  const int restarts = Play(params, w, kCycles);
  const std::uint64_t h = Hash(w);
  EXPECT_EQ(h, kGoldenHash) << fmt::format("the hash is now 0x{:016x}ULL", h);
  // the run is a real game: the clock ran (a kick called offside stops it for that cycle, each
  // such call a restart) and the policy moved players and ball about
  EXPECT_GE(w.time, kCycles - restarts);
  EXPECT_GT(w.players[SlotOf(Side::kLeft, 5)].counts.dash, 100);
  EXPECT_GT(w.players[SlotOf(Side::kRight, 5)].counts.turn, 10);
  int kicks = 0;
  for (const Player& p : w.players) kicks += p.counts.kick;
  EXPECT_GT(kicks, 100);
  RecordProperty("restarts", restarts);
  RecordProperty("kicks", kicks);
  // and running it again in the same process gives the same bits
  EXPECT_EQ(Hash(RunGame(params, kSeed, kCycles)), h);
}

TEST(DeterminismTest, FourThreadsAtOnceGiveTheSameHash) {
  const Params params = Params::Rcss19();
  const std::uint64_t single = Hash(RunGame(params, kSeed, kCycles));
  std::array<std::uint64_t, 4> hashes{};
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < hashes.size(); ++i) {
    threads.emplace_back(
        [&params, &hashes, i] { hashes[i] = Hash(RunGame(params, kSeed, kCycles)); });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < hashes.size(); ++i) {
    EXPECT_EQ(hashes[i], single) << "thread " << i;
    EXPECT_EQ(hashes[i], kGoldenHash) << "thread " << i;
  }
}

TEST(DeterminismTest, DifferentSeedsGiveDifferentGames) {
  const Params params = Params::Rcss19();
  constexpr int kShort = 1000;
  std::set<std::uint64_t> hashes;
  std::vector<Vec2> balls;
  const std::uint64_t seeds[] = {kSeed, kSeed + 1, 1, 2, 0xdeadbeefULL};
  for (const std::uint64_t seed : seeds) {
    const World w = RunGame(params, seed, kShort);
    hashes.insert(Hash(w));
    // a player's position (the ball may just have been put back at the centre)
    balls.push_back(w.players[SlotOf(Side::kLeft, 7)].pos);
  }
  EXPECT_EQ(hashes.size(), std::size(seeds));
  // not only the generator's state differs: the noise drove the games apart
  for (std::size_t i = 0; i < balls.size(); ++i) {
    for (std::size_t j = i + 1; j < balls.size(); ++j) {
      EXPECT_NE(balls[i], balls[j]) << "seeds " << seeds[i] << " and " << seeds[j];
    }
  }
}

TEST(DeterminismTest, ACopiedWorldStepsLikeTheOriginal) {
  const Params params = Params::Rcss19();
  World original = RunGame(params, kSeed, 500);
  const std::uint64_t before = Hash(original);
  World copy = original;
  ASSERT_EQ(Hash(copy), before);
  // stepping the copy leaves the original alone
  Play(params, copy, 1000);
  EXPECT_NE(Hash(copy), before);
  EXPECT_EQ(Hash(original), before);
  // the original stepped the same way ends in the same bits
  Play(params, original, 1000);
  EXPECT_EQ(Hash(original), Hash(copy));
  EXPECT_EQ(original.ball.pos, copy.ball.pos);
  EXPECT_EQ(original.rng, copy.rng);
  for (int s = 0; s < kMaxPlayers; ++s) {
    EXPECT_EQ(original.players[s].pos, copy.players[s].pos) << s;
    EXPECT_EQ(original.players[s].stamina, copy.players[s].stamina) << s;
  }
  // and both equal one uninterrupted run of 1500 cycles
  EXPECT_EQ(Hash(RunGame(params, kSeed, 1500)), Hash(original));
}

}  // namespace
}  // namespace imbbop
