// What every registered strategy must do, whatever it is: play thousands of cycles against
// every strategy of another role, on either side and under either parameter profile, without
// an exception, sending only commands the server accepts as they are, and the same commands
// again after Reset with the same seed. A new strategy is checked here without a line added.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "imbbop/agent/strategy.h"
#include "imbbop/agent/world_model.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

constexpr int kCycles = 2000;    // per pairing, side and profile
constexpr int kTrialLimit = 250;  // cycles before a trial is restarted

// why cmd is not a command the player of slot may send in world as it is ("" if it may)
std::string Illegal(const Params& p, const World& w, int slot, const PlayerCommands& cmd) {
  const BodyCommand& b = cmd.body;
  const auto in = [](double v, double lo, double hi) {
    return std::isfinite(v) && lo <= v && v <= hi;
  };
  using K = BodyCommand::Kind;
  switch (b.kind) {
    case K::kNone:
      break;
    case K::kDash:
      if (!in(b.a, p.min_dash_power, p.max_dash_power)) return "dash power " + std::to_string(b.a);
      if (!in(b.b, p.min_dash_angle, p.max_dash_angle)) return "dash dir " + std::to_string(b.b);
      break;
    case K::kTurn:
      if (!in(b.a, p.minmoment, p.maxmoment)) return "turn moment " + std::to_string(b.a);
      break;
    case K::kKick:
      if (!in(b.a, p.minpower, p.maxpower)) return "kick power " + std::to_string(b.a);
      if (!in(b.b, p.minmoment, p.maxmoment)) return "kick dir " + std::to_string(b.b);
      break;
    case K::kCatch:
      if (!w.players[slot].goalie) return "catch by a field player";
      if (!in(b.a, p.min_catch_angle, p.max_catch_angle)) return "catch dir " + std::to_string(b.a);
      break;
    case K::kMove:
      if (w.play_mode == PlayMode::kPlayOn) return "move during play on";
      break;
    case K::kTackle:
      if (!in(b.a, p.minmoment, p.maxmoment)) return "tackle dir " + std::to_string(b.a);
      break;
  }
  if (cmd.turn_neck && !in(cmd.neck_moment, p.minneckmoment, p.maxneckmoment)) {
    return "turn_neck moment " + std::to_string(cmd.neck_moment);
  }
  return "";
}

// A player on the pitch for a test: its strategy and role.
struct Seat {
  const StrategyInfo* info;
  std::unique_ptr<Agent> agent;
  int slot = -1;
};

// where the ball carrier (a field player, at the attacker's end) and the others start
void StartTrial(const Params& params, World& w, const std::vector<Seat>& seats, Side attacker,
                std::mt19937_64& rng) {
  const double dir = attacker == Side::kLeft ? 1.0 : -1.0;  // toward the attacked goal
  std::uniform_real_distribution<double> x(5.0, 35.0), y(-20.0, 20.0);
  const Vec2 carrier{dir * x(rng), y(rng)};
  const Vec2 still{};
  TrainerChangeMode(params, w, PlayMode::kPlayOn);
  TrainerMoveBall(w, carrier + Vec2{dir * 0.6, 0.0}, still);
  for (const Seat& s : seats) {
    const Player& pl = w.players[s.slot];
    const double side_dir = pl.side == Side::kLeft ? 1.0 : -1.0;
    Vec2 pos;
    if (pl.goalie) {
      pos = {side_dir * -51.0, 0.0};  // on its own goal line
    } else if (pl.side == attacker) {
      pos = carrier;
    } else {
      pos = {carrier.x + dir * 10.0, -carrier.y * 0.5};  // a defender goalside
    }
    const double body = side_dir > 0 ? 0.0 : 180.0;
    TrainerMovePlayer(params, w, s.slot, pos, &body, &still);
  }
  TrainerRecover(params, w);
}

// Plays cycles of the seats' agents (index 0 is the one under test) from seed and returns the
// tested agent's commands, cycle by cycle; fails the test at the first illegal command of any.
std::vector<PlayerCommands> Play(const Params& params, std::vector<Seat>& seats, Side attacker,
                                 std::uint64_t seed) {
  World w = MakeWorld(params, seed);
  for (Seat& s : seats) {
    const bool goalie = s.info->role == Role::kGoalie;
    const Side side = (s.info->role == Role::kGoalie || s.info->role == Role::kDefender)
                          ? Opponent(attacker)
                          : attacker;
    const int unum = goalie ? 1 : 9;
    s.slot = SlotOf(side, unum);
    AddPlayer(params, w, side, unum, goalie, {0, 0}, 0);
  }
  std::mt19937_64 rng(seed);
  StartTrial(params, w, seats, attacker, rng);
  std::vector<PlayerCommands> out;
  Commands cmds{};
  int trial = 0;
  for (int c = 0; c < kCycles; ++c) {
    for (Seat& s : seats) {
      cmds[s.slot] = s.agent->Act(ExactBelief(w, s.slot));
      const std::string why = Illegal(params, w, s.slot, cmds[s.slot]);
      if (!why.empty()) {
        ADD_FAILURE() << s.agent->Spec() << " at cycle " << c << ": " << why;
        return out;
      }
    }
    out.push_back(cmds[seats[0].slot]);
    Step(params, w, cmds);
    if (w.play_mode != PlayMode::kPlayOn || w.ball_catcher >= 0 || ++trial > kTrialLimit) {
      StartTrial(params, w, seats, attacker, rng);
      for (Seat& s : seats) s.agent->Reset();
      trial = 0;
    }
  }
  return out;
}

