// rcssserver's reading of reals (boost::spirit classic real_p), checked against the values the
// real server was found to run with (a replay of the after-goal traces against rcssserver 19
// with and without its ~/.rcssserver/server.conf).
#include "imbbop/sim/server_real.h"

#include <gtest/gtest.h>

namespace imbbop {
namespace {

TEST(ServerRealTest, FractionsAreScaledDigitsNotCorrectlyRounded) {
  // the values rcssserver 19 ran the recorded traces with
  EXPECT_EQ(*ServerReal("0.3"), 0.30000000000000004);
  EXPECT_EQ(*ServerReal("0.94"), 0.94000000000000006);
  EXPECT_EQ(*ServerReal("0.7"), 0.70000000000000007);
  EXPECT_EQ(*ServerReal("0.6"), 0.60000000000000009);
  EXPECT_EQ(*ServerReal("-0.0012"), -0.0012000000000000001);
  // and where the scaled digits happen to round as strtod does
  EXPECT_EQ(*ServerReal("2.7"), 2.7);
  EXPECT_EQ(*ServerReal("0.016"), 0.016);
  EXPECT_EQ(*ServerReal("0.4"), 0.4);
}

TEST(ServerRealTest, SignsExponentsAndBareDots) {
  EXPECT_EQ(*ServerReal("-0.3"), -0.30000000000000004);
  EXPECT_EQ(*ServerReal("+2"), 2.0);
  EXPECT_EQ(*ServerReal("130600"), 130600.0);
  EXPECT_EQ(*ServerReal("5."), 5.0);
  EXPECT_EQ(*ServerReal(".5"), 0.5);
  EXPECT_EQ(*ServerReal("1e-05"), 1e-05);
  EXPECT_EQ(*ServerReal("2.5E3"), 2500.0);
}

TEST(ServerRealTest, NotANumberIsNullopt) {
  for (const char* bad : {"", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "abc", "0x10", "1 ", " 1",
                          "inf", "nan", "1,5"}) {
    EXPECT_FALSE(ServerReal(bad).has_value()) << bad;
  }
}

TEST(ServerRealTest, TheConfRoundTripPrintsSixDigitsAndReadsThemBack) {
  EXPECT_EQ(ServerConfRoundTrip(0.3), 0.30000000000000004);
  EXPECT_EQ(ServerConfRoundTrip(0.94), 0.94000000000000006);
  EXPECT_EQ(ServerConfRoundTrip(130600.0), 130600.0);
  EXPECT_EQ(ServerConfRoundTrip(0.006), *ServerReal("0.006"));
  EXPECT_EQ(ServerConfRoundTrip(-100.0), -100.0);
  // more than six digits are lost as the server's file loses them
  EXPECT_EQ(ServerConfRoundTrip(1.23456789), *ServerReal("1.23457"));
}

}  // namespace
}  // namespace imbbop
