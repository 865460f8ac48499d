// The Table 1 runner (experiment/games.h) and the statistics it tests the paper's claims with
// (the t, Welch, Mann-Whitney and Poisson functions of experiment/stats.h, added for it).
//
// References marked "mpmath" were computed in Python with mpmath at 40 digits: the t CDF from
// betainc(df/2, 1/2, 0, df/(df+t^2), regularized=True), quantiles by findroot on it, Welch's t,
// df and p from the samples' exact means and variances, Poisson bounds by findroot on
// gammainc(k+1, mu, inf, regularized=True). Closed forms: the t CDF for df 1 (Cauchy:
// 1/2 + atan(t)/pi) and df 2 (1/2 + t / (2 sqrt(2 + t^2))). Tables: Student's t quantiles and
// Garwood's exact Poisson bounds as printed in standard tables.
#include "imbbop/experiment/games.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "imbbop/sim/rng.h"

namespace imbbop::experiment {
namespace {

// ---- statistics ----

TEST(GamesStats, StudentTCdfClosedForms) {
  for (const double t : {-30.0, -3.0, -0.7, 0.0, 0.4, 1.0, 2.5, 12.0, 1e4}) {
    EXPECT_NEAR(StudentTCdf(t, 1.0), 0.5 + std::atan(t) / std::numbers::pi, 1e-13) << t;
    EXPECT_NEAR(StudentTCdf(t, 2.0), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-13) << t;
  }
}

TEST(GamesStats, StudentTCdfMatchesReferences) {
  struct Case {
    double t, df, p;  // mpmath
  };
  const Case cases[] = {
      {2.0, 5.0, 0.94903026058507082188},    {-1.5, 3.7, 0.1067990846010067653},
      {0.3, 1000.0, 0.61788024791637797779}, {2.5, 8.0, 0.9815289811431879476},
      {10.0, 2.5, 0.99777925211634628761},   {-4.0, 30.0, 0.00019092281804187842162},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(StudentTCdf(c.t, c.df), c.p, 1e-12 * std::max(1.0, c.p)) << c.t << " " << c.df;
  }
  EXPECT_NEAR(StudentTCdf(-4.0, 30.0) / 0.00019092281804187842162, 1.0, 1e-10);  // a small tail
  EXPECT_THROW(StudentTCdf(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(StudentTCdf(std::nan(""), 3.0), std::invalid_argument);
}

TEST(GamesStats, StudentTQuantileTablesAndReferences) {
  // printed tables (3 decimals)
  EXPECT_NEAR(StudentTQuantile(0.975, 8.0), 2.306, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 10.0), 2.228, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.95, 9.0), 1.833, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.995, 2.0), 9.925, 5e-4);
  // mpmath
  EXPECT_NEAR(StudentTQuantile(0.975, 8.0), 2.3060041352041661143, 1e-11);
  EXPECT_NEAR(StudentTQuantile(0.975, 1.0), 12.706204736174693314, 1e-10);
  EXPECT_NEAR(StudentTQuantile(0.975, 899.0), 1.9626062692929974539, 1e-11);
  EXPECT_NEAR(StudentTQuantile(0.995, 3.3), 5.3443060697210781627, 1e-10);
  EXPECT_NEAR(StudentTQuantile(0.025, 8.0), -2.3060041352041661143, 1e-11);
  EXPECT_EQ(StudentTQuantile(0.5, 4.0), 0.0);
  EXPECT_THROW(StudentTQuantile(1.0, 4.0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.9, -1.0), std::invalid_argument);
}

TEST(GamesStats, IncompleteBetaAndGamma) {
  EXPECT_NEAR(RegularizedBeta(0.3, 2.5, 0.5), 0.018927124071945651653, 1e-13);  // mpmath
  EXPECT_NEAR(RegularizedBeta(0.97, 200.0, 3.5), 0.092341705902869978664, 1e-12);
  EXPECT_NEAR(RegularizedBeta(0.25, 1.0, 1.0), 0.25, 1e-14);  // uniform: I_x(1, 1) = x
  EXPECT_NEAR(RegularizedGammaP(3.5, 2.0), 0.22022259152428407907, 1e-13);
  EXPECT_NEAR(RegularizedGammaP(50.0, 60.0), 0.91559331890630817038, 1e-12);
  EXPECT_NEAR(RegularizedGammaP(1.0, 2.0), 1.0 - std::exp(-2.0), 1e-14);  // exponential
  EXPECT_THROW(RegularizedBeta(1.5, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(RegularizedGammaP(0.0, 1.0), std::invalid_argument);
}

TEST(GamesStats, SummaryAndMeanInterval) {
  const SampleSummary s = Summarize({2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-14);  // sum of squares 32, n - 1 = 7
  const Interval ci = MeanInterval(s);
  const double half =
      2.3646242515927853 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // t(.975, 7), mpmath
  EXPECT_NEAR(ci.lo, 5.0 - half, 1e-10);
  EXPECT_NEAR(ci.hi, 5.0 + half, 1e-10);
  EXPECT_TRUE(std::isinf(MeanInterval(Summarize({3.0})).lo));
  EXPECT_EQ(Summarize({}).n, 0u);
}

TEST(GamesStats, WelchHandComputedIntegerDf) {
  // a = {0, 2}, b = {3, 5}: means 1 and 4, variances 2 and 2, se = sqrt(2), t = -3 / sqrt(2),
  // df = (1 + 1)^2 / (1 / 1 + 1 / 1) = 2, two-sided p = 1 - |t| / sqrt(2 + t^2) (df 2 form)
  const WelchTest w = Welch(Summarize({0.0, 2.0}), Summarize({3.0, 5.0}));
  const double t = -3.0 / std::sqrt(2.0);
  EXPECT_NEAR(w.t, t, 1e-14);
  EXPECT_NEAR(w.df, 2.0, 1e-14);
  EXPECT_NEAR(w.p_two, 1.0 - std::abs(t) / std::sqrt(2.0 + t * t), 1e-13);
  EXPECT_NEAR(w.p_less, w.p_two / 2.0, 1e-14);
  EXPECT_NEAR(w.p_greater, 1.0 - w.p_two / 2.0, 1e-14);
}

TEST(GamesStats, WelchMatchesReferences) {
  // mpmath, fractional df
  WelchTest w = Welch(Summarize({8, 10, 9, 11, 7, 9, 12, 10, 8}), Summarize({4, 3, 5, 2, 4, 6, 3}));
  EXPECT_NEAR(w.t, 7.4779450207670838416, 1e-12);
  EXPECT_NEAR(w.df, 13.838514887464530645, 1e-11);
  EXPECT_NEAR(w.p_two / 3.1928994260706305112e-6, 1.0, 1e-8);
  EXPECT_NEAR(w.p_greater / 1.5964497130353152556e-6, 1.0, 1e-8);
  w = Welch(Summarize({3, 5, 2, 6, 4}), Summarize({5, 7, 4, 8, 9, 6, 5}));
  EXPECT_NEAR(w.t, -2.3297128229581924994, 1e-12);
  EXPECT_NEAR(w.df, 9.438984865300189552, 1e-11);
  EXPECT_NEAR(w.p_two, 0.043509623064235887789, 1e-12);
  EXPECT_NEAR(w.p_greater, 0.97824518846788205611, 1e-12);
  // from summaries: the paper's s2 (10.6 ± 1.3) against s1 (8.9 ± 1.5), 9 games each
  w = Welch(SampleSummary{9, 10.6, 1.3}, SampleSummary{9, 8.9, 1.5});
  EXPECT_NEAR(w.t, 2.5693428814853785873, 1e-12);
  EXPECT_NEAR(w.df, 15.683176319046296209, 1e-11);
  EXPECT_NEAR(w.p_two, 0.020817167990675627584, 1e-12);
}

TEST(GamesStats, WelchDegenerate) {
  const WelchTest same = Welch(Summarize({3, 3, 3}), Summarize({3, 3}));
  EXPECT_EQ(same.t, 0.0);
  EXPECT_EQ(same.p_two, 1.0);
  const WelchTest apart = Welch(Summarize({4, 4, 4}), Summarize({3, 3}));
  EXPECT_TRUE(std::isinf(apart.t));
  EXPECT_EQ(apart.p_two, 0.0);
  EXPECT_EQ(apart.p_greater, 0.0);
  EXPECT_EQ(apart.p_less, 1.0);
  EXPECT_THROW(Welch(Summarize({1}), Summarize({1, 2})), std::invalid_argument);
}

TEST(GamesStats, MannWhitneyHandComputed) {
  // no ties: U = 0, mean 4.5, variance 3 * 3 * 7 / 12 = 5.25; z = (0 - 4.5 - 0.5) / sqrt(5.25).
  // R: wilcox.test(c(1,2,3), c(4,5,6), exact = FALSE) gives p = 0.08086.
  MannWhitneyTest m = MannWhitneyU({1, 2, 3}, {4, 5, 6});
  EXPECT_EQ(m.u, 0.0);
  EXPECT_NEAR(m.z, -5.0 / std::sqrt(5.25), 1e-14);
  EXPECT_NEAR(m.p_greater, 0.985451834129373892099637406953, 1e-12);
  EXPECT_NEAR(m.p_two, 0.0808555983700522912332788485105, 1e-12);
  // ties: a = {1, 2, 2, 3}, b = {2, 3, 3}: ranks 1, 3, 3, 3 | 6, 6, 6; R_a = 13, U = 3;
  // variance 4 * 3 / 12 * (8 - (24 + 24) / (7 * 6)) = 6.857142...
  m = MannWhitneyU({1, 2, 2, 3}, {2, 3, 3});
  EXPECT_EQ(m.u, 3.0);
  EXPECT_NEAR(m.z, -3.5 / std::sqrt(8.0 - 48.0 / 42.0), 1e-14);
  EXPECT_NEAR(m.p_greater, 0.909320862047843285984865306852, 1e-12);
  EXPECT_NEAR(m.p_two, 0.339727775866097862790484888539, 1e-12);
  // all tied: nothing to test
  m = MannWhitneyU({2, 2}, {2, 2, 2});
  EXPECT_EQ(m.p_two, 1.0);
  EXPECT_THROW(MannWhitneyU({}, {1}), std::invalid_argument);
}

TEST(GamesStats, PoissonBounds) {
  // 0 events: -ln(0.05) = 2.9957; Garwood's tables (one-sided 95%): upper 4.744, 6.296, 7.754,
  // 16.96 for k = 1, 2, 3, 10; lower 0.0513, 0.355, 0.818, 5.425
  EXPECT_NEAR(PoissonUpper(0), 2.995732273553991, 1e-14);
  EXPECT_EQ(PoissonLower(0), 0.0);
  const struct {
    int k;
    double up, lo;  // mpmath
  } cases[] = {{1, 4.7438645183905783759, 0.051293294387550533426},
               {2, 6.2957936218719897418, 0.35536151069866205222},
               {3, 7.7536565279327269111, 0.81769144716395332652},
               {10, 16.962219235721901468, 5.4254056970912925813},
               {100, 118.07927278209706, 84.139277218314197404}};
  for (const auto& c : cases) {
    EXPECT_NEAR(PoissonUpper(c.k), c.up, 1e-9 * c.up) << c.k;
    EXPECT_NEAR(PoissonLower(c.k), c.lo, 1e-9 * c.up) << c.k;
  }
  EXPECT_NEAR(PoissonLower(1), -std::log(0.95), 1e-12);  // 1 - e^-mu = 0.05
  EXPECT_NEAR(PoissonCdf(5, 3.2), 0.89459189453082256649, 1e-13);
  EXPECT_NEAR(PoissonCdf(300, 330), 0.05052919526483067289, 1e-12);
  EXPECT_EQ(PoissonCdf(-1, 2.0), 0.0);
  EXPECT_THROW(PoissonUpper(-1), std::invalid_argument);
  EXPECT_THROW(PoissonUpper(3, 1.0), std::invalid_argument);
}

// ---- the runner, with a fake match ----

// A fake match: each side's goals a deterministic draw from the game's seed around a rate that
// depends on the team (rates[label]), with the shots etc. set from the goals so the figures can
// be checked; records every call.
struct Fake {
  std::map<std::string, double> rates;  // goals per game by TeamSpec::Label()
  MatchResult operator()(const Params&, const agent::TeamSpec& l, const agent::TeamSpec& r,
                         const MatchOptions& o) const {
    MatchResult m;
    m.left = l.ToString();
    m.right = r.ToString();
    m.seed = o.seed;
    Rng rng(o.seed);
    const agent::TeamSpec* sides[2] = {&l, &r};
    for (int s = 0; s < 2; ++s) {
      const double rate = rates.at(sides[s]->Label());
      // a spread of +-2 around the rate, never negative
      const int g = std::max(0, static_cast<int>(std::floor(rate + rng.Uniform(-2.0, 2.0))));
      m.score[s] = rate == 0.0 ? 0 : g;
      m.teams[s].goals = m.score[s];
      m.teams[s].shots = 2 * m.score[s] + 1 + s;  // side-dependent, to tell the sides apart
      m.teams[s].passes = 10 + s;
      m.teams[s].passes_completed = 7 + s;
      m.teams[s].possession_cycles = 100 * (s + 1);
      m.teams[s].touches[0] = 1;
      m.teams[s].touches[1 + s] = 1;
    }
    m.play_cycles = 1000;
    m.in_play_cycles = 800;
    m.cycles = 1200;
    m.time_over = true;
    return m;
  }
};

Fake PaperLikeFake() {
  Fake f;
  f.rates = {{"cmu99(s1)", 9.0}, {"cmu99(s2)", 10.5}, {"cmu99(s3)", 8.5}, {"cmu99(s4)", 3.6},
             {"cmu99(s5)", 3.6}, {"cmu98", 0.0},      {"cmu99", 9.0}};
  // the default cmu99 (breakaway s1) may be labelled either way
  return f;
}

GamesConfig SmallConfig(const Fake& fake, int games, int scale, int threads) {
  GamesConfig c;
  c.games = games;
  c.scale = scale;
  c.threads = threads;
  c.seed = 7;
  c.match = fake;
  return c;
}

TEST(Games, RowsAndPaperValues) {
  GamesConfig c;
  const std::vector<GamesRow> rows = GamesRows(c);
  ASSERT_EQ(rows.size(), 7u);
  const double means[] = {8.9, 10.6, 8.6, 3.6, 3.6};
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(rows[k].paper.has_value()) << k;
    EXPECT_EQ(rows[k].paper->mean, means[k]);
    EXPECT_FALSE(rows[k].self_play);
    EXPECT_EQ(rows[k].opponent.ToString(), "cmu98");
    EXPECT_EQ(rows[k].label, "cmu99(s" + std::to_string(k + 1) + ") vs cmu98");
  }
  EXPECT_TRUE(rows[5].self_play);
  EXPECT_EQ(rows[5].team.ToString(), "cmu98");
  EXPECT_FALSE(rows[5].paper.has_value());
  EXPECT_EQ(rows[6].team.kind, agent::TeamKind::kCmu99);
  c.self_play = false;
  EXPECT_EQ(GamesRows(c).size(), 5u);
  EXPECT_FALSE(PaperTable1("s6").has_value());
}

TEST(Games, SeedsSidesAndFigures) {
  const Fake fake = PaperLikeFake();
  const GamesResult r = RunGames(SmallConfig(fake, 2, 2, 1));
  ASSERT_EQ(r.per_row, 4);
  ASSERT_EQ(r.games.size(), 7u * 4u);
  std::set<std::uint64_t> seeds;
  for (const GameRecord& g : r.games) {
    EXPECT_EQ(g.seed, GameSeed(7, g.row, g.index));
    EXPECT_EQ(g.version_left, g.index % 2 == 0);
    seeds.insert(g.seed);
    // the version's figures come from its side: shots = 2 goals + 1 on the left, + 2 on the right
    EXPECT_EQ(g.version.shots, 2 * g.version.goals + (g.version_left ? 1 : 2));
    EXPECT_EQ(g.opponent.shots, 2 * g.opponent.goals + (g.version_left ? 2 : 1));
    EXPECT_EQ(g.version.players_touched, 2);
    EXPECT_DOUBLE_EQ(g.ball_in_play, 0.8);
    if (!r.rows[g.row].self_play) {
      EXPECT_EQ(g.opponent.goals, 0);  // cmu98's rate 0 here
    }
  }
  EXPECT_EQ(seeds.size(), r.games.size());  // every game its own seed
  EXPECT_NE(GameSeed(7, 0, 1), GameSeed(7, 1, 0));
  EXPECT_NE(GameSeed(7, 0, 0), GameSeed(8, 0, 0));
}

TEST(Games, ResultsDoNotDependOnThreadsAndPrefixIsTheBudgetRun) {
  const Fake fake = PaperLikeFake();
  const GamesResult one = RunGames(SmallConfig(fake, 3, 2, 1));
  const GamesResult two = RunGames(SmallConfig(fake, 3, 2, 2));
  const GamesResult budget = RunGames(SmallConfig(fake, 3, 1, 2));
  ASSERT_EQ(one.games.size(), two.games.size());
  for (std::size_t i = 0; i < one.games.size(); ++i) {
    EXPECT_EQ(one.games[i].seed, two.games[i].seed);
    EXPECT_EQ(one.games[i].version.goals, two.games[i].version.goals);
    EXPECT_EQ(one.games[i].opponent.goals, two.games[i].opponent.goals);
  }
  // the paper-budget run's games are the first games of each row of the scaled run
  for (const GameRecord& g : budget.games) {
    const GameRecord& s = one.games[g.row * 6 + static_cast<std::size_t>(g.index)];
    EXPECT_EQ(s.seed, g.seed);
    EXPECT_EQ(s.version.goals, g.version.goals);
  }
}

TEST(Games, SummaryMatchesTheGames) {
  const Fake fake = PaperLikeFake();
  const GamesResult r = RunGames(SmallConfig(fake, 4, 1, 2));
  const std::vector<RowSummary> rows = SummarizeRows(r, 4);
  ASSERT_EQ(rows.size(), 7u);
  for (const RowSummary& s : rows) {
    std::vector<double> g;
    double shots = 0.0;
    for (int k = 0; k < 4; ++k) {
      g.push_back(r.games[s.row * 4 + k].version.goals);
      shots += r.games[s.row * 4 + k].version.shots;
    }
    const SampleSummary want = Summarize(g);
    EXPECT_DOUBLE_EQ(s.goals_for.mean, want.mean);
    EXPECT_DOUBLE_EQ(s.goals_for.sd, want.sd);
    EXPECT_DOUBLE_EQ(s.ci_for.lo, MeanInterval(want).lo);
    EXPECT_DOUBLE_EQ(s.shots_for, shots / 4.0);
    EXPECT_DOUBLE_EQ(s.completed_for, 7.5);   // 7 on the left, 8 on the right, two games each
    EXPECT_DOUBLE_EQ(s.possession_for, 0.5);  // 100 or 200 of 300, sides alternating
    EXPECT_EQ(s.vs_paper.has_value(), r.rows[s.row].paper.has_value());
  }
  EXPECT_THROW(SummarizeRows(r, 5), std::invalid_argument);
}

// A result built by hand: the five versions' goals per game given, cmu98 scoring `against`.
GamesResult HandResult(const std::vector<std::vector<int>>& goals, int against,
                       std::vector<int> self_play = {}) {
  GamesConfig c;
  c.self_play = !self_play.empty();
  GamesResult r;
  r.rows = GamesRows(c);
  r.per_row = static_cast<std::int64_t>(goals[0].size());
  for (std::size_t row = 0; row < r.rows.size(); ++row) {
    for (std::int64_t k = 0; k < r.per_row; ++k) {
      GameRecord g;
      g.row = row;
      g.index = k;
      if (row < goals.size()) {
        g.version.goals = goals[row][static_cast<std::size_t>(k)];
        g.opponent.goals = (row == 0 && k == 0) ? against : 0;
      } else {
        g.version.goals = self_play[static_cast<std::size_t>(k)];
      }
      r.games.push_back(g);
    }
  }
  return r;
}

TEST(Games, ClaimsOnSyntheticData) {
  // IMBBOP versions far ahead, s2 a little ahead of s1, cmu98 never scores
  const std::vector<std::vector<int>> paper_like = {{9, 8, 10, 9, 7, 11, 9, 8, 9},
                                                    {11, 10, 12, 10, 9, 12, 11, 10, 10},
                                                    {8, 9, 6, 12, 9, 7, 10, 8, 8},
                                                    {3, 4, 2, 5, 3, 4, 6, 3, 2},
                                                    {4, 3, 4, 2, 5, 3, 4, 4, 3}};
  GamesResult r = HandResult(paper_like, 0, {0, 1, 0, 0, 1, 0, 0, 0, 1});
  std::vector<GamesClaim> c = EvaluateGamesClaims(r, 9);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].id, "1-3 > 4-5");
  EXPECT_EQ(c[0].verdict, Verdict::kSupported);
  std::vector<double> a, b;
  for (int k = 0; k < 3; ++k) a.insert(a.end(), paper_like[k].begin(), paper_like[k].end());
  for (int k = 3; k < 5; ++k) b.insert(b.end(), paper_like[k].begin(), paper_like[k].end());
  EXPECT_DOUBLE_EQ(c[0].p, Welch(Summarize(a), Summarize(b)).p_greater);
  const WelchTest w21 = Welch(Summarize({11, 10, 12, 10, 9, 12, 11, 10, 10}),
                              Summarize({9, 8, 10, 9, 7, 11, 9, 8, 9}));
  EXPECT_DOUBLE_EQ(c[1].p, w21.p_two);
  EXPECT_EQ(c[1].verdict, w21.p_two < 0.10 ? Verdict::kSupported : Verdict::kNotSignificant);
  EXPECT_EQ(c[2].verdict, Verdict::kSupported);  // 0 goals
  EXPECT_NEAR(c[2].hi, -std::log(0.05) / 45.0, 1e-12);
  // self-play: 3 goals in 9 games = 18 team-games, 0.167 per team per game; the interval
  // [PoissonLower(3, .975), PoissonUpper(3, .975)] / 18 straddles 1/6: not significant
  EXPECT_EQ(c[3].verdict, Verdict::kNotSignificant);
  EXPECT_NEAR(c[3].estimate, 3.0 / 18.0, 1e-15);

  // reversed: the distance versions ahead; s1 ahead of s2; cmu98 scores often
  std::vector<std::vector<int>> reversed = {paper_like[3], paper_like[4], paper_like[3],
                                            paper_like[0], paper_like[1]};
  reversed[0] = {12, 13, 12, 14, 11, 12, 13, 12, 12};  // s1 far above s2 (= old s5)
  r = HandResult(reversed, 40, {5, 6, 4, 7, 5, 6, 5, 6, 6});
  c = EvaluateGamesClaims(r, 9);
  EXPECT_EQ(c[0].verdict, Verdict::kContradicted);  // pooled 6.5 against 9.8 goals per game
  EXPECT_EQ(c[1].verdict, Verdict::kContradicted);
  EXPECT_EQ(c[2].verdict, Verdict::kContradicted);  // 40 in 45 games: far above 0.067
  EXPECT_EQ(c[3].verdict, Verdict::kContradicted);  // 50 / 18 = 2.8 per team per game
  // one goal by cmu98 in 45 games: not "never", but not more than the paper's zero allows
  r = HandResult(paper_like, 1);
  c = EvaluateGamesClaims(r, 9);
  EXPECT_EQ(c[2].verdict, Verdict::kNotSignificant);
  EXPECT_EQ(c[3].verdict, Verdict::kNotTested);  // no self-play rows
  // one game per row: nothing can be tested
  for (const GamesClaim& x : EvaluateGamesClaims(r, 1)) {
    EXPECT_EQ(x.verdict, Verdict::kNotTested) << x.id;
  }
}

TEST(Games, ClaimOneContradictedWhenDistanceVersionsWin) {
  const std::vector<int> low = {3, 4, 2, 5, 3, 4, 6, 3, 2};
  const std::vector<int> high = {9, 8, 10, 9, 7, 11, 9, 8, 9};
  const GamesResult r = HandResult({low, low, low, high, high}, 0);
  const std::vector<GamesClaim> c = EvaluateGamesClaims(r, 9);
  EXPECT_EQ(c[0].verdict, Verdict::kContradicted);
  EXPECT_LT(c[0].estimate, 0.0);
  // identical versions: nothing significant
  const GamesResult same = HandResult({high, high, high, high, high}, 0);
  EXPECT_EQ(EvaluateGamesClaims(same, 9)[0].verdict, Verdict::kNotSignificant);
  EXPECT_EQ(EvaluateGamesClaims(same, 9)[1].verdict, Verdict::kNotSignificant);
}

TEST(Games, JsonAndCsv) {
  const Fake fake = PaperLikeFake();
  const GamesConfig cfg = SmallConfig(fake, 2, 2, 2);
  const GamesResult r = RunGames(cfg);
  const nlohmann::json j = nlohmann::json::parse(GamesJson(cfg, r, {"v", "cmd"}));
  EXPECT_EQ(j["command"], "cmd");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["config"]["games"], 2);
  EXPECT_EQ(j["config"]["scale"], 2);
  EXPECT_EQ(j["config"]["cycles_per_game"], 6000);
  ASSERT_EQ(j["games"].size(), r.games.size());
  for (std::size_t i = 0; i < r.games.size(); ++i) {
    EXPECT_EQ(j["games"][i]["seed"], r.games[i].seed);
    EXPECT_EQ(j["games"][i]["score"][0], r.games[i].version.goals);
    EXPECT_EQ(j["games"][i]["version_side"], r.games[i].version_left ? "left" : "right");
  }
  ASSERT_EQ(j["tables"].size(), 2u);
  EXPECT_EQ(j["tables"][0]["games_per_row"], 2);
  EXPECT_EQ(j["tables"][1]["games_per_row"], 4);
  EXPECT_EQ(j["tables"][1]["rows"].size(), 7u);
  EXPECT_EQ(j["tables"][1]["rows"][1]["paper"]["mean"], 10.6);
  EXPECT_EQ(j["tables"][1]["claims"].size(), 4u);
  EXPECT_EQ(j["tables"][1]["rows"][0]["goals_for"]["mean"].get<double>(),
            SummarizeRows(r, 4)[0].goals_for.mean);
  const std::string csv = GamesCsv(r);
  std::vector<std::string> lines;
  for (std::size_t p = 0, q; (q = csv.find('\n', p)) != std::string::npos; p = q + 1) {
    lines.push_back(csv.substr(p, q - p));
  }
  ASSERT_EQ(lines.size(), 1 + r.games.size());
  EXPECT_EQ(lines[0].substr(0, 20), "row,team,opponent,ga");
  EXPECT_EQ(lines[1].substr(0, r.rows[0].label.size() + 1), r.rows[0].label + ",");
  const std::string md = GamesMarkdown(cfg, r, "table1.png", "");
  EXPECT_NE(md.find("## Table 1"), std::string::npos);
  EXPECT_NE(md.find("![Table 1](table1.png)"), std::string::npos);
  EXPECT_NE(md.find("10.6 ± 1.3"), std::string::npos);
}