bool Same(const PlayerCommands& x, const PlayerCommands& y) {
  return x.body.kind == y.body.kind && x.body.a == y.body.a && x.body.b == y.body.b &&
         x.turn_neck == y.turn_neck && x.neck_moment == y.neck_moment;
}

// the spec string of every registered strategy at its defaults, and of each of its aliases
std::vector<std::string> SpecsOf(const StrategyInfo& info) {
  std::vector<std::string> specs = {info.name};
  for (const StrategyAlias& a : info.aliases) specs.push_back(a.alias);
  return specs;
}

TEST(RegistryTest, NamesAndAliasesAreUniqueAndParseToTheirStrategy) {
  std::set<std::string> names;
  for (const StrategyInfo& i : Strategies()) {
    EXPECT_TRUE(names.insert(i.name).second) << i.name << " registered twice";
    EXPECT_NE(i.make, nullptr) << i.name;
    EXPECT_FALSE(i.doc.empty()) << i.name;
    for (const ParamSpec& p : i.params) {
      EXPECT_LE(p.min, p.default_value) << i.name << "." << p.name;
      EXPECT_LE(p.default_value, p.max) << i.name << "." << p.name;
    }
    for (const StrategyAlias& a : i.aliases) {
      EXPECT_TRUE(names.insert(a.alias).second) << a.alias << " names two things";
      const StrategySpec s = ParseStrategy(a.alias, i.role);
      EXPECT_EQ(s.name, i.name) << a.alias;
      EXPECT_EQ(s.ToString(), ParseStrategy(a.spec, i.role).ToString()) << a.alias;
    }
  }
  // Strategies() is sorted by role
  for (std::size_t k = 1; k < Strategies().size(); ++k) {
    EXPECT_LE(Strategies()[k - 1].role, Strategies()[k].role);
  }
}

TEST(RegistryTest, RolesHaveNames) {
  std::set<std::string_view> seen;
  for (const Role r : kRoles) {
    EXPECT_TRUE(seen.insert(RoleName(r)).second);
    EXPECT_EQ(ParseRole(RoleName(r)), r);
  }
  EXPECT_EQ(ParseRole("striker"), Role::kStriker);
  EXPECT_EQ(ParseRole("goalie"), Role::kGoalie);
  EXPECT_EQ(ParseRole("keeper"), std::nullopt);
}

TEST(RegistryTest, EveryStrategyPlaysLegallyAndDeterministically) {
  int pairings = 0;
  for (const StrategyInfo& tested : Strategies()) {
    for (const StrategyInfo& opponent : Strategies()) {
      if (opponent.role == tested.role) continue;
      for (const std::string& spec : SpecsOf(tested)) {
        for (const char* profile : {"era1999", "rcss19"}) {
          const Params params = Params::Profile(profile);
          for (const Side attacker : {Side::kLeft, Side::kRight}) {
            SCOPED_TRACE(spec + " vs " + opponent.name + ", " + profile +
                         (attacker == Side::kLeft ? ", attacking right" : ", attacking left"));
            std::vector<Seat> seats;
            seats.push_back({&tested, MakeStartedAgent(params, ParseStrategy(spec, tested.role))});
            seats.push_back(
                {&opponent, MakeStartedAgent(params, ParseStrategy(opponent.name, opponent.role))});
            const std::uint64_t seed = 17 + static_cast<std::uint64_t>(pairings);
            std::vector<PlayerCommands> first, again;
            ASSERT_NO_THROW(first = Play(params, seats, attacker, seed));
            ASSERT_EQ(first.size(), static_cast<std::size_t>(kCycles));
            for (Seat& s : seats) s.agent->Reset();
            ASSERT_NO_THROW(again = Play(params, seats, attacker, seed));
            ASSERT_EQ(again.size(), first.size());
            for (std::size_t c = 0; c < first.size(); ++c) {
              ASSERT_TRUE(Same(first[c], again[c])) << "cycle " << c << " differs after Reset";
            }
            ++pairings;
          }
        }
      }
    }
  }
  EXPECT_GE(pairings, 4);
}

}  // namespace
}  // namespace imbbop::agent
