#include "imbbop/io/protocol.h"

#include <gtest/gtest.h>

#include <string>

namespace imbbop::io {
namespace {

TEST(ProtocolTest, ParsesBodyCommands) {
  auto c = ParsePlayerCommands("(dash 100 45)");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ClientCommand::Kind::kBody);
  EXPECT_EQ(c[0].body.kind, BodyCommand::Kind::kDash);
  EXPECT_EQ(c[0].body.a, 100.0);
  EXPECT_EQ(c[0].body.b, 45.0);
  c = ParsePlayerCommands("(dash -50)");
  EXPECT_EQ(c[0].body.b, 0.0);
  c = ParsePlayerCommands("(kick 80 -30)");
  EXPECT_EQ(c[0].body.kind, BodyCommand::Kind::kKick);
  EXPECT_EQ(c[0].body.b, -30.0);
}

TEST(ProtocolTest, ParsesSeveralCommandsInOneDatagram) {
  const auto c = ParsePlayerCommands("(turn_neck 90)(turn 45)");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, ClientCommand::Kind::kTurnNeck);
  EXPECT_EQ(c[0].neck_moment, 90.0);
  EXPECT_EQ(c[1].body.kind, BodyCommand::Kind::kTurn);
}

TEST(ProtocolTest, RejectsMalformedAndUnknownCommands) {
  for (const char* bad :
       {"(dash)", "(kick 100)", "(foo 1)", "(dash 100", "dash 100)", "((dash 100))", "(dash abc)",
        "(dash nan)", "(turn 1e400)", "", "(dash 100 0 0)"}) {
    EXPECT_THROW(ParsePlayerCommands(bad), ProtocolError) << bad;
  }
}

TEST(ProtocolTest, ParsesTackleWithAndWithoutTheFoulFlag) {
  // Player::parseCommand: (tackle POWER) and (tackle POWER true|on|false|off)
  auto c = ParsePlayerCommands("(tackle 45)");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ClientCommand::Kind::kBody);
  EXPECT_EQ(c[0].body.kind, BodyCommand::Kind::kTackle);
  EXPECT_EQ(c[0].body.a, 45.0);
  EXPECT_EQ(c[0].body.b, 0.0);
  for (const char* on : {"(tackle 0 on)", "(tackle 0 true)"}) {
    c = ParsePlayerCommands(on);
    EXPECT_EQ(c[0].body.kind, BodyCommand::Kind::kTackle) << on;
    EXPECT_EQ(c[0].body.b, 1.0) << on;
  }
  for (const char* off : {"(tackle -90 off)", "(tackle -90 false)"}) {
    c = ParsePlayerCommands(off);
    EXPECT_EQ(c[0].body.kind, BodyCommand::Kind::kTackle) << off;
    EXPECT_EQ(c[0].body.a, -90.0) << off;
    EXPECT_EQ(c[0].body.b, 0.0) << off;
  }
  // another word: the server only logs an error and does not tackle
  c = ParsePlayerCommands("(tackle 0 maybe)");
  EXPECT_EQ(c[0].kind, ClientCommand::Kind::kIgnored);
  for (const char* bad : {"(tackle)", "(tackle on)", "(tackle 0 on 1)"}) {
    EXPECT_THROW(ParsePlayerCommands(bad), ProtocolError) << bad;
  }
}

TEST(ProtocolTest, ChangeViewAsTheServersGrammarHasIt) {
  auto c = ParsePlayerCommands("(change_view wide low)");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ClientCommand::Kind::kChangeView);
  EXPECT_EQ(c[0].view_width, ViewWidth::kWide);
  EXPECT_EQ(c[0].view_quality, -1);
  c = ParsePlayerCommands("(change_view narrow high)(synch_see)");
  EXPECT_EQ(c[0].view_width, ViewWidth::kNarrow);
  EXPECT_EQ(c[0].view_quality, 1);
  EXPECT_EQ(c[1].kind, ClientCommand::Kind::kSynchSee);
  c = ParsePlayerCommands("(change_view normal)");
  EXPECT_EQ(c[0].view_width, ViewWidth::kNormal);
  EXPECT_EQ(c[0].view_quality, 0);  // the one-word form
  // anything else is the server's illegal_command_form
  for (const char* bad : {"(change_view)", "(change_view far)", "(change_view wide medium)",
                          "(change_view wide high 1)", "(change_view (wide))", "(synch_see 1)"}) {
    EXPECT_THROW(ParsePlayerCommands(bad), ProtocolError) << bad;
  }
}

TEST(ProtocolTest, TrainerMoveForms) {
  auto t = ParseTrainerCommand("(move (ball) 1 2)");
  EXPECT_EQ(t.kind, TrainerCommand::Kind::kMoveBall);
  EXPECT_FALSE(t.has_vel);
  t = ParseTrainerCommand("(move (ball) 1 2 0 0.5 -0.5)");
  EXPECT_TRUE(t.has_vel);
  EXPECT_EQ(t.vel.y, -0.5);
  t = ParseTrainerCommand("(move (player L 3) -10 5 20 0 0)");
  EXPECT_EQ(t.kind, TrainerCommand::Kind::kMovePlayer);
  EXPECT_EQ(t.team, "L");
  EXPECT_EQ(t.unum, 3);
  EXPECT_TRUE(t.has_body);
  EXPECT_EQ(t.body, 20.0);
  t = ParseTrainerCommand("(change_mode goal_kick_r)");
  EXPECT_EQ(t.mode, PlayMode::kGoalKickRight);
}

TEST(ProtocolTest, TrainerRejectsWhatTheServerRejects) {
  // the server refuses a ball velocity without the direction argument
  EXPECT_THROW(ParseTrainerCommand("(move (ball) 1 2 3 4)"), ProtocolError);
  EXPECT_THROW(ParseTrainerCommand("(move)"), ProtocolError);
  EXPECT_THROW(ParseTrainerCommand("(move (player L 12) 0 0)"), ProtocolError);
  EXPECT_THROW(ParseTrainerCommand("(change_mode nosuch)"), ProtocolError);
  EXPECT_THROW(ParseTrainerCommand("(warp 1 2)"), ProtocolError);
}

TEST(ProtocolTest, DeepNestingIsAnErrorNotAStackOverflow) {
  // tens of thousands of '(' used to recurse once per level until the stack overflowed
  for (const std::string& deep : {std::string(100000, '('), std::string(100000, '(') + "dash",
                                  "(dash " + std::string(70, '(') + std::string(70, ')') + ")"}) {
    try {
      ParsePlayerCommands(deep);
      ADD_FAILURE() << "no error";
    } catch (const ProtocolError& e) {
      EXPECT_NE(std::string(e.what()).find("nested deeper than 64"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ParseTrainerCommand(deep), ProtocolError);
  }
  // 64 levels are read (and then rejected for what they say, not for their depth)
  const std::string ok = "(dash " + std::string(62, '(') + std::string(62, ')') + ")";
  try {
    ParsePlayerCommands(ok);
    ADD_FAILURE() << "no error";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()).find("nested"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imbbop::io
