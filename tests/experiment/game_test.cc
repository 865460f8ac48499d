// A whole game as rcssserver 19 referees it: 22 random agents play both halves to time over,
// reaching every play mode the referee can call, deterministically; the events the runner
// records agree with the world; the .rcg it writes reads back; bad sides are refused.
#include "imbbop/experiment/game.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "../test_util.h"
#include "imbbop/agent/random_agent.h"
#include "imbbop/io/rcg_read.h"
#include "imbbop/sim/step.h"

namespace imbbop::experiment {
namespace {

// The golden game's seed: the World's generator, and (with the slot) every agent's.
constexpr std::uint64_t kSeed = 45;

// Hash(world) at the end of the golden game (FullGameReachesEveryModeToTimeOver).
//
// A change of this value means the game changed (the simulator or its referee, the random
// agent, the runner's kick-off starts, Hash itself): check that the change is intended, then
// regenerate it by running
//   ./build/tests/experiment_game_test --gtest_filter='*FullGameReachesEveryMode*'
// and pasting the hash the failure message prints. If the changed game no longer reaches
// every mode of kReachable or shows no red card (the failure names what is missing), pick a
// new kSeed: the first one from kSeed up that does, with its hash, is printed by
//   ./build/tests/experiment_game_test --gtest_also_run_disabled_tests --gtest_filter='*Find*'
// (about four seeds in five reach every mode; one in seven shows a red card). The value was
// computed on x86-64 with glibc 2.36's libm (see tests/sim/determinism_test.cc: a mismatch on
// a new platform alone is a portability finding).
constexpr std::uint64_t kGoldenHash = 0x26aa6d62bd1f7d16ULL;

// rcssserver 19's defaults but for what makes the game end at time over after its two halves
// whatever the score: no extra halves and no penalty shoot-out.
Params GameParams() {
  Params p = Params::Rcss19();
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = 0;
  return p;
}

// Every play mode the referee can reach with GameParams(): every mode rcssserver 19's referees
// call with its defaults, drop_ball included (the world passes through it within a cycle: the
// runner's event says when). Not reachable, and asserted never seen: the null mode; foul_push_l/r
// (no referee of the server calls them); the extra halves' and penalty shoot-out's (off here);
// illegal_defense_l/r (illegal_defense_number is 0 by default, which disables the rule).
constexpr PlayMode kReachable[] = {
    PlayMode::kBeforeKickOff,
    PlayMode::kTimeOver,
    PlayMode::kPlayOn,
    PlayMode::kKickOffLeft,
    PlayMode::kKickOffRight,
    PlayMode::kKickInLeft,
    PlayMode::kKickInRight,
    PlayMode::kFreeKickLeft,
    PlayMode::kFreeKickRight,
    PlayMode::kCornerKickLeft,
    PlayMode::kCornerKickRight,
    PlayMode::kGoalKickLeft,
    PlayMode::kGoalKickRight,
    PlayMode::kAfterGoalLeft,
    PlayMode::kAfterGoalRight,
    PlayMode::kDropBall,
    PlayMode::kOffsideLeft,
    PlayMode::kOffsideRight,
    PlayMode::kBackPassLeft,
    PlayMode::kBackPassRight,
    PlayMode::kFreeKickFaultLeft,
    PlayMode::kFreeKickFaultRight,
    PlayMode::kCatchFaultLeft,
    PlayMode::kCatchFaultRight,
    PlayMode::kIndirectFreeKickLeft,
    PlayMode::kIndirectFreeKickRight,
    PlayMode::kFoulChargeLeft,
    PlayMode::kFoulChargeRight,
};

// 1..11 random agents a side, numbered from 1 (the goalie), each seeded from (seed, slot).
struct RandomTeams {
  RandomTeams(const Params& params, std::uint64_t seed, int per_side = kTeamSize) {
    for (const Side side : {Side::kLeft, Side::kRight}) {
      GameTeam& team = side == Side::kLeft ? left : right;
      for (int unum = 1; unum <= per_side; ++unum) {
        Rng r = Rng::ForStream(seed, static_cast<std::uint64_t>(SlotOf(side, unum)));
        agents.push_back(std::make_unique<agent::RandomAgent>(r.Next()));
        agents.back()->Start(params);
        team.players.push_back({unum, unum == 1, agents.back().get(), {}});
      }
    }
  }
  std::vector<std::unique_ptr<agent::RandomAgent>> agents;
  GameTeam left{"random_l", {}}, right{"random_r", {}};
};

GameOptions Seeded(std::uint64_t seed) {
  GameOptions o;
  o.seed = seed;
  return o;
}

std::string ModeName(PlayMode m) {
  return std::string(PlayModeName(m));
}

// The reachable modes the game did not reach, and the modes it reached that are not reachable.
struct ModeCheck {
  std::vector<std::string> missing, unexpected;
};
ModeCheck CheckModes(const GameResult& r) {
  ModeCheck c;
  std::set<PlayMode> reachable(std::begin(kReachable), std::end(kReachable));
  for (std::size_t i = 0; i < r.modes_seen.size(); ++i) {
    const PlayMode m = static_cast<PlayMode>(i);
    const bool want = reachable.count(m) != 0;
    if (want && !r.modes_seen[i]) c.missing.push_back(ModeName(m));
    if (!want && r.modes_seen[i]) c.unexpected.push_back(ModeName(m) + "#" + std::to_string(i));
  }
  return c;
}

// The set plays a taker kicks off (their player is filled in when it does).
bool IsSetPlayEvent(GameEventKind k) {
  return k == GameEventKind::kKickOff || k == GameEventKind::kKickIn ||
         k == GameEventKind::kCornerKick || k == GameEventKind::kGoalKick ||
         k == GameEventKind::kFreeKick || k == GameEventKind::kIndirectFreeKick;
}

int CountEvents(const GameResult& r, GameEventKind kind) {
  return static_cast<int>(std::count_if(r.events.begin(), r.events.end(),
                                        [&](const GameEvent& e) { return e.kind == kind; }));
}

// Every cycle as an observer sees it.
struct Recorder : GameObserver {
  struct Cycle {
    int time = 0, stoppage_time = 0;
    PlayMode mode = PlayMode::kNull;
    std::array<int, 2> score{};
    std::vector<GameEvent> events;
  };
  void OnCycle(const World& w, std::span<const GameEvent> events) override {
    cycles.push_back(
        {w.time, w.stoppage_time, w.play_mode, w.score, {events.begin(), events.end()}});
  }
  std::vector<Cycle> cycles;
};

TEST(GameTest, FullGameReachesEveryModeToTimeOver) {
  const Params params = GameParams();
  RandomTeams teams(params, kSeed);
  const GameResult r = PlayGame(params, teams.left, teams.right, Seeded(kSeed));
  // both halves to time over at 6,000
  ASSERT_TRUE(r.time_over);
  EXPECT_EQ(r.world.play_mode, PlayMode::kTimeOver);
  EXPECT_EQ(r.world.time, 6000);
  ASSERT_FALSE(r.events.empty());
  const GameEvent& first = r.events.front();
  EXPECT_EQ(first.kind, GameEventKind::kKickOff);
  EXPECT_EQ(first.side, Side::kLeft);
  EXPECT_EQ(first.time, 0);
  EXPECT_EQ(first.stoppage_time, 100);  // kick_off_wait cycles of before_kick_off
  const auto half = std::find_if(r.events.begin(), r.events.end(), [](const GameEvent& e) {
    return e.kind == GameEventKind::kHalfTime;
  });
  ASSERT_NE(half, r.events.end());
  EXPECT_EQ(half->time, 3000);
  EXPECT_EQ(half->side, Side::kRight);
  ASSERT_NE(half + 1, r.events.end());
  EXPECT_EQ((half + 1)->kind, GameEventKind::kKickOff);  // the second half's, by the other side
  EXPECT_EQ((half + 1)->side, Side::kRight);
  EXPECT_EQ((half + 1)->time, 3000);
  EXPECT_EQ((half + 1)->mode, PlayMode::kKickOffRight);
  EXPECT_EQ(r.events.back().kind, GameEventKind::kTimeOver);
  EXPECT_EQ(r.events.back().time, 6000);
  // every mode the referee can reach, and no other
  const ModeCheck modes = CheckModes(r);
  EXPECT_TRUE(modes.missing.empty())
      << "not reached: " << fmt::format("{}", fmt::join(modes.missing, " "));
  EXPECT_TRUE(modes.unexpected.empty())
      << "reached but not reachable: " << fmt::format("{}", fmt::join(modes.unexpected, " "));
  // the cards too
  EXPECT_GE(CountEvents(r, GameEventKind::kYellowCard), 1);
  EXPECT_GE(CountEvents(r, GameEventKind::kRedCard), 1);
  const std::uint64_t h = Hash(r.world);
  EXPECT_EQ(h, kGoldenHash) << fmt::format("the hash is now 0x{:016x}ULL", h);
  RecordProperty("cycles", static_cast<int>(r.cycles));
  RecordProperty("events", static_cast<int>(r.events.size()));
  RecordProperty("score", fmt::format("{}-{}", r.world.score[0], r.world.score[1]));
}

TEST(GameTest, TheSameSeedPlaysTheSameGame) {
  const Params params = GameParams();
  RandomTeams teams(params, kSeed);
  const GameResult a = PlayGame(params, teams.left, teams.right, Seeded(kSeed));
  // fresh agents of the same seeds
  RandomTeams again(params, kSeed);
  const GameResult b = PlayGame(params, again.left, again.right, Seeded(kSeed));
  EXPECT_EQ(Hash(b.world), Hash(a.world));
  EXPECT_EQ(b.events, a.events);
  EXPECT_EQ(b.cycles, a.cycles);
  // the same agents once more: the runner resets them
  const GameResult c = PlayGame(params, teams.left, teams.right, Seeded(kSeed));
  EXPECT_EQ(Hash(c.world), Hash(a.world));
  EXPECT_EQ(c.events, a.events);
  // another World seed is another game
  const GameResult d = PlayGame(params, teams.left, teams.right, Seeded(kSeed + 1));
  EXPECT_NE(Hash(d.world), Hash(a.world));
}

// Checks a game's events against its world and its cycles as an observer saw them.
void CheckEventsAgreeWithTheWorld(std::uint64_t seed) {
  SCOPED_TRACE(fmt::format("seed {}", seed));
  const Params params = GameParams();
  RandomTeams teams(params, seed);
  Recorder rec;
  const GameResult r = PlayGame(params, teams.left, teams.right, Seeded(seed), &rec);
  const World& w = r.world;
  ASSERT_TRUE(r.time_over);
  // the observer saw every cycle and every event, once, in order (a set play's taker is filled
  // in later, when it kicks)
  ASSERT_EQ(static_cast<std::int64_t>(rec.cycles.size()), r.cycles);
  std::vector<GameEvent> seen;
  for (const Recorder::Cycle& c : rec.cycles)
    seen.insert(seen.end(), c.events.begin(), c.events.end());
  ASSERT_EQ(seen.size(), r.events.size());
  int takers = 0, set_plays = 0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    GameEvent e = r.events[i];
    if (IsSetPlayEvent(e.kind) && seen[i].player < 0) {
      ++set_plays;
      takers += e.player >= 0;
      // the taker is of the side taking the set play, but at an indirect free kick, whose
      // clearing leaves the defenders on their goal line, one of whom may kick first
      if (e.player >= 0 && SideOfSlot(e.player) != e.side) {
        EXPECT_EQ(e.kind, GameEventKind::kIndirectFreeKick) << "taker at " << e.time;
      }
      e.player = -1;
    }
    EXPECT_EQ(seen[i], e) << "event " << i;
  }
  EXPECT_GT(takers, set_plays / 2);  // most set plays are taken
  // goals: the score; each by its last toucher
  std::array<int, 2> goals{};
  for (const GameEvent& e : r.events) {
    if (e.kind != GameEventKind::kGoal) continue;
    ++goals[e.side == Side::kLeft ? 0 : 1];
    EXPECT_GE(e.player, 0) << "goal at " << e.time;
  }
  EXPECT_EQ(goals, w.score);
  // a kick-off at each half's start and after each goal
  EXPECT_EQ(CountEvents(r, GameEventKind::kKickOff), 2 + w.score[0] + w.score[1]);
  EXPECT_EQ(CountEvents(r, GameEventKind::kHalfTime), 1);
  EXPECT_EQ(CountEvents(r, GameEventKind::kTimeOver), 1);
  // fouls: each tackler's foul count; cards: the players' flags (a red card with
  // red_card_probability 0 is a second yellow: a yellow card event before it)
  for (int s = 0; s < kMaxPlayers; ++s) {
    const Player& p = w.players[s];
    int fouls = 0, yellows = 0, reds = 0;
    for (const GameEvent& e : r.events) {
      if (e.player != s) continue;
      fouls += e.kind == GameEventKind::kFoul;
      yellows += e.kind == GameEventKind::kYellowCard;
      reds += e.kind == GameEventKind::kRedCard;
      if (e.kind == GameEventKind::kFoul || e.kind == GameEventKind::kYellowCard ||
          e.kind == GameEventKind::kRedCard) {
        EXPECT_EQ(e.side, p.side) << GameEventName(e.kind) << " at " << e.time;
      }
    }
    EXPECT_EQ(fouls, p.foul_count) << "slot " << s;
    EXPECT_EQ(reds, p.red_card ? 1 : 0) << "slot " << s;
    EXPECT_EQ(yellows, p.red_card || p.yellow_card ? 1 : 0) << "slot " << s;
    EXPECT_EQ(p.enabled, !p.red_card) << "slot " << s;
  }
  // the players the events name
  for (const GameEvent& e : r.events) {
    SCOPED_TRACE(fmt::format("{} at {}+{}", GameEventName(e.kind), e.time, e.stoppage_time));
    EXPECT_GE(e.player, -1);
    EXPECT_LT(e.player, kMaxPlayers);
    const auto side_of = [](int slot) { return SideOfSlot(slot); };
    switch (e.kind) {
      case GameEventKind::kOffside:
        // (of the side called offside, but when a team-mate's collision with the ball marked
        // it: OffsideRef keeps the side of the last kick with a push, see referee_offside.cc)
        ASSERT_GE(e.player, 0);
        break;
      case GameEventKind::kFreeKickFault:
        ASSERT_GE(e.player, 0);
        EXPECT_EQ(side_of(e.player), e.side);
        break;
      case GameEventKind::kBackPass:
      case GameEventKind::kCatchFault:
      case GameEventKind::kGoalieCatch:
        ASSERT_GE(e.player, 0);
        EXPECT_EQ(side_of(e.player), e.side);
        EXPECT_TRUE(w.players[e.player].goalie);
        break;
      default:
        break;
    }
  }
  // the modes: every change of mode between cycles has its event, and every event's mode is
  // the cycle's (a kick-off the runner started: the mode the cycle began in)
  PlayMode prev = PlayMode::kBeforeKickOff;
  int prev_time = 0;
  for (const Recorder::Cycle& c : rec.cycles) {
    SCOPED_TRACE(fmt::format("cycle at {}+{} in {}", c.time, c.stoppage_time, ModeName(c.mode)));
    PlayMode began = prev;
    for (const GameEvent& e : c.events) {
      if (e.kind == GameEventKind::kKickOff && e.time == prev_time && e.mode != c.mode &&
          &e == &c.events.front()) {
        began = e.mode;  // the runner's start after the previous cycle
        continue;
      }
      if (e.mode == PlayMode::kNull || e.mode == PlayMode::kDropBall) continue;
      EXPECT_EQ(e.mode, c.mode) << GameEventName(e.kind);
    }
    if (c.mode != began && c.mode != PlayMode::kPlayOn) {
      EXPECT_TRUE(std::any_of(c.events.begin(), c.events.end(),
                              [&](const GameEvent& e) { return e.mode == c.mode; }))
          << "no event for the change from " << ModeName(began);
    }
    prev = c.mode;
    prev_time = c.time;
  }
}

TEST(GameTest, EventsAgreeWithTheWorld) {
  for (std::uint64_t seed = kSeed; seed < kSeed + 4; ++seed) CheckEventsAgreeWithTheWorld(seed);
}

TEST(GameTest, AShootOutsPenaltiesAreEventsThatAgreeWithItsScore) {
  // two 10-cycle halves and no extra time: most random games end 0-0 and go to penalties
  Params params = Params::Rcss19();
  params.half_time = 1.0;
  params.nr_extra_halfs = 0.0;
  ASSERT_NE(params.penalty_shoot_outs, 0.0);
  int shoot_outs = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    RandomTeams teams(params, seed);
    const GameResult r = PlayGame(params, teams.left, teams.right, Seeded(seed));
    ASSERT_TRUE(r.time_over);
    const PenaltyRefState& pen = r.world.referee.penalty;
    if (!pen.started) continue;
    ++shoot_outs;
    std::array<int, 2> scored{}, missed{};
    for (const GameEvent& e : r.events) {
      if (e.kind != GameEventKind::kPenaltyScore && e.kind != GameEventKind::kPenaltyMiss) {
        continue;
      }
      ASSERT_NE(e.side, Side::kNeutral);
      const std::size_t i = e.side == Side::kLeft ? 0 : 1;
      (e.kind == GameEventKind::kPenaltyScore ? scored : missed)[i] += 1;
      if (e.player >= 0) {
        EXPECT_EQ(r.world.players[e.player].side, e.side);
      }
    }
    EXPECT_EQ(scored, pen.points);
    EXPECT_EQ((std::array<int, 2>{scored[0] + missed[0], scored[1] + missed[1]}), pen.taken);
    EXPECT_GT(pen.taken[0] + pen.taken[1], 0);
  }
  EXPECT_GE(shoot_outs, 3) << "of 6 games of two 10-cycle halves";
}

