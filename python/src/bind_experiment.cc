// The strategy registry, the breakaway study (RunStudy, ReplayTrial), matches (PlayMatch) and
// Table 1's games (RunGames); the long runs release the GIL.
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "bindings.h"
#include "convert.h"
#include "imbbop/agent/strategy.h"
#include "imbbop/agent/team.h"
#include "imbbop/experiment/breakaway.h"
#include "imbbop/experiment/games.h"
#include "imbbop/experiment/match.h"
#include "imbbop/experiment/results.h"
#include "imbbop/experiment/stats.h"
#include "imbbop/io/limits.h"
#include "imbbop/sim/params.h"

namespace py = pybind11;

namespace imbbop::python {
namespace {

agent::Role RoleFrom(const std::string& name) {
  const std::optional<agent::Role> r = agent::ParseRole(name);
  if (!r) {
    throw py::value_error("unknown role '" + name +
                          "' (striker, goalie, defender, midfielder, forward)");
  }
  return *r;
}

py::dict SpecDict(const agent::StrategySpec& s) {
  py::dict d;
  d["name"] = s.name;
  py::dict params;
  for (const auto& [k, v] : s.params) params[py::str(k)] = v;
  d["params"] = params;
  d["alias"] = s.alias.empty() ? py::object(py::none()) : py::object(py::str(s.alias));
  d["spec"] = s.ToString();
  d["label"] = s.Label();
  return d;
}

// a str is a one-item list
std::vector<std::string> Items(py::handle h, const char* what) {
  if (py::isinstance<py::str>(h)) return {py::cast<std::string>(h)};
  try {
    return py::cast<std::vector<std::string>>(h);
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(what) + " must be a string or a list of strings");
  }
}

Params ParamsOr(const std::optional<Params>& p) {
  Params out = p ? *p : Params::Era1999();
  out.Validate();
  return out;
}

experiment::TrialSetup Setup(double start_distance, int trial_cycle_limit, int reset_cycles,
                             double distance_jitter, double angle_jitter, double goalie_depth) {
  if (!(start_distance > 5.0 && start_distance <= 50.0)) {
    throw py::value_error("start_distance " + std::string(py::str(py::float_(start_distance))) +
                          " must be in (5, 50] (m from the goal)");
  }
  if (trial_cycle_limit <= 0) throw py::value_error("trial_cycle_limit must be > 0");
  if (reset_cycles < 0 || reset_cycles > 100000) {
    throw py::value_error("reset_cycles must be in [0, 100000]");
  }
  if (!(std::isfinite(distance_jitter) && distance_jitter >= 0.0)) {
    throw py::value_error("distance_jitter must be a finite number >= 0 (m)");
  }
  if (!(std::isfinite(angle_jitter) && angle_jitter >= 0.0)) {
    throw py::value_error("angle_jitter must be a finite number >= 0 (deg)");
  }
  if (!(std::isfinite(goalie_depth) && goalie_depth >= 0.0)) {
    throw py::value_error("goalie_depth must be a finite number >= 0 (m)");
  }
  experiment::TrialSetup s;
  s.start_distance = start_distance;
  s.trial_cycle_limit = trial_cycle_limit;
  s.reset_cycles = reset_cycles;
  s.distance_jitter = distance_jitter;
  s.angle_jitter = angle_jitter;
  s.goalie_depth = goalie_depth;
  return s;
}

void CheckThreads(int threads) {
  if (threads < 1 || threads > limits::kMaxThreads) {
    throw py::value_error("threads must be in [1, " + std::to_string(limits::kMaxThreads) + "]");
  }
}

template <class T, std::size_t N>
py::array_t<std::int64_t> IntArray(const std::array<T, N>& a) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(N));
  auto w = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < N; ++i) w(static_cast<py::ssize_t>(i)) = a[i];
  return out;
}

py::dict CellDict(const experiment::PairingResult& c) {
  py::dict d;
  d["striker"] = c.striker.Label();
  d["striker_spec"] = c.striker.ToString();
  d["goalie"] = c.goalie.Label();
  d["goalie_spec"] = c.goalie.ToString();
  d["seed"] = c.seed;
  d["cycles"] = c.cycles;
  d["attempts"] = c.attempts;
  d["goals"] = c.goals;
  d["caught"] = c.caught;
  d["missed"] = c.missed;
  d["timeouts"] = c.timeouts;
  d["shots"] = c.shots;
  d["goal_rate"] = c.goal_rate();
  d["mean_shot_distance"] = c.mean_shot_distance();
  const experiment::Interval w = experiment::Wilson(c.goals, c.attempts);
  d["wilson95"] = py::make_tuple(w.lo, w.hi);
  py::dict causes;
  for (int k = 0; k < experiment::kCauseCount; ++k) {
    causes[py::str(std::string(experiment::CauseName(static_cast<experiment::Cause>(k))))] =
        c.causes[static_cast<std::size_t>(k)];
  }
  d["causes"] = causes;
  d["margin_shots"] = IntArray(c.margin_shots);
  d["margin_goals"] = IntArray(c.margin_goals);
  d["trial_hash"] = c.trial_hash;
  d["trial_hash_hex"] = experiment::TrialHashHex(c.trial_hash);
  return d;
}

