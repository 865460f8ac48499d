#include "imbbop/experiment/games.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imbbop/experiment/breakaway.h"
#include "imbbop/sim/rng.h"

namespace imbbop::experiment {
namespace {

using json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// the evidence of a claim on the five versions that had too few games
constexpr const char* kNeedsVersions =
    "not tested: the five versions against cmu98 with 2 or more games each are needed";
constexpr int kPaperGames = 9;  // games per version in the paper's Table 1
constexpr int kPaperVersions = 5;

json Num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string Pv(double p) {
  if (p < 1e-300) return "<1e-300";
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

// "8.9 ± 1.5 [7.8, 10.0]" (the interval left out when infinite)
std::string MeanText(const SampleSummary& s, const Interval& ci) {
  if (!std::isfinite(ci.lo)) return fmt::format("{:.2f} ± {:.2f}", s.mean, s.sd);
  return fmt::format("{:.2f} ± {:.2f} [{:.2f}, {:.2f}]", s.mean, s.sd, ci.lo, ci.hi);
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// The canonical spec of the paper's version k (1..5): cmu99 with breakaway sk.
std::string VersionSpec(int k) {
  return agent::ParseTeam(fmt::format("cmu99(breakaway=s{})", k)).ToString();
}

// The row of the paper's version k against cmu98 (-1 if none).
int PaperRow(const GamesResult& r, int k) {
  const std::string spec = VersionSpec(k);
  const std::string cmu98 = agent::ParseTeam("cmu98").ToString();
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    if (!r.rows[i].self_play && r.rows[i].team.ToString() == spec &&
        r.rows[i].opponent.ToString() == cmu98) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int SelfPlayRow(const GamesResult& r, agent::TeamKind kind) {
  const std::string spec = agent::ParseTeam(std::string(agent::TeamKindName(kind))).ToString();
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    if (r.rows[i].self_play && r.rows[i].team.ToString() == spec) return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> GoalsFor(const GamesResult& r, std::size_t row, std::int64_t n) {
  std::vector<double> out;
  for (std::int64_t g = 0; g < n; ++g) {
    out.push_back(r.games[row * static_cast<std::size_t>(r.per_row) + static_cast<std::size_t>(g)]
                      .version.goals);
  }
  return out;
}

GameTeamFigures Figures(const MatchResult& m, int side) {
  const TeamStats& t = m.teams[static_cast<std::size_t>(side)];
  GameTeamFigures f;
  f.goals = m.score[static_cast<std::size_t>(side)];
  f.own_goals = t.own_goals;
  f.shots = t.shots;
  f.shots_on_target = t.shots_on_target;
  f.passes = t.passes;
  f.passes_completed = t.passes_completed;
  f.breakaways = t.breakaways;
  f.breakaway_goals = t.breakaway_ends[static_cast<std::size_t>(BreakawayEnd::kGoal)];
  f.set_plays = t.set_plays;
  f.set_plays_dropped = t.set_plays_dropped;
  f.players_touched = t.players_touched();
  f.possession_cycles = t.possession_cycles;
  return f;
}

json FiguresJson(const GameTeamFigures& f) {
  json j;
  j["goals"] = f.goals;
  j["own_goals"] = f.own_goals;
  j["shots"] = f.shots;
  j["shots_on_target"] = f.shots_on_target;
  j["passes"] = f.passes;
  j["passes_completed"] = f.passes_completed;
  j["breakaways"] = f.breakaways;
  j["breakaway_goals"] = f.breakaway_goals;
  j["set_plays"] = f.set_plays;
  j["set_plays_dropped"] = f.set_plays_dropped;
  j["players_touched"] = f.players_touched;
  j["possession_cycles"] = f.possession_cycles;
  return j;
}

json WelchJson(const WelchTest& w) {
  json j;
  j["diff"] = Num(w.diff);
  j["se"] = Num(w.se);
  j["t"] = Num(w.t);
  j["df"] = Num(w.df);
  j["p_two_sided"] = Num(w.p_two);
  j["p_greater"] = Num(w.p_greater);
  return j;
}

json RowsJson(const GamesResult& r, const std::vector<RowSummary>& rows) {
  json a = json::array();
  for (const RowSummary& s : rows) {
    const GamesRow& row = r.rows[s.row];
    json j;
    j["label"] = row.label;
    j["team"] = row.team.ToString();
    j["opponent"] = row.opponent.ToString();
    j["self_play"] = row.self_play;
    j["games"] = s.games;
    j["goals_for"] = {{"mean", Num(s.goals_for.mean)},
                      {"sd", Num(s.goals_for.sd)},
                      {"ci95", {Num(s.ci_for.lo), Num(s.ci_for.hi)}},
                      {"total", s.total_for}};
    j["goals_against"] = {{"mean", Num(s.goals_against.mean)},
                          {"sd", Num(s.goals_against.sd)},
                          {"ci95", {Num(s.ci_against.lo), Num(s.ci_against.hi)}},
                          {"total", s.total_against}};
    if (row.paper) {
      j["paper"] = {{"mean", row.paper->mean}, {"sd", row.paper->sd}, {"games", kPaperGames}};
    } else {
      j["paper"] = nullptr;
    }
    j["vs_paper"] = s.vs_paper ? WelchJson(*s.vs_paper) : json(nullptr);
    j["ball_in_play"] = Num(s.ball_in_play);
    j["drop_balls_per_game"] = Num(s.drop_balls);
    j["set_plays_dropped_per_game"] = Num(s.set_plays_dropped);
    j["own_goals"] = {s.own_goals_for, s.own_goals_against};
    j["players_touched"] = {Num(s.players_touched_for), Num(s.players_touched_against)};
    j["shots_per_game"] = {Num(s.shots_for), Num(s.shots_against)};
    j["shots_on_target_per_game"] = {Num(s.on_target_for), Num(s.on_target_against)};
    j["passes_per_game"] = {Num(s.passes_for), Num(s.passes_against)};
    j["passes_completed_per_game"] = {Num(s.completed_for), Num(s.completed_against)};
    j["breakaways_per_game"] = {Num(s.breakaways_for), Num(s.breakaways_against)};
    j["breakaway_goals_per_game"] = {Num(s.breakaway_goals_for), Num(s.breakaway_goals_against)};
    j["possession"] = Num(s.possession_for);
    j["games_not_time_over"] = s.not_time_over;
    j["seconds"] = Num(s.seconds);
    a.push_back(std::move(j));
  }
  return a;
}

json ClaimsJson(const std::vector<GamesClaim>& claims) {
  json a = json::array();
  for (const GamesClaim& c : claims) {
    json j;
    j["id"] = c.id;
    j["claim"] = c.claim;
    j["test"] = c.test;
    j["verdict"] = VerdictName(c.verdict);
    j["statistic"] = Num(c.statistic);
    j["p"] = Num(c.p);
    j["estimate"] = Num(c.estimate);
    j["ci95"] = {Num(c.lo), Num(c.hi)};
    j["evidence"] = c.evidence;
    a.push_back(std::move(j));
  }
  return a;
}

// The budgets a run's tables are read at: the paper's, and the whole run if larger.
std::vector<std::int64_t> Budgets(const GamesConfig& config, const GamesResult& r) {
  std::vector<std::int64_t> b = {std::min<std::int64_t>(config.games, r.per_row)};
  if (r.per_row > b[0]) b.push_back(r.per_row);
  return b;
}

}  // namespace

std::optional<PaperGoals> PaperTable1(const std::string& breakaway_label) {
  static constexpr PaperGoals kPaper[kPaperVersions] = {
      {8.9, 1.5}, {10.6, 1.3}, {8.6, 2.6}, {3.6, 1.4}, {3.6, 1.0}};
  for (int k = 1; k <= kPaperVersions; ++k) {
    if (breakaway_label == fmt::format("s{}", k)) return kPaper[k - 1];
  }
  return std::nullopt;
}

std::vector<agent::TeamSpec> DefaultVersions() {
  std::vector<agent::TeamSpec> v;
  for (int k = 1; k <= kPaperVersions; ++k) {
    v.push_back(agent::ParseTeam(fmt::format("cmu99(breakaway=s{})", k)));
  }
  return v;
}

GamesConfig::GamesConfig() : versions(DefaultVersions()), opponent(agent::ParseTeam("cmu98")) {}

std::vector<GamesRow> GamesRows(const GamesConfig& config) {
  std::vector<GamesRow> rows;
  const std::string cmu98 = agent::ParseTeam("cmu98").ToString();
  for (const agent::TeamSpec& v : config.versions) {
    GamesRow r;
    r.team = v;
    r.opponent = config.opponent;
    r.label = fmt::format("{} vs {}", v.Label(), config.opponent.Label());
    for (int k = 1; k <= kPaperVersions; ++k) {
      if (v.ToString() != VersionSpec(k)) continue;
      // the paper's versions by their strategy, also the default one (s1)
      r.label = fmt::format("cmu99(s{}) vs {}", k, config.opponent.Label());
      if (config.opponent.ToString() == cmu98) r.paper = PaperTable1(fmt::format("s{}", k));
    }
    rows.push_back(std::move(r));
  }
  if (config.self_play) {
    for (const char* t : {"cmu98", "cmu99"}) {
      GamesRow r;
      r.team = agent::ParseTeam(t);
      r.opponent = r.team;
      r.self_play = true;
      r.label = fmt::format("{} vs {}", r.team.Label(), r.opponent.Label());
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

std::uint64_t GameSeed(std::uint64_t seed, std::size_t row, std::int64_t game) {
  Rng r = Rng::ForStream(
      seed, (static_cast<std::uint64_t>(row) << 32) ^ static_cast<std::uint64_t>(game));
  return r.Next();
}

GamesResult RunGames(const GamesConfig& cfg) {
  if (cfg.games < 1) throw std::invalid_argument("games per version must be >= 1");
  if (cfg.scale < 1) throw std::invalid_argument("scale must be >= 1");
  if (cfg.threads < 1) throw std::invalid_argument("threads must be >= 1");
  if (cfg.versions.empty()) throw std::invalid_argument("no versions to play");
  const auto t0 = std::chrono::steady_clock::now();
  GamesResult out;
  out.rows = GamesRows(cfg);
  out.per_row = static_cast<std::int64_t>(cfg.games) * cfg.scale;
  const std::size_t total = out.rows.size() * static_cast<std::size_t>(out.per_row);
  out.games.resize(total);
  Params params = cfg.params;
  if (cfg.normal_time_only) {
    params.nr_extra_halfs = 0;
    params.penalty_shoot_outs = 0;
  }
  const MatchFunction match =
      cfg.match
          ? cfg.match
          : MatchFunction([](const Params& p, const agent::TeamSpec& l, const agent::TeamSpec& r,
                             const MatchOptions& o) { return PlayMatch(p, l, r, o); });
  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const std::size_t w = next.fetch_add(1);
      if (w >= total) return;
      GameRecord& g = out.games[w];
      g.row = w / static_cast<std::size_t>(out.per_row);
      g.index = static_cast<std::int64_t>(w % static_cast<std::size_t>(out.per_row));
      g.seed = GameSeed(cfg.seed, g.row, g.index);
      g.version_left = g.index % 2 == 0;
      const GamesRow& row = out.rows[g.row];
      MatchOptions mo;
      mo.seed = g.seed;
      mo.game = cfg.game;
      mo.keep_records = false;
      const auto g0 = std::chrono::steady_clock::now();
      try {
        const MatchResult m = g.version_left ? match(params, row.team, row.opponent, mo)
                                             : match(params, row.opponent, row.team, mo);
        const int v = g.version_left ? 0 : 1;
        g.version = Figures(m, v);
        g.opponent = Figures(m, 1 - v);
        g.ball_in_play = m.ball_in_play();
        g.drop_balls = m.drop_balls;
        g.cycles = m.cycles;
        g.time_over = m.time_over;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(total);  // the others stop after their current game
        done.store(static_cast<std::int64_t>(total));
        return;
      }
      g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
      ++done;
    }
  };
  const int threads = std::max(1, std::min<int>(cfg.threads, static_cast<int>(total)));
  std::function<bool()> report;
  const auto all = static_cast<std::int64_t>(total);
  if (cfg.progress) {
    report = [&] {
      if (done.load() >= all) return false;
      cfg.progress(done.load(), all);
      return true;
    };
  }
  RunWorkers(threads, worker, report);
  if (error) std::rethrow_exception(error);
  if (cfg.progress) cfg.progress(all, all);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<RowSummary> SummarizeRows(const GamesResult& r, std::int64_t n) {
  if (n < 1 || n > r.per_row) {
    throw std::invalid_argument(fmt::format("SummarizeRows: n must be in 1..{}", r.per_row));
  }
  std::vector<RowSummary> out;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    RowSummary s;
    s.row = i;
    s.games = n;
    std::vector<double> gf, ga;
    std::int64_t poss_for = 0, poss_all = 0;
    for (std::int64_t k = 0; k < n; ++k) {
      const GameRecord& g =
          r.games[i * static_cast<std::size_t>(r.per_row) + static_cast<std::size_t>(k)];
      gf.push_back(g.version.goals);
      ga.push_back(g.opponent.goals);
      s.total_for += g.version.goals;
      s.total_against += g.opponent.goals;
      s.ball_in_play += g.ball_in_play;
      s.drop_balls += g.drop_balls;
      s.set_plays_dropped += g.version.set_plays_dropped + g.opponent.set_plays_dropped;
      s.own_goals_for += g.version.own_goals;
      s.own_goals_against += g.opponent.own_goals;
      s.players_touched_for += g.version.players_touched;
      s.players_touched_against += g.opponent.players_touched;
      s.shots_for += g.version.shots;
      s.shots_against += g.opponent.shots;
      s.on_target_for += g.version.shots_on_target;
      s.on_target_against += g.opponent.shots_on_target;
      s.passes_for += g.version.passes;
      s.passes_against += g.opponent.passes;
      s.completed_for += g.version.passes_completed;
      s.completed_against += g.opponent.passes_completed;
      s.breakaways_for += g.version.breakaways;
      s.breakaways_against += g.opponent.breakaways;
      s.breakaway_goals_for += g.version.breakaway_goals;
      s.breakaway_goals_against += g.opponent.breakaway_goals;
      poss_for += g.version.possession_cycles;
      poss_all += g.version.possession_cycles + g.opponent.possession_cycles;
      s.not_time_over += g.time_over ? 0 : 1;
      s.seconds += g.seconds;
    }
    const double dn = static_cast<double>(n);
    for (double* v : {&s.ball_in_play, &s.drop_balls, &s.set_plays_dropped, &s.players_touched_for,
                      &s.players_touched_against, &s.shots_for, &s.shots_against, &s.on_target_for,
                      &s.on_target_against, &s.passes_for, &s.passes_against, &s.completed_for,
                      &s.completed_against, &s.breakaways_for, &s.breakaways_against,
                      &s.breakaway_goals_for, &s.breakaway_goals_against}) {
      *v /= dn;
    }
    s.possession_for =
        poss_all > 0 ? static_cast<double>(poss_for) / static_cast<double>(poss_all) : kNaN;
    s.goals_for = Summarize(gf);
    s.goals_against = Summarize(ga);
    s.ci_for = MeanInterval(s.goals_for);
    s.ci_against = MeanInterval(s.goals_against);
    if (r.rows[i].paper && n >= 2) {
      s.vs_paper = Welch(s.goals_for,
                         SampleSummary{kPaperGames, r.rows[i].paper->mean, r.rows[i].paper->sd});
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<GamesClaim> EvaluateGamesClaims(const GamesResult& r, std::int64_t n,
                                            const GamesClaimOptions& opt) {
  if (n < 1 || n > r.per_row) {
    throw std::invalid_argument(fmt::format("EvaluateGamesClaims: n must be in 1..{}", r.per_row));
  }
  std::vector<GamesClaim> out;
  int rows[kPaperVersions + 1] = {-1, -1, -1, -1, -1, -1};
  for (int k = 1; k <= kPaperVersions; ++k) rows[k] = PaperRow(r, k);
  const auto have = [&](std::initializer_list<int> ks) {
    for (const int k : ks) {
      if (rows[k] < 0) return false;
    }
    return n >= 2;
  };
  const auto goals = [&](int k) { return GoalsFor(r, static_cast<std::size_t>(rows[k]), n); };
  const auto pooled = [&](std::initializer_list<int> ks) {
    std::vector<double> v;
    for (const int k : ks) {
      const std::vector<double> g = goals(k);
      v.insert(v.end(), g.begin(), g.end());
    }
    return v;
  };

  {
    GamesClaim c;
    c.id = "1-3 > 4-5";
    c.claim =
        "The three strategies (1-3) using some form of IMBBOP all performed significantly better "
        "than the two (4-5) which do not.";
    c.test = fmt::format(
        "one-sided Welch t-test (primary) of goals per game, the pooled s1-s3 games against the "
        "pooled s4-s5 games; supported if p < {0:g}, contradicted if the opposite one-sided p < "
        "{0:g}; Mann-Whitney U (normal approximation with tie and continuity corrections) and the "
        "six pairwise one-sided Welch tests (Holm-adjusted) as evidence",
        opt.alpha);
    if (have({1, 2, 3, 4, 5})) {
      const std::vector<double> a = pooled({1, 2, 3}), b = pooled({4, 5});
      const SampleSummary sa = Summarize(a), sb = Summarize(b);
      const WelchTest w = Welch(sa, sb);
      const MannWhitneyTest mw = MannWhitneyU(a, b);
      c.statistic = w.t;
      c.p = w.p_greater;
      c.estimate = w.diff;
      const double q = StudentTQuantile(0.975, w.df);
      c.lo = w.diff - q * w.se;
      c.hi = w.diff + q * w.se;
      c.verdict = w.p_greater < opt.alpha ? Verdict::kSupported
                  : w.p_less < opt.alpha  ? Verdict::kContradicted
                                          : Verdict::kNotSignificant;
      c.evidence.push_back(fmt::format(
          "s1-s3 {:.2f} ± {:.2f} goals/game ({} games) vs s4-s5 {:.2f} ± {:.2f} ({} games): "
          "difference {:.2f} [{:.2f}, {:.2f}], Welch t = {:.2f}, df = {:.1f}, one-sided p = {}",
          sa.mean, sa.sd, sa.n, sb.mean, sb.sd, sb.n, w.diff, c.lo, c.hi, w.t, w.df,
          Pv(w.p_greater)));
      c.evidence.push_back(fmt::format("Mann-Whitney U = {:g}, z = {:.2f}, one-sided p = {}", mw.u,
                                       mw.z, Pv(mw.p_greater)));
      std::vector<double> ps;
      std::vector<std::string> names;
      std::vector<WelchTest> ws;
      for (const int i : {1, 2, 3}) {
        for (const int j : {4, 5}) {
          ws.push_back(Welch(Summarize(goals(i)), Summarize(goals(j))));
          ps.push_back(ws.back().p_greater);
          names.push_back(fmt::format("s{} vs s{}", i, j));
        }
      }
      const std::vector<double> holm = HolmAdjust(ps);
      int sig = 0;
      std::string line = "pairwise (one-sided Welch, Holm):";
      for (std::size_t k = 0; k < ps.size(); ++k) {
        sig += holm[k] < opt.alpha;
        line += fmt::format(" {} {:+.2f} (p = {}, Holm {}){}", names[k], ws[k].diff, Pv(ps[k]),
                            Pv(holm[k]), k + 1 < ps.size() ? ";" : "");
      }
      c.evidence.push_back(line);
      c.evidence.push_back(fmt::format("{} of the 6 pairs significant after Holm", sig));
    } else {
      c.evidence.push_back(kNeedsVersions);
    }
    out.push_back(std::move(c));
  }

  {
    GamesClaim c;
    c.id = "2 vs 1";
    c.claim =
        "Although breakaway strategy 2 ... outperforms strategy 1, which uses both, the result "
        "is only borderline significant.";
    c.test = fmt::format(
        "two-sided Welch t-test of goals per game, s2 against s1; supported if s2's mean is "
        "higher with p < {:g} (significant if p < {:g}, borderline if {:g} <= p < {:g}), "
        "contradicted if s1's is higher with p < {:g}, else not significant",
        opt.borderline, opt.alpha, opt.alpha, opt.borderline, opt.alpha);
    if (have({1, 2})) {
      const SampleSummary s2 = Summarize(goals(2)), s1 = Summarize(goals(1));
      const WelchTest w = Welch(s2, s1);
      c.statistic = w.t;
      c.p = w.p_two;
      c.estimate = w.diff;
      const double q = StudentTQuantile(0.975, w.df);
      c.lo = w.diff - q * w.se;
      c.hi = w.diff + q * w.se;
      c.verdict = (w.diff > 0.0 && w.p_two < opt.borderline) ? Verdict::kSupported
                  : (w.diff < 0.0 && w.p_two < opt.alpha)    ? Verdict::kContradicted
                                                             : Verdict::kNotSignificant;
      const std::string strength = w.p_two < opt.alpha        ? "significant"
                                   : w.p_two < opt.borderline ? "borderline"
                                                              : "not significant";
      c.evidence.push_back(fmt::format(
          "s2 {:.2f} ± {:.2f} vs s1 {:.2f} ± {:.2f} goals/game ({} games each): difference "
          "{:+.2f} [{:.2f}, {:.2f}], Welch t = {:.2f}, df = {:.1f}, two-sided p = {} ({})",
          s2.mean, s2.sd, s1.mean, s1.sd, s1.n, w.diff, c.lo, c.hi, w.t, w.df, Pv(w.p_two),
          strength));
      const WelchTest paper =
          Welch(SampleSummary{kPaperGames, 10.6, 1.3}, SampleSummary{kPaperGames, 8.9, 1.5});
      c.evidence.push_back(fmt::format(
          "the paper's own numbers (10.6 ± 1.3 vs 8.9 ± 1.5, 9 games each) give Welch t = "
          "{:.2f}, df = {:.1f}, two-sided p = {}",
          paper.t, paper.df, Pv(paper.p_two)));
    } else {
      c.evidence.push_back(
          "not tested: cmu99(s1) and cmu99(s2) against cmu98 with 2 or more "
          "games each are needed");
    }
    out.push_back(std::move(c));
  }

  {
    GamesClaim c;
    c.id = "cmu98 never scores";
    c.claim = "CMUnited-98 never scored (in the 45 games against the five versions).";
    const double paper_upper = -std::log(0.05) / (kPaperVersions * kPaperGames);
    c.test = fmt::format(
        "cmu98's goals over all five versions' games, a Poisson count: supported if 0, "
        "contradicted if the exact one-sided 95% lower bound of its rate exceeds {:.4f} goals per "
        "game (the most the paper's 0 in 45 games allows at 95%: -ln 0.05 / 45), else not "
        "significant; the exact one-sided 95% upper bound of its rate is given",
        paper_upper);
    c.p = kNaN;
    if (have({1, 2, 3, 4, 5})) {
      std::int64_t k = 0, own = 0;  // cmu98's goals; of them, the versions' own goals
      for (int v = 1; v <= kPaperVersions; ++v) {
        for (std::int64_t i = 0; i < n; ++i) {
          const GameRecord& g =
              r.games[static_cast<std::size_t>(rows[v]) * static_cast<std::size_t>(r.per_row) +
                      static_cast<std::size_t>(i)];
          k += g.opponent.goals;
          own += g.version.own_goals;
        }
      }
      const double games = static_cast<double>(n * kPaperVersions);
      c.statistic = static_cast<double>(k);
      c.estimate = static_cast<double>(k) / games;
      c.lo = PoissonLower(k) / games;
      c.hi = PoissonUpper(k) / games;
      c.verdict = k == 0               ? Verdict::kSupported
                  : c.lo > paper_upper ? Verdict::kContradicted
                                       : Verdict::kNotSignificant;
      c.evidence.push_back(fmt::format(
          "cmu98 scored {} goals in {:g} games ({} of them own goals by the versions): {:.4f} per "
          "game, one-sided 95% bounds [{:.4f}, {:.4f}] per game",
          k, games, own, c.estimate, c.lo, c.hi));
    } else {
      c.evidence.push_back(kNeedsVersions);
    }
    out.push_back(std::move(c));
  }

  {
    GamesClaim c;
    c.id = "cmu98 self-play";
    c.claim =
        "When playing against itself, there are many shots on goal, but few goals (roughly one "
        "by each team every 3 games).";
    c.test =
        "goals per team per game of cmu98 vs cmu98 (both teams' goals over 2 x games), with its "
        "exact two-sided 95% Poisson interval; supported if the interval lies within [1/6, 2/3] "
        "(\"roughly\": within a factor of 2 of 1/3), contradicted if it is disjoint from it, else "
        "not significant";
    c.p = kNaN;
    const int row = SelfPlayRow(r, agent::TeamKind::kCmu98);
    if (row >= 0 && n >= 2) {
      std::int64_t k = 0, shots = 0;
      for (std::int64_t i = 0; i < n; ++i) {
        const GameRecord& g =
            r.games[static_cast<std::size_t>(row) * static_cast<std::size_t>(r.per_row) +
                    static_cast<std::size_t>(i)];
        k += g.version.goals + g.opponent.goals;
        shots += g.version.shots + g.opponent.shots;
      }
      const double team_games = 2.0 * static_cast<double>(n);
      c.statistic = static_cast<double>(k);
      c.estimate = static_cast<double>(k) / team_games;
      c.lo = PoissonLower(k, 0.975) / team_games;
      c.hi = PoissonUpper(k, 0.975) / team_games;
      constexpr double kLo = 1.0 / 6.0, kHi = 2.0 / 3.0;
      c.verdict = (c.lo >= kLo && c.hi <= kHi) ? Verdict::kSupported
                  : (c.hi < kLo || c.lo > kHi) ? Verdict::kContradicted
                                               : Verdict::kNotSignificant;
      c.evidence.push_back(fmt::format(
          "{} goals in {} games ({:g} team-games): {:.3f} per team per game [{:.3f}, {:.3f}] (the "
          "paper: about 0.333); {:.1f} shots per team per game",
          k, n, team_games, c.estimate, c.lo, c.hi, static_cast<double>(shots) / team_games));
    } else {
      c.evidence.push_back(
          "not tested: the cmu98 vs cmu98 row (self-play) with 2 or more games "
          "is needed");
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string GamesTable(const GamesResult& r, const std::vector<RowSummary>& rows) {
  std::string out = fmt::format(
      "{:<24} {:>5} {:>30} {:>11} {:>30} {:>6} {:>5} {:>5} {:>11} {:>11} {:>11} {:>9} {:>6}\n",
      "row", "games", "goals/game: ours [95%]", "paper", "theirs [95%]", "inplay", "drops", "owng",
      "touched", "shots", "compl.pass", "breakaway", "s");
  for (const RowSummary& s : rows) {
    const GamesRow& row = r.rows[s.row];
    out += fmt::format(
        "{:<24} {:>5} {:>30} {:>11} {:>30} {:>5.1f}% {:>5.2f} {:>5} {:>5.1f}/{:<5.1f} "
        "{:>5.1f}/{:<5.1f} {:>5.1f}/{:<5.1f} {:>4.1f}/{:<4.1f} {:>6.1f}\n",
        row.label, s.games, MeanText(s.goals_for, s.ci_for),
        row.paper ? fmt::format("{:.1f} ± {:.1f}", row.paper->mean, row.paper->sd) : "-",
        MeanText(s.goals_against, s.ci_against), 100.0 * s.ball_in_play, s.set_plays_dropped,
        fmt::format("{}/{}", s.own_goals_for, s.own_goals_against), s.players_touched_for,
        s.players_touched_against, s.shots_for, s.shots_against, s.completed_for,
        s.completed_against, s.breakaways_for, s.breakaways_against, s.seconds);
  }
  out +=
      "(goals/game: mean ± sd [t-based 95% interval of the mean]; inplay: ball in play; drops: "
      "drop-balled set plays per game; owng: own goals ours/theirs; touched: players of 11 who "
      "touched the ball; shots, completed passes, breakaways: per game, ours/theirs; s: the "
      "games' summed wall time)\n";
  return out;
}

std::string GamesJson(const GamesConfig& cfg, const GamesResult& r, const GamesMeta& meta) {
  json j;
  j["imbbop_version"] = meta.version;
  j["command"] = meta.command;
  j["seed"] = cfg.seed;
  json c;
  c["profile"] = cfg.profile;
  c["half_time_s"] = cfg.params.half_time;
  c["normal_time_only"] = cfg.normal_time_only;
  c["cycles_per_game"] =
      cfg.params.half_time_cycles() * static_cast<int>(cfg.params.nr_normal_halfs);
  c["versions"] = json::array();
  for (const agent::TeamSpec& v : cfg.versions) c["versions"].push_back(v.ToString());
  c["opponent"] = cfg.opponent.ToString();
  c["games"] = cfg.games;
  c["scale"] = cfg.scale;
  c["games_per_row"] = r.per_row;
  c["self_play"] = cfg.self_play;
  c["seed"] = cfg.seed;
  c["game_seed"] = "GameSeed(seed, row, game)";
  c["sides"] = "the row's team plays left in even games, right in odd games";
  j["config"] = c;
  j["seconds"] = Num(r.seconds);
  j["rows"] = json::array();
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    json row;
    row["label"] = r.rows[i].label;
    row["team"] = r.rows[i].team.ToString();
    row["opponent"] = r.rows[i].opponent.ToString();
    row["self_play"] = r.rows[i].self_play;
    j["rows"].push_back(std::move(row));
  }
  j["tables"] = json::array();
  for (const std::int64_t n : Budgets(cfg, r)) {
    json t;
    t["name"] = n == cfg.games ? "paper budget" : "scaled";
    t["games_per_row"] = n;
    t["rows"] = RowsJson(r, SummarizeRows(r, n));
    t["claims"] = ClaimsJson(EvaluateGamesClaims(r, n));
    j["tables"].push_back(std::move(t));
  }
  j["games"] = json::array();
  for (const GameRecord& g : r.games) {
    json x;
    x["row"] = g.row;
    x["index"] = g.index;
    x["seed"] = g.seed;
    x["version_side"] = g.version_left ? "left" : "right";
    x["score"] = {g.version.goals, g.opponent.goals};
    x["version"] = FiguresJson(g.version);
    x["opponent"] = FiguresJson(g.opponent);
    x["ball_in_play"] = Num(g.ball_in_play);
    x["drop_balls"] = g.drop_balls;
    x["cycles"] = g.cycles;
    x["time_over"] = g.time_over;
    j["games"].push_back(std::move(x));
  }
  return j.dump(1) + "\n";
}

std::string GamesCsv(const GamesResult& r) {
  std::string out =
      "row,team,opponent,game,seed,team_side,goals_for,goals_against,own_goals_for,"
      "own_goals_against,shots_for,shots_against,on_target_for,on_target_against,passes_for,"
      "passes_against,completed_for,completed_against,breakaways_for,breakaways_against,"
      "breakaway_goals_for,breakaway_goals_against,set_plays_dropped_for,"
      "set_plays_dropped_against,players_touched_for,players_touched_against,ball_in_play,"
      "drop_balls,cycles,time_over\n";
  for (const GameRecord& g : r.games) {
    const GamesRow& row = r.rows[g.row];
    const GameTeamFigures& a = g.version;
    const GameTeamFigures& b = g.opponent;
    out += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}"
        "\n",
        CsvField(row.label), CsvField(row.team.ToString()), CsvField(row.opponent.ToString()),
        g.index, g.seed, g.version_left ? "left" : "right", a.goals, b.goals, a.own_goals,
        b.own_goals, a.shots, b.shots, a.shots_on_target, b.shots_on_target, a.passes, b.passes,
        a.passes_completed, b.passes_completed, a.breakaways, b.breakaways, a.breakaway_goals,
        b.breakaway_goals, a.set_plays_dropped, b.set_plays_dropped, a.players_touched,
        b.players_touched, g.ball_in_play, g.drop_balls, g.cycles, g.time_over ? 1 : 0);
  }
  return out;
}

std::string GamesMarkdown(const GamesConfig& cfg, const GamesResult& r, const std::string& figure,
                          const std::string& figure_error) {
  std::string md = "## Table 1: CMUnited-99's breakaway strategies against CMUnited-98\n\n";
  md += fmt::format(
      "Five versions of our CMUnited-99-like team (`cmu99`), differing only in the breakaway "
      "strategy (s1..s5, as in the breakaway study), each play whole games against our "
      "CMUnited-98-like team (`cmu98`) on {} ({} cycles per game: {} halves of {:g} s); the "
      "paper played 9 ten-minute games per version. Sides alternate (the version left in even "
      "games); game g of row r is seeded from the run's seed {} by (r, g). The paper-budget table "
      "is the first {} games of each row; the scaled one all {}. Self-play rows (cmu98 vs cmu98, "
      "cmu99 vs cmu99) are sanity checks. Intervals are t-based 95% intervals of the mean "
      "(n - 1 df).\n\n",
      cfg.profile, cfg.params.half_time_cycles() * static_cast<int>(cfg.params.nr_normal_halfs),
      static_cast<int>(cfg.params.nr_normal_halfs), cfg.params.half_time, cfg.seed,
      std::min<std::int64_t>(cfg.games, r.per_row), r.per_row);
  md += !figure.empty() ? fmt::format("![Table 1]({})\n\n", figure)
                        : fmt::format("(The figure could not be drawn: {}.)\n\n", figure_error);
  for (const std::int64_t n : Budgets(cfg, r)) {
    const std::vector<RowSummary> rows = SummarizeRows(r, n);
    md += fmt::format("### {} games per row ({})\n\n", n,
                      n == cfg.games ? "the paper's budget" : "scaled");
    md +=
        "| row | goals/game (ours) mean ± sd [95%] | the paper | vs the paper (Welch p) | "
        "opponent's goals/game [95%] |\n|---|---|---|---|---|\n";
    for (const RowSummary& s : rows) {
      const GamesRow& row = r.rows[s.row];
      md += fmt::format(
          "| {} | {} | {} | {} | {} |\n", row.label, MeanText(s.goals_for, s.ci_for),
          row.paper ? fmt::format("{:.1f} ± {:.1f}", row.paper->mean, row.paper->sd) : "-",
          s.vs_paper ? Pv(s.vs_paper->p_two) : "-", MeanText(s.goals_against, s.ci_against));
    }
    md +=
        "\nQuality figures per game (ours / theirs): ball in play, drop-balled set plays (both "
        "teams), own goals (totals), players who touched the ball (of 11), shots (on target), "
        "passes completed of made, breakaways (ending in a goal), possession.\n\n"
        "| row | in play | dropped set plays | own goals | touched | shots (on target) | passes "
        "completed / made | breakaways (goals) | possession | time (s) |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const RowSummary& s : rows) {
      md += fmt::format(
          "| {} | {:.1f}% | {:.2f} | {} / {} | {:.1f} / {:.1f} | {:.1f} ({:.1f}) / {:.1f} ({:.1f}) "
          "| {:.1f}/{:.1f} / {:.1f}/{:.1f} | {:.2f} ({:.2f}) / {:.2f} ({:.2f}) | {:.1f}% | {:.1f} "
          "|\n",
          r.rows[s.row].label, 100.0 * s.ball_in_play, s.set_plays_dropped, s.own_goals_for,
          s.own_goals_against, s.players_touched_for, s.players_touched_against, s.shots_for,
          s.on_target_for, s.shots_against, s.on_target_against, s.completed_for, s.passes_for,
          s.completed_against, s.passes_against, s.breakaways_for, s.breakaway_goals_for,
          s.breakaways_against, s.breakaway_goals_against, 100.0 * s.possession_for, s.seconds);
    }
    std::string apart;
    for (const RowSummary& s : rows) {
      const GamesRow& row = r.rows[s.row];
      if (!row.paper || !s.vs_paper || s.vs_paper->p_two >= 0.05) continue;
      apart += fmt::format("{}{} {:.2f} against the paper's {:.1f} (Welch p = {})",
                           apart.empty() ? "" : "; ", row.label, s.goals_for.mean, row.paper->mean,
                           Pv(s.vs_paper->p_two));
    }
    if (!apart.empty()) {
      md += fmt::format(
          "\nGoals per game significantly different from the paper's (two-sided "
          "Welch against its mean ± sd over 9 games, p < 0.05): {}.\n",
          apart);
    }
    md += "\nThe paper's claims, tested on these games:\n\n";
    for (const GamesClaim& c : EvaluateGamesClaims(r, n)) {
      md += fmt::format("- **{}: {}** — *{}*\n  Test: {}\n", c.id, VerdictName(c.verdict), c.claim,
                        c.test);
      for (const std::string& e : c.evidence) md += fmt::format("  - {}\n", e);
    }
    md += "\n";
  }
  md +=
      "What is ours: both teams are this project's implementations from the paper's text "
      "(CMUnited-98's and CMUnited-99's code is not used): formation, set plays, passing, "
      "dribbling and goalkeeping are ours, and the cmu98 team uses the same skills with "
      "distance and opponent-count rules instead of the ideal models, so absolute goal counts "
      "are not CMUnited's; the paper's claims are about differences between the versions. The "
      "simulator is rcssserver 19's rules with the profile's values.\n\n";
  return md;
}

}  // namespace imbbop::experiment