TEST(GameTest, TheRcgReadsBack) {
  const Params params = GameParams();
  RandomTeams teams(params, kSeed);
  const std::string path = (test::Scratch() / "game.rcg").string();
  Recorder rec;
  struct Both : GameObserver {
    GameObserver* a;
    GameObserver* b;
    Both(GameObserver* x, GameObserver* y) : a(x), b(y) {}
    void OnCycle(const World& w, std::span<const GameEvent> e) override {
      a->OnCycle(w, e);
      b->OnCycle(w, e);
    }
  };
  GameRcgLog log(path, params, teams.left.name, teams.right.name);
  Both both(&rec, &log);
  const GameResult r = PlayGame(params, teams.left, teams.right, Seeded(kSeed), &both);
  log.Close();
  const io::Replay replay = io::LoadReplay(path);
  // a show per cycle but those before a kick-off, as rcssserver logs a game
  std::set<std::string> modes;
  std::int64_t shows = 0;
  for (const Recorder::Cycle& c : rec.cycles) {
    if (c.mode == PlayMode::kBeforeKickOff) continue;
    ++shows;
    modes.insert(ModeName(c.mode));
  }
  EXPECT_EQ(log.shows(), shows);
  ASSERT_EQ(static_cast<std::int64_t>(replay.frames.size()), shows);
  EXPECT_EQ(replay.log_format, "ULG6");
  EXPECT_EQ(replay.teams[0], "random_l");
  EXPECT_EQ(replay.teams[1], "random_r");
  EXPECT_EQ(replay.frames.front().time, 1);  // the first cycle of the kick-off
  EXPECT_EQ(replay.frames.back().time, 6000);
  EXPECT_EQ(replay.frames.back().score, r.world.score);
  EXPECT_EQ(replay.modes[static_cast<std::size_t>(replay.frames.back().mode)], "time_over");
  EXPECT_EQ(std::set<std::string>(replay.modes.begin(), replay.modes.end()), modes);
  // every frame's mode and score as the world had them
  std::size_t i = 0;
  for (const Recorder::Cycle& c : rec.cycles) {
    if (c.mode == PlayMode::kBeforeKickOff) continue;
    ASSERT_LT(i, replay.frames.size());
    const io::ReplayFrame& f = replay.frames[i++];
    ASSERT_EQ(f.time, c.time);
    ASSERT_EQ(replay.modes[static_cast<std::size_t>(f.mode)], ModeName(c.mode)) << c.time;
    ASSERT_EQ(f.score, c.score) << c.time;
  }
}