TEST(Games, BadConfigAndMatchErrors) {
  GamesConfig c = SmallConfig(PaperLikeFake(), 0, 1, 1);
  EXPECT_THROW(RunGames(c), std::invalid_argument);
  c.games = 1;
  c.scale = 0;
  EXPECT_THROW(RunGames(c), std::invalid_argument);
  c.scale = 1;
  c.versions.clear();
  EXPECT_THROW(RunGames(c), std::invalid_argument);
  c = SmallConfig(PaperLikeFake(), 1, 1, 2);
  c.match = [](const Params&, const agent::TeamSpec&, const agent::TeamSpec&,
               const MatchOptions&) -> MatchResult { throw std::runtime_error("boom"); };
  EXPECT_THROW(RunGames(c), std::runtime_error);
}

// ---- one small real run ----

TEST(Games, RealGamesShortHalvesAnyThreadCount) {
  GamesConfig c;
  c.params.half_time = 15.0;  // 150 cycles per half
  c.games = 1;
  c.scale = 1;
  c.threads = 2;
  c.self_play = false;
  const GamesResult r = RunGames(c);
  ASSERT_EQ(r.games.size(), 5u);
  for (const GameRecord& g : r.games) {
    EXPECT_TRUE(g.time_over);
    EXPECT_GE(g.cycles, 300);
    EXPECT_GE(g.version.goals, 0);
    EXPECT_GT(g.ball_in_play, 0.0);
    EXPECT_LE(g.ball_in_play, 1.0);
    EXPECT_GE(g.version.players_touched + g.opponent.players_touched, 1);
  }
  // another thread count, the same games
  c.threads = 1;
  const GamesResult one = RunGames(c);
  for (std::size_t i = 0; i < r.games.size(); ++i) {
    EXPECT_EQ(one.games[i].seed, r.games[i].seed);
    EXPECT_EQ(one.games[i].version.goals, r.games[i].version.goals);
    EXPECT_EQ(one.games[i].opponent.goals, r.games[i].opponent.goals);
    EXPECT_EQ(one.games[i].version.shots, r.games[i].version.shots);
    EXPECT_EQ(one.games[i].version.passes, r.games[i].version.passes);
    EXPECT_EQ(one.games[i].cycles, r.games[i].cycles);
  }
  // the same seed replays the same game: normal time only (no extra halves after a draw); game
  // 0 of row 3 has the version on the left
  MatchOptions mo;
  mo.seed = r.games[3].seed;
  mo.keep_records = false;
  Params p = c.params;
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = 0;
  ASSERT_TRUE(r.games[3].version_left);
  const MatchResult m = PlayMatch(p, c.versions[3], c.opponent, mo);
  EXPECT_EQ(m.score[0], r.games[3].version.goals);
  EXPECT_EQ(m.score[1], r.games[3].opponent.goals);
  EXPECT_EQ(m.cycles, r.games[3].cycles);
}

}  // namespace
}  // namespace imbbop::experiment