template <class T, class F>
py::array_t<T> Column(const std::vector<experiment::TrialRecord>& trials, F&& f) {
  py::array_t<T> out(static_cast<py::ssize_t>(trials.size()));
  auto w = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < trials.size(); ++i) {
    w(static_cast<py::ssize_t>(i)) = static_cast<T>(f(trials[i]));
  }
  return out;
}

py::list CauseNames() {
  py::list names;
  for (int k = 0; k < experiment::kCauseCount; ++k) {
    names.append(std::string(experiment::CauseName(static_cast<experiment::Cause>(k))));
  }
  return names;
}

py::dict TrialsDict(const std::vector<experiment::TrialRecord>& t) {
  using R = experiment::TrialRecord;
  py::dict d;
  d["cell"] = Column<std::uint32_t>(t, [](const R& r) { return r.cell; });
  d["shard"] = Column<std::uint32_t>(t, [](const R& r) { return r.shard; });
  d["index"] = Column<std::uint32_t>(t, [](const R& r) { return r.index; });
  d["seed"] = Column<std::uint64_t>(t, [](const R& r) { return r.seed; });
  d["start_time"] = Column<std::int64_t>(t, [](const R& r) { return r.start_time; });
  d["start_x"] = Column<double>(t, [](const R& r) { return r.start_x; });
  d["start_y"] = Column<double>(t, [](const R& r) { return r.start_y; });
  d["cause"] = Column<std::int64_t>(t, [](const R& r) { return static_cast<int>(r.cause); });
  d["cycles"] = Column<std::int64_t>(t, [](const R& r) { return r.cycles; });
  d["shot"] = Column<bool>(t, [](const R& r) { return r.shot; });
  d["decision_cycle"] = Column<std::int64_t>(t, [](const R& r) { return r.decision_cycle; });
  d["decision_distance"] = Column<double>(t, [](const R& r) { return r.decision_distance; });
  d["shot_margin"] = Column<double>(t, [](const R& r) { return r.shot_margin; });
  d["cycles_to_steal"] = Column<double>(t, [](const R& r) { return r.cycles_to_steal; });
  d["model_shot_speed"] = Column<double>(t, [](const R& r) { return r.model_shot_speed; });
  d["model_kicks"] = Column<std::int64_t>(t, [](const R& r) { return r.model_kicks; });
  d["shot_speed"] = Column<double>(t, [](const R& r) { return r.shot_speed; });
  d["kicks"] = Column<std::int64_t>(t, [](const R& r) { return r.kicks; });
  d["goalie_x"] = Column<double>(t, [](const R& r) { return r.goalie_x; });
  d["goalie_y"] = Column<double>(t, [](const R& r) { return r.goalie_y; });
  d["cause_names"] = CauseNames();
  return d;
}

agent::StrategySpec OneStrategy(const std::string& text, agent::Role role) {
  return agent::ParseStrategy(text, role);
}

agent::TeamSpec TeamFrom(py::handle h) {
  return agent::ParseTeam(py::cast<std::string>(h));
}

// params with a half_time (s) of the caller's, validated
Params WithHalfTime(Params p, std::optional<int> half_time) {
  if (half_time) {
    if (*half_time < 1 || *half_time > 100000) {
      throw py::value_error("half_time must be in [1, 100000] (s)");
    }
    p.half_time = *half_time;
    p.Validate();
  }
  return p;
}

}  // namespace