// A small game on short halves: auto mode's waits, half time, the other side's kick-off.
TEST(GameTest, KickOffsWaitAsTheServersAutoMode) {
  Params params = GameParams();
  params.half_time = 5;  // 50 cycles a half
  {
    // fewer than 22 players: connect_wait (300) before the first kick-off, kick_off_wait (100)
    // after half time, counted from the cycle that called it (checkAutoMode counts it: 99 more)
    RandomTeams teams(params, 7, 1);
    const GameResult r = PlayGame(params, teams.left, teams.right, Seeded(7));
    ASSERT_TRUE(r.time_over);
    EXPECT_EQ(r.world.time, 100);
    const auto kick_offs = [&] {
      std::vector<GameEvent> k;
      for (const GameEvent& e : r.events) {
        if (e.kind == GameEventKind::kKickOff && (e.time == 0 || e.time == 50)) k.push_back(e);
      }
      return k;
    }();
    ASSERT_GE(kick_offs.size(), 2u);
    EXPECT_EQ(kick_offs[0].time, 0);
    EXPECT_EQ(kick_offs[0].stoppage_time, 300);
    EXPECT_EQ(kick_offs[0].side, Side::kLeft);
    EXPECT_EQ(kick_offs.back().time, 50);
    EXPECT_EQ(kick_offs.back().stoppage_time, 99);
    EXPECT_EQ(kick_offs.back().side, Side::kRight);
  }
  {
    // the waits as options
    RandomTeams teams(params, 7, 2);
    GameOptions o = Seeded(7);
    o.kick_off_wait = 10;
    o.connect_wait = 20;
    const GameResult r = PlayGame(params, teams.left, teams.right, o);
    ASSERT_TRUE(r.time_over);
    EXPECT_EQ(r.events.front().stoppage_time, 20);
    const auto second = std::find_if(r.events.begin(), r.events.end(), [](const GameEvent& e) {
      return e.kind == GameEventKind::kKickOff && e.side == Side::kRight && e.time == 50;
    });
    ASSERT_NE(second, r.events.end());
    EXPECT_EQ(second->stoppage_time, 9);
  }
  {
    // 22 players and no wait: the kick-off after the first cycle
    RandomTeams teams(params, 7);
    GameOptions o = Seeded(7);
    o.kick_off_wait = 0;
    GameRunner game(params, teams.left, teams.right, o);
    ASSERT_TRUE(game.Cycle());
    EXPECT_EQ(game.world().play_mode, PlayMode::kKickOffLeft);
    ASSERT_EQ(game.events().size(), 1u);
    EXPECT_EQ(game.events()[0].stoppage_time, 1);
  }
}

