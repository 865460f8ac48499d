// The world model, the only writer of a Belief: from the full state and from sightings.
#include "imbbop/agent/world_model.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "imbbop/agent/strategy.h"
#include "imbbop/sim/params.h"
#include "imbbop/sim/step.h"

namespace imbbop::agent {
namespace {

World ThreePlayers(const Params& p) {
  World w = MakeWorld(p, 3);
  w.play_mode = PlayMode::kPlayOn;
  AddPlayer(p, w, Side::kLeft, 9, false, {20.0, 3.0}, 10.0);
  AddPlayer(p, w, Side::kLeft, 7, false, {10.0, -8.0}, 0.0);
  AddPlayer(p, w, Side::kRight, 1, true, {50.0, 0.0}, 180.0);
  TrainerMoveBall(w, {20.5, 3.0}, {0.4, 0.1});
  return w;
}

void ExpectSame(const PlayerBelief& q, const Player& p) {
  EXPECT_TRUE(q.known);
  EXPECT_EQ(q.side, p.side);
  EXPECT_EQ(q.unum, p.unum);
  EXPECT_EQ(q.goalie, p.goalie);
  EXPECT_EQ(q.pos, p.pos);
  EXPECT_EQ(q.vel, p.vel);
  EXPECT_EQ(q.body, p.body);
  EXPECT_EQ(q.age, 0);
}

TEST(WorldModelTest, FullStateIdentifiesEveryEnabledPlayerBySideAndNumber) {
  const Params p = Params::Rcss19();
  const World w = ThreePlayers(p);
  const Belief b = ExactBelief(w, SlotOf(Side::kLeft, 9));
  EXPECT_EQ(b.side(), Side::kLeft);
  EXPECT_EQ(b.unum(), 9);
  EXPECT_EQ(b.time(), w.time);
  EXPECT_EQ(b.play_mode(), PlayMode::kPlayOn);
  EXPECT_EQ(b.ball().pos, w.ball.pos);
  EXPECT_EQ(b.ball().vel, w.ball.vel);
  EXPECT_EQ(b.ball().age, 0);
  ExpectSame(b.me(), w.player(Side::kLeft, 9));
  ExpectSame(b.player(Side::kLeft, 7), w.player(Side::kLeft, 7));
  ExpectSame(b.player(Side::kRight, 1), w.player(Side::kRight, 1));
  int known = 0;
  for (const PlayerBelief& q : b.identified()) known += q.known;
  EXPECT_EQ(known, 3);
  EXPECT_FALSE(b.player(Side::kRight, 2).known);
  EXPECT_TRUE(b.unidentified().empty());
  EXPECT_EQ(b.stamina(), w.player(Side::kLeft, 9).stamina);
  EXPECT_EQ(b.OpponentGoalie(), &b.player(Side::kRight, 1));
  EXPECT_EQ(b.NearestOpponent({0, 0}), &b.player(Side::kRight, 1));
}

TEST(WorldModelTest, UpdatingInPlaceEqualsAFreshModelEveryCycle) {
  const Params p = Params::Rcss19();
  World w = ThreePlayers(p);
  const int me = SlotOf(Side::kRight, 1);
  WorldModel m(Side::kRight, 1);
  Commands cmds{};
  for (int c = 0; c < 60; ++c) {
    m.UpdateFromFullState(w);
    const Belief fresh = ExactBelief(w, me);
    const Belief& b = m.belief();
    ASSERT_EQ(b.time(), fresh.time());
    ASSERT_EQ(b.ball().pos, fresh.ball().pos);
    for (int s = 0; s < kMaxPlayers; ++s) {
      ASSERT_EQ(b.identified()[s].known, fresh.identified()[s].known);
      if (b.identified()[s].known) {
        ASSERT_EQ(b.identified()[s].pos, fresh.identified()[s].pos);
      }
    }
    ASSERT_EQ(b.holding_ball(), fresh.holding_ball());
    cmds[SlotOf(Side::kLeft, 9)].body = BodyCommand::Dash(100.0);
    cmds[me].body = BodyCommand::Turn(5.0);
    Step(p, w, cmds);
  }
  EXPECT_GT(m.belief().time(), 50);
}

TEST(WorldModelTest, UpdatingOnlyTheEnabledSlotsEqualsTheFullUpdate) {
  const Params p = Params::Rcss19();
  World w = ThreePlayers(p);
  const int slots[] = {SlotOf(Side::kLeft, 9), SlotOf(Side::kLeft, 7), SlotOf(Side::kRight, 1)};
  WorldModel full(Side::kLeft, 9), some(Side::kLeft, 9);
  some.UpdateFromFullState(w);  // the full update once, as after Forget
  Commands cmds{};
  for (int c = 0; c < 80; ++c) {
    full.UpdateFromFullState(w);
    some.UpdateFromFullState(w, slots);
    const Belief& a = full.belief();
    const Belief& b = some.belief();
    ASSERT_EQ(a.time(), b.time());
    ASSERT_EQ(a.play_mode(), b.play_mode());
    ASSERT_EQ(a.ball().pos, b.ball().pos);
    ASSERT_EQ(a.ball().vel, b.ball().vel);
    ASSERT_EQ(a.stamina(), b.stamina());
    ASSERT_EQ(a.holding_ball(), b.holding_ball());
    for (int s = 0; s < kMaxPlayers; ++s) {
      const PlayerBelief& x = a.identified()[s];
      const PlayerBelief& y = b.identified()[s];
      ASSERT_EQ(x.known, y.known) << s;
      if (!x.known) continue;
      ASSERT_EQ(x.pos, y.pos);
      ASSERT_EQ(x.vel, y.vel);
      ASSERT_EQ(x.body, y.body);
    }
    cmds[slots[0]].body = BodyCommand::Dash(100.0, c * 7.0);
    cmds[slots[1]].body = c % 3 == 0 ? BodyCommand::Turn(30.0) : BodyCommand::Dash(60.0);
    cmds[slots[2]].body = BodyCommand::Dash(40.0);
    Step(p, w, cmds);
  }
  // the players moved: the comparison was of changing beliefs
  EXPECT_GT(w.player(Side::kLeft, 9).pos.dist(Vec2{20.0, 3.0}), 5.0);
}

TEST(WorldModelTest, SightAgesWhatIsNotSeenAndKeepsUnnumberedPlayersApart) {
  WorldModel m(Side::kLeft, 9);
  std::vector<PlayerSighting> seen = {
      {Side::kRight, 1, true, {50.0, 0.0}, Vec2{0.0, 0.0}, 180.0},
      {Side::kLeft, 7, false, {10.0, -8.0}, std::nullopt, std::nullopt},
      {Side::kRight, 0, false, {40.0, 20.0}, std::nullopt, std::nullopt},    // team, no number
      {Side::kNeutral, 0, false, {-30.0, 5.0}, std::nullopt, std::nullopt},  // neither
  };
  Sight s;
  s.time = 10;
  s.play_mode = PlayMode::kPlayOn;
  s.self_pos = {20.0, 3.0};
  s.ball = BallBelief{{21.0, 3.0}, {0.5, 0.0}, 7};
  s.players = seen;
  m.UpdateFromSight(s);
  const Belief& b = m.belief();
  EXPECT_EQ(b.time(), 10);
  EXPECT_EQ(b.ball().age, 0);
  EXPECT_EQ(b.me().pos, Vec2(20.0, 3.0));
  EXPECT_TRUE(b.player(Side::kRight, 1).known);
  EXPECT_TRUE(b.player(Side::kRight, 1).goalie);
  EXPECT_TRUE(b.player(Side::kLeft, 7).known);
  EXPECT_FALSE(b.player(Side::kRight, 2).known);
  ASSERT_EQ(b.unidentified().size(), 2u);
  EXPECT_EQ(b.unidentified()[0].side, Side::kRight);
  EXPECT_EQ(b.unidentified()[0].unum, 0);
  EXPECT_EQ(b.unidentified()[1].side, Side::kNeutral);
  // the nearest opponent to (40, 19) is the unnumbered opponent, not the goalie
  EXPECT_EQ(b.NearestOpponent({40.0, 19.0}), &b.unidentified()[0]);
  EXPECT_EQ(b.OpponentGoalie(), &b.player(Side::kRight, 1));

  // three cycles later only the goalie is seen, facing elsewhere, velocity not seen
  seen = {{Side::kRight, 1, true, {49.0, 1.0}, std::nullopt, 170.0}};
  s.time = 13;
  s.ball.reset();
  s.players = seen;
  m.UpdateFromSight(s);
  EXPECT_EQ(b.ball().age, 3);
  EXPECT_EQ(b.ball().pos, Vec2(21.0, 3.0));  // last seen
  EXPECT_EQ(b.player(Side::kRight, 1).age, 0);
  EXPECT_EQ(b.player(Side::kRight, 1).pos, Vec2(49.0, 1.0));
  EXPECT_EQ(b.player(Side::kRight, 1).body, 170.0);
  EXPECT_EQ(b.player(Side::kLeft, 7).age, 3);
  EXPECT_EQ(b.player(Side::kLeft, 7).estimate().unseen_cycles, 3);
  EXPECT_TRUE(b.unidentified().empty());
  EXPECT_EQ(b.me().age, 0);

  // forgetting: nothing known, and a sight at any time is accepted again
  WorldModel forgot = m;
  forgot.Forget();
  EXPECT_FALSE(forgot.belief().player(Side::kRight, 1).known);
  EXPECT_EQ(forgot.belief().OpponentGoalie(), nullptr);
  s.time = 1;
  EXPECT_NO_THROW(forgot.UpdateFromSight(s));
  EXPECT_EQ(forgot.belief().unum(), 9);

  // the full state afterwards: every player identified, every age 0
  const Params p = Params::Rcss19();
  m.UpdateFromFullState(ThreePlayers(p));
  EXPECT_EQ(b.player(Side::kLeft, 7).age, 0);
  EXPECT_TRUE(b.unidentified().empty());
}

TEST(WorldModelTest, SightRejectsTimeTravelAndImpossibleNumbers) {
  WorldModel m(Side::kLeft, 9);
  Sight s;
  s.time = 5;
  m.UpdateFromSight(s);
  s.time = 4;
  EXPECT_THROW(m.UpdateFromSight(s), std::invalid_argument);
  s.time = 6;
  std::vector<PlayerSighting> bad = {{Side::kRight, 12, false, {}, std::nullopt, std::nullopt}};
  s.players = bad;
  EXPECT_THROW(m.UpdateFromSight(s), std::invalid_argument);
  bad = {{Side::kNeutral, 3, false, {}, std::nullopt, std::nullopt}};
  s.players = bad;
  EXPECT_THROW(m.UpdateFromSight(s), std::invalid_argument);
  EXPECT_EQ(m.belief().time(), 5);  // a rejected sight changes nothing
}

TEST(AgentTest, GetsItsParamsOnceBeforeItActs) {
  const Params p = Params::Rcss19();
  const World w = ThreePlayers(p);
  std::unique_ptr<Agent> a = MakeAgent(ParseStrategy("s1", Role::kStriker));
  EXPECT_FALSE(a->started());
  const Belief b = ExactBelief(w, SlotOf(Side::kLeft, 9));
  EXPECT_THROW(a->Act(b), std::logic_error);
  a->Start(p);
  EXPECT_TRUE(a->started());
  EXPECT_NO_THROW(a->Act(b));
  EXPECT_THROW(a->Start(p), std::logic_error);
  // Reset keeps the parameters
  a->Reset();
  EXPECT_NO_THROW(a->Act(b));
}

}  // namespace
}  // namespace imbbop::agent