void BindExperiment(py::module_& m) {
  m.def(
      "strategies",
      [] {
        py::list out;
        for (const agent::StrategyInfo& s : agent::Strategies()) {
          py::dict d;
          d["name"] = s.name;
          d["role"] = std::string(agent::RoleName(s.role));
          d["doc"] = s.doc;
          py::list params;
          for (const agent::ParamSpec& p : s.params) {
            py::dict pd;
            pd["name"] = p.name;
            pd["default"] = p.default_value;
            pd["min"] = p.min;
            pd["max"] = p.max;
            pd["doc"] = p.doc;
            pd["optional"] = p.optional;
            params.append(pd);
          }
          d["params"] = params;
          py::list aliases;
          for (const agent::StrategyAlias& a : s.aliases) {
            py::dict ad;
            ad["alias"] = a.alias;
            ad["spec"] = a.spec;
            aliases.append(ad);
          }
          d["aliases"] = aliases;
          out.append(d);
        }
        return out;
      },
      "Every registered strategy: name, role, doc, params (name, default, min, max, doc), aliases");
  m.def(
      "aliases",
      [] {
        py::dict d;
        for (const auto& [alias, spec] : agent::Aliases()) d[py::str(alias)] = spec;
        return d;
      },
      "Every alias (s1..s5, g1..g3) to its strategy string");
  m.def(
      "parse_strategy",
      [](const std::string& text, const std::string& role) {
        return SpecDict(OneStrategy(text, RoleFrom(role)));
      },
      py::arg("text"), py::arg("role") = "striker",
      "A strategy string parsed for role: name, params, alias, spec, label");
  m.def(
      "parse_strategy_list",
      [](py::object items, const std::string& role) {
        py::list out;
        for (const agent::StrategySpec& s :
             agent::ParseStrategyList(Items(items, "items"), RoleFrom(role))) {
          out.append(SpecDict(s));
        }
        return out;
      },
      py::arg("items"), py::arg("role") = "striker",
      "Strategy strings (all, aliases, LO:HI:STEP sweeps) expanded for role");
  m.def(
      "parse_team",
      [](const std::string& text) {
        const agent::TeamSpec t = agent::ParseTeam(text);
        py::dict d;
        d["kind"] = std::string(agent::TeamKindName(t.kind));
        d["breakaway"] = SpecDict(t.breakaway);
        py::dict params;
        for (const auto& [k, v] : t.params) params[py::str(k)] = v;
        d["params"] = params;
        d["spec"] = t.ToString();
        d["label"] = t.Label();
        return d;
      },
      py::arg("text"), "A team spec (cmu99, cmu98, cmu99(breakaway=s2), ...) parsed");

  m.def(
      "run_study",
      [](py::object strikers, py::object goalies, std::optional<Params> params, std::int64_t cycles,
         std::uint64_t seed, int threads, bool keep_trials, double start_distance,
         int trial_cycle_limit, int reset_cycles, double distance_jitter, double angle_jitter,
         double goalie_depth) {
        if (cycles <= 0) throw py::value_error("cycles must be > 0");
        if (cycles > limits::kMaxCyclesPerPairing) {
          throw py::value_error(
              "cycles must be <= " + std::to_string(limits::kMaxCyclesPerPairing) + " per pairing");
        }
        CheckThreads(threads);
        experiment::StudyConfig c;
        c.setup = Setup(start_distance, trial_cycle_limit, reset_cycles, distance_jitter,
                        angle_jitter, goalie_depth);
        c.strikers = agent::ParseStrategyList(Items(strikers, "strikers"), agent::Role::kStriker);
        c.goalies = agent::ParseStrategyList(Items(goalies, "goalies"), agent::Role::kGoalie);
        const auto pairings = static_cast<std::int64_t>(c.strikers.size() * c.goalies.size());
        if (cycles > limits::kMaxTotalCycles / std::max<std::int64_t>(1, pairings)) {
          throw py::value_error("cycles " + std::to_string(cycles) + " x " +
                                std::to_string(pairings) + " pairings is more than the limit of " +
                                std::to_string(limits::kMaxTotalCycles) + " cycles in all");
        }
        c.params = ParamsOr(params);
        c.cycles_per_pairing = cycles;
        c.seed = seed;
        c.threads = threads;
        c.keep_trials = keep_trials;
        experiment::StudyResult r;
        {
          py::gil_scoped_release release;
          r = experiment::RunStudy(c);
        }
        py::dict d;
        py::list cells;
        for (const experiment::PairingResult& cell : r.cells) cells.append(CellDict(cell));
        d["cells"] = cells;
        py::list sl, gl;
        for (const agent::StrategySpec& s : c.strikers) sl.append(s.Label());
        for (const agent::StrategySpec& g : c.goalies) gl.append(g.Label());
        d["strikers"] = sl;
        d["goalies"] = gl;
        d["seed"] = seed;
        d["cycles"] = cycles;
        d["profile"] = c.params.profile;
        py::list labels;
        for (int b = 0; b < experiment::kMarginBins; ++b) {
          labels.append(experiment::MarginBinLabel(b));
        }
        d["margin_bin_labels"] = labels;
        d["cause_names"] = CauseNames();
        d["seconds"] = r.seconds;
        if (keep_trials) d["trials"] = TrialsDict(r.trials);
        return d;
      },
      py::arg("strikers") = std::vector<std::string>{"all"},
      py::arg("goalies") = std::vector<std::string>{"all"}, py::arg("params") = py::none(),
      py::arg("cycles") = 10000, py::arg("seed") = 1, py::arg("threads") = 1,
      py::arg("keep_trials") = false, py::arg("start_distance") = 30.0,
      py::arg("trial_cycle_limit") = 300, py::arg("reset_cycles") = 0,
      py::arg("distance_jitter") = 1.0, py::arg("angle_jitter") = 15.0,
      py::arg("goalie_depth") = 1.0,
      "The breakaway study: every striker against every goalie for cycles per pairing");

  m.def(
      "replay_trial",
      [](const std::string& striker, const std::string& goalie, std::uint64_t trial_seed,
         std::optional<Params> params, int start_time, double start_distance, int trial_cycle_limit,
         double distance_jitter, double angle_jitter, double goalie_depth) {
        const agent::StrategySpec s = OneStrategy(striker, agent::Role::kStriker);
        const agent::StrategySpec g = OneStrategy(goalie, agent::Role::kGoalie);
        const experiment::TrialSetup setup = Setup(start_distance, trial_cycle_limit, 0,
                                                   distance_jitter, angle_jitter, goalie_depth);
        const Params p = ParamsOr(params);
        experiment::TrialRecord r;
        {
          py::gil_scoped_release release;
          r = experiment::ReplayTrial(p, s, g, trial_seed, start_time, setup);
        }
        return TrialRecordDict(r);
      },
      py::arg("striker"), py::arg("goalie"), py::arg("trial_seed"), py::arg("params") = py::none(),
      py::arg("start_time") = 0, py::arg("start_distance") = 30.0,
      py::arg("trial_cycle_limit") = 300, py::arg("distance_jitter") = 1.0,
      py::arg("angle_jitter") = 15.0, py::arg("goalie_depth") = 1.0,
      "One breakaway trial played again from its seed: its record (m, m/cycle, cycles)");

  m.def(
      "play_match",
      [](py::object left, py::object right, std::uint64_t seed, std::optional<Params> params,
         bool keep_records, std::optional<int> half_time, std::int64_t max_cycles) {
        const agent::TeamSpec l = TeamFrom(left);
        const agent::TeamSpec r = TeamFrom(right);
        const Params p = WithHalfTime(ParamsOr(params), half_time);
        experiment::MatchOptions opt;
        opt.seed = seed;
        opt.keep_records = keep_records;
        opt.game.max_cycles = max_cycles;
        nlohmann::json j;
        {
          py::gil_scoped_release release;
          j = experiment::MatchResultJson(experiment::PlayMatch(p, l, r, opt));
        }
        return ToPython(j);
      },
      py::arg("left") = "cmu99", py::arg("right") = "cmu98", py::arg("seed") = 1,
      py::arg("params") = py::none(), py::arg("keep_records") = true,
      py::arg("half_time") = py::none(), py::arg("max_cycles") = -1,
      "A whole match (default era1999); its summary (cycles, m, m/cycle) as MatchResultJson");

  m.def(
      "run_games",
      [](py::object versions, const std::string& opponent, int games, int scale, bool self_play,
         std::uint64_t seed, int threads, std::optional<Params> params, bool normal_time_only,
         std::optional<int> half_time) {
        if (games < 1) throw py::value_error("games must be >= 1");
        if (scale < 1) throw py::value_error("scale must be >= 1");
        CheckThreads(threads);
        experiment::GamesConfig cfg;
        if (!versions.is_none()) {
          cfg.versions.clear();
          for (const std::string& v : Items(versions, "versions")) {
            cfg.versions.push_back(agent::ParseTeam(v));
          }
          if (cfg.versions.empty()) throw py::value_error("versions: give at least one team");
        }
        cfg.opponent = agent::ParseTeam(opponent);
        cfg.params = WithHalfTime(ParamsOr(params), half_time);
        cfg.profile = cfg.params.profile;
        cfg.games = games;
        cfg.scale = scale;
        cfg.self_play = self_play;
        cfg.seed = seed;
        cfg.threads = threads;
        cfg.normal_time_only = normal_time_only;
        experiment::GamesMeta meta;
        meta.version = IMBBOP_VERSION;
        meta.command = "imbbop.run_games(...)";
        std::string text;
        {
          py::gil_scoped_release release;
          const experiment::GamesResult r = experiment::RunGames(cfg);
          text = experiment::GamesJson(cfg, r, meta);
        }
        return ToPython(nlohmann::ordered_json::parse(text));
      },
      py::arg("versions") = py::none(), py::arg("opponent") = "cmu98", py::arg("games") = 9,
      py::arg("scale") = 1, py::arg("self_play") = true, py::arg("seed") = 1,
      py::arg("threads") = 1, py::arg("params") = py::none(), py::arg("normal_time_only") = true,
      py::arg("half_time") = py::none(),
      "The paper's Table 1 games (default era1999): games.json as a dict (goals per game)");
}

}  // namespace imbbop::python