TEST(GameTest, TheCycleCapEndsAnyGame) {
  const Params params = GameParams();
  RandomTeams teams(params, kSeed);
  GameOptions o = Seeded(kSeed);
  o.max_cycles = 500;
  GameRunner game(params, teams.left, teams.right, o);
  EXPECT_EQ(game.max_cycles(), 500);
  game.Run();
  EXPECT_TRUE(game.over());
  EXPECT_EQ(game.cycles(), 500);
  EXPECT_FALSE(game.Result().time_over);
  EXPECT_FALSE(game.Cycle());  // nothing more is played
  EXPECT_EQ(game.cycles(), 500);
  // the default cap: ten times the game's length and waits
  GameRunner full(params, teams.left, teams.right, Seeded(kSeed));
  EXPECT_EQ(full.max_cycles(), 10 * (6000 + 2 * 2 * 300));
}

// An agent that checks every command of a RandomAgent against what the server accepts.
class LegalityChecker : public agent::Agent {
 public:
  explicit LegalityChecker(std::uint64_t seed) : inner_(seed) {}
  void Reset() override { inner_.Reset(); }
  std::string Spec() const override { return "checked(" + inner_.Spec() + ")"; }
  std::vector<std::string> problems;
  std::array<int, static_cast<std::size_t>(BodyCommand::Kind::kTackle) + 1> kinds{};
  int moves = 0, fouls = 0;

 protected:
  void OnStart() override { inner_.Start(params()); }
  PlayerCommands Decide(const agent::Belief& b) override {
    const PlayerCommands c = inner_.Act(b);
    const Params& p = params();
    const auto in = [&](double v, double lo, double hi, const char* what) {
      if (!std::isfinite(v) || v < lo || v > hi) {
        problems.push_back(
            fmt::format("{} {} at {} ({})", what, v, b.time(), ModeName(b.play_mode())));
      }
    };
    const BodyCommand& body = c.body;
    ++kinds[static_cast<std::size_t>(body.kind)];
    switch (body.kind) {
      case BodyCommand::Kind::kNone:
        break;
      case BodyCommand::Kind::kDash:
        in(body.a, p.min_dash_power, p.max_dash_power, "dash power");
        in(body.b, p.min_dash_angle, p.max_dash_angle, "dash direction");
        break;
      case BodyCommand::Kind::kTurn:
        in(body.a, p.minmoment, p.maxmoment, "turn moment");
        break;
      case BodyCommand::Kind::kKick:
        in(body.a, p.minpower, p.maxpower, "kick power");
        in(body.b, p.minmoment, p.maxmoment, "kick direction");
        break;
      case BodyCommand::Kind::kCatch:
        if (!b.me().goalie)
          problems.push_back(fmt::format("a field player's catch at {}", b.time()));
        in(body.a, p.min_catch_angle, p.max_catch_angle, "catch direction");
        break;
      case BodyCommand::Kind::kMove: {
        const PlayMode m = b.play_mode();
        const bool free_kick = m == PlayMode::kFreeKickLeft || m == PlayMode::kFreeKickRight;
        if (m != PlayMode::kBeforeKickOff && m != PlayMode::kAfterGoalLeft &&
            m != PlayMode::kAfterGoalRight && !(free_kick && b.holding_ball())) {
          problems.push_back(fmt::format("a move in {} at {}", ModeName(m), b.time()));
        }
        in(body.a, -Params::kPitchLength / 2, Params::kPitchLength / 2, "move x");
        in(body.b, -Params::kPitchWidth / 2, Params::kPitchWidth / 2, "move y");
        ++moves;
        break;
      }
      case BodyCommand::Kind::kTackle:
        in(body.a, p.minmoment, p.maxmoment, "tackle direction");
        if (body.b != 0.0 && body.b != 1.0) problems.push_back("a tackle's foul flag");
        fouls += body.b != 0.0;
        break;
    }
    if (c.turn_neck) in(c.neck_moment, p.minneckmoment, p.maxneckmoment, "turn_neck moment");
    return c;
  }

 private:
  agent::RandomAgent inner_;
};

TEST(GameTest, RandomAgentsSendOnlyLegalCommands) {
  const Params params = GameParams();
  std::vector<std::unique_ptr<LegalityChecker>> agents;
  GameTeam left, right;
  for (int slot = 0; slot < kMaxPlayers; ++slot) {
    agents.push_back(std::make_unique<LegalityChecker>(Rng::ForStream(kSeed + 10, slot).Next()));
    agents.back()->Start(params);
    (slot < kTeamSize ? left : right)
        .players.push_back({UnumOfSlot(slot), UnumOfSlot(slot) == 1, agents.back().get(), {}});
  }
  const GameResult r = PlayGame(params, left, right, Seeded(kSeed + 10));
  EXPECT_TRUE(r.time_over);
  int moves = 0, fouls = 0;
  std::array<int, static_cast<std::size_t>(BodyCommand::Kind::kTackle) + 1> kinds{};
  for (const auto& a : agents) {
    EXPECT_TRUE(a->problems.empty()) << a->Spec() << ": " << a->problems.front();
    moves += a->moves;
    fouls += a->fouls;
    for (std::size_t k = 0; k < kinds.size(); ++k) kinds[k] += a->kinds[k];
  }
  // every kind of command was sent, moves and intentional fouls among them
  for (std::size_t k = 0; k < kinds.size(); ++k) EXPECT_GT(kinds[k], 0) << "command kind " << k;
  EXPECT_GT(moves, 0);
  EXPECT_GT(fouls, 0);
}

TEST(GameTest, RandomAgentBasics) {
  agent::RandomAgent a(42);
  EXPECT_EQ(a.Spec(), "random(seed=42)");
  EXPECT_THROW(agent::KickOffSpot(0), std::out_of_range);
  EXPECT_THROW(agent::KickOffSpot(12), std::out_of_range);
  // the kick-off spots: in the own half, outside the centre circle, the goalie at its goal
  for (int unum = 1; unum <= kTeamSize; ++unum) {
    const Vec2 s = agent::KickOffSpot(unum);
    EXPECT_LT(s.x, 0.0);
    EXPECT_GT(s.r(), Params::kCenterCircleRadius);
  }
  EXPECT_LT(agent::KickOffSpot(1).x, -45.0);
}

// What the runner refuses, and how it says so.
void ExpectRefused(const GameTeam& left, const GameTeam& right, const std::string& says,
                   const GameOptions& options = {}) {
  try {
    GameRunner game(GameParams(), left, right, options);
    ADD_FAILURE() << "accepted; wanted: " << says;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(GameTest, BadSidesAndOptionsAreRefused) {
  const Params params = GameParams();
  RandomTeams teams(params, kSeed, 3);
  const GameTeam& l = teams.left;
  const GameTeam& r = teams.right;
  ExpectRefused(GameTeam{}, r, "the left team has no players");
  ExpectRefused(l, GameTeam{}, "the right team has no players");
  {
    GameTeam twice = l;
    twice.players.push_back(twice.players[1]);
    ExpectRefused(twice, r, "left player 2 is given twice");
  }
  {
    GameTeam bad = l;
    bad.players[2].unum = 12;
    ExpectRefused(bad, r, "left player 12: a uniform number is 1..11");
    bad.players[2].unum = 0;
    ExpectRefused(bad, r, "left player 0: a uniform number is 1..11");
  }
  {
    GameTeam goalies = r;
    goalies.players[2].goalie = true;
    ExpectRefused(l, goalies, "the right team has two goalies (1 and 3)");
  }
  {
    GameTeam none = l;
    none.players[1].agent = nullptr;
    ExpectRefused(none, r, "left player 2 has no agent");
    agent::RandomAgent idle(1);
    none.players[1].agent = &idle;
    ExpectRefused(none, r, "left player 2's agent is not started");
  }
  {
    GameTeam shared = r;
    shared.players[2].agent = l.players[0].agent;
    ExpectRefused(l, shared, "one agent plays for left 1 and right 3");
  }
  {
    GameTeam far = l;
    far.players[1].start = Vec2{60.0, 0.0};
    ExpectRefused(far, r, "left player 2 starts at (60");
    far.players[1].start = Vec2{std::nan(""), 0.0};
    ExpectRefused(far, r, "outside the pitch");
  }
  {
    GameTeam many = l;
    for (int i = 0; i < 9; ++i) many.players.push_back(many.players[0]);
    ExpectRefused(many, r, "the left team has 12 players (at most 11)");
  }
  GameOptions o;
  o.max_cycles = 0;
  ExpectRefused(l, r, "max_cycles 0 must be positive", o);
  o = {};
  o.kick_off_wait = -2;
  ExpectRefused(l, r, "kick_off_wait -2 is below -1", o);
  o = {};
  o.connect_wait = -5;
  ExpectRefused(l, r, "connect_wait -5 is below -1", o);
  // bad parameters: Params::Validate's message
  Params bad = params;
  bad.half_time = 2.5;
  EXPECT_THROW(GameRunner(bad, l, r), std::invalid_argument);
  // a start of one's own is taken (own frame: the right team's is mirrored)
  GameTeam placed = r;
  placed.players[1].start = Vec2{-30.0, 10.0};
  GameRunner game(params, l, placed);
  EXPECT_EQ(game.world().player(Side::kRight, 2).pos, (Vec2{30.0, -10.0}));
  EXPECT_TRUE(game.world().player(Side::kRight, 1).goalie);
  EXPECT_FALSE(game.world().player(Side::kRight, 4).enabled);
}

// Finds the first seed from kSeed up whose game reaches every mode and shows a red card, and
// prints it with its hash (for regenerating kSeed and kGoldenHash; see kGoldenHash).
TEST(GameTest, DISABLED_FindGoldenSeed) {
  const Params params = GameParams();
  for (std::uint64_t seed = kSeed; seed < kSeed + 500; ++seed) {
    RandomTeams teams(params, seed);
    const GameResult r = PlayGame(params, teams.left, teams.right, Seeded(seed));
    const ModeCheck modes = CheckModes(r);
    if (r.time_over && modes.missing.empty() && modes.unexpected.empty() &&
        CountEvents(r, GameEventKind::kYellowCard) >= 1 &&
        CountEvents(r, GameEventKind::kRedCard) >= 1) {
      std::printf("kSeed = %llu, kGoldenHash = 0x%016llxULL\n",
                  static_cast<unsigned long long>(seed),
                  static_cast<unsigned long long>(Hash(r.world)));
      return;
    }
  }
  ADD_FAILURE() << "no seed of 500 reaches every mode with a red card";
}

}  // namespace
}  // namespace imbbop::experiment
